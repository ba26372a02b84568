//! One module from two: a GLSL scene pass is a vertex file and a fragment
//! file, which naga's GLSL frontend parses into a module each, while the
//! engine (the interface checks, the pipeline, the debugger) takes a scene
//! pass as one module with `vs_main` and `fs_main`, as WGSL writes it. The
//! vertex module's types, constants, globals and functions are carried into
//! the fragment module here, each handle renumbered; a uniform both stages
//! declare at the same binding becomes one global, and one declared at the
//! same binding with a different type is refused. Spans move by the offset
//! of the vertex file's text in the composed shader, so its errors and trace
//! lines stay its own.

use naga::{Arena, Expression, Handle, Span, Statement, Type, TypeInner};

use crate::shader::statements::each_statement;

/// Where each of the vertex module's handles went in the merged module.
#[derive(Default)]
struct Renumbered {
    types: Vec<Handle<Type>>,
    constants: Vec<Handle<naga::Constant>>,
    overrides: Vec<Handle<naga::Override>>,
    globals: Vec<Handle<naga::GlobalVariable>>,
    global_expressions: Vec<Handle<Expression>>,
    functions: Vec<Handle<naga::Function>>,
}

/// Why two modules could not be merged, and the span (in the vertex
/// module's own numbering, already moved by the offset) it concerns.
pub(crate) struct MergeError {
    pub message: String,
    pub span: Option<Span>,
}

/// Carries `vertex` (whose spans lie `offset` bytes into the composed text)
/// into `fragment`.
pub(crate) fn merge_vertex_into(
    fragment: &mut naga::Module,
    vertex: naga::Module,
    offset: u32,
) -> Result<(), MergeError> {
    let moved = |span: Span| shifted(span, offset);
    let mut map = Renumbered::default();
    for (handle, ty) in vertex.types.iter() {
        let inner = renumber_type(&ty.inner, &map);
        map.types
            .push(fragment.types.insert(Type { name: ty.name.clone(), inner }, moved(vertex.types.get_span(handle))));
    }
    for (kind, &ty) in &vertex.special_types.predeclared_types {
        fragment.special_types.predeclared_types.entry(kind.clone()).or_insert(map.types[ty.index()]);
    }
    for (handle, expression) in vertex.global_expressions.iter() {
        let span = moved(vertex.global_expressions.get_span(handle));
        let renumbered = renumber_expression(expression, &map, Some(&map.global_expressions))
            .ok_or_else(|| MergeError { message: unmergeable(expression), span: Some(span) })?;
        map.global_expressions.push(fragment.global_expressions.append(renumbered, span));
    }
    for (handle, constant) in vertex.constants.iter() {
        let constant = naga::Constant {
            name: constant.name.clone(),
            ty: map.types[constant.ty.index()],
            init: map.global_expressions[constant.init.index()],
        };
        map.constants.push(fragment.constants.append(constant, moved(vertex.constants.get_span(handle))));
    }
    for (handle, over) in vertex.overrides.iter() {
        let over = naga::Override {
            name: over.name.clone(),
            id: over.id,
            ty: map.types[over.ty.index()],
            init: over.init.map(|init| map.global_expressions[init.index()]),
        };
        map.overrides.push(fragment.overrides.append(over, moved(vertex.overrides.get_span(handle))));
    }
    for (handle, global) in vertex.global_variables.iter() {
        let span = moved(vertex.global_variables.get_span(handle));
        let ty = map.types[global.ty.index()];
        let shared = global.binding.as_ref().and_then(|binding| {
            let found = fragment.global_variables.iter().find(|(_, other)| other.binding.as_ref() == Some(binding));
            found.map(|(existing, other)| (existing, other, binding))
        });
        if let Some((existing, other, binding)) = shared {
            if other.ty != ty || other.space != global.space {
                return Err(MergeError {
                    message: format!(
                        "set {} binding {} is declared differently here than in the fragment shader: both stages must declare it alike",
                        binding.group, binding.binding
                    ),
                    span: Some(span),
                });
            }
            map.globals.push(existing);
            continue;
        }
        let global = naga::GlobalVariable {
            ty,
            init: global.init.map(|init| map.global_expressions[init.index()]),
            ..global.clone()
        };
        map.globals.push(fragment.global_variables.append(global, span));
    }
    for (handle, function) in vertex.functions.iter() {
        let function = renumber_function(function, &map, offset)?;
        map.functions.push(fragment.functions.append(function, moved(vertex.functions.get_span(handle))));
    }
    for entry in vertex.entry_points {
        let function = renumber_function(&entry.function, &map, offset)?;
        fragment.entry_points.push(naga::EntryPoint { function, ..entry });
    }
    Ok(())
}

/// `span` moved `offset` bytes on; an undefined span stays undefined.
pub fn shifted(span: Span, offset: u32) -> Span {
    match span.to_range().filter(|_| span.is_defined()) {
        Some(range) => Span::new(range.start as u32 + offset, range.end as u32 + offset),
        None => span,
    }
}

