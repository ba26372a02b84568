//! `#import` for WGSL and `#include` for GLSL, so that what many shaders
//! share (the engine's `Frame`,
//! the NaN and range guards, the clamped texel load) is written once. A line
//! of its own takes one of two forms:
//!
//! - `#import shaderlab::NAME` — the engine's module `shaders/lib/NAME.wgsl`
//!   (the file on disk where the project's folder exists, else the copy
//!   embedded in the binary);
//! - `#import "PATH.wgsl"` — a file of the author's, relative to the file
//!   that imports it.
//!
//! WGSL's module-scope declarations may come in any order, so composing needs
//! no rewriting: the importing text stays where it is (each import line is
//! blanked to spaces of the same length, so every byte and line keeps its
//! place) and each imported module follows it once, in the order first
//! imported, whatever imports it again (a cycle is harmless). A span in the
//! composed text maps back to its own file through the segments, so an error
//! inside an imported module names that module's file and line.
//!
//! GLSL wants declarations before their use, so `#include <shaderlab/NAME.glsl>`
//! (the engine's `shaders/lib/NAME.glsl`) and `#include "PATH"` put the file
//! in place instead (`splice`), each once, and the same map places a span.

use std::path::{Path, PathBuf};

use super::source::{ShaderSource, embedded_shader, project_shader_dir};
use super::{Diagnostic, Language};

/// A shader with its imports resolved: the text naga parses, and where each
/// part of it came from.
#[derive(Clone, Debug)]
pub struct ComposedShader {
    /// The root file's text, then each imported module's.
    pub text: String,
    /// Its root file's language, which `validate` parses it as.
    pub language: Language,
    /// The root first, then the imported modules in the order they follow it.
    segments: Vec<Segment>,
    /// Where a GLSL scene pass's vertex file (and what it includes) starts
    /// in `text`, after the fragment file and its includes.
    pub(super) vertex_start: Option<usize>,
    /// The root file's first segment where the author's files come in
    /// another order (a Shadertoy pass's Common code before its own).
    pub(super) root_segment: Option<usize>,
}

/// One file's part of the composed text.
#[derive(Clone, Debug)]
struct Segment {
    /// Byte offset of its first byte in the composed text.
    start: usize,
    /// The name shown in messages: the path, or `embedded:NAME`.
    name: String,
    /// The file on disk it was read from, where there is one.
    path: Option<PathBuf>,
    /// The file's own text, import lines included.
    text: String,
    /// It is one of the engine's modules (`#import shaderlab::NAME`).
    engine: bool,
    /// Byte offset in `text` of the segment's first byte: a GLSL file that
    /// includes another is split around it into segments of its own.
    origin: usize,
}

/// What one `#import` (or GLSL `#include`) line asks for: an engine
/// module's file in `shaders/lib/`, or a file relative to the importer.
enum Import {
    Engine(String),
    File(String),
}

impl ComposedShader {
    /// Resolves the imports of `root`, transitively. An import that cannot
    /// be resolved is an error at its line.
    pub fn compose(root: &ShaderSource) -> Result<Self, Diagnostic> {
        // A file too large, or with a line too long, is refused before any rewrite reads it.
        for source in [Some(root), root.vertex(), root.common()].into_iter().flatten() {
            super::limits::check_file(&source.text).map_err(|crossed| {
                Diagnostic::at(&source.display_name, &source.text, Some(crossed.span()), crossed.message)
            })?;
        }
        let mut composed = Self {
            text: String::new(),
            language: root.language,
            segments: Vec::new(),
            vertex_start: None,
            root_segment: None,
        };
        let legacy_vertex = root.vertex().is_some_and(|vertex| vertex.language == Language::LegacyGlsl);
        match root.language {
            Language::Shadertoy(shadertoy) => {
                composed.compose_shadertoy(root, shadertoy)?;
                return Ok(composed);
            }
            // A 4.50 fragment file with a 1.10 vertex file is refused there.
            Language::LegacyGlsl | Language::Glsl if root.language == Language::LegacyGlsl || legacy_vertex => {
                composed.compose_legacy(root)?;
                return Ok(composed);
            }
            Language::Glsl | Language::LegacyGlsl | Language::Wgsl => {}
        }
        if root.language == Language::Glsl {
            composed.splice(root, false, &mut Vec::new())?;
            if let Some(vertex) = root.vertex() {
                if !composed.text.ends_with('\n') {
                    composed.text.push('\n');
                }
                composed.vertex_start = Some(composed.text.len());
                // Each stage is parsed on its own, so each includes what it needs.
                composed.splice(vertex, false, &mut Vec::new())?;
            }
            return Ok(composed);
        }
        let mut pending = vec![(root.clone(), false)];
        while let Some((source, engine)) = pending.pop() {
            let key = identity(source.path.as_deref(), &source.display_name);
            if composed.segments.iter().any(|segment| identity(segment.path.as_deref(), &segment.name) == key) {
                continue;
            }
            let imports = composed.append(&source, engine)?;
            // Depth first, in the order written: the first import follows first.
            pending.extend(imports.into_iter().rev());
        }
        Ok(composed)
    }

