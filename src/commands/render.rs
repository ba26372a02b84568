//! `shaderlab render`: a preset to files, headless. One pass to one `.png`
//! or `.exr`, or several to `NAME.png` and `NAME.exr` in a folder; `--json`
//! reports the adapter and what each pass did.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context, bail};

use crate::gpu::GpuContext;
use crate::graph::{FrameReport, RenderRequest, Renderer};
use crate::image_file::{ImageKind, write_image};
use crate::preset::{Preset, apply_setting, load_preset};
use crate::scene::BUILTIN_MODELS;
use crate::shader::ParamValue;

/// Everything `render` (and `export`) take besides the preset.
#[derive(Clone, Debug, Default)]
pub struct RenderOptions {
    pub size: Option<(u32, u32)>,
    /// Pass names to write; `all` for every enabled pass; empty for the output.
    pub passes: Vec<String>,
    /// `KEY=VALUE` settings.
    pub sets: Vec<String>,
    /// `PASS=FILE` inputs.
    pub inputs: Vec<String>,
    pub model: Option<String>,
}

/// A preset with the command line's changes, and the folder its paths resolve against.
#[derive(Clone)]
pub struct PreparedPreset {
    pub preset: Preset,
    pub base_dir: PathBuf,
}

/// Loads `path` and applies `options`' size, model and settings.
pub fn prepare(path: &Path, options: &RenderOptions) -> anyhow::Result<PreparedPreset> {
    let mut preset = load_preset(path)?;
    let base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
    if let Some(size) = options.size {
        preset.size = size;
    }
    if let Some(model) = &options.model {
        let builtin = BUILTIN_MODELS.contains(&model.split(':').next().unwrap_or(model));
        // A path on the command line is relative to where the command runs, not to the preset.
        preset.scene.model = if builtin {
            model.clone()
        } else {
            std::path::absolute(model).with_context(|| format!("model path {model}"))?.display().to_string()
        };
    }
    for setting in &options.sets {
        let (key, value) = setting.split_once('=').with_context(|| format!("--set {setting}: expected KEY=VALUE"))?;
        let value = ParamValue::parse(value).map_err(|reason| anyhow::anyhow!("--set {key}: {reason}"))?;
        apply_setting(&mut preset, key, &value).map_err(anyhow::Error::msg)?;
    }
    Ok(PreparedPreset { preset, base_dir })
}

/// The passes whose textures `options` ask for.
pub fn selected_passes(preset: &Preset, options: &RenderOptions) -> Vec<String> {
    if options.passes.iter().any(|pass| pass == "all") {
        return preset.passes.iter().filter(|pass| pass.enabled).map(|pass| pass.name.clone()).collect();
    }
    if options.passes.is_empty() { vec![preset.output.clone()] } else { options.passes.clone() }
}

/// Builds the render request: outputs and `--input` textures.
pub fn request(prepared: &PreparedPreset, options: &RenderOptions) -> anyhow::Result<RenderRequest> {
    let mut injected = BTreeMap::new();
    for input in &options.inputs {
        let (pass, file) = input.split_once('=').with_context(|| format!("--input {input}: expected PASS=FILE"))?;
        let desc = prepared.preset.pass(pass).with_context(|| {
            let names: Vec<&str> = prepared.preset.passes.iter().map(|p| p.name.as_str()).collect();
            format!("--input {input}: there is no pass {pass:?} (the passes: {})", names.join(", "))
        })?;
        let size = crate::graph::scaled_size(prepared.preset.size, desc.scale);
        let data = crate::graph::load_image_input(Path::new(file), size).map_err(anyhow::Error::msg)?;
        injected.insert(pass.to_string(), data);
    }
    Ok(RenderRequest { outputs: selected_passes(&prepared.preset, options), injected, ..Default::default() })
}

/// What a render did, for `--json`.
#[derive(Debug, serde::Serialize)]
pub struct RenderSummary {
    pub adapter: String,
    pub backend: String,
    pub size: (u32, u32),
    pub passes: Vec<crate::graph::PassReport>,
    pub outputs: Vec<PathBuf>,
}

/// Renders `preset_path` with `options` and writes the selected passes to `output`.
pub fn run(
    gpu: &GpuContext,
    preset_path: &Path,
    output: &Path,
    options: &RenderOptions,
) -> anyhow::Result<RenderSummary> {
    let prepared = prepare(preset_path, options)?;
    let request = request(&prepared, options)?;
    let mut renderer = Renderer::new(gpu, &prepared.preset, &prepared.base_dir, &request)
        .with_context(|| format!("{}", preset_path.display()))?;
    let report: FrameReport = renderer.render(gpu)?;
    let outputs = write_outputs(gpu, &renderer, &request.outputs, output)?;
    Ok(RenderSummary {
        adapter: gpu.adapter_name(),
        backend: gpu.backend_name(),
        size: prepared.preset.size,
        passes: report.passes,
        outputs,
    })
}

/// One pass to a `.png`/`.exr` file, or each pass to `NAME.png` and `NAME.exr` in a folder.
pub fn write_outputs(
    gpu: &GpuContext,
    renderer: &Renderer,
    passes: &[String],
    output: &Path,
) -> anyhow::Result<Vec<PathBuf>> {
    let mut written = Vec::new();
    if ImageKind::of(output).is_some() {
        if passes.len() != 1 {
            bail!(
                "{}: one file takes one pass, but {} were asked for; give a folder instead",
                output.display(),
                passes.len()
            );
        }
        write_image(output, &renderer.read(gpu, &passes[0])?).map_err(anyhow::Error::msg)?;
        written.push(output.to_path_buf());
        return Ok(written);
    }
    for pass in passes {
        let data = renderer.read(gpu, pass)?;
        for extension in ["png", "exr"] {
            let path = output.join(format!("{pass}.{extension}"));
            write_image(&path, &data).map_err(anyhow::Error::msg)?;
            written.push(path);
        }
    }
    Ok(written)
}
