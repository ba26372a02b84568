//! GLSL's `inout` and `out` parameters copy: the argument is copied in
//! before the call and out after it. naga's GLSL frontend passes a pointer
//! instead, and where the argument is a part of a variable — an array's
//! element or a vector's component, `f(v[i])` — that pointer is an access
//! chain that naga 30.0.2's SPIR-V writer never writes before the call: it
//! panics (`block.rs:3847`, "Expression … is not cached"), inside wgpu,
//! after the validator accepted the module. Real Shadertoy shaders do this.
//!
//! So the module is mended right after the parse, where only the IR can
//! say it: such an argument goes through a local variable of the
//! parameter's type, stored from the part before the call and stored back
//! after it — GLSL's own meaning of the call, which the writers take. A
//! whole variable passed as it is keeps its pointer.

use naga::{Block, Expression, Function, Handle, LocalVariable, Module, Span, Statement, TypeInner};

/// Mends every call in `module` that passes a part of a variable to a
/// pointer parameter.
pub(crate) fn copy_inout_parts(module: &mut Module) {
    let parameters: Vec<Vec<Option<Handle<naga::Type>>>> = module
        .functions
        .iter()
        .map(|(_, function)| {
            function
                .arguments
                .iter()
                .map(|argument| match module.types[argument.ty].inner {
                    TypeInner::Pointer { base, .. } => Some(base),
                    _ => None,
                })
                .collect()
        })
        .collect();
    let mend = |function: &mut Function| {
        let body = std::mem::take(&mut function.body);
        function.body = mend_block(body, function, &parameters);
    };
    for (_, function) in module.functions.iter_mut() {
        mend(function);
    }
    for entry in &mut module.entry_points {
        mend(&mut entry.function);
    }
}

/// The pointee type of each pointer parameter of each function, by the
/// function's index.
type Parameters = [Vec<Option<Handle<naga::Type>>>];

fn mend_block(block: Block, function: &mut Function, parameters: &Parameters) -> Block {
    let mut mended = Block::with_capacity(block.len());
    for (statement, span) in block.span_into_iter() {
        let statement = match statement {
            Statement::Block(inner) => Statement::Block(mend_block(inner, function, parameters)),
            Statement::If { condition, accept, reject } => Statement::If {
                condition,
                accept: mend_block(accept, function, parameters),
                reject: mend_block(reject, function, parameters),
            },
            Statement::Loop { body, continuing, break_if } => Statement::Loop {
                body: mend_block(body, function, parameters),
                continuing: mend_block(continuing, function, parameters),
                break_if,
            },
            Statement::Switch { selector, cases } => Statement::Switch {
                selector,
                cases: cases
                    .into_iter()
                    .map(|case| naga::SwitchCase { body: mend_block(case.body, function, parameters), ..case })
                    .collect(),
            },
            Statement::Call { function: callee, mut arguments, result } => {
                let mut copied_back = Vec::new();
                for (index, argument) in arguments.iter_mut().enumerate() {
                    let Some(Some(pointee)) = parameters.get(callee.index()).and_then(|p| p.get(index)) else {
                        continue;
                    };
                    if !matches!(
                        function.expressions[*argument],
                        Expression::Access { .. } | Expression::AccessIndex { .. }
                    ) {
                        continue;
                    }
                    let part = *argument;
                    let copy = function.local_variables.append(
                        LocalVariable { name: Some("sl_inout_copy".to_string()), ty: *pointee, init: None },
                        span,
                    );
                    let copy = function.expressions.append(Expression::LocalVariable(copy), span);
                    store(&mut mended, function, (copy, part), span);
                    *argument = copy;
                    copied_back.push((part, copy));
                }
                mended.push(Statement::Call { function: callee, arguments, result }, span);
                for (part, copy) in copied_back {
                    store(&mut mended, function, (part, copy), span);
                }
                continue;
            }
            other => other,
        };
        mended.push(statement, span);
    }
    mended
}

/// Appends to `block` the store of what `from` points at into `to`.
fn store(block: &mut Block, function: &mut Function, (to, from): (Handle<Expression>, Handle<Expression>), span: Span) {
    let value = function.expressions.append(Expression::Load { pointer: from }, span);
    block.push(Statement::Emit(naga::Range::new_from_bounds(value, value)), span);
    block.push(Statement::Store { pointer: to, value }, span);
}
