//! GLSL 4.50 (the Vulkan style most engines and tools write) through naga's
//! GLSL frontend into the same IR as WGSL, at the one place a shader's text
//! becomes a module (`diagnostic::validate`): after it nothing knows which
//! language a pass was written in. A file is GLSL by its extension: `.frag`
//! for a filter pass, `.comp` for a compute pass, a `.frag` with its `.vert`
//! for a scene pass (each stage parsed alone, then merged: `merge.rs`).
//!
//! What WGSL's frontend gives and GLSL's does not is made here: the entry
//! point (GLSL's `main`) takes the convention's name, `fs_main` or
//! `cs_main`, and the `//` comments above each member of a uniform block
//! become its doc comments, so that `@range`, `@default`, … annotate a GLSL
//! parameter as `///` does a WGSL one. naga's GLSL frontend is known to
//! panic on some inputs: a panic inside it is caught and reported as an
//! error of the file, never a crash.
//!
//! `#include` is the composer's (`compose.rs`), and so is the translation of
//! GLSL 1.10/1.20 (`legacy/`), which reaches this file as 4.50; 1.30 to
//! 3.30 are refused with their version.

pub(super) mod array_declarations;
pub(super) mod call_order;
pub(super) mod implicit_returns;
pub(super) mod inout_copies;
pub(super) mod legacy;
pub(super) mod merge;
pub(super) mod naga_rewrites;
pub(super) mod sampler_params;
pub(super) mod shadertoy;

use naga::front::glsl::ErrorKind;
use pp_rs::token::PreprocessorError;

use crate::shader::caught::catch_panic;
use crate::shader::statements::each_statement;
use crate::shader::{ComposedShader, Diagnostic, Language, PassInterface, ShaderSource};
use call_order::order_callees_first;
use legacy::{Dialect, dialect};
use merge::{merge_vertex_into, shifted};

/// How many of the errors naga's GLSL frontend reports for one file are
/// kept: every one a file of errors is likely to have, without a wall of
/// repeats for a file that is not GLSL at all.
const MAX_REPORTED_ERRORS: usize = 16;

/// The stage a GLSL file is, by its extension; `None` for any other file.
pub fn glsl_stage(name: &str) -> Option<naga::ShaderStage> {
    match name.rsplit_once('.').map(|(_, extension)| extension) {
        Some("frag") => Some(naga::ShaderStage::Fragment),
        Some("comp") => Some(naga::ShaderStage::Compute),
        Some("vert") => Some(naga::ShaderStage::Vertex),
        // A Shadertoy pass's file (`shadertoy/`); an included `.glsl` is never parsed alone.
        Some("glsl") => Some(naga::ShaderStage::Fragment),
        _ => None,
    }
}

/// Why `source` (with the vertex file it names, if any) cannot be the
/// shader of a pass with `interface`; `None` where it can.
pub fn glsl_refusal(source: &ShaderSource, interface: PassInterface) -> Option<String> {
    let vertex_stage = source.vertex().map(|vertex| glsl_stage(&vertex.display_name));
    if matches!(source.language, Language::Shadertoy(_)) {
        // The site's convention makes a fragment shader of it, whatever its name.
        return None;
    }
    let plain_glsl = matches!(source.language, Language::Glsl | Language::LegacyGlsl);
    let Some(stage) = glsl_stage(&source.display_name).filter(|_| plain_glsl) else {
        return vertex_stage.map(|_| {
            "a WGSL scene pass has its vertex stage (vs_main) in its own file: only a GLSL scene pass names a vertex shader"
                .to_string()
        });
    };
    match (interface, stage) {
        (PassInterface::Filter { .. }, naga::ShaderStage::Fragment)
        | (PassInterface::Compute { .. }, naga::ShaderStage::Compute) => None,
        (PassInterface::Scene, naga::ShaderStage::Fragment) => match vertex_stage {
            Some(Some(naga::ShaderStage::Vertex)) => None,
            Some(_) => Some("a GLSL scene pass's vertex shader is a .vert file".to_string()),
            None => Some(
                "a GLSL scene pass names its vertex shader as well: scene: \"x.frag\", vertex: \"x.vert\"".to_string(),
            ),
        },
        (PassInterface::Scene, _) => Some(
            "a GLSL scene pass names its fragment shader (a .frag file) as scene, and its .vert as vertex".to_string(),
        ),
        (PassInterface::Filter { .. }, _) => {
            Some("a filter pass's GLSL is a fragment shader (a .frag file)".to_string())
        }
        (PassInterface::Compute { .. }, _) => {
            Some("a compute pass's GLSL is a compute shader (a .comp file)".to_string())
        }
    }
}

