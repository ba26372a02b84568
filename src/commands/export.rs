//! `shaderlab export`: a whole session to a folder that stands on its own —
//! the preset with the shaders, model and images it uses copied beside it and
//! its paths rewritten, every pass as PNG and EXR, and a manifest with the
//! adapter, each pass's time and format, and its per-channel figures.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Context;

use super::render::{PreparedPreset, RenderOptions, prepare, write_outputs};
use crate::gpu::{GpuContext, TextureStats};
use crate::graph::{RenderRequest, Renderer};
use crate::preset::{PassKind, Preset, load_preset, save_preset};
use crate::scene::builtin_mesh;
use crate::shader::load_shader;

/// One pass in the manifest.
#[derive(Debug, serde::Serialize)]
pub struct ManifestPass {
    pub name: String,
    pub format: String,
    pub status: crate::graph::PassStatus,
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ms: Option<f64>,
    pub stats: TextureStats,
}

/// `DIR/manifest.json`.
#[derive(Debug, serde::Serialize)]
pub struct Manifest {
    pub name: String,
    pub size: (u32, u32),
    pub adapter: String,
    pub backend: String,
    pub passes: Vec<ManifestPass>,
}

/// Exports `preset_path` (with `options`' size and settings) to `dir`.
pub fn run(gpu: &GpuContext, preset_path: &Path, dir: &Path, options: &RenderOptions) -> anyhow::Result<Manifest> {
    export(gpu, &prepare(preset_path, options)?, dir)
}

/// Exports a preset held in memory (the editor's, say) to `dir`.
pub fn export(gpu: &GpuContext, prepared: &PreparedPreset, dir: &Path) -> anyhow::Result<Manifest> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}: cannot create the folder", dir.display()))?;
    let portable = self_contained(&prepared.preset, &prepared.base_dir, dir)?;
    let exported = dir.join("preset.ron");
    save_preset(&portable, &exported).with_context(|| format!("{}: cannot write it", exported.display()))?;

    // Render what was written, not what is in memory: the folder must reproduce itself.
    let preset = load_preset(&exported)?;
    let passes: Vec<String> = preset.passes.iter().filter(|pass| pass.enabled).map(|pass| pass.name.clone()).collect();
    let request = RenderRequest { outputs: passes.clone(), ..Default::default() };
    let mut renderer = Renderer::new(gpu, &preset, dir, &request).with_context(|| exported.display().to_string())?;
    let report = renderer.render(gpu)?;
    write_outputs(gpu, &renderer, &passes, &dir.join("passes"))?;

    let mut manifest_passes = Vec::new();
    for (pass, entry) in preset.passes.iter().zip(&report.passes) {
        if !passes.contains(&pass.name) {
            continue;
        }
        let stats = renderer.read(gpu, &pass.name)?.stats();
        manifest_passes.push(ManifestPass {
            name: pass.name.clone(),
            format: pass.format.name().to_string(),
            status: entry.status,
            ms: entry.ms,
            stats,
        });
    }
    let manifest = Manifest {
        name: preset.name.clone(),
        size: preset.size,
        adapter: gpu.adapter_name(),
        backend: gpu.backend_name(),
        passes: manifest_passes,
    };
    let json = serde_json::to_string_pretty(&manifest)?;
    let manifest_path = dir.join("manifest.json");
    crate::preset::write_atomically(&manifest_path, |file| std::io::Write::write_all(file, json.as_bytes()))
        .with_context(|| format!("{}: cannot write it", manifest_path.display()))?;
    Ok(manifest)
}

/// A copy of `preset` whose files all live in `dir`: shaders in `shaders/`,
/// images in `images/`, a model file in `models/`, the paths rewritten.
fn self_contained(preset: &Preset, base_dir: &Path, dir: &Path) -> anyhow::Result<Preset> {
    let mut portable = preset.clone();
    let mut copied: BTreeMap<PathBuf, String> = BTreeMap::new();
    let mut place = |folder: &str, name: &str, content: &[u8], source: PathBuf| -> anyhow::Result<String> {
        if let Some(relative) = copied.get(&source) {
            return Ok(relative.clone());
        }
        let file_name =
            Path::new(name).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| name.to_string());
        // Two different files of one name get a number, never overwrite each other.
        let mut relative = format!("{folder}/{file_name}");
        let mut counter = 2;
        while copied.values().any(|taken| *taken == relative) {
            relative = format!("{folder}/{counter}-{file_name}");
            counter += 1;
        }
        let target = dir.join(&relative);
        std::fs::create_dir_all(target.parent().unwrap_or(dir))?;
        crate::preset::write_atomically(&target, |file| std::io::Write::write_all(file, content))
            .with_context(|| format!("{}: cannot write it", target.display()))?;
        copied.insert(source, relative.clone());
        Ok(relative)
    };
    for pass in &mut portable.passes {
        let kind = pass.kind().map_err(anyhow::Error::msg)?;
        match kind {
            PassKind::Scene(shader) | PassKind::Filter(shader) => {
                let source = load_shader(shader, base_dir).map_err(anyhow::Error::msg)?;
                let origin = source.path.clone().unwrap_or_else(|| PathBuf::from(&source.display_name));
                let relative = place("shaders", shader, source.text.as_bytes(), origin)?;
                if pass.scene.is_some() {
                    pass.scene = Some(relative);
                } else {
                    pass.filter = Some(relative);
                }
            }
            PassKind::Image(image) => {
                let path = base_dir.join(image);
                let bytes = std::fs::read(&path).with_context(|| format!("{}: cannot read it", path.display()))?;
                pass.image = Some(place("images", image, &bytes, path)?);
            }
        }
    }
    let model = &preset.scene.model;
    if builtin_mesh(model).is_none() {
        let path = base_dir.join(model);
        let bytes = std::fs::read(&path).with_context(|| format!("{}: cannot read it", path.display()))?;
        portable.scene.model = place("models", model, &bytes, path)?;
    }
    Ok(portable)
}