    /// GLSL's `#include`: declarations come before their use, so an
    /// included file's text goes in place, after its `#include` line (blanked,
    /// so the including file's lines keep their numbers up to it), and the
    /// rest of the including file follows as a segment of its own. A file
    /// already included is not included again (as a guard would).
    pub(super) fn splice(
        &mut self,
        source: &ShaderSource,
        engine: bool,
        seen: &mut Vec<PathBuf>,
    ) -> Result<(), Diagnostic> {
        seen.push(identity(source.path.as_deref(), &source.display_name));
        self.open_segment(source, engine, 0);
        let mut offset = 0;
        for line in source.text.split_inclusive('\n') {
            let content = line.trim_end_matches(['\n', '\r']);
            let trimmed = content.trim_start();
            let at = offset + (content.len() - trimmed.len());
            offset += line.len();
            let Some(argument) = trimmed.strip_prefix("#include") else {
                self.text.push_str(line);
                continue;
            };
            let span = naga::Span::new(at as u32, (at + trimmed.len()) as u32);
            let fail = |message: String| Diagnostic::at(&source.display_name, &source.text, Some(span), message);
            let include = parse_include(argument).map_err(fail)?;
            let included = resolve(&include, source).map_err(fail)?;
            self.text.push_str(&" ".repeat(content.len()));
            self.text.push_str(&line[content.len()..]);
            if !self.text.ends_with('\n') {
                self.text.push('\n');
            }
            if seen.contains(&identity(included.path.as_deref(), &included.display_name)) {
                continue;
            }
            self.splice(&included, matches!(include, Import::Engine(_)), seen)?;
            if !self.text.ends_with('\n') {
                self.text.push('\n');
            }
            self.open_segment(source, engine, offset);
        }
        Ok(())
    }

    /// `translated`, a rewrite of `source`'s text with the same lines, as
    /// `source`'s segment: where a line's length changed, a new segment
    /// starts at the next line, so that every line keeps its number.
    pub(super) fn push_translated(&mut self, source: &ShaderSource, translated: &str) {
        if !self.text.is_empty() && !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        self.open_segment(source, false, 0);
        let mut origin = 0;
        for (line, original) in translated.split_inclusive('\n').zip(source.text.split_inclusive('\n')) {
            self.text.push_str(line);
            origin += original.len();
            if line.len() != original.len() {
                self.open_segment(source, false, origin);
            }
        }
        if !self.text.ends_with('\n') {
            self.text.push('\n');
        }
    }

    /// Text the engine writes around the file `beside` (`what` it is for), as an engine segment.
    pub(super) fn splice_generated(
        &mut self,
        text: String,
        beside: &ShaderSource,
        what: &str,
    ) -> Result<(), Diagnostic> {
        let generated = ShaderSource::new(format!("{} ({what})", beside.display_name), text);
        self.splice(&generated, true, &mut Vec::new())
    }

    /// How many segments there are so far.
    pub(super) fn segments_len(&self) -> usize {
        self.segments.len()
    }

    /// Starts a segment of `source` from its byte `origin` at the end of the text.
    pub(super) fn open_segment(&mut self, source: &ShaderSource, engine: bool, origin: usize) {
        self.segments.push(Segment {
            start: self.text.len(),
            name: source.display_name.clone(),
            path: source.path.clone(),
            text: source.text.clone(),
            engine,
            origin,
        });
    }