/// The convention's name for a stage's entry point.
fn entry_name(stage: naga::ShaderStage) -> &'static str {
    match stage {
        naga::ShaderStage::Vertex => "vs_main",
        naga::ShaderStage::Compute => "cs_main",
        _ => "fs_main",
    }
}

/// Parses `shader` as GLSL of `stage`: the module as the WGSL frontend
/// would have made it, or the first error at its place. A scene pass's
/// vertex file is parsed on its own and merged in (`merge.rs`).
pub(crate) fn parse_glsl(shader: &ComposedShader, stage: naga::ShaderStage) -> Result<naga::Module, Diagnostic> {
    let (text, vertex) = shader.stage_texts();
    let mut module = parse_stage(shader, text, 0, stage)?;
    if let Some((text, offset)) = vertex {
        let vertex = parse_stage(shader, text, offset, naga::ShaderStage::Vertex)?;
        merge_vertex_into(&mut module, vertex, offset as u32)
            .map_err(|error| shader.diagnostic(error.span, error.message))?;
    }
    module.doc_comments = Some(Box::new(block_member_comments(&module, &shader.text)));
    legacy::restore_names(&mut module);
    keep_to_the_author(&mut module, shader);
    // GLSL's copy-in/copy-out of a variable's part, which naga's SPIR-V writer cannot take as a pointer.
    inout_copies::copy_inout_parts(&mut module);
    // A value-returning function's path that falls off its end returns zero, as drivers do.
    implicit_returns::return_zero_where_glsl_falls_off(&mut module);
    Ok(module)
}

/// Every span of the module's functions that starts in the engine's text
/// and ends in the author's placed in the author's (`author_part`).
fn keep_to_the_author(module: &mut naga::Module, shader: &ComposedShader) {
    for function in
        module.functions.iter_mut().map(|(_, f)| f).chain(module.entry_points.iter_mut().map(|e| &mut e.function))
    {
        let mut placed = naga::Arena::new();
        for (handle, expression) in function.expressions.iter() {
            placed.append(expression.clone(), shader.author_part(function.expressions.get_span(handle)));
        }
        function.expressions = placed;
        each_statement(&mut function.body, &mut |_, span| {
            if let Some(span) = span {
                *span = shader.author_part(*span);
            }
        });
    }
}

