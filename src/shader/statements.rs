//! Every statement of a block, the nested blocks' included: what the GLSL
//! path walks more than once (to place a span, to renumber a call).

/// Calls `visit` on each statement of `block` and of every block inside it,
/// with the statement's span where it has one.
pub fn each_statement(block: &mut naga::Block, visit: &mut dyn FnMut(&mut naga::Statement, Option<&mut naga::Span>)) {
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