    /// Adds `source` after what is there, its import lines blanked, and
    /// returns the modules it imports.
    fn append(&mut self, source: &ShaderSource, engine: bool) -> Result<Vec<(ShaderSource, bool)>, Diagnostic> {
        if !self.text.is_empty() && !self.text.ends_with('\n') {
            self.text.push('\n');
        }
        let start = self.text.len();
        let mut imports = Vec::new();
        let mut offset = 0;
        for line in source.text.split_inclusive('\n') {
            let content = line.trim_end_matches(['\n', '\r']);
            let trimmed = content.trim_start();
            if let Some(argument) = trimmed.strip_prefix("#import") {
                let at = offset + (content.len() - trimmed.len());
                let span = naga::Span::new(at as u32, (at + trimmed.len()) as u32);
                let fail = |message: String| Diagnostic::at(&source.display_name, &source.text, Some(span), message);
                let import = parse_import(argument).map_err(fail)?;
                let from_engine = matches!(import, Import::Engine(_));
                imports.push((resolve(&import, source).map_err(fail)?, from_engine));
                self.text.push_str(&" ".repeat(content.len()));
                self.text.push_str(&line[content.len()..]);
            } else {
                self.text.push_str(line);
            }
            offset += line.len();
        }
        self.segments.push(Segment {
            start,
            name: source.display_name.clone(),
            path: source.path.clone(),
            text: source.text.clone(),
            engine,
            origin: 0,
        });
        Ok(imports)
    }

    /// The text of each stage a GLSL scene pass keeps in a file of its own:
    /// the fragment shader's, and the vertex shader's with its offset in
    /// `text`; for any other shader, the whole text and `None`.
    pub(crate) fn stage_texts(&self) -> (&str, Option<(&str, usize)>) {
        match self.vertex_start {
            Some(start) => (&self.text[..start], Some((&self.text[start..], start))),
            None => (&self.text, None),
        }
    }

    /// The root file's segment: the first of the author's (a legacy GLSL
    /// file's is preceded by the engine's prelude).
    fn root(&self) -> Option<&Segment> {
        let named = self.root_segment.and_then(|index| self.segments.get(index));
        named.or_else(|| self.segments.iter().find(|segment| !segment.engine)).or(self.segments.first())
    }

    /// The root file's own text (its annotations are the shader's).
    pub(crate) fn root_text(&self) -> &str {
        self.root().map_or("", |segment| segment.text.as_str())
    }

    /// The root file's name as shown in messages.
    pub(crate) fn root_name(&self) -> &str {
        self.root().map_or("", |segment| segment.name.as_str())
    }

    /// The files on disk the shader was composed from, the root first: a
    /// change to any of them changes the shader.
    pub fn files(&self) -> Vec<PathBuf> {
        let mut files: Vec<PathBuf> = Vec::new();
        let root = self.root().and_then(|segment| segment.path.clone());
        for path in root.into_iter().chain(self.segments.iter().filter_map(|segment| segment.path.clone())) {
            if !files.contains(&path) {
                files.push(path);
            }
        }
        files
    }

    /// The author's own files the shader imports, directly or not (the
    /// engine's modules left out), as they were read.
    pub(crate) fn imported_files(&self) -> Vec<PathBuf> {
        let root = self.root().and_then(|segment| segment.path.as_ref());
        let engine: Vec<&PathBuf> =
            self.segments.iter().filter(|segment| segment.engine).filter_map(|segment| segment.path.as_ref()).collect();
        self.files().into_iter().filter(|path| Some(path) != root && !engine.contains(&path)).collect()
    }

    /// `span` kept to the author's text where it starts in the engine's and
    /// ends in the author's: a call whose first tokens came from a macro of
    /// the legacy prelude (`texture2D`, a sampler's name) is placed at its
    /// last byte, the author's closing parenthesis, not in the prelude.
    pub(crate) fn author_part(&self, span: naga::Span) -> naga::Span {
        let Some(range) = span.to_range().filter(|range| span.is_defined() && range.end > range.start) else {
            return span;
        };
        match (self.segment_at(range.start), self.segment_at(range.end - 1)) {
            (Some(first), Some(last)) if first.engine && !last.engine => {
                naga::Span::new(range.end as u32 - 1, range.end as u32)
            }
            _ => span,
        }
    }

    /// The segment holding composed byte `offset`.
    fn segment_at(&self, offset: usize) -> Option<&Segment> {
        self.segments.iter().rev().find(|segment| segment.start <= offset)
    }

