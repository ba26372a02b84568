//! naga's parse and validation errors as `path:line:column: message` with
//! the source line and a caret under it, and as data for the editor; each
//! placed in the file it lies in when the shader imports others.

use naga::valid::{Capabilities, ValidationFlags, Validator};

use super::ComposedShader;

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
}

impl Diagnostic {
    /// A diagnostic at the byte `span` of `source`, or with no position.
    pub fn at(path: &str, source: &str, span: Option<naga::Span>, message: String) -> Self {
        let location = span.filter(|span| span.is_defined()).map(|span| span.location(source));
        Self::from_location(path, source, location, message)
    }

    fn from_location(path: &str, source: &str, location: Option<naga::SourceLocation>, message: String) -> Self {
        let Some(location) = location else {
            return Self { path: path.to_string(), line: None, column: None, message, source_line: None, length: 0 };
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
        }
    }

    /// `path:line:column: message`, then the line and a caret.
    pub fn render(&self) -> String {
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

/// Parses (keeping `///` doc comments, which carry parameter hints) and
/// validates a composed shader. The module and its layout info come back on
/// success; an error is placed in the file it lies in.
pub fn validate(shader: &ComposedShader) -> Result<(naga::Module, naga::valid::ModuleInfo), Diagnostic> {
    let options = naga::front::wgsl::Options { parse_doc_comments: true, ..naga::front::wgsl::Options::new() };
    let module = naga::front::wgsl::Frontend::new_with_options(options).parse(&shader.text).map_err(|error| {
        let span = error.labels().next().map(|(span, _)| span);
        shader.diagnostic(span, error.message().to_string())
    })?;
    let info = Validator::new(ValidationFlags::all(), Capabilities::default()).validate(&module).map_err(|error| {
        let mut message = error.as_inner().to_string();
        let mut cause: Option<&dyn std::error::Error> = std::error::Error::source(error.as_inner());
        while let Some(inner) = cause {
            message.push_str(&format!(": {inner}"));
            cause = inner.source();
        }
        shader.diagnostic(error.spans().next().map(|(span, _)| *span), message)
    })?;
    Ok((module, info))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn validate_text(path: &str, text: &str) -> Result<(naga::Module, naga::valid::ModuleInfo), Diagnostic> {
        let source = super::super::ShaderSource { path: None, display_name: path.to_string(), text: text.to_string() };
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
    fn a_type_error_is_found_by_validation() {
        let source =
            "@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    let x: f32 = 1u;\n    return vec4<f32>(x);\n}\n";
        let diagnostic = validate_text("typed.wgsl", source).expect_err("invalid");
        assert_eq!(diagnostic.line, Some(3), "{}", diagnostic.render());
    }
}
