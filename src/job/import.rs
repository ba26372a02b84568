//! `shaderlab import`: a Shadertoy shader as a preset folder that runs on its
//! own. A `.glsl` is one Image pass; the site's JSON (its export and API
//! form: `Shader.info`, `Shader.renderpass[]`) is all its passes, Buffers A
//! to D, the Cubemap pass, then the Image pass, as the site runs them, each channel bound as the
//! site binds it: a buffer that runs earlier in the frame is read as this
//! frame left it, the pass itself and later buffers as the last frame did
//! (`NAME@prev`). Textures it names `/media/a/FILE` are taken from `FILE`
//! beside the JSON, or `textures/FILE` or `media/a/FILE` there.
//!
//! Where the site shows black, so does the import, with a warning naming
//! the pass, the channel and why, kept in `import.json` and shown in the
//! editor's log (`import_channels.rs`). A Sound pass is a Sound pass of the
//! preset, which no picture reads; a Cubemap pass draws faces of the
//! site's size, 1024 texels (`face_size`, written out so it can be lowered).
//!
//! The JSON is input from strangers: a texture name with a separator or
//! `..`, code that is megabytes long, an unknown pass type, a channel outside
//! 0–3 or two passes writing one output is refused with what and where;
//! nothing is read outside the JSON's folder, and the folder is written
//! whole or not at all (`staging.rs`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::JobError;
use super::import_channels::{ChannelBinder, ChannelBinding};
use super::staging::staged;
use crate::preset::{PassDesc, PassFormat, Preset, SITE_FACE_SIZE, SceneSettings, save_preset};

/// The most code one pass may have.
const MAX_CODE_BYTES: usize = 512 * 1024;

/// What an import wrote, and what the user must still do.
#[derive(Debug, Default, serde::Serialize)]
pub struct Imported {
    /// The preset written.
    pub preset: PathBuf,
    /// Its passes, in the order they run.
    pub passes: Vec<String>,
    /// Inputs the import could not fill and settings it could not keep, one line each.
    pub warnings: Vec<String>,
}

/// One pass of the site's JSON, checked.
pub(super) struct SitePass {
    pub kind: String,
    pub name: String,
    pub code: String,
    pub inputs: Vec<SiteInput>,
    pub output: Option<String>,
}

/// One channel of a pass.
pub(super) struct SiteInput {
    pub channel: usize,
    pub kind: String,
    pub id: String,
    pub source: String,
    pub sampler: Value,
}

pub(super) fn refused(file: &Path, reason: String) -> JobError {
    JobError::Io { path: file.to_path_buf(), action: "cannot import it", reason }
}

/// Imports `file` (a `.glsl` or the site's `.json`) into the folder `dir`.
pub fn import(file: &Path, dir: &Path) -> Result<Imported, JobError> {
    let bytes = std::fs::read(file).map_err(|error| refused(file, error.to_string()))?;
    let text = String::from_utf8(bytes).map_err(|_| refused(file, "it is not UTF-8 text".to_string()))?;
    if file.extension().is_some_and(|extension| extension == "json") {
        let (title, passes) = read_site_json(file, &text)?;
        write_staged(file, &title, &passes, dir)
    } else {
        let name = file.file_stem().map_or("shader".into(), |stem| stem.to_string_lossy().into_owned());
        import_code(file, &text, &name, dir)
    }
}

/// Imports `code`, a shader as the site's editor shows it (one Image pass),
/// into the folder `dir` under `title`; `origin` is where it came from (a
/// file, or what a paste is called) for messages and `import.json`.
pub fn import_code(origin: &Path, code: &str, title: &str, dir: &Path) -> Result<Imported, JobError> {
    if code.len() > MAX_CODE_BYTES {
        return Err(refused(
            origin,
            format!("it is {} bytes, more than the {MAX_CODE_BYTES} a pass may have", code.len()),
        ));
    }
    let pass = SitePass {
        kind: "image".into(),
        name: "Image".into(),
        code: code.to_string(),
        inputs: Vec::new(),
        output: None,
    };
    write_staged(origin, title, &[pass], dir)
}

