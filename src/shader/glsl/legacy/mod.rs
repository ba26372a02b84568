//! GLSL 1.10 and 1.20 as written — the seed report's dialect and that of
//! the course material of its time — turned into the GLSL 4.50 naga's
//! frontend takes. The author's text keeps every byte in its place: a
//! declaration the translation moves (`uniform`, `varying`) is blanked to
//! spaces, and the fixed-function names it provides (`gl_FragColor`,
//! `gl_LightSource`, …) become `sl_` names of the same length, so every
//! error and every trace step of the translated text is at the author's
//! line and column. What the translation adds lives before the text (the
//! prelude: the engine's `Frame`, the `Params` block the loose uniforms make,
//! the inputs, the state the fixed-function names read) and after it (the
//! postlude: a `main` that fills that state, calls the author's `main` and
//! writes `gl_FragColor` out).
//!
//! - A loose `uniform float Ka;` (`int`, `uint`, `bool`, vectors of those)
//!   is the pass's parameter `Ka`; its comment (above, or after it on the
//!   line) is the parameter's documentation, and a range written `(0.0-1.0)`
//!   there, as the seed writes it, is its `@range`.
//! - `uniform sampler2D`s are the pass's inputs in declaration order; a scene
//!   pass's one sampler is the ramp the engine generates (levels from the
//!   added parameter `NAME_levels`).
//! - `varying`s meet by name, at the locations of the vertex file's order.
//! - `gl_Vertex`, `gl_Normal`, `gl_MultiTexCoord0`, `gl_ModelViewMatrix`,
//!   `gl_ProjectionMatrix`, `gl_ModelViewProjectionMatrix`, `gl_NormalMatrix`,
//!   `ftransform()`, `gl_LightSource[0]` (its position in eye space, as
//!   OpenGL keeps it), `gl_FrontMaterial`, `gl_TexCoord[0]` (a filter's uv,
//!   or the varying a vertex file writes) and `gl_FragColor` come from the
//!   preset's mesh, camera, light and material as the WGSL ports read them.
//!   Any other `gl_` state, another index of those arrays, an `attribute` of
//!   the author's or a sampler other than `sampler2D` is refused by name at
//!   its place.

pub(in crate::shader) mod compose;
pub(in crate::shader) mod prelude;

use std::fmt::Write as _;

use crate::shader::glsl_text::{identifiers, without_comments};

/// The dialect a GLSL file is written in, from its `#version` line.
pub(crate) enum Dialect {
    /// `#version 450` (or later): naga takes it as it is.
    Modern,
    /// No `#version`, or 100 to 120; the span of the line where there is one.
    Legacy(Option<naga::Span>),
    /// A version between the two, which neither path takes.
    Unsupported(naga::Span, u32),
}

/// The dialect of `text`.
pub fn dialect(text: &str) -> Dialect {
    let mut offset = 0;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim_start();
        if let Some(rest) = trimmed.strip_prefix("#version") {
            let start = offset + line.len() - trimmed.len();
            let span = naga::Span::new(start as u32, (start + trimmed.trim_end().len()) as u32);
            return match rest.split_whitespace().next().and_then(|number| number.parse::<u32>().ok()) {
                Some(version) if version >= 450 => Dialect::Modern,
                Some(version) if version <= 120 => Dialect::Legacy(Some(span)),
                Some(version) => Dialect::Unsupported(span, version),
                None => Dialect::Modern,
            };
        }
        offset += line.len();
    }
    Dialect::Legacy(None)
}

/// Whether `text` is GLSL that `translate` takes.
pub(crate) fn is_legacy(text: &str) -> bool {
    matches!(dialect(text), Dialect::Legacy(_))
}

/// What the translation refuses, at its place in the author's file.
#[derive(Debug)]
pub struct Refusal {
    pub span: naga::Span,
    pub message: String,
}

fn refuse<T>(start: usize, end: usize, message: String) -> Result<T, Refusal> {
    Err(Refusal { span: naga::Span::new(start as u32, end as u32), message })
}

/// A loose uniform: a parameter of the pass.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct LooseUniform {
    pub name: String,
    /// Its GLSL type as declared (`bool` is carried as `uint`).
    pub ty: String,
    /// Its documentation lines, annotations included, `//`-prefixed.
    pub docs: Vec<String>,
}