    /// An error at `span` of the composed text, placed in the file the span
    /// lies in; with no span, at the top of the root file.
    pub fn diagnostic(&self, span: Option<naga::Span>, message: String) -> Diagnostic {
        let defined = span.filter(|span| span.is_defined()).and_then(|span| span.to_range());
        match defined.and_then(|range| Some((self.segment_at(range.start)?, range))) {
            Some((segment, range)) => {
                let local = |at: usize| (segment.origin + at - segment.start) as u32;
                let local = naga::Span::new(local(range.start), local(range.end.max(range.start)));
                Diagnostic::at(&segment.name, &segment.text, Some(local), message)
            }
            // Nowhere better to point: the top of the shader's own file.
            None if self.root_text().is_empty() => Diagnostic::at_empty_file(self.root_name(), message),
            None => Diagnostic::at(self.root_name(), self.root_text(), Some(naga::Span::new(0, 1)), message),
        }
    }

    /// The span of the line of the struct at `struct_span` that declares
    /// member `name` (the struct's own span where the line is not found).
    /// Where naga kept no span for the struct (GLSL's uniform blocks), the
    /// whole text is searched for the member's declaration (`TYPE name;`).
    pub(crate) fn member_span(&self, struct_span: naga::Span, name: &str) -> Option<naga::Span> {
        let range = struct_span.to_range().filter(|_| struct_span.is_defined()).unwrap_or(0..self.text.len());
        let body = self.text.get(range.clone())?;
        let mut offset = range.start;
        for line in body.split_inclusive('\n') {
            let trimmed = line.trim_start();
            let wgsl = trimmed.starts_with(name) && trimmed[name.len()..].trim_start().starts_with(':');
            let glsl = trimmed.contains(';') && crate::shader::glsl::declared_names(trimmed).contains(&name);
            if !trimmed.starts_with("//") && (wgsl || glsl) {
                let at = if wgsl { 0 } else { trimmed.find(name).unwrap_or(0) };
                let start = offset + (line.len() - trimmed.len()) + at;
                return Some(naga::Span::new(start as u32, (start + name.len()) as u32));
            }
            offset += line.len();
        }
        Some(struct_span)
    }
}

/// What tells two files apart: the canonical path on disk, else the name.
fn identity(path: Option<&Path>, name: &str) -> PathBuf {
    path.and_then(|path| path.canonicalize().ok()).unwrap_or_else(|| PathBuf::from(name))
}

fn parse_import(argument: &str) -> Result<Import, String> {
    let argument = argument.trim();
    let engine = argument.strip_prefix("shaderlab::");
    let file = argument.strip_prefix('"').and_then(|rest| rest.strip_suffix('"'));
    if let Some(name) =
        engine.filter(|name| !name.is_empty() && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_'))
    {
        return Ok(Import::Engine(format!("{name}.wgsl")));
    }
    if let Some(path) = file.filter(|path| !path.is_empty()) {
        return Ok(Import::File(path.to_string()));
    }
    Err(format!(
        "`#import {argument}`: an import is `#import shaderlab::NAME` (the engine's modules: {}) or `#import \"PATH.wgsl\"`",
        engine_modules().join(", ")
    ))
}

fn parse_include(argument: &str) -> Result<Import, String> {
    let argument = argument.trim();
    let engine = argument.strip_prefix("<shaderlab/").and_then(|rest| rest.strip_suffix('>'));
    let file = argument.strip_prefix('"').and_then(|rest| rest.strip_suffix('"'));
    if let Some(name) = engine.filter(|name| {
        name.ends_with(".glsl") && name.chars().all(|c| c.is_ascii_alphanumeric() || c == '_' || c == '.')
    }) {
        return Ok(Import::Engine(name.to_string()));
    }
    if let Some(path) = file.filter(|path| !path.is_empty()) {
        return Ok(Import::File(path.to_string()));
    }
    let engine: Vec<&str> = super::BUILTIN_SHADERS
        .iter()
        .filter_map(|(name, _)| name.strip_prefix("lib/").filter(|name| name.ends_with(".glsl")))
        .collect();
    Err(format!(
        "`#include {argument}`: an include is `#include <shaderlab/NAME.glsl>` (the engine's: {}) or `#include \"PATH\"`",
        engine.join(", ")
    ))
}

/// The names of the engine's modules, as `#import shaderlab::NAME` takes them.
pub fn engine_modules() -> Vec<&'static str> {
    super::BUILTIN_SHADERS.iter().filter_map(|(name, _)| name.strip_prefix("lib/")?.strip_suffix(".wgsl")).collect()
}

