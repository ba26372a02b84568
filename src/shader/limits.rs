//! Bounds on a shader's text before naga reads it. naga's parsers and the
//! writers wgpu runs recurse over nesting, and a stack overflow cannot be
//! caught: it aborts the process. A shared shader can nest 20 000
//! parentheses deep, by accident (generated code) or on purpose. Each bound
//! here is far above what real shaders reach (`docs/limits.md` gives the
//! measured maxima) and is checked where it is crossed, so the refusal names
//! the line and column and the limit:
//!
//! - a file's size and its longest line, on the file as written;
//! - the nesting of `(`, `[` and `{`, and the tokens of one statement, on
//!   what the parser will meet: for GLSL the tokens after the
//!   preprocessor (`preprocess.rs`, itself bounded), for WGSL its own;
//! - the nesting of blocks in the module naga made (`if` without braces,
//!   `else if` chains), before the validator and the writers walk it.
//!
//! A statement's tokens bound the depth of an expression without brackets
//! (`a + a + … + a`), which naga's frontends also lower recursively.

use super::tokens::Token;

/// The most bytes one shader file may have.
pub const MAX_FILE_BYTES: usize = 1 << 20;
/// The longest line a shader file may have, in bytes.
pub const MAX_LINE_BYTES: usize = 64 * 1024;
/// The deepest `(`, `[` and `{` may nest, counted together.
pub const MAX_NESTING: usize = 256;
/// The most tokens one statement (between `;`, `{` and `}`) may have.
pub const MAX_STATEMENT_TOKENS: usize = 32 * 1024;
/// The deepest blocks may nest in the module (a braceless `if` is a block).
pub const MAX_BLOCK_DEPTH: usize = 512;

/// A limit crossed at byte `at` of the text checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Crossed {
    pub at: usize,
    /// How many bytes the caret marks.
    pub length: usize,
    pub message: String,
}

impl Crossed {
    /// The bytes the caret marks, as naga places a diagnostic.
    pub(crate) fn span(&self) -> naga::Span {
        naga::Span::new(self.at as u32, (self.at + self.length) as u32)
    }
}

/// The size of `text` and its longest line.
pub(crate) fn check_file(text: &str) -> Result<(), Crossed> {
    if text.len() > MAX_FILE_BYTES {
        return Err(Crossed {
            at: 0,
            length: 1,
            message: format!(
                "the file is {} bytes, more than the {MAX_FILE_BYTES} a shader may have (shaderlab's limit on file size)",
                text.len()
            ),
        });
    }
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        if line.len() > MAX_LINE_BYTES {
            return Err(Crossed {
                at: offset + MAX_LINE_BYTES.min(line.len() - 1),
                length: 1,
                message: format!(
                    "this line is {} bytes, more than the {MAX_LINE_BYTES} a line may have (shaderlab's limit on line length)",
                    line.len()
                ),
            });
        }
        offset += line.len();
    }
    Ok(())
}

/// Each of `tokens` with how deep brackets nest there and how many tokens
/// the statement it is in has reached.
fn token_depths(tokens: &[Token]) -> impl Iterator<Item = (usize, usize, &Token)> {
    let (mut depth, mut statement) = (0usize, 0usize);
    tokens.iter().map(move |token| {
        match token.text.as_str() {
            "(" | "[" | "{" => depth += 1,
            ")" | "]" | "}" => depth = depth.saturating_sub(1),
            _ => {}
        }
        statement = if matches!(token.text.as_str(), ";" | "{" | "}") { 0 } else { statement + 1 };
        (depth, statement, token)
    })
}

/// The deepest nesting of brackets in `tokens` and their longest statement.
pub(crate) fn deepest_tokens(tokens: &[Token]) -> (usize, usize) {
    token_depths(tokens)
        .fold((0, 0), |(deepest, longest), (depth, statement, _)| (deepest.max(depth), longest.max(statement)))
}

/// What the parser will meet in `tokens`: how deep brackets nest and how
/// long a statement is.
pub(crate) fn check_tokens(tokens: &[Token]) -> Result<(), Crossed> {
    for (depth, statement, token) in token_depths(tokens) {
        if depth > MAX_NESTING {
            return Err(Crossed {
                at: token.at,
                length: 1,
                message: format!(
                    "brackets nest deeper than {MAX_NESTING} here (shaderlab's limit on nesting of (, [ and {{)"
                ),
            });
        }
        if statement > MAX_STATEMENT_TOKENS {
            return Err(Crossed {
                at: token.at,
                length: token.text.len(),
                message: format!(
                    "this statement has more than {MAX_STATEMENT_TOKENS} tokens (shaderlab's limit on statement length)"
                ),
            });
        }
    }
    Ok(())
}