/// What one legacy file declares and reads.
#[derive(Debug, Default)]
pub(crate) struct Declarations {
    pub uniforms: Vec<LooseUniform>,
    /// `uniform sampler2D` names, in order, with their spans.
    pub samplers: Vec<(String, naga::Span)>,
    /// `varying`s: type, name, span.
    pub varyings: Vec<(String, String, naga::Span)>,
    /// The fixed-function names it reads, without `gl_`.
    pub fixed: Vec<&'static str>,
    /// The author's text with declarations blanked and `gl_` names renamed.
    pub text: String,
}

/// The fixed-function names the translation provides, and in which stage.
const FIXED: [(&str, Stages); 11] = [
    ("FragColor", Stages::Fragment),
    ("TexCoord", Stages::Both),
    ("Vertex", Stages::Vertex),
    ("Normal", Stages::Vertex),
    ("MultiTexCoord0", Stages::Vertex),
    ("ModelViewMatrix", Stages::Both),
    ("ProjectionMatrix", Stages::Both),
    ("ModelViewProjectionMatrix", Stages::Both),
    ("NormalMatrix", Stages::Both),
    ("LightSource", Stages::Both),
    ("FrontMaterial", Stages::Both),
];

/// GLSL 4.50's own built-ins, which stay as they are.
const KEPT: [&str; 7] =
    ["gl_Position", "gl_FragCoord", "gl_FrontFacing", "gl_PointCoord", "gl_VertexID", "gl_InstanceID", "gl_PointSize"];

#[derive(Clone, Copy, PartialEq)]
enum Stages {
    Vertex,
    Fragment,
    Both,
}

/// Reads what a legacy file of `stage` declares and uses, and makes its
/// text (declarations blanked, `gl_` names renamed).
pub fn scan(text: &str, stage: naga::ShaderStage) -> Result<Declarations, Refusal> {
    let code = without_comments(text);
    let mut declarations = Declarations::default();
    let mut translated: Vec<u8> = text.as_bytes().to_vec();
    let blank = |start: usize, end: usize, translated: &mut Vec<u8>| {
        for byte in &mut translated[start..end] {
            if *byte != b'\n' {
                *byte = b' ';
            }
        }
    };
    if let Dialect::Legacy(Some(span)) = dialect(text)
        && let Some(range) = span.to_range()
    {
        blank(range.start, range.end, &mut translated);
    }
    for (start, end) in top_level_statements(&code) {
        let statement = &code[start..end];
        let words: Vec<&str> =
            statement.split(|c: char| c.is_whitespace() || c == ',' || c == ';').filter(|w| !w.is_empty()).collect();
        match words.first().copied() {
            Some("uniform") => declare_uniform(text, statement, start, &words, stage, &mut declarations)?,
            Some("varying") => {
                let ty = words.get(1).copied().unwrap_or_default().to_string();
                for name in declared(statement) {
                    let at = start + statement.find(name).unwrap_or(0);
                    let span = naga::Span::new(at as u32, (at + name.len()) as u32);
                    declarations.varyings.push((ty.clone(), name.to_string(), span));
                }
            }
            Some("attribute") => {
                return refuse(
                    start,
                    end,
                    format!(
                        "`attribute` declares an input the mesh does not have: the mesh gives gl_Vertex, gl_Normal and gl_MultiTexCoord0 ({})",
                        statement.trim_end_matches(';').trim()
                    ),
                );
            }
            _ => continue,
        }
        blank(start, end, &mut translated);
    }
    for (at, name) in identifiers(&code) {
        let Some(fixed) = name.strip_prefix("gl_") else { continue };
        if KEPT.contains(&name) {
            continue;
        }
        let provided = FIXED.iter().find(|(known, stages)| {
            *known == fixed
                && match stages {
                    Stages::Both => true,
                    Stages::Vertex => stage == naga::ShaderStage::Vertex,
                    Stages::Fragment => stage == naga::ShaderStage::Fragment,
                }
        });
        let Some((known, _)) = provided else {
            return refuse(
                at,
                at + name.len(),
                format!(
                    "{name} is fixed-function state shaderlab does not provide in a {} shader (it has gl_FragColor, gl_TexCoord[0], gl_Vertex, gl_Normal, gl_MultiTexCoord0, gl_ModelViewMatrix, gl_ProjectionMatrix, gl_ModelViewProjectionMatrix, gl_NormalMatrix, ftransform(), gl_LightSource[0], gl_FrontMaterial)",
                    if stage == naga::ShaderStage::Vertex { "vertex" } else { "fragment" }
                ),
            );
        };
        if matches!(*known, "LightSource" | "TexCoord") {
            let after = code[at + name.len()..].trim_start();
            let index = after.strip_prefix('[').and_then(|rest| rest.split(']').next()).map(str::trim);
            if index != Some("0") {
                return refuse(
                    at,
                    at + name.len(),
                    format!(
                        "{name} is read at index 0 only (gl_{known}[0]): shaderlab has one light and one set of texture coordinates"
                    ),
                );
            }
        }
        translated[at] = b's';
        if !declarations.fixed.contains(known) {
            declarations.fixed.push(known);
        }
    }
    declarations.text = String::from_utf8(translated).unwrap_or_default();
    Ok(declarations)
}

