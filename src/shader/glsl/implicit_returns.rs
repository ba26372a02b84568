//! A function of GLSL that returns a value may end without a `return` on
//! some path (an `if` whose every branch returns but the last `else if`,
//! say): GLSL leaves the value undefined, and drivers give zero. naga's GLSL
//! frontend ends each such path with a `return;` of no value, which its own
//! validator then refuses ("The `return` expression None does not match the
//! declared return type"), and real Shadertoy shaders do this. So right
//! after the parse each of those returns naga added (they have no place in
//! the text) returns the function's type's zero instead. A `return;` the
//! author wrote has its place, and stays an error.

use naga::{Block, Expression, Function, Handle, Module, Span, Statement};

/// Mends every function of `module` that returns a value.
pub(crate) fn return_zero_where_glsl_falls_off(module: &mut Module) {
    for (_, function) in module.functions.iter_mut() {
        mend(function);
    }
}

fn mend(function: &mut Function) {
    let Some(result) = &function.result else { return };
    let ty = result.ty;
    let mut body = std::mem::take(&mut function.body);
    let mut zero = None;
    let mut zero_value =
        || *zero.get_or_insert_with(|| function.expressions.append(Expression::ZeroValue(ty), Span::UNDEFINED));
    mend_block(&mut body, &mut zero_value);
    function.body = body;
}

fn mend_block(block: &mut Block, zero: &mut dyn FnMut() -> Handle<Expression>) {
    for (statement, span) in block.span_iter_mut() {
        match statement {
            Statement::Return { value } if value.is_none() && span.is_none_or(|span| !span.is_defined()) => {
                *value = Some(zero());
            }
            Statement::Block(inner) => mend_block(inner, zero),
            Statement::If { accept, reject, .. } => {
                mend_block(accept, zero);
                mend_block(reject, zero);
            }
            Statement::Loop { body, continuing, .. } => {
                mend_block(body, zero);
                mend_block(continuing, zero);
            }
            Statement::Switch { cases, .. } => {
                for case in cases {
                    mend_block(&mut case.body, zero);
                }
            }
            _ => {}
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parsed(text: &str) -> Module {
        let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
        let mut module = naga::front::glsl::Frontend::default().parse(&options, text).expect("parses");
        return_zero_where_glsl_falls_off(&mut module);
        module
    }

    fn validates(module: &Module) -> bool {
        naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
            .validate(module)
            .is_ok()
    }

    #[test]
    fn a_path_that_falls_off_returns_zero_and_a_written_bare_return_stays_refused() {
        let falls_off = r#"#version 450
layout(location = 0) out vec4 c;
vec3 pick(float x) {
    if (x < 0.0) { return vec3(1.0); } else if (x < 1.0) { return vec3(2.0); }
}
void main() { c = vec4(pick(0.5), 1.0); }
"#;
        assert!(validates(&parsed(falls_off)));
        let written = r#"#version 450
layout(location = 0) out vec4 c;
vec3 pick(float x) {
    if (x < 0.0) { return; }
    return vec3(x);
}
void main() { c = vec4(pick(0.5), 1.0); }
"#;
        assert!(!validates(&parsed(written)));
    }
}
