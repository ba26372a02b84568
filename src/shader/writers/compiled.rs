//! The module the writers take: the one the renderer hands wgpu, compacted
//! (a function only declared — a GLSL prototype never defined —, a helper
//! an import brought and the pass does not call: gone, as they are from what
//! the driver compiles), with every resource of the binding convention still
//! declared, read or not. A host binds each input the pass lists, and an
//! exported WGSL pass must declare each one to be a pass of shaderlab again.

use naga::{GlobalVariable, Handle, Module, StructMember, Type, TypeInner};

use super::validated;
use crate::shader::worker::on_deep_stack;

/// `module` compacted, its resources kept, and validated again.
pub fn as_compiled(module: &Module) -> Result<(Module, naga::valid::ModuleInfo), String> {
    on_deep_stack(|| {
        let mut compacted = module.clone();
        naga::compact::compact(&mut compacted, naga::compact::KeepUnused::No);
        for (handle, global) in module.global_variables.iter() {
            let Some(binding) = global.binding else { continue };
            if compacted.global_variables.iter().any(|(_, kept)| kept.binding == Some(binding)) {
                continue;
            }
            let ty = copy_type(module, &mut compacted, global.ty);
            let span = module.global_variables.get_span(handle);
            compacted.global_variables.append(GlobalVariable { ty, init: None, ..global.clone() }, span);
        }
        let info = validated(&compacted).map_err(|error| format!("compacted, it does not validate: {error}"))?;
        Ok((compacted, info))
    })
    .and_then(|compacted| compacted)
}

/// Type `ty` of `from` in `into` (the same type where `into` has it), with
/// the doc comments of a struct's members, where a parameter's annotations live.
fn copy_type(from: &Module, into: &mut Module, ty: Handle<Type>) -> Handle<Type> {
    let original = &from.types[ty];
    let inner = match &original.inner {
        TypeInner::Struct { members, span } => TypeInner::Struct {
            members: members
                .iter()
                .map(|member| StructMember { ty: copy_type(from, into, member.ty), ..member.clone() })
                .collect(),
            span: *span,
        },
        TypeInner::Array { base, size, stride } => {
            TypeInner::Array { base: copy_type(from, into, *base), size: *size, stride: *stride }
        }
        TypeInner::BindingArray { base, size } => {
            TypeInner::BindingArray { base: copy_type(from, into, *base), size: *size }
        }
        TypeInner::Pointer { base, space } => TypeInner::Pointer { base: copy_type(from, into, *base), space: *space },
        // Scalars, vectors, matrices, images and samplers name no other type.
        other => other.clone(),
    };
    let copied = into.types.insert(Type { name: original.name.clone(), inner }, from.types.get_span(ty));
    if let (TypeInner::Struct { members, .. }, Some(docs)) = (&original.inner, from.doc_comments.as_deref()) {
        for index in 0..members.len() {
            if let Some(lines) = docs.struct_members.get(&(ty, index)) {
                let into_docs = into.doc_comments.get_or_insert_with(Default::default);
                into_docs.struct_members.insert((copied, index), lines.clone());
            }
        }
    }
    copied
}