/// The byte ranges of the statements at brace depth 0 that end in `;`.
fn top_level_statements(code: &str) -> Vec<(usize, usize)> {
    let mut statements = Vec::new();
    let (mut depth, mut start) = (0usize, 0usize);
    let mut offset = 0;
    for line in code.split_inclusive('\n') {
        if line.trim_start().starts_with('#') {
            offset += line.len();
            start = offset;
            continue;
        }
        for (at, c) in line.char_indices() {
            let here = offset + at;
            match c {
                '{' => depth += 1,
                '}' => {
                    depth = depth.saturating_sub(1);
                    if depth == 0 {
                        start = here + 1;
                    }
                }
                ';' if depth == 0 => {
                    let skipped = code[start..here].len() - code[start..here].trim_start().len();
                    statements.push((start + skipped, here + 1));
                    start = here + 1;
                }
                _ => {}
            }
        }
        offset += line.len();
    }
    statements
}

/// The names a declaration statement declares (`uniform float a, b = 1.0;`).
fn declared(statement: &str) -> Vec<&str> {
    let body = statement.trim_end_matches(';');
    let mut parts = body.split(',');
    let first = parts.next().unwrap_or_default();
    let first_name = first.split('=').next().unwrap_or_default().split_whitespace().next_back();
    first_name
        .into_iter()
        .chain(parts.filter_map(|part| part.split('=').next()?.split_whitespace().next()))
        .map(|name| name.split('[').next().unwrap_or(name))
        .collect()
}

const PARAMETER_TYPES: [&str; 16] = [
    "float", "int", "uint", "bool", "vec2", "vec3", "vec4", "ivec2", "ivec3", "ivec4", "uvec2", "uvec3", "uvec4",
    "bvec2", "bvec3", "bvec4",
];

fn declare_uniform(
    text: &str,
    statement: &str,
    start: usize,
    words: &[&str],
    stage: naga::ShaderStage,
    declarations: &mut Declarations,
) -> Result<(), Refusal> {
    let end = start + statement.len();
    let ty = words.iter().skip(1).copied().find(|word| !matches!(*word, "lowp" | "mediump" | "highp")).unwrap_or("");
    if ty == "sampler2D" {
        if stage == naga::ShaderStage::Vertex {
            return refuse(
                start,
                end,
                "a vertex shader's texture is not supported: sample it in the fragment shader".to_string(),
            );
        }
        for name in declared(statement) {
            let at = start + statement.find(name).unwrap_or(0);
            declarations.samplers.push((name.to_string(), naga::Span::new(at as u32, (at + name.len()) as u32)));
        }
        return Ok(());
    }
    if ty.starts_with("sampler") || ty.starts_with("isampler") || ty.starts_with("usampler") {
        return refuse(start, end, format!("a {ty} is not an input shaderlab has: its inputs are sampler2D"));
    }
    if ty.starts_with('b') && ty.len() == 5 || !PARAMETER_TYPES.contains(&ty) || statement.contains('[') {
        return refuse(
            start,
            end,
            format!(
                "`{}` cannot be a parameter: a loose uniform is a float, int, uint or bool, or a vector of float, int or uint",
                statement.trim_end_matches(';').trim()
            ),
        );
    }
    let docs = comments_of(text, start, end);
    for name in declared(statement) {
        let default = statement
            .split(',')
            .find(|part| part.split('=').next().is_some_and(|lhs| lhs.split_whitespace().next_back() == Some(name)))
            .and_then(|part| {
                part.split_once('=').map(|(_, value)| value.trim().trim_end_matches(';').trim().to_string())
            })
            .filter(|value| value.parse::<f64>().is_ok());
        let mut docs = docs.clone();
        if let Some(value) = default {
            docs.push(format!("// @default({value})"));
        }
        declarations.uniforms.push(LooseUniform { name: name.to_string(), ty: ty.to_string(), docs });
    }
    Ok(())
}