/// Reads what `import`, written in `importer`, names.
fn resolve(import: &Import, importer: &ShaderSource) -> Result<ShaderSource, String> {
    match import {
        Import::Engine(name) => {
            let file = format!("lib/{name}");
            let on_disk = project_shader_dir().join(&file);
            if on_disk.is_file() {
                return ShaderSource::read(&on_disk).map_err(|error| error.to_string());
            }
            embedded_shader(&file).map(|text| ShaderSource::new(format!("embedded:{file}"), text)).ok_or_else(|| {
                let module = name
                    .strip_suffix(".wgsl")
                    .map_or_else(|| format!("<shaderlab/{name}>"), |m| format!("shaderlab::{m}"));
                format!("there is no engine module {module} (there are: {})", engine_modules().join(", "))
            })
        }
        Import::File(relative) => {
            let Some(importer_path) = &importer.path else {
                return Err(format!(
                    "{} is embedded in the binary, so it cannot import the file {relative:?}",
                    importer.display_name
                ));
            };
            let folder = importer_path.parent().unwrap_or(Path::new(""));
            ShaderSource::read(&folder.join(relative)).map_err(|error| error.to_string())
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn source(name: &str, text: &str) -> ShaderSource {
        ShaderSource::new(name, text)
    }

    #[test]
    fn the_importing_text_keeps_every_byte_in_place() {
        let root = source("root.wgsl", "#import shaderlab::guards\nfn f() -> f32 { return 1.0; }\n");
        let composed = ComposedShader::compose(&root).expect("composes");
        let (first_line, rest) = composed.text.split_once('\n').expect("lines");
        assert_eq!(first_line.len(), "#import shaderlab::guards".len());
        assert!(first_line.trim().is_empty());
        assert!(rest.starts_with("fn f() -> f32"));
        assert!(composed.text.contains("fn is_nan"), "the module follows");
    }

    #[test]
    fn an_empty_file_is_placed_at_its_first_line() {
        let shader = source("empty.wgsl", "");
        let checked = crate::shader::check_shader(&shader, crate::shader::PassInterface::Filter { inputs: 0 });
        let Err(diagnostic) = checked else { panic!("an empty file is no filter") };
        assert_eq!((diagnostic.line, diagnostic.column), (Some(1), Some(1)), "{diagnostic:?}");
        assert!(diagnostic.message.contains("empty"), "{}", diagnostic.message);
    }

    #[test]
    fn a_module_imported_twice_comes_once() {
        let root = source("root.wgsl", "#import shaderlab::guards\n#import shaderlab::guards\n");
        let composed = ComposedShader::compose(&root).expect("composes");
        assert_eq!(composed.text.matches("fn is_nan").count(), 1);
    }

    #[test]
    fn a_span_in_a_module_maps_to_the_module() {
        let root = source("root.wgsl", "#import shaderlab::guards\n\nfn f() {}\n");
        let composed = ComposedShader::compose(&root).expect("composes");
        let at = composed.text.find("fn is_nan").expect("there");
        let diagnostic = composed.diagnostic(Some(naga::Span::new(at as u32, at as u32 + 2)), "here".into());
        assert!(diagnostic.path.ends_with("lib/guards.wgsl"), "{}", diagnostic.path);
        let module_text = embedded_shader("lib/guards.wgsl").expect("embedded");
        let line = module_text[..module_text.find("fn is_nan").expect("there")].lines().count() as u32 + 1;
        assert_eq!(diagnostic.line, Some(line));
        let in_root = composed.diagnostic(Some(naga::Span::new(27, 29)), "here".into());
        assert_eq!((in_root.path.as_str(), in_root.line), ("root.wgsl", Some(3)));
    }

    #[test]
    fn a_bad_import_is_an_error_at_its_line() {
        for line in ["#import shaderlab::nowhere", "#import frame", "#import \"sibling.wgsl\""] {
            let root = source("root.wgsl", &format!("fn f() {{}}\n  {line}\n"));
            let diagnostic = ComposedShader::compose(&root).expect_err(line);
            assert_eq!((diagnostic.line, diagnostic.column), (Some(2), Some(3)), "{line}: {}", diagnostic.render());
        }
    }
}
