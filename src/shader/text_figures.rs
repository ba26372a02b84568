//! How large and deep a shader's text is, measured as `limits.rs` bounds
//! it: the tokens naga's parser will meet (GLSL's after its preprocessor,
//! WGSL's own), and from them the deepest bracket and the longest
//! statement; the longest line; the deepest block. The limits are set far
//! above what real shaders measure here (`docs/limits.md`, measured by
//! `cargo test --test suite real_shader_maxima -- --nocapture`).

use super::glsl_text::without_comments;
use super::limits::Crossed;
use super::limits::{deepest_block, deepest_tokens};
use super::preprocess::preprocess;
use super::tokens::{Token, tokens};
use super::{ComposedShader, Diagnostic, Language, ShaderSource, validate};

/// The figures of one shader, composed.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct TextFigures {
    pub bytes: usize,
    pub longest_line: usize,
    /// Tokens after the preprocessor (GLSL) or as written (WGSL).
    pub tokens: usize,
    /// The deepest `(`, `[` and `{` nest, counted together.
    pub nesting: usize,
    pub statement_tokens: usize,
    /// The deepest blocks nest in naga's module; `None` where it does not validate.
    pub block_depth: Option<usize>,
}

/// The tokens naga's parser will meet in `shader`, or the preprocessor's limit it crossed.
pub(super) fn parser_tokens(shader: &ComposedShader) -> Result<Vec<Token>, Crossed> {
    match shader.language {
        Language::Wgsl => Ok(tokens(&without_comments(&shader.text), 0)),
        Language::Glsl | Language::LegacyGlsl | Language::Shadertoy(_) => preprocess(&shader.text),
    }
}

/// Measures `source` composed with what it imports.
pub fn text_figures(source: &ShaderSource) -> Result<TextFigures, Diagnostic> {
    let composed = ComposedShader::compose(source)?;
    let tokens = parser_tokens(&composed).map_err(|crossed| composed.diagnostic(None, crossed.message))?;
    let (nesting, statement_tokens) = deepest_tokens(&tokens);
    Ok(TextFigures {
        bytes: composed.text.len(),
        longest_line: composed.text.lines().map(str::len).max().unwrap_or(0),
        tokens: tokens.len(),
        nesting,
        statement_tokens,
        block_depth: validate(&composed).ok().map(|(module, _)| deepest_block(&module)),
    })
}