/// Writes the preset of `passes` into `dir`, whole or not at all.
fn write_staged(origin: &Path, title: &str, passes: &[SitePass], dir: &Path) -> Result<Imported, JobError> {
    let earlier = |dir: &Path| dir.join("preset.ron").is_file() && dir.join("import.json").is_file();
    staged(dir, ("import", earlier), |staging| write_preset(origin, title, passes, staging, dir))
}

/// The title and checked passes of the site's JSON.
fn read_site_json(file: &Path, text: &str) -> Result<(String, Vec<SitePass>), JobError> {
    let json: Value = serde_json::from_str(text).map_err(|error| refused(file, format!("not JSON: {error}")))?;
    let shader = json.get("Shader").unwrap_or(&json);
    let title = shader["info"]["name"].as_str().unwrap_or("Shadertoy shader").to_string();
    let Some(renderpasses) = shader["renderpass"].as_array() else {
        return Err(refused(
            file,
            "it has no `renderpass` list (the site's export gives `Shader.renderpass[]`)".into(),
        ));
    };
    let mut passes = Vec::new();
    for (index, pass) in renderpasses.iter().enumerate() {
        let kind = pass["type"].as_str().unwrap_or_default().to_string();
        // The site shows a pass without a name (`"name": ""`) by its kind.
        let name = pass["name"].as_str().filter(|name| !name.trim().is_empty()).unwrap_or(&kind).to_string();
        let at = |reason: String| refused(file, format!("renderpass {index} ({name}): {reason}"));
        match kind.as_str() {
            "image" | "buffer" | "common" | "sound" | "cubemap" => {}
            other => {
                return Err(at(format!(
                    "unknown pass type {other:?} (the site's are image, buffer, common, sound, cubemap)"
                )));
            }
        }
        let code = pass["code"].as_str().ok_or_else(|| at("it has no `code`".into()))?.to_string();
        if code.len() > MAX_CODE_BYTES {
            return Err(at(format!(
                "its code is {} bytes, more than the {MAX_CODE_BYTES} a pass may have",
                code.len()
            )));
        }
        let mut inputs = Vec::new();
        for input in pass["inputs"].as_array().into_iter().flatten() {
            let channel = input["channel"].as_u64().unwrap_or(u64::MAX);
            if channel > 3 {
                return Err(at(format!("a channel {} outside 0–3", input["channel"])));
            }
            let text = |key: &str| input[key].as_str().map(str::to_string);
            inputs.push(SiteInput {
                channel: channel as usize,
                kind: text("ctype").or_else(|| text("type")).unwrap_or_default(),
                id: text("id").or_else(|| input["id"].as_u64().map(|id| id.to_string())).unwrap_or_default(),
                source: text("src").or_else(|| text("filepath")).unwrap_or_default(),
                sampler: input["sampler"].clone(),
            });
        }
        let output = pass["outputs"].as_array().and_then(|outputs| outputs.first()).and_then(|output| {
            output["id"].as_str().map(str::to_string).or_else(|| output["id"].as_u64().map(|id| id.to_string()))
        });
        passes.push(SitePass { kind, name, code, inputs, output });
    }
    let mut seen = BTreeMap::new();
    for pass in passes.iter().filter(|pass| matches!(pass.kind.as_str(), "buffer" | "cubemap")) {
        if let Some(output) = &pass.output
            && let Some(other) = seen.insert(output.clone(), pass.name.clone())
        {
            return Err(refused(file, format!("{} and {other} both write the output {output}", pass.name)));
        }
    }
    if !passes.iter().any(|pass| pass.kind == "image") {
        return Err(refused(file, "it has no image pass".into()));
    }
    Ok((title, passes))
}

/// The preset's name for a pass of the site: `image`, `buffer_a`, `common`.
fn pass_name(pass: &SitePass) -> String {
    pass.name.to_lowercase().replace(|c: char| !c.is_ascii_alphanumeric(), "_")
}

