//! `shaderlab import`: a Shadertoy shader as a preset folder that runs on its
//! own. A `.glsl` is one Image pass; the site's JSON (its export and API
//! form: `Shader.info`, `Shader.renderpass[]`) is all its passes, Buffers A
//! to D then the Image pass, as the site runs them, each channel bound as the
//! site binds it: a buffer that runs earlier in the frame is read as this
//! frame left it, the pass itself and later buffers as the last frame did
//! (`NAME@prev`). Textures it names `/media/a/FILE` are taken from `FILE`
//! beside the JSON, or `textures/FILE` or `media/a/FILE` there.
//!
//! The JSON is input from strangers: a texture name with a separator or
//! `..`, code that is megabytes long, an unknown pass type, a channel outside
//! 0–3, two passes writing one output, or a read of an output no pass writes
//! is refused with what and where; nothing is read outside the JSON's
//! folder, and the folder is written whole or not at all (`staging.rs`).

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use serde_json::Value;

use super::JobError;
use super::staging::staged;
use crate::preset::{
    InputSampler, PassDesc, PassFormat, Preset, SamplerFilter, SamplerWrap, SceneSettings, save_preset,
};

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
struct SitePass {
    kind: String,
    name: String,
    code: String,
    inputs: Vec<SiteInput>,
    output: Option<String>,
}

/// One channel of a pass.
struct SiteInput {
    channel: usize,
    kind: String,
    id: String,
    source: String,
    sampler: Value,
}

