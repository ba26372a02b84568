//! Functions in the order naga's validator wants, callees first. naga's
//! GLSL frontend adds a function to the module where it is first declared,
//! so a prototype (`float noise(vec2 p);`) whose body calls a function
//! defined after the prototype puts the caller first — the validator then
//! refuses the module ("depends on … which has
//! not been processed yet"), common in Shadertoy code. The functions are
//! reordered, callees before callers, and every call renumbered.

use naga::{Arena, Expression, Function, Handle, Module, Statement};

use crate::shader::statements::each_statement;

/// The functions each function calls.
fn callees(function: &Function) -> Vec<Handle<Function>> {
    function
        .expressions
        .iter()
        .filter_map(|(_, expression)| match expression {
            Expression::CallResult(callee) => Some(*callee),
            _ => None,
        })
        .chain(calls_in(&function.body))
        .collect()
}

fn calls_in(block: &naga::Block) -> Vec<Handle<Function>> {
    let mut block = block.clone();
    let mut found = Vec::new();
    each_statement(&mut block, &mut |statement, _| {
        if let Statement::Call { function, .. } = statement {
            found.push(*function);
        }
    });
    found
}

/// Puts `module`'s functions callees first where they are not; a call
/// cycle (recursion, which GLSL forbids) is left for the validator to name.
pub(crate) fn order_callees_first(module: &mut Module) {
    let count = module.functions.len();
    let calls: Vec<Vec<Handle<Function>>> = module.functions.iter().map(|(_, f)| callees(f)).collect();
    let mut order = Vec::with_capacity(count);
    let mut state = vec![0u8; count]; // 0 unseen, 1 on the path, 2 placed
    fn visit(index: usize, calls: &[Vec<Handle<Function>>], state: &mut [u8], order: &mut Vec<usize>) -> bool {
        match state[index] {
            2 => return true,
            1 => return false,
            _ => {}
        }
        state[index] = 1;
        for callee in &calls[index] {
            if !visit(callee.index(), calls, state, order) {
                return false;
            }
        }
        state[index] = 2;
        order.push(index);
        true
    }
    for index in 0..count {
        if !visit(index, &calls, &mut state, &mut order) {
            return;
        }
    }
    if order.iter().enumerate().all(|(position, &index)| position == index) {
        return;
    }
    let mut new_index = vec![0usize; count];
    for (position, &index) in order.iter().enumerate() {
        new_index[index] = position;
    }
    let old: Vec<Handle<Function>> = module.functions.iter().map(|(handle, _)| handle).collect();
    let mut functions = Arena::new();
    let handles: Vec<Handle<Function>> = order
        .iter()
        .map(|&index| functions.append(module.functions[old[index]].clone(), module.functions.get_span(old[index])))
        .collect();
    let renumbered = |callee: Handle<Function>| handles[new_index[callee.index()]];
    let renumber = |function: &mut Function| {
        let mut expressions = Arena::new();
        for (handle, expression) in function.expressions.iter() {
            let expression = match expression {
                Expression::CallResult(callee) => Expression::CallResult(renumbered(*callee)),
                other => other.clone(),
            };
            expressions.append(expression, function.expressions.get_span(handle));
        }
        function.expressions = expressions;
        each_statement(&mut function.body, &mut |statement, _| {
            if let Statement::Call { function, .. } = statement {
                *function = renumbered(*function);
            }
        });
    };
    for (_, function) in functions.iter_mut() {
        renumber(function);
    }
    module.functions = functions;
    for entry in &mut module.entry_points {
        renumber(&mut entry.function);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_caller_before_its_prototyped_callee_validates_once_reordered() {
        let text = r#"#version 450
float twice(float x);
float half_of(float x) { return x * 0.5; }
float twice(float x) { return 4.0 * half_of(x); }
layout(location = 0) out vec4 colour;
void main() { colour = vec4(twice(1.0)); }
"#;
        let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
        let mut module = naga::front::glsl::Frontend::default().parse(&options, text).expect("parses");
        let validates = |module: &Module| {
            naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
                .validate(module)
                .is_ok()
        };
        assert!(!validates(&module), "naga 30 gives `twice` its place at the prototype, before its callee");
        order_callees_first(&mut module);
        assert!(validates(&module), "callees first");
        let names: Vec<_> = module.functions.iter().map(|(_, f)| f.name.clone().unwrap_or_default()).collect();
        assert_eq!(names, ["half_of", "twice", "main"]);
    }
}
