//! naga's parse and validation errors as `path:line:column: message` with
//! the source line and a caret under it, and as data for the editor; each
//! placed in the file it lies in when the shader imports others.

use naga::valid::{Capabilities, ValidationError, ValidationFlags, Validator};

use super::caught::catch_panic;
use super::limits::{Crossed, check_block_depth, check_file, check_tokens};
use super::text_figures::parser_tokens;
use super::worker::on_deep_stack;
use super::{ComposedShader, Language};
use crate::shader::glsl::{glsl_stage, parse_glsl};

/// One error in a shader file.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}", self.render())]
pub struct Diagnostic {
    pub path: String,
    /// 1-based line and column, where naga knows them.
    pub line: Option<u32>,
    pub column: Option<u32>,
    pub message: String,
    /// The offending source line, where known.
    pub source_line: Option<String>,
    /// How many characters the caret underlines.
    pub length: u32,
    /// The errors the parser reported after this one, each at its place
    /// (naga's GLSL frontend reports every error it meets; WGSL's, one).
    pub further: Vec<Diagnostic>,
}

impl Diagnostic {
    /// A diagnostic at the byte `span` of `source`, or with no position.
    pub fn at(path: &str, source: &str, span: Option<naga::Span>, message: String) -> Self {
        // A span past the text, or inside a character, would panic naga's
        // `location`: such a span is moved back to the last place it can mean.
        let location = span.filter(|span| span.is_defined()).and_then(|span| {
            let range = span.to_range()?;
            let start = (0..=range.start.min(source.len())).rev().find(|&at| source.is_char_boundary(at))?;
            let end = range.end.clamp(start, source.len());
            Some(naga::Span::new(start as u32, end as u32).location(source))
        });
        Self::from_location(path, source, location, message)
    }

    /// A diagnostic about a file with no text at all, placed at its only
    /// place, line 1, column 1.
    pub(crate) fn at_empty_file(path: &str, message: String) -> Self {
        Self {
            path: path.to_string(),
            line: Some(1),
            column: Some(1),
            message: format!("{message} (the file is empty)"),
            source_line: Some(String::new()),
            length: 1,
            further: Vec::new(),
        }
    }

    fn from_location(path: &str, source: &str, location: Option<naga::SourceLocation>, message: String) -> Self {
        let Some(location) = location else {
            return Self {
                path: path.to_string(),
                line: None,
                column: None,
                message,
                source_line: None,
                length: 0,
                further: Vec::new(),
            };
        };
        let source_line = source.lines().nth(location.line_number.saturating_sub(1) as usize).map(str::to_string);
        let length = source
            .get(location.offset as usize..(location.offset + location.length) as usize)
            .map_or(1, |text| text.lines().next().unwrap_or("").chars().count().max(1) as u32);
        Self {
            path: path.to_string(),
            line: Some(location.line_number),
            column: Some(location.line_position),
            message,
            source_line,
            length,
            further: Vec::new(),
        }
    }

    /// This error and those reported after it, in the order reported.
    pub fn all(&self) -> impl Iterator<Item = &Diagnostic> + '_ {
        std::iter::once(self).chain(&self.further)
    }

    /// `path:line:column: message`, then the line and a caret; then each
    /// further error the same way.
    pub fn render(&self) -> String {
        let mut text = self.render_one();
        for further in &self.further {
            text.push('\n');
            text.push_str(&further.render_one());
        }
        text
    }

    /// This error alone, rendered.
    fn render_one(&self) -> String {
        let mut text = self.path.clone();
        if let (Some(line), Some(column)) = (self.line, self.column) {
            text.push_str(&format!(":{line}:{column}"));
        }
        text.push_str(": ");
        text.push_str(&self.message);
        if let (Some(source_line), Some(column)) = (&self.source_line, self.column) {
            let indent: String = source_line
                .chars()
                .take(column.saturating_sub(1) as usize)
                .map(|c| if c == '\t' { '\t' } else { ' ' })
                .collect();
            text.push_str(&format!("\n    {source_line}\n    {indent}{}", "^".repeat(self.length as usize)));
        }
        text
    }
}

