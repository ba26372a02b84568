//! Every statement of a block, the nested blocks' included: what the GLSL
//! path walks more than once (to place a span, to renumber a call), and
//! what the engine asks of a whole module (whether it can discard, whether
//! a loop's body writes its counter).

/// Calls `visit` on each statement of `block` and of every block inside it,
/// with the statement's span where it has one.
pub(crate) fn each_statement(
    block: &mut naga::Block,
    visit: &mut dyn FnMut(&mut naga::Statement, Option<&mut naga::Span>),
) {
    for (statement, span) in block.span_iter_mut() {
        visit(statement, span);
        match statement {
            naga::Statement::Block(inner) => each_statement(inner, visit),
            naga::Statement::If { accept, reject, .. } => {
                each_statement(accept, visit);
                each_statement(reject, visit);
            }
            naga::Statement::Loop { body, continuing, .. } => {
                each_statement(body, visit);
                each_statement(continuing, visit);
            }
            naga::Statement::Switch { cases, .. } => {
                cases.iter_mut().for_each(|case| each_statement(&mut case.body, visit));
            }
            _ => {}
        }
    }
}

/// Whether `test` holds for a statement of `block` or of a block inside it.
pub(crate) fn any_statement(block: &naga::Block, test: &mut dyn FnMut(&naga::Statement) -> bool) -> bool {
    block.iter().any(|statement| {
        test(statement)
            || match statement {
                naga::Statement::Block(inner) => any_statement(inner, test),
                naga::Statement::If { accept, reject, .. } => {
                    any_statement(accept, test) || any_statement(reject, test)
                }
                naga::Statement::Loop { body, continuing, .. } => {
                    any_statement(body, test) || any_statement(continuing, test)
                }
                naga::Statement::Switch { cases, .. } => cases.iter().any(|case| any_statement(&case.body, test)),
                _ => false,
            }
    })
}

/// Whether a function of `module` (an entry point's included) can discard
/// its fragment (`discard`, naga's `Kill`).
pub fn can_discard(module: &naga::Module) -> bool {
    let bodies = module.functions.iter().map(|(_, function)| &function.body);
    let mut bodies = bodies.chain(module.entry_points.iter().map(|entry| &entry.function.body));
    bodies.any(|body| any_statement(body, &mut |statement| matches!(statement, naga::Statement::Kill)))
}