/// Parses `text`, which lies `offset` bytes into `shader`'s text, as one
/// stage; its spans are the text's own, errors are placed in `shader`.
fn parse_stage(
    shader: &ComposedShader,
    text: &str,
    offset: usize,
    stage: naga::ShaderStage,
) -> Result<naga::Module, Diagnostic> {
    let place = |span: Option<naga::Span>| span.map(|span| shifted(span, offset as u32));
    if let Dialect::Unsupported(span, version) = dialect(text) {
        return Err(shader.diagnostic(
            place(Some(span)),
            format!(
                "GLSL {version} is not supported: write `#version 450`, or GLSL 1.10/1.20, which shaderlab translates"
            ),
        ));
    }
    let parsed =
        catch_panic(|| naga::front::glsl::Frontend::default().parse(&naga::front::glsl::Options::from(stage), text));
    let mut module = match parsed {
        Ok(Ok(module)) => module,
        Ok(Err(errors)) => {
            let mut reported = errors.errors.iter().take(MAX_REPORTED_ERRORS).map(|error| {
                let span = Some(error.meta).filter(naga::Span::is_defined);
                // The preprocessor names a stray character without saying where it is.
                if matches!(error.kind, ErrorKind::PreprocessorError(PreprocessorError::UnexpectedCharacter)) {
                    let span = span.or_else(|| stray_character(text));
                    return shader.diagnostic(place(span), "a character GLSL does not have".to_string());
                }
                shader.diagnostic(place(span), frontend_message(&error.kind))
            });
            let Some(mut first) = reported.next() else {
                return Err(shader.diagnostic(None, "naga's GLSL frontend failed".to_string()));
            };
            for further in reported {
                let repeated = first.all().any(|seen| (&seen.message, seen.line) == (&further.message, further.line));
                if !repeated {
                    first.further.push(further);
                }
            }
            return Err(first);
        }
        Err(reason) => {
            let span = (offset > 0).then(|| shifted(naga::Span::new(0, 1), offset as u32));
            return Err(shader.diagnostic(span, format!("naga's GLSL frontend panicked on this shader: {reason}")));
        }
    };
    for entry in &mut module.entry_points {
        if entry.name == "main" {
            entry.name = entry_name(entry.stage).to_string();
        }
    }
    repair_spans(&mut module);
    order_callees_first(&mut module);
    Ok(module)
}

/// Gives a place to what naga's GLSL frontend leaves without one, so that
/// errors and the debugger's trace name a line of the file: an expression
/// takes the extent of its operands (a type error in `a + b` lies there),
/// and the entry point's copies of inputs and outputs take the declaration
/// of the global they copy (`in vec2 uv;`).
fn repair_spans(module: &mut naga::Module) {
    let globals: Vec<naga::Span> =
        module.global_variables.iter().map(|(h, _)| module.global_variables.get_span(h)).collect();
    for function in
        module.functions.iter_mut().map(|(_, f)| f).chain(module.entry_points.iter_mut().map(|e| &mut e.function))
    {
        let mut emitted = vec![naga::Span::default(); function.expressions.len()];
        emit_spans(&mut function.body, &mut emitted);
        let mut repaired = naga::Arena::new();
        let mut spans: Vec<naga::Span> = Vec::with_capacity(function.expressions.len());
        for (handle, expression) in function.expressions.iter() {
            let mut span = function.expressions.get_span(handle);
            if !span.is_defined() {
                span = emitted[handle.index()];
            }
            if !span.is_defined() {
                for operand in operands(expression) {
                    if let Some(&at) = spans.get(operand.index()).filter(|at| at.is_defined()) {
                        if span.is_defined() { span.subsume(at) } else { span = at }
                    }
                }
            }
            spans.push(span);
            repaired.append(expression.clone(), span);
        }
        function.expressions = repaired;
        for (statement, span) in function.body.span_iter_mut() {
            let (naga::Statement::Store { pointer, .. }, Some(span)) = (statement, span) else { continue };
            if let (false, naga::Expression::GlobalVariable(global)) =
                (span.is_defined(), &function.expressions[*pointer])
            {
                *span = globals[global.index()];
            }
        }
    }
}

/// What naga's GLSL frontend's error says, in a shader author's words where
/// naga's would mislead.
fn frontend_message(kind: &ErrorKind) -> String {
    match kind {
        // Said of a plain struct too: naga lays out every struct as a std140 block.
        ErrorKind::UnsupportedMatrixWithTwoRowsInStd140 { columns } => format!(
            "a struct member of type mat{columns}x2{}: naga's GLSL frontend lays out every struct as a std140 \
             block, which cannot hold one (gfx-rs/wgpu#4375); keep its columns as vec2 members instead",
            if *columns == 2 { " (mat2)" } else { "" }
        ),
        other => other.to_string(),
    }
}