/// Parses (WGSL keeping `///` doc comments, which carry parameter hints;
/// GLSL through `glsl::parse_glsl`) and validates a composed shader. The module and its layout info come back on
/// success; an error is placed in the file it lies in.
pub fn validate(shader: &ComposedShader) -> Result<(naga::Module, naga::valid::ModuleInfo), Diagnostic> {
    // On a deep stack (`worker.rs`): what the limits let through has room there.
    on_deep_stack(|| validate_here(shader))
        .unwrap_or_else(|reason| Err(shader.diagnostic(None, format!("reading this shader failed: {reason}"))))
}

fn validate_here(shader: &ComposedShader) -> Result<(naga::Module, naga::valid::ModuleInfo), Diagnostic> {
    let crossed = |crossed: Crossed| shader.diagnostic(Some(crossed.span()), crossed.message);
    check_file(&shader.text).map_err(crossed)?;
    // The one place a language becomes naga's IR: GLSL (a Shadertoy pass is
    // composed to a GLSL fragment shader) of the stage its extension says, or WGSL.
    let stage = match shader.language {
        Language::Wgsl => None,
        Language::Shadertoy(_) => Some(naga::ShaderStage::Fragment),
        Language::Glsl | Language::LegacyGlsl => {
            Some(glsl_stage(shader.root_name()).unwrap_or(naga::ShaderStage::Fragment))
        }
    };
    // What the parser will meet: GLSL's tokens after its (bounded) preprocessor.
    let tokens = parser_tokens(shader).map_err(crossed)?;
    check_tokens(&tokens).map_err(crossed)?;
    let module = match stage {
        Some(stage) => parse_glsl(shader, stage)?,
        None => {
            let options = naga::front::wgsl::Options { parse_doc_comments: true, ..naga::front::wgsl::Options::new() };
            naga::front::wgsl::Frontend::new_with_options(options).parse(&shader.text).map_err(|error| {
                let span = error.labels().next().map(|(span, _)| span);
                shader.diagnostic(span, error.message().to_string())
            })?
        }
    };
    check_block_depth(&module).map_err(|(span, message)| shader.diagnostic(span, message))?;
    // naga's validator has panicked on modules its GLSL frontend made: caught
    // here, a panic is an error of the shader's file, never a crash.
    let validated = catch_panic(|| {
        Validator::new(ValidationFlags::all(), Capabilities::default()).validate(&module).map_err(Box::new)
    })
    .map_err(|reason| shader.diagnostic(None, format!("naga's validator panicked on this shader: {reason}")))?;
    let info = validated.map_err(|error| {
        let mut message = error.as_inner().to_string();
        let mut cause: Option<&dyn std::error::Error> = std::error::Error::source(error.as_inner());
        while let Some(inner) = cause {
            message.push_str(&format!(": {inner}"));
            cause = inner.source();
        }
        // naga labels the outer item first (the function), then what in it
        // is wrong (the expression): the last label is the most precise.
        let span = error
            .spans()
            .filter(|(span, _)| span.is_defined())
            .last()
            .map(|(span, _)| *span)
            .or_else(|| fallback_span(&module, error.as_inner(), &shader.text));
        shader.diagnostic(span, message)
    })?;
    Ok((module, info))
}

/// Where an error naga gives no span for lies: the declaration of the type,
/// constant, global, function or entry point it names, found in the text
/// where naga kept no span for it. `None` leaves the error at the top of the
/// shader's own file.
fn fallback_span(module: &naga::Module, error: &ValidationError, text: &str) -> Option<naga::Span> {
    use naga::common::wgsl::TypeContext;
    let defined = |span: naga::Span| span.is_defined().then_some(span);
    match error {
        ValidationError::Type { handle, name, .. } => defined(module.types.get_span(*handle))
            .or_else(|| find_word(text, &format!("struct {name}")).filter(|_| !name.is_empty()))
            .or_else(|| find_word(text, &module.to_ctx().type_to_string(*handle)))
            .or_else(|| scalar_of(&module.types[*handle].inner).and_then(|scalar| find_word(text, scalar))),
        ValidationError::Constant { handle, name, .. } => {
            defined(module.constants.get_span(*handle)).or_else(|| find_word(text, &format!("const {name}")))
        }
        ValidationError::Override { handle, name, .. } => {
            defined(module.overrides.get_span(*handle)).or_else(|| find_word(text, &format!("override {name}")))
        }
        ValidationError::GlobalVariable { handle, name, .. } => {
            defined(module.global_variables.get_span(*handle)).or_else(|| find_word(text, name))
        }
        ValidationError::Function { handle, name, .. } => {
            defined(module.functions.get_span(*handle)).or_else(|| find_word(text, &format!("fn {name}")))
        }
        ValidationError::EntryPoint { name, .. } => find_word(text, &format!("fn {name}")),
        ValidationError::ConstExpression { handle, .. } | ValidationError::ArraySizeError { handle } => {
            defined(module.global_expressions.get_span(*handle))
        }
        _ => None,
    }
}

