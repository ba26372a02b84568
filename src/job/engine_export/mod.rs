//! The export's part for other engines (`export --as LANGUAGE`): every pass
//! that runs a shader written by naga's writer for each language asked, in
//! `DIR/LANGUAGE/`, one file per pass (and per entry point for GLSL), each
//! opening with a header that says where it came from and how to bind it
//! (`header.rs`); the engine's full-screen vertex stage beside them for the
//! filter passes; `DIR/params.json` with the values a host fills the
//! uniform blocks with (`params_file.rs`); and, with WGSL, `DIR/preset-wgsl.ron`,
//! the same passes as a preset of plain WGSL files (`wgsl_preset.rs`).
//!
//! A writer that refuses a pass's module (or panics on it) is named with its
//! reason in the manifest (`shaderlab export` prints each, the editor logs
//! it); the other passes and languages are still written. What was written is checked: WGSL parsed back by naga and
//! validated, SPIR-V by `spirv-val` and GLSL by `glslangValidator` where
//! they are installed (`validators.rs`); MSL and HLSL are not compiled here.

mod header;
mod params_file;
mod pass_facts;
mod validators;
mod wgsl_preset;

use std::path::Path;

use super::JobError;
use crate::atomic_file::write_atomically;
use crate::graph::{GraphError, Renderer};
use crate::preset::PassDesc;
use crate::shader::{
    CheckedShader, ComposedShader, ShaderSource, TargetLanguage, WrittenCode, as_compiled, check_shader,
    embedded_shader, load_pass_shader, parse_back_wgsl, validate, write_module,
};
use header::header_lines;
use pass_facts::{PassFacts, Run};
pub(crate) use validators::Validator;

/// One file the export wrote for an engine.
#[derive(Clone, Debug, serde::Serialize)]
pub struct EngineFile {
    pub pass: String,
    pub language: &'static str,
    /// Relative to the export's folder.
    pub path: String,
    /// How it was checked: `naga: valid`, `spirv-val: valid`, or why it was not.
    pub checked: String,
}

/// A pass a writer did not write, and why.
#[derive(Clone, Debug, serde::Serialize)]
pub struct EngineRefusal {
    pub pass: String,
    pub language: &'static str,
    pub reason: String,
}

/// What `export --as` wrote, for the manifest.
#[derive(Clone, Debug, Default, serde::Serialize)]
pub struct EngineExport {
    pub files: Vec<EngineFile>,
    pub refused: Vec<EngineRefusal>,
}

/// The name the engine's full-screen vertex stage is written under.
const FULLSCREEN: &str = "fullscreen";

/// Writes every pass `renderer` runs (rendered from the exported preset in
/// `dir`) in each of `languages`, with `params.json` and, for WGSL,
/// `preset-wgsl.ron`.
pub(crate) fn write_for_engines(
    renderer: &Renderer,
    dir: &Path,
    languages: &[TargetLanguage],
    validators: &[Validator],
) -> Result<EngineExport, JobError> {
    let mut export = EngineExport::default();
    if languages.is_empty() {
        return Ok(export);
    }
    let built = renderer.built();
    let mut checked_passes = Vec::new();
    let mut unprepared = Vec::new();
    for pass in built.passes.iter().filter(|pass| pass.enabled) {
        match checked_pass(pass, built.common_of(pass), renderer.base_dir()) {
            Ok(Some(checked)) => checked_passes.push((pass, checked)),
            Ok(None) => {}
            // The renderer compiled it, so this is rare; it is that pass's refusal, not the export's.
            Err(error) => {
                unprepared.push(pass.name.clone());
                for &language in languages {
                    let reason = format!("its module could not be prepared for the writers: {error}");
                    export.refused.push(EngineRefusal { pass: pass.name.clone(), language: language.name(), reason });
                }
            }
        }
    }
    let file_names = file_names(checked_passes.iter().map(|(pass, _)| pass.name.as_str()));
    let facts: Vec<PassFacts> =
        checked_passes.iter().map(|(pass, checked)| PassFacts::of(renderer, pass, checked)).collect();
    let fullscreen = fullscreen_module()?;
    for &language in languages {
        let folder = dir.join(language.name());
        std::fs::create_dir_all(&folder).map_err(|error| io_error(&folder, "cannot create the folder", &error))?;
        if facts.iter().any(|facts| matches!(facts.run, Run::Filter)) {
            let facts = PassFacts::fullscreen(built);
            write_pass(&mut export, (dir, (language, None), validators), (&facts, &fullscreen, FULLSCREEN), &[])?;
        }
        // The full-screen stage's vertex file as written, which the filter passes' headers name.
        let fullscreen_file = export
            .files
            .iter()
            .find(|file| file.pass.is_empty() && file.language == language.name())
            .map(|file| file.path.clone());
        for (((pass, checked), file_name), facts) in checked_passes.iter().zip(&file_names).zip(&facts) {
            let switched_off = checked.layout.switched_off(&pass.params);
            let target = (dir, (language, fullscreen_file.as_deref()), validators);
            write_pass(&mut export, target, (facts, checked, file_name), &switched_off)?;
        }
    }
    params_file::write_params_file(renderer, (&checked_passes, &facts), &export, dir)?;
    if languages.contains(&TargetLanguage::Wgsl) {
        let written: Vec<(&PassDesc, &CheckedShader, &str)> = checked_passes
            .iter()
            .zip(&file_names)
            .map(|((pass, checked), file_name)| (*pass, checked, file_name.as_str()))
            .collect();
        wgsl_preset::write_wgsl_preset(built, (&written, &unprepared), &mut export, dir)?;
    }
    Ok(export)
}