/// The span of the statement that emits each expression, where it has one.
fn emit_spans(block: &mut naga::Block, spans: &mut [naga::Span]) {
    each_statement(block, &mut |statement, span| {
        if let (naga::Statement::Emit(range), Some(span)) = (statement, span)
            && span.is_defined()
        {
            for handle in range.clone() {
                spans[handle.index()] = *span;
            }
        }
    });
}

/// The expressions an expression reads, for the ones whose place is theirs.
fn operands(expression: &naga::Expression) -> Vec<naga::Handle<naga::Expression>> {
    use naga::Expression as E;
    match expression {
        E::Binary { left, right, .. } => vec![*left, *right],
        E::Unary { expr, .. } | E::Splat { value: expr, .. } | E::As { expr, .. } | E::Load { pointer: expr } => {
            vec![*expr]
        }
        E::Swizzle { vector, .. } => vec![*vector],
        E::AccessIndex { base, .. } => vec![*base],
        E::Access { base, index } => vec![*base, *index],
        E::Select { condition, accept, reject } => vec![*condition, *accept, *reject],
        E::Compose { components, .. } => components.clone(),
        E::Math { arg, arg1, arg2, arg3, .. } => [Some(*arg), *arg1, *arg2, *arg3].into_iter().flatten().collect(),
        E::Relational { argument, .. } => vec![*argument],
        _ => Vec::new(),
    }
}

/// The first character outside comments that GLSL has no use for.
fn stray_character(text: &str) -> Option<naga::Span> {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let code = line.split("//").next().unwrap_or(line);
        if let Some((at, c)) =
            code.char_indices().find(|&(_, c)| matches!(c, '@' | '$' | '`' | '\'' | '\\') || !c.is_ascii())
        {
            let start = offset + at;
            return Some(naga::Span::new(start as u32, (start + c.len_utf8()) as u32));
        }
        offset += line.len();
    }
    None
}

/// The `//` comment lines right above each member of every uniform block
/// (or struct) in `text`, as naga keeps a WGSL member's `///` lines.
fn block_member_comments(module: &naga::Module, text: &str) -> naga::DocComments {
    let mut docs = naga::DocComments::default();
    for (handle, ty) in module.types.iter() {
        let (Some(name), naga::TypeInner::Struct { members, .. }) = (&ty.name, &ty.inner) else { continue };
        let Some(body) = block_body(text, name) else { continue };
        let mut comments: Vec<String> = Vec::new();
        for line in body.lines().map(str::trim) {
            if let Some(comment) = line.strip_prefix("//") {
                comments.push(format!("///{comment}"));
                continue;
            }
            if line.is_empty() {
                continue;
            }
            for declared in declared_names(line) {
                if let Some(index) = members.iter().position(|member| member.name.as_deref() == Some(declared)) {
                    docs.struct_members.insert((handle, index), comments.clone());
                }
            }
            comments.clear();
        }
    }
    docs
}

/// The text between the braces of the block or struct called `name`.
fn block_body<'a>(text: &'a str, name: &str) -> Option<&'a str> {
    let is_ident = |c: char| c.is_alphanumeric() || c == '_';
    let mut from = 0;
    while let Some(at) = text[from..].find(name).map(|at| at + from) {
        from = at + name.len();
        let before = text[..at].chars().next_back();
        let after = &text[from..];
        if before.is_some_and(is_ident) || after.chars().next().is_some_and(is_ident) {
            continue;
        }
        if let Some(open) = after.trim_start().strip_prefix('{') {
            let close = open.find('}')?;
            return Some(&open[..close]);
        }
    }
    None
}