/// Calls `visit` with each statement of `module` that opens blocks, the
/// depth its blocks are at and its span, until `visit` breaks. Walked with
/// a stack of its own, so a module that nests too deep is measured, not
/// recursed into.
fn each_block_opener(
    module: &naga::Module,
    mut visit: impl FnMut(usize, naga::Span) -> std::ops::ControlFlow<()>,
) -> std::ops::ControlFlow<()> {
    let functions = module.functions.iter().map(|(_, function)| function);
    for function in functions.chain(module.entry_points.iter().map(|entry| &entry.function)) {
        let mut pending: Vec<(&naga::Block, usize)> = vec![(&function.body, 1)];
        while let Some((block, depth)) = pending.pop() {
            for (statement, span) in block.span_iter() {
                let inner: Vec<&naga::Block> = match statement {
                    naga::Statement::Block(inner) => vec![inner],
                    naga::Statement::If { accept, reject, .. } => vec![accept, reject],
                    naga::Statement::Loop { body, continuing, .. } => vec![body, continuing],
                    naga::Statement::Switch { cases, .. } => cases.iter().map(|case| &case.body).collect(),
                    _ => Vec::new(),
                };
                if !inner.is_empty() {
                    visit(depth + 1, *span)?;
                }
                pending.extend(inner.into_iter().map(|block| (block, depth + 1)));
            }
        }
    }
    std::ops::ControlFlow::Continue(())
}

/// How deep the blocks of `module` nest (a function's body is 1).
pub(crate) fn deepest_block(module: &naga::Module) -> usize {
    let mut deepest = 1;
    let _ = each_block_opener(module, |depth, _| {
        deepest = deepest.max(depth);
        std::ops::ControlFlow::Continue(())
    });
    deepest
}

/// The span of the first statement of `module` whose blocks nest deeper
/// than `MAX_BLOCK_DEPTH`, with the refusal.
pub(crate) fn check_block_depth(module: &naga::Module) -> Result<(), (Option<naga::Span>, String)> {
    use std::ops::ControlFlow;
    let mut crossed = None;
    let _ = each_block_opener(module, |depth, span| {
        if depth <= MAX_BLOCK_DEPTH {
            return ControlFlow::Continue(());
        }
        crossed = Some(span);
        ControlFlow::Break(())
    });
    match crossed {
        Some(span) => Err((
            Some(span).filter(|span| span.is_defined()),
            format!(
                "blocks (if, else, loops) nest deeper than {MAX_BLOCK_DEPTH} here (shaderlab's limit on block nesting)"
            ),
        )),
        None => Ok(()),
    }
}

#[cfg(test)]
mod tests {
    use super::super::tokens::tokens;
    use super::*;

    #[test]
    fn nesting_and_statements_are_refused_where_they_cross() {
        let deep = format!("x = {}1{};", "(".repeat(MAX_NESTING + 1), ")".repeat(MAX_NESTING + 1));
        let crossed = check_tokens(&tokens(&deep, 0)).expect_err("too deep");
        assert_eq!(crossed.at, 4 + MAX_NESTING, "at the bracket that crosses");
        let fine = format!("x = {}1{};", "(".repeat(MAX_NESTING), ")".repeat(MAX_NESTING));
        assert_eq!(check_tokens(&tokens(&fine, 0)), Ok(()));
        let long = format!("x = {};", vec!["a"; MAX_STATEMENT_TOKENS].join(" + "));
        assert!(check_tokens(&tokens(&long, 0)).expect_err("long").message.contains("statement length"));
    }

    #[test]
    fn files_and_lines_are_bounded() {
        assert!(check_file(&"x".repeat(MAX_FILE_BYTES + 1)).expect_err("big").message.contains("file size"));
        let line = format!("a\n{}\n", "b".repeat(MAX_LINE_BYTES + 1));
        let crossed = check_file(&line).expect_err("long line");
        assert_eq!(crossed.at, 2 + MAX_LINE_BYTES);
        assert_eq!(check_file("fine\n"), Ok(()));
    }
}