/// `pass`'s shader loaded (with the Common code `common` it is composed
/// with) and checked as the renderer did (`None` for a pass without one:
/// an image, a given input).
fn checked_pass(pass: &PassDesc, common: Option<&str>, base_dir: &Path) -> Result<Option<CheckedShader>, JobError> {
    let Some(shader) = pass.shader().map_err(GraphError::from)? else {
        return Ok(None);
    };
    let source = load_pass_shader((shader.file, shader.language), pass.vertex.as_deref(), common, base_dir)
        .map_err(|error| GraphError::Source { pass: pass.name.clone(), error })?;
    let mut checked = check_shader(&source, shader.interface)
        .map_err(|diagnostic| GraphError::Shader { pass: pass.name.clone(), diagnostic: Box::new(diagnostic) })?;
    // What the renderer compiled, no more: the writers take the same IR.
    (checked.module, checked.module_info) = as_compiled(&checked.module).map_err(|reason| JobError::Io {
        path: base_dir.join(shader.file),
        action: "cannot export it",
        reason,
    })?;
    Ok(Some(checked))
}

/// The engine's full-screen vertex stage, checked as a module of its own.
fn fullscreen_module() -> Result<CheckedShader, JobError> {
    let text = embedded_shader("fullscreen.wgsl").unwrap_or_default();
    let source = ShaderSource::new("embedded:fullscreen.wgsl", text);
    let built = ComposedShader::compose(&source).and_then(|composed| validate(&composed));
    let (module, module_info) = built.map_err(|diagnostic| JobError::Io {
        path: "fullscreen.wgsl".into(),
        action: "cannot export it",
        reason: diagnostic.render(),
    })?;
    Ok(CheckedShader {
        module,
        module_info,
        info: Default::default(),
        layout: Default::default(),
        traits: Default::default(),
        files: Vec::new(),
        name: "fullscreen.wgsl".to_string(),
    })
}

/// A file name for each pass: its name where that is a plain file name,
/// else with the other characters as `_`, numbered where two would meet
/// (or would take the full-screen stage's name).
fn file_names<'a>(passes: impl Iterator<Item = &'a str>) -> Vec<String> {
    let mut taken = vec![FULLSCREEN.to_string()];
    let mut names = Vec::new();
    for pass in passes {
        let plain: String =
            pass.chars().map(|c| if c.is_ascii_alphanumeric() || c == '-' || c == '_' { c } else { '_' }).collect();
        let mut name = plain.clone();
        let mut counter = 2;
        while taken.contains(&name) {
            name = format!("{plain}-{counter}");
            counter += 1;
        }
        taken.push(name.clone());
        names.push(name);
    }
    names
}

/// Writes one pass (or the full-screen stage) in one language, each file
/// with its header, and checks what was written.
fn write_pass(
    export: &mut EngineExport,
    (dir, (language, fullscreen), validators): (&Path, (TargetLanguage, Option<&str>), &[Validator]),
    (facts, checked, file_name): (&PassFacts, &CheckedShader, &str),
    switched_off: &[String],
) -> Result<(), JobError> {
    let files = match write_module(&checked.module, &checked.module_info, language, switched_off) {
        Ok(files) => files,
        Err(reason) => {
            export.refused.push(EngineRefusal { pass: facts.pass.clone(), language: language.name(), reason });
            return Ok(());
        }
    };
    for file in files {
        let relative = format!("{}/{file_name}{}", language.name(), file.suffix);
        let path = dir.join(&relative);
        let header = header_lines(facts, checked, (language, fullscreen), &file);
        let (bytes, sidecar) = match &file.code {
            WrittenCode::Text(text) => {
                let text = match language {
                    TargetLanguage::Wgsl => wgsl_preset::with_param_docs(text, &checked.module),
                    _ => text.clone(),
                };
                (with_header(&header, &text).into_bytes(), None)
            }
            // A binary has no room for comments: its header is a file beside it.
            WrittenCode::Words(_) => (file.code.bytes(), Some(header.join("\n") + "\n")),
        };
        write_atomically(&path, |out| std::io::Write::write_all(out, &bytes))
            .map_err(|error| io_error(&path, "cannot write it", &error))?;
        if let Some(sidecar) = sidecar {
            let sidecar_path = dir.join(format!("{relative}.txt"));
            write_atomically(&sidecar_path, |out| std::io::Write::write_all(out, sidecar.as_bytes()))
                .map_err(|error| io_error(&sidecar_path, "cannot write it", &error))?;
        }
        let checked = match language {
            TargetLanguage::Wgsl => match parse_back_wgsl(&String::from_utf8_lossy(&bytes)) {
                Ok(()) => "naga: valid".to_string(),
                Err(reason) => {
                    export.refused.push(EngineRefusal {
                        pass: facts.pass.clone(),
                        language: language.name(),
                        reason: format!("the WGSL written does not parse back: {reason}"),
                    });
                    "naga: invalid".to_string()
                }
            },
            _ => validators::check_file(validators, language, &path),
        };
        export.files.push(EngineFile { pass: facts.pass.clone(), language: language.name(), path: relative, checked });
    }
    Ok(())
}

/// `code` after its header, as line comments (WGSL's shader traits among
/// them, where the engine reads them).
fn with_header(header: &[String], code: &str) -> String {
    let mut text = String::new();
    for line in header {
        text.push_str(if line.is_empty() { "//" } else { "// " });
        text.push_str(line);
        text.push('\n');
    }
    text.push('\n');
    text.push_str(code);
    text
}

fn io_error(path: &Path, action: &'static str, error: &std::io::Error) -> JobError {
    JobError::Io { path: path.to_path_buf(), action, reason: error.to_string() }
}