/// The WGSL name of the scalar a type is made of, for a type written out
/// with no declaration of its own (`f64` inside `vec3<f64>`).
fn scalar_of(inner: &naga::TypeInner) -> Option<&'static str> {
    let scalar = match inner {
        naga::TypeInner::Scalar(scalar)
        | naga::TypeInner::Vector { scalar, .. }
        | naga::TypeInner::Matrix { scalar, .. } => *scalar,
        naga::TypeInner::Atomic(scalar) => *scalar,
        _ => return None,
    };
    Some(match (scalar.kind, scalar.width) {
        (naga::ScalarKind::Float, 8) => "f64",
        (naga::ScalarKind::Float, 2) => "f16",
        (naga::ScalarKind::Sint, 8) => "i64",
        (naga::ScalarKind::Uint, 8) => "u64",
        _ => return None,
    })
}

/// The first place `needle` stands in `text` as whole words, outside `//` comments.
pub(super) fn find_word(text: &str, needle: &str) -> Option<naga::Span> {
    if needle.is_empty() {
        return None;
    }
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split("//").next().unwrap_or("");
        let mut from = 0;
        while let Some(found) = code[from..].find(needle) {
            let start = from + found;
            let end = start + needle.len();
            let before = code[..start].chars().next_back().is_none_or(|c| !is_ident(c));
            let after = code[end..].chars().next().is_none_or(|c| !is_ident(c));
            if before && after {
                return Some(naga::Span::new((offset + start) as u32, (offset + end) as u32));
            }
            from = start + needle.len().max(1);
        }
        offset += line.len();
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    fn validate_text(path: &str, text: &str) -> Result<(naga::Module, naga::valid::ModuleInfo), Diagnostic> {
        let source = super::super::ShaderSource::new(path, text);
        validate(&ComposedShader::compose(&source)?)
    }

    #[test]
    fn a_syntax_error_names_its_line_and_column() {
        let source = "@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    return vec4<f32>(1.0) +;\n}\n";
        let diagnostic = validate_text("broken.wgsl", source).expect_err("invalid");
        assert_eq!(diagnostic.line, Some(3));
        let text = diagnostic.render();
        assert!(text.starts_with("broken.wgsl:3:"), "{text}");
        assert!(text.contains("return vec4<f32>(1.0) +;"), "{text}");
        assert!(text.contains('^'), "{text}");
    }

    #[test]
    fn a_span_past_the_text_or_inside_a_character_is_placed_not_panicked_on() {
        let text = "fn é() {}\n";
        let beyond = Diagnostic::at("a.wgsl", text, Some(naga::Span::new(40, 44)), "x".into());
        assert_eq!(beyond.line, Some(2));
        let inside = Diagnostic::at("a.wgsl", text, Some(naga::Span::new(4, 5)), "x".into());
        assert_eq!((inside.line, inside.column), (Some(1), Some(4)));
    }

    #[test]
    fn a_type_error_is_found_by_validation() {
        let source = r#"@fragment
fn fs_main() -> @location(0) vec4<f32> {
    let x: f32 = 1u;
    return vec4<f32>(x);
}
"#;
        let diagnostic = validate_text("typed.wgsl", source).expect_err("invalid");
        assert_eq!(diagnostic.line, Some(3), "{}", diagnostic.render());
    }
}