fn refused(file: &Path, reason: String) -> JobError {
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
        let name = pass["name"].as_str().unwrap_or(&kind).to_string();
        let at = |reason: String| refused(file, format!("renderpass {index} ({name}): {reason}"));
        match kind.as_str() {
            "image" | "buffer" | "common" => {}
            "sound" | "cubemap" => return Err(at(format!("a {kind} pass is not something shaderlab renders"))),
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
    for pass in passes.iter().filter(|pass| pass.kind == "buffer") {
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
    // The site runs Buffers A to D in the order of their names, then the Image pass.
    let mut order: Vec<&SitePass> = passes.iter().filter(|pass| pass.kind == "buffer").collect();
    order.sort_by_key(|pass| pass.name.clone());
    order.extend(passes.iter().filter(|pass| pass.kind == "image").take(1));
    let writers: BTreeMap<&str, (usize, String)> = order
        .iter()
        .enumerate()
        .filter_map(|(at, pass)| Some((pass.output.as_deref()?, (at, pass_name(pass)))))
        .collect();
    let mut imported = Imported { preset: dir.join("preset.ron"), ..Imported::default() };
    let mut preset_passes: Vec<PassDesc> = Vec::new();
    let mut textures: BTreeMap<(String, bool), String> = BTreeMap::new();
    for (at, pass) in order.iter().enumerate() {
        let name = pass_name(pass);
        let shader = format!("{name}.glsl");
        std::fs::write(staging.join(&shader), &pass.code).map_err(io(&staging.join(&shader)))?;
        let channels = crate::shader::shadertoy_channel_count(&[&pass.code]);
        let mut inputs: Vec<Option<String>> = vec![None; channels];
        let mut samplers = vec![InputSampler::default(); channels];
        for input in pass.inputs.iter().filter(|input| input.channel < channels) {
            let place = format!("{}'s iChannel{}", pass.name, input.channel);
            let bound = match input.kind.as_str() {
                "buffer" => {
                    let Some((writer_at, writer)) = writers.get(input.id.as_str()) else {
                        return Err(refused(
                            file,
                            format!("{place} reads the output {} that no pass writes", input.id),
                        ));
                    };
                    // Earlier in the frame: this frame's; itself or later: the last frame's.
                    if *writer_at < at { writer.clone() } else { format!("{writer}@prev") }
                }
                "texture" => texture_input(file, input, &place, staging, &mut textures, &mut imported.warnings)?,
                other => {
                    return Err(refused(
                        file,
                        format!(
                            "{place} is a {other} input, which shaderlab does not have (it reads buffers and textures)"
                        ),
                    ));
                }
            };
            samplers[input.channel] = site_sampler(&place, input, &mut imported.warnings);
            inputs[input.channel] = Some(bound);
        }
        let inputs = inputs
            .into_iter()
            .enumerate()
            .map(|(channel, bound)| {
                bound.ok_or_else(|| {
                    refused(
                        file,
                        format!("{}'s code reads iChannel{channel}, which the JSON gives no input", pass.name),
                    )
                })
            })
            .collect::<Result<Vec<_>, _>>()?;
        imported.passes.push(name.clone());
        if samplers.iter().all(|sampler| *sampler == InputSampler::default()) {
            samplers.clear();
        }
        preset_passes.push(PassDesc {
            shadertoy: Some(shader),
            format: PassFormat::Rgba32Float,
            inputs,
            samplers,
            // What the Image pass writes is the site's canvas colour; a buffer's is data.
            srgb_colour: pass.kind == "image",
            ..PassDesc::named(&name)
        });
    }
    for ((texture, upside_down), pass) in textures {
        let image = PassDesc::image_of(&pass, &format!("textures/{texture}"));
        preset_passes.insert(0, PassDesc { as_stored: true, upside_down, ..image });
    }
    let common = passes.iter().find(|pass| pass.kind == "common");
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

/// The image pass a texture channel reads, its file copied into
/// `staging/textures/`; a texture found nowhere is named in `warnings`. A
/// channel with `vflip: false` reads an image pass of its own, upside down.
fn texture_input(
    file: &Path,
    input: &SiteInput,
    place: &str,
    staging: &Path,
    textures: &mut BTreeMap<(String, bool), String>,
    warnings: &mut Vec<String>,
) -> Result<String, JobError> {
    let name = input.source.rsplit('/').next().unwrap_or_default().to_string();
    let prefix_ok =
        input.source.strip_suffix(name.as_str()).is_some_and(|prefix| prefix.is_empty() || prefix == "/media/a/");
    if name.is_empty() || name.contains(['\\', '\0']) || name == ".." || name.starts_with('.') || !prefix_ok {
        return Err(refused(
            file,
            format!("{place} names the texture {:?}: only /media/a/FILE is taken", input.source),
        ));
    }
    let upside_down = input.sampler["vflip"].as_str() == Some("false");
    let stem: String = name.split('.').next().unwrap_or("image").chars().take(12).collect();
    let pass = if upside_down { format!("texture_{stem}_upside_down") } else { format!("texture_{stem}") };
    if let Some(pass) = textures.get(&(name.clone(), upside_down)) {
        return Ok(pass.clone());
    }
    let folder = file.parent().unwrap_or(Path::new("."));
    let found = [folder.join(&name), folder.join("textures").join(&name), folder.join("media/a").join(&name)]
        .into_iter()
        .find(|candidate| candidate.is_file());
    std::fs::create_dir_all(staging.join("textures")).map_err(|error| refused(file, error.to_string()))?;
    match found {
        Some(found) => {
            std::fs::copy(&found, staging.join("textures").join(&name)).map_err(|error| refused(&found, error.to_string()))?;
        }
        None => warnings.push(format!(
            "{place}: the texture {name} is neither beside the JSON nor in textures/ or media/a/ there: put it at textures/{name} in the imported folder"
        )),
    }
    textures.insert((name, upside_down), pass.clone());
    Ok(pass)
}

/// The channel's sampler as the site sets it (filter nearest, linear or
/// mipmap, wrap clamp or repeat; `vflip` is the image pass's, in
/// `texture_input`), and a warning where shaderlab reads it otherwise: the
/// site makes a buffer's mip levels every frame, shaderlab's buffers have
/// level 0 alone, read linear.
fn site_sampler(place: &str, input: &SiteInput, warnings: &mut Vec<String>) -> InputSampler {
    let setting = |key: &str| input.sampler[key].as_str().map(str::to_string);
    let filter = match setting("filter").as_deref() {
        Some("nearest") => SamplerFilter::Nearest,
        Some("mipmap") if input.kind == "texture" => SamplerFilter::Mipmap,
        Some("mipmap") => {
            warnings.push(format!(
                "{place}: the JSON's filter mipmap on a buffer is not kept (read linear from its one level)"
            ));
            SamplerFilter::Linear
        }
        _ => SamplerFilter::Linear,
    };
    let wrap = if setting("wrap").as_deref() == Some("repeat") { SamplerWrap::Repeat } else { SamplerWrap::Clamp };
    InputSampler { filter, wrap }
}