/// The names a declaration line declares: `float a, b[2];` → a, b.
pub(super) fn declared_names(line: &str) -> Vec<&str> {
    let Some(declaration) = line.split(';').next() else { return Vec::new() };
    declaration
        .split(',')
        .filter_map(|part| {
            let part = part.split('[').next()?.trim();
            part.rsplit(|c: char| c.is_whitespace()).next().filter(|name| !name.is_empty())
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shader::{Companion, ShaderSource};

    fn composed(name: &str, text: &str) -> ComposedShader {
        let source = ShaderSource::new(name, text);
        ComposedShader::compose(&source).expect("composes")
    }

    #[test]
    fn a_fragment_shader_gets_the_conventions_entry_point_and_its_block_comments() {
        let text = r#"#version 450
layout(set = 1, binding = 0) uniform Params {
    // How bright.
    // @range(0, 2) @default(1)
    float gain;
    float bias;
} params;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(uv * params.gain + params.bias, 0.0, 1.0); }
"#;
        let module = parse_glsl(&composed("gain.frag", text), naga::ShaderStage::Fragment).expect("parses");
        assert_eq!(module.entry_points[0].name, "fs_main");
        let docs = module.doc_comments.expect("comments");
        let lines: Vec<&Vec<String>> = docs.struct_members.values().collect();
        assert_eq!(lines.len(), 2, "{lines:?}");
        assert!(lines[0].iter().any(|line| line.contains("@range(0, 2)")), "{lines:?}");
        assert!(lines[1].is_empty(), "bias has no comment: {lines:?}");
    }

    #[test]
    fn errors_and_old_versions_are_placed_at_their_line() {
        let error = parse_glsl(
            &composed("bad.frag", "#version 450\nvoid main() {\n    float x = ;\n}\n"),
            naga::ShaderStage::Fragment,
        )
        .expect_err("a syntax error");
        assert_eq!(error.line, Some(3), "{}", error.render());
        let old = parse_glsl(
            &composed("old.frag", "#version 330\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n"),
            naga::ShaderStage::Fragment,
        )
        .expect_err("GLSL 3.30");
        assert_eq!(old.line, Some(1), "{}", old.render());
        let stray = parse_glsl(
            &composed("at.frag", "#version 450\nvoid main() {\n    @ float x = 1.0;\n}\n"),
            naga::ShaderStage::Fragment,
        )
        .expect_err("a stray character");
        assert_eq!((stray.line, stray.column), (Some(3), Some(5)), "{}", stray.render());
        assert!(old.message.contains("not supported"), "{}", old.message);
        let held = parse_glsl(
            &composed("held.frag", "#version 450\nstruct Space {\n    mat2 turn;\n};\nvoid main() {}\n"),
            naga::ShaderStage::Fragment,
        )
        .expect_err("a mat2 in a struct");
        assert_eq!(held.line, Some(3), "{}", held.render());
        assert!(held.message.starts_with("a struct member of type mat2x2 (mat2)"), "{}", held.message);
    }

    #[test]
    fn a_glsl_file_fits_only_its_pass_kind() {
        let file = |name: &str| ShaderSource::new(name, String::new());
        let pair = |fragment: &str, vertex: &str| ShaderSource {
            companion: Companion::Vertex(Box::new(file(vertex))),
            ..file(fragment)
        };
        assert_eq!(glsl_refusal(&file("a.frag"), PassInterface::Filter { inputs: 1 }), None);
        assert_eq!(glsl_refusal(&file("a.wgsl"), PassInterface::Scene), None);
        assert_eq!(glsl_refusal(&pair("a.frag", "a.vert"), PassInterface::Scene), None);
        assert!(glsl_refusal(&file("a.frag"), PassInterface::Scene).is_some_and(|reason| reason.contains("vertex:")));
        assert!(glsl_refusal(&pair("a.frag", "a.frag"), PassInterface::Scene).is_some());
        assert!(glsl_refusal(&pair("a.wgsl", "a.vert"), PassInterface::Scene).is_some());
        assert!(glsl_refusal(&file("a.comp"), PassInterface::Filter { inputs: 0 }).is_some());
        assert_eq!(declared_names("float a, b[2];"), ["a", "b"]);
    }
}
