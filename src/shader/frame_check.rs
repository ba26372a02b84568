//! The engine's `Frame` as shaders see it, read from its one WGSL definition
//! (`shaders/lib/frame.wgsl`, as embedded in this binary: the engine fills
//! exactly that layout), and the check of a `Frame` a shader declares
//! itself: member by member, name, type and byte offset, so that a member in
//! the wrong order or of the wrong type is refused at its line instead of
//! reading another member's bytes.

use std::sync::OnceLock;

use naga::common::wgsl::TypeContext;

use super::{ComposedShader, Diagnostic};

/// One member of the engine's `Frame`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct FrameMember {
    pub name: String,
    /// As WGSL writes it: `mat4x4<f32>`, `vec2<f32>`, `f32`.
    pub ty: String,
    /// Byte offset in the uniform.
    pub offset: u32,
}

/// The engine's `Frame`: its members and its size in bytes.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct FrameLayout {
    pub members: Vec<FrameMember>,
    pub size: u32,
}

/// The layout of `struct Frame` in the embedded engine module.
pub fn engine_frame() -> &'static FrameLayout {
    static LAYOUT: OnceLock<FrameLayout> = OnceLock::new();
    LAYOUT.get_or_init(|| {
        let text = super::embedded_shader("lib/frame.wgsl").unwrap_or_default();
        naga::front::wgsl::parse_str(text)
            .ok()
            .and_then(|module| {
                let (handle, _) = module.types.iter().find(|(_, ty)| ty.name.as_deref() == Some("Frame"))?;
                struct_layout(&module, handle)
            })
            .unwrap_or_default()
    })
}

/// The members and size of the struct type `handle` of `module`.
fn struct_layout(module: &naga::Module, handle: naga::Handle<naga::Type>) -> Option<FrameLayout> {
    let naga::TypeInner::Struct { members, span } = &module.types[handle].inner else { return None };
    let context = module.to_ctx();
    let members = members
        .iter()
        .map(|member| FrameMember {
            name: member.name.clone().unwrap_or_default(),
            ty: context.type_to_string(member.ty),
            offset: member.offset,
        })
        .collect();
    Some(FrameLayout { members, size: *span })
}

/// Checks the struct type `handle`, bound where the engine binds `Frame`,
/// against the engine's: it may stop early, but every member it declares
/// must be the engine's member at that place.
pub(crate) fn check_frame(
    module: &naga::Module,
    shader: &ComposedShader,
    handle: naga::Handle<naga::Type>,
    binding_span: Option<naga::Span>,
) -> Result<(), Diagnostic> {
    let engine = engine_frame();
    let Some(declared) = struct_layout(module, handle) else {
        return Err(shader
            .diagnostic(binding_span, "@group(0) @binding(0): expected `var<uniform> frame: Frame`, a struct".into()));
    };
    let struct_span = module.types.get_span(handle);
    for (index, member) in declared.members.iter().enumerate() {
        let span = shader.member_span(struct_span, &member.name);
        let Some(expected) = engine.members.get(index) else {
            return Err(shader.diagnostic(
                span,
                format!(
                    "Frame member `{}` is past the end of the engine's Frame, which has {} members (#import shaderlab::frame to use it as it is)",
                    member.name,
                    engine.members.len()
                ),
            ));
        };
        if member != expected {
            return Err(shader.diagnostic(
                span,
                format!(
                    "Frame member {index} is `{}: {}` at byte {}; the engine's is `{}: {}` at byte {} (#import shaderlab::frame to use it as it is)",
                    member.name, member.ty, member.offset, expected.name, expected.ty, expected.offset
                ),
            ));
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_engine_frame_is_read_from_its_module() {
        let frame = engine_frame();
        assert_eq!(frame.members.first().map(|m| (m.name.as_str(), m.ty.as_str())), Some(("view", "mat4x4<f32>")));
        assert!(frame.members.iter().any(|m| m.name == "output_resolution" && m.ty == "vec2<f32>"));
        assert!(frame.size > 0);
    }
}
