//! What GLSL says and WGSL cannot, said in WGSL before naga's WGSL writer
//! sees it: a `switch` case that falls through into the next, which the
//! writer refuses ("fall-through switch case block"). (GLSL's `isnan` and
//! `isinf`, which it refuses too, a Shadertoy pass already tests by their
//! bits, `glsl/naga_rewrites.rs`.) WGSL has no fall-through, but it has cases of several
//! values. A run of cases falling into one another becomes one case of all
//! their values, each body guarded by whether the selector is a value that
//! reaches it: `case 0: a(); case 1: b(); break;` is `case 0, 1: { if (s ==
//! 0) { a(); } b(); }`. A `break` inside a guard still leaves the switch, as
//! it did. A case that ends in a `return` or a discard is not falling,
//! however it is marked. A run may end in `default` (its body needs no
//! guard); one where `default` falls into a later case, or that falls out of
//! the switch's last case, is left as it is (and refused).
//!
//! The module is validated again before it is written.

use naga::{
    Arena, BinaryOperator, Block, Expression, Handle, Literal, Module, Range, Span, Statement, SwitchCase, SwitchValue,
};

/// `module` with its falling cases said as WGSL can, or `None` where it has none.
pub(super) fn said_in_wgsl(module: &Module) -> Option<Module> {
    let functions = || {
        module
            .functions
            .iter()
            .map(|(_, function)| function)
            .chain(module.entry_points.iter().map(|entry| &entry.function))
    };
    if !functions().any(|function| falls_through(&function.body)) {
        return None;
    }
    let mut module = module.clone();
    let functions = module.functions.iter_mut().map(|(_, function)| function);
    for function in functions.chain(module.entry_points.iter_mut().map(|entry| &mut entry.function)) {
        let mut body = std::mem::take(&mut function.body);
        merge_fall_through(&mut body, &mut function.expressions);
        function.body = body;
    }
    Some(module)
}

/// The blocks directly inside `statement`.
fn inner_blocks(statement: &Statement) -> Vec<&Block> {
    match statement {
        Statement::Block(inner) => vec![inner],
        Statement::If { accept, reject, .. } => vec![accept, reject],
        Statement::Loop { body, continuing, .. } => vec![body, continuing],
        Statement::Switch { cases, .. } => cases.iter().map(|case| &case.body).collect(),
        _ => Vec::new(),
    }
}

/// Whether a `switch` in `block` has a case with code that falls through.
fn falls_through(block: &Block) -> bool {
    block.iter().any(|statement| {
        let here = matches!(statement, Statement::Switch { cases, .. }
            if cases.iter().any(|case| case.fall_through && !case.body.is_empty()));
        here || inner_blocks(statement).into_iter().any(falls_through)
    })
}

/// Merges every run of falling cases in `block`, inner blocks first.
fn merge_fall_through(block: &mut Block, expressions: &mut Arena<Expression>) {
    for (statement, _) in block.span_iter_mut() {
        match statement {
            Statement::Block(inner) => merge_fall_through(inner, expressions),
            Statement::If { accept, reject, .. } => {
                merge_fall_through(accept, expressions);
                merge_fall_through(reject, expressions);
            }
            Statement::Loop { body, continuing, .. } => {
                merge_fall_through(body, expressions);
                merge_fall_through(continuing, expressions);
            }
            Statement::Switch { selector, cases } => {
                for case in cases.iter_mut() {
                    merge_fall_through(&mut case.body, expressions);
                }
                merge_runs(*selector, cases, expressions);
            }
            _ => {}
        }
    }
}

/// Each run of cases that fall into one another, ending in one that does
/// not, as one case of all their values (see the module's comment).
fn merge_runs(selector: Handle<Expression>, cases: &mut [SwitchCase], expressions: &mut Arena<Expression>) {
    // A case that ends in a return (or a discard) cannot reach the next, whatever it is marked.
    for case in cases.iter_mut() {
        if leaves(&case.body) {
            case.fall_through = false;
        }
    }
    let mut start = 0;
    while start < cases.len() {
        let mut last = start;
        while last < cases.len() && cases[last].fall_through {
            last += 1;
        }
        if last == cases.len() {
            return; // The last case falls out of the switch: left as it is.
        }
        // Every case but the last is guarded by its values: `default` may only end the run.
        let run = &cases[start..=last];
        let has_code = run[..run.len() - 1].iter().any(|case| !case.body.is_empty());
        let default_inside = run[..run.len() - 1].iter().any(|case| case.value == SwitchValue::Default);
        if has_code && !default_inside {
            let mut merged = Block::new();
            let mut values = Vec::new();
            for case in &mut cases[start..last] {
                values.push(case.value);
                if case.body.is_empty() {
                    continue;
                }
                // The guard first: a body is taken only where it gets one.
                let Some((guard, emitted)) = any_of(selector, &values, expressions) else { continue };
                let body = std::mem::take(&mut case.body);
                merged.push(Statement::Emit(emitted), Span::UNDEFINED);
                merged.push(Statement::If { condition: guard, accept: body, reject: Block::new() }, Span::UNDEFINED);
            }
            merged.extend_block(std::mem::take(&mut cases[last].body));
            cases[last].body = merged;
        }
        start = last + 1;
    }
}

/// Whether every path through `block` ends in a return, a discard, a break
/// or a continue: the code after it is never reached.
fn leaves(block: &Block) -> bool {
    match block.last() {
        Some(Statement::Return { .. } | Statement::Kill | Statement::Break | Statement::Continue) => true,
        Some(Statement::Block(inner)) => leaves(inner),
        Some(Statement::If { accept, reject, .. }) => leaves(accept) && leaves(reject),
        _ => false,
    }
}

/// `selector == v0 || selector == v1 …`, its expressions appended to
/// `expressions`, and the range that must be emitted before it is read.
fn any_of(
    selector: Handle<Expression>,
    values: &[SwitchValue],
    expressions: &mut Arena<Expression>,
) -> Option<(Handle<Expression>, Range<Expression>)> {
    // The literals first: they are in scope without being emitted.
    let literals: Vec<Handle<Expression>> = values
        .iter()
        .filter_map(|value| {
            let literal = match *value {
                SwitchValue::I32(value) => Literal::I32(value),
                SwitchValue::U32(value) => Literal::U32(value),
                // Only the run's last case may be `default`, and it is not guarded.
                SwitchValue::Default => return None,
            };
            Some(expressions.append(Expression::Literal(literal), Span::UNDEFINED))
        })
        .collect();
    let mut first = None;
    let mut guard = None;
    for literal in literals {
        let equal = expressions
            .append(Expression::Binary { op: BinaryOperator::Equal, left: selector, right: literal }, Span::UNDEFINED);
        first.get_or_insert(equal);
        guard = Some(match guard {
            None => equal,
            Some(before) => expressions.append(
                Expression::Binary { op: BinaryOperator::LogicalOr, left: before, right: equal },
                Span::UNDEFINED,
            ),
        });
    }
    Some((guard?, Range::new_from_bounds(first?, guard?)))
}
