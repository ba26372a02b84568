//! Every statement of a block, the nested blocks' included: what the GLSL
//! path walks more than once (to place a span, to renumber a call), and
//! what the engine asks of a whole module (whether it can discard).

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

/// Whether a function of `module` (an entry point's included) can discard
/// its fragment (`discard`, naga's `Kill`).
pub fn can_discard(module: &naga::Module) -> bool {
    let bodies = module.functions.iter().map(|(_, function)| &function.body);
    let mut discards = false;
    for body in bodies.chain(module.entry_points.iter().map(|entry| &entry.function.body)) {
        each_statement(&mut body.clone(), &mut |statement, _| discards |= matches!(statement, naga::Statement::Kill));
    }
    discards
}