/// Writes the preset for `passes` into `staging` (which becomes `dir`).
fn write_preset(
    file: &Path,
    title: &str,
    passes: &[SitePass],
    staging: &Path,
    dir: &Path,
) -> Result<Imported, JobError> {
    let io = |path: &Path| {
        let path = path.to_path_buf();
        move |error: std::io::Error| JobError::Io { path, action: "cannot write it", reason: error.to_string() }
    };
    std::fs::create_dir_all(staging).map_err(io(staging))?;
    // The site runs Buffers A to D in the order of their names, then the Cubemap pass, then the Image pass.
    let mut order: Vec<&SitePass> = passes.iter().filter(|pass| pass.kind == "buffer").collect();
    order.sort_by_key(|pass| pass.name.clone());
    order.extend(passes.iter().filter(|pass| pass.kind == "cubemap").take(1));
    order.extend(passes.iter().filter(|pass| pass.kind == "image").take(1));
    let writers: BTreeMap<&str, (usize, String)> = order
        .iter()
        .enumerate()
        .filter_map(|(at, pass)| Some((pass.output.as_deref()?, (at, pass_name(pass)))))
        .collect();
    let mut imported = Imported { preset: dir.join("preset.ron"), ..Imported::default() };
    let mut preset_passes: Vec<PassDesc> = Vec::new();
    let common = passes.iter().find(|pass| pass.kind == "common");
    let mut binder = ChannelBinder::new(file, staging, &writers);
    // The Sound pass after the frame's: no picture reads it; `render-sound` and `record --audio` render it.
    let sound = passes.iter().find(|pass| pass.kind == "sound");
    for (at, pass) in order.iter().copied().chain(sound).enumerate() {
        let name = pass_name(pass);
        let shader = format!("{name}.glsl");
        std::fs::write(staging.join(&shader), &pass.code).map_err(io(&staging.join(&shader)))?;
        // The channels its code reads with the Common code's macros expanded in it, as it is composed.
        let texts: Vec<&str> =
            common.map(|common| common.code.as_str()).into_iter().chain([pass.code.as_str()]).collect();
        let channels = crate::shader::shadertoy_channel_count(&texts);
        let ChannelBinding { inputs, samplers, dimensions } = binder.bind(pass, at, channels)?;
        let desc = PassDesc { inputs, samplers, channel_dimensions: dimensions, ..PassDesc::named(&name) };
        if pass.kind == "sound" {
            preset_passes.push(PassDesc { sound: Some(shader), ..desc });
            continue;
        }
        if pass.kind == "cubemap" {
            imported.passes.push(name.clone());
            preset_passes.push(PassDesc { cubemap: Some(shader), face_size: Some(SITE_FACE_SIZE), ..desc });
            continue;
        }
        imported.passes.push(name.clone());
        preset_passes.push(PassDesc {
            shadertoy: Some(shader),
            // What the Image pass writes is the site's canvas colour, kept as the canvas
            // keeps it; a buffer's is data, in floats as on the site.
            format: if pass.kind == "image" { PassFormat::Rgba8UnormSrgb } else { PassFormat::Rgba32Float },
            srgb_colour: pass.kind == "image",
            ..desc
        });
    }
    let (image_passes, warnings) = binder.finish()?;
    imported.warnings.extend(warnings);
    for image in image_passes {
        preset_passes.insert(0, image);
    }
    if let Some(common) = common {
        std::fs::write(staging.join("common.glsl"), &common.code).map_err(io(&staging.join("common.glsl")))?;
    }
    let output = imported.passes.last().cloned().unwrap_or_else(|| "image".into());
    let preset = Preset {
        version: 1,
        name: title.to_string(),
        size: (640, 360),
        scene: SceneSettings::default(),
        common: common.map(|_| "common.glsl".to_string()),
        passes: preset_passes,
        output,
    };
    save_preset(&preset, &staging.join("preset.ron")).map_err(|error| JobError::Io {
        path: dir.join("preset.ron"),
        action: "cannot write it",
        reason: error.to_string(),
    })?;
    let record = serde_json::json!({ "imported_from": file.display().to_string(), "title": title, "warnings": imported.warnings });
    std::fs::write(staging.join("import.json"), format!("{record:#}\n")).map_err(io(&staging.join("import.json")))?;
    Ok(imported)
}