/// The `//` comment lines right above the statement at `start..end` and the
/// one after it on its last line; a range written `(0.0-1.0)` in them is
/// given as `@range(0.0, 1.0)`.
fn comments_of(text: &str, start: usize, end: usize) -> Vec<String> {
    let line_start = text[..start].rfind('\n').map_or(0, |at| at + 1);
    let mut above: Vec<String> = text[..line_start]
        .lines()
        .rev()
        .map(str::trim)
        .take_while(|line| line.starts_with("//"))
        .map(str::to_string)
        .collect();
    above.reverse();
    let line_end = text[end..].find('\n').map_or(text.len(), |at| end + at);
    if let Some(at) = text[end..line_end].find("//") {
        above.push(text[end + at..line_end].trim().to_string());
    }
    let range = above.iter().find_map(|line| written_range(line));
    if let Some((low, high)) = range {
        above.push(format!("// @range({low}, {high})"));
    }
    above
}

/// `(A-B)` with A and B unsigned numbers, anywhere in `line`.
fn written_range(line: &str) -> Option<(String, String)> {
    let inner = line.split('(').nth(1)?.split(')').next()?;
    let (low, high) = inner.split_once('-')?;
    let (low, high) = (low.trim(), high.trim());
    (low.parse::<f64>().is_ok() && high.parse::<f64>().is_ok()).then(|| (low.to_string(), high.to_string()))
}

/// The `Params` block both stages declare alike, from their loose uniforms
/// (a bool as a uint), and a ramp's level count where a scene pass samples one.
pub(crate) fn params_block(uniforms: &[LooseUniform], ramp: Option<&str>) -> String {
    let mut block = String::new();
    if uniforms.is_empty() && ramp.is_none() {
        return block;
    }
    block.push_str("layout(set = 1, binding = 0) uniform Params {\n");
    for uniform in uniforms {
        for doc in &uniform.docs {
            let _ = writeln!(block, "    {doc}");
        }
        let ty = match uniform.ty.as_str() {
            "bool" => "uint",
            other => other,
        };
        let _ = writeln!(block, "    {ty} {};", uniform.name);
    }
    if let Some(sampler) = ramp {
        let _ =
            writeln!(block, "    // Levels of the ramp the engine generates for {sampler} (the seed's lookup table).");
        let _ = writeln!(block, "    // @range(1, 16) @default(7) @ramp_levels");
        let _ = writeln!(block, "    uint {sampler}_levels;");
    }
    block.push_str("} sl_params;\n");
    for uniform in uniforms {
        let _ = writeln!(block, "{} {};", uniform.ty, uniform.name);
    }
    block
}

/// The statements of the postlude's `main` that copy the parameters into
/// the loose uniforms' names.
pub(crate) fn copy_params(uniforms: &[LooseUniform]) -> String {
    uniforms
        .iter()
        .map(|uniform| match uniform.ty.as_str() {
            "bool" => format!("    {0} = sl_params.{0} != 0u;\n", uniform.name),
            _ => format!("    {0} = sl_params.{0};\n", uniform.name),
        })
        .collect()
}

/// The fixed-function names the translated text reads under `sl_` given
/// back their `gl_` names in `module`, so that the debugger's trace and
/// errors name what the author wrote.
pub(crate) fn restore_names(module: &mut naga::Module) {
    for (_, global) in module.global_variables.iter_mut() {
        let Some(name) = global.name.as_deref() else { continue };
        let known =
            |fixed: &&str| FIXED.iter().any(|(known, _)| known == fixed) || *fixed == super::shadertoy::FRAG_COORD;
        if let Some(fixed) = name.strip_prefix("sl_").filter(known) {
            global.name = Some(format!("gl_{fixed}"));
        }
    }
}