/// What the merge cannot carry, in words.
fn unmergeable(expression: &Expression) -> String {
    let name = format!("{expression:?}");
    let kind = name.split([' ', '(', '{']).next().unwrap_or("an expression");
    format!(
        "the vertex shader uses {kind} at module scope, which a GLSL scene pass cannot merge with its fragment shader"
    )
}

fn renumber_type(inner: &TypeInner, map: &Renumbered) -> TypeInner {
    let ty = |handle: Handle<Type>| map.types[handle.index()];
    let size = |size: naga::ArraySize| match size {
        naga::ArraySize::Pending(over) => {
            naga::ArraySize::Pending(map.overrides.get(over.index()).copied().unwrap_or(over))
        }
        other => other,
    };
    match inner {
        TypeInner::Pointer { base, space } => TypeInner::Pointer { base: ty(*base), space: *space },
        TypeInner::Array { base, size: length, stride } => {
            TypeInner::Array { base: ty(*base), size: size(*length), stride: *stride }
        }
        TypeInner::BindingArray { base, size: length } => {
            TypeInner::BindingArray { base: ty(*base), size: size(*length) }
        }
        TypeInner::Struct { members, span } => TypeInner::Struct {
            members: members.iter().map(|member| naga::StructMember { ty: ty(member.ty), ..member.clone() }).collect(),
            span: *span,
        },
        other => other.clone(),
    }
}

/// `expression` with its module-level handles renumbered; operands are
/// renumbered through `operands` where given (module-scope expressions),
/// else kept (a function's expressions keep their own arena). `None` for
/// what a GLSL vertex shader does not make and the merge does not carry.
fn renumber_expression(
    expression: &Expression,
    map: &Renumbered,
    operands: Option<&[Handle<Expression>]>,
) -> Option<Expression> {
    let ty = |handle: Handle<Type>| map.types[handle.index()];
    let operand = |handle: Handle<Expression>| operands.map_or(handle, |operands| operands[handle.index()]);
    Some(match expression {
        Expression::Constant(handle) => Expression::Constant(map.constants[handle.index()]),
        Expression::Override(handle) => Expression::Override(map.overrides[handle.index()]),
        Expression::ZeroValue(handle) => Expression::ZeroValue(ty(*handle)),
        Expression::Compose { ty: handle, components } => {
            Expression::Compose { ty: ty(*handle), components: components.iter().map(|&c| operand(c)).collect() }
        }
        Expression::Splat { size, value } => Expression::Splat { size: *size, value: operand(*value) },
        Expression::Literal(_) => expression.clone(),
        _ if operands.is_some() => return None,
        Expression::GlobalVariable(handle) => Expression::GlobalVariable(map.globals[handle.index()]),
        Expression::CallResult(handle) => Expression::CallResult(map.functions[handle.index()]),
        Expression::AtomicResult { ty: handle, comparison } => {
            Expression::AtomicResult { ty: ty(*handle), comparison: *comparison }
        }
        Expression::WorkGroupUniformLoadResult { ty: handle } => {
            Expression::WorkGroupUniformLoadResult { ty: ty(*handle) }
        }
        Expression::SubgroupOperationResult { ty: handle } => Expression::SubgroupOperationResult { ty: ty(*handle) },
        Expression::CooperativeLoad { .. } | Expression::RayQueryGetIntersection { .. } => return None,
        other => other.clone(),
    })
}

fn renumber_function(function: &naga::Function, map: &Renumbered, offset: u32) -> Result<naga::Function, MergeError> {
    let moved = |span: Span| shifted(span, offset);
    let ty = |handle: Handle<Type>| map.types[handle.index()];
    let mut expressions = Arena::new();
    for (handle, expression) in function.expressions.iter() {
        let span = moved(function.expressions.get_span(handle));
        let renumbered = renumber_expression(expression, map, None)
            .ok_or_else(|| MergeError { message: unmergeable(expression), span: Some(span) })?;
        expressions.append(renumbered, span);
    }
    let mut local_variables = Arena::new();
    for (handle, local) in function.local_variables.iter() {
        let local = naga::LocalVariable { ty: ty(local.ty), ..local.clone() };
        local_variables.append(local, moved(function.local_variables.get_span(handle)));
    }
    let mut body = function.body.clone();
    renumber_block(&mut body, map, &moved);
    Ok(naga::Function {
        name: function.name.clone(),
        arguments: function
            .arguments
            .iter()
            .map(|argument| naga::FunctionArgument { ty: ty(argument.ty), ..argument.clone() })
            .collect(),
        result: function.result.as_ref().map(|result| naga::FunctionResult { ty: ty(result.ty), ..result.clone() }),
        local_variables,
        expressions,
        named_expressions: function.named_expressions.clone(),
        body,
        diagnostic_filter_leaf: None,
    })
}

/// Calls renumbered and spans moved, through every nested block.
fn renumber_block(block: &mut naga::Block, map: &Renumbered, moved: &dyn Fn(Span) -> Span) {
    each_statement(block, &mut |statement, span| {
        if let Some(span) = span {
            *span = moved(*span);
        }
        if let Statement::Call { function, .. } = statement {
            *function = map.functions[function.index()];
        }
    });
}
