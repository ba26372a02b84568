//! What GLSL says and WGSL cannot, said in WGSL: `isnan(x)` (naga's
//! `Relational::IsNan`, which its WGSL writer refuses, "Unsupported
//! relational function") becomes `x != x`, true exactly where x is NaN in
//! IEEE arithmetic. The expression keeps its handle and type, so the module
//! stays whole; it is validated again before it is written.

use naga::{BinaryOperator, Expression, Function, Module, RelationalFunction};

/// `module` with every `isnan` said as WGSL can, or `None` where it has none.
pub(super) fn said_in_wgsl(module: &Module) -> Option<Module> {
    let asks = |function: &Function| {
        function
            .expressions
            .iter()
            .any(|(_, expression)| matches!(expression, Expression::Relational { fun: RelationalFunction::IsNan, .. }))
    };
    if !module.functions.iter().any(|(_, function)| asks(function))
        && !module.entry_points.iter().any(|entry| asks(&entry.function))
    {
        return None;
    }
    let mut module = module.clone();
    let functions = module.functions.iter_mut().map(|(_, function)| function);
    for function in functions.chain(module.entry_points.iter_mut().map(|entry| &mut entry.function)) {
        for (_, expression) in function.expressions.iter_mut() {
            if let Expression::Relational { fun: RelationalFunction::IsNan, argument } = *expression {
                *expression = Expression::Binary { op: BinaryOperator::NotEqual, left: argument, right: argument };
            }
        }
    }
    Some(module)
}
