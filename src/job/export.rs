//! Exporting a session to a folder that stands on its own — the preset with
//! the shaders (and the files they import), model and images it uses copied
//! beside it and its paths rewritten, every pass as PNG and EXR, and a
//! manifest with the adapter, each pass's time and format, and its
//! per-channel figures. `shaderlab export` and the editor's export both
//! come here.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::engine_export::{EngineExport, Validator, write_for_engines};
use super::outputs::write_outputs_telling;
use super::staging::staged;
use super::{Job, JobError};
use crate::atomic_file::write_atomically;
use crate::document::Document;
use crate::gpu::{GpuContext, TextureStats};
use crate::graph::{GraphError, PassStatus, RenderRequest, cube_files};
use crate::preset::{PassKind, PassShader, Preset, load_preset, save_preset};
use crate::scene::builtin_mesh;
use crate::shader::{ComposedShader, Language, ShaderSource, TargetLanguage, load_pass_shader, load_shader};

/// One pass in the manifest.
#[derive(Debug, serde::Serialize)]
pub struct ManifestPass {
    pub name: String,
    pub format: String,
    pub status: PassStatus,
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
    /// What `--as LANGUAGE` wrote for other engines, and what a writer refused.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub engines: Option<EngineExport>,
}

fn io_error(path: &Path, action: &'static str) -> impl FnOnce(std::io::Error) -> JobError + use<> {
    let path = path.to_path_buf();
    move |error| JobError::Io { path, action, reason: error.to_string() }
}

/// Exports `job` to `dir`, whole or not at all: everything is written into a
/// staging folder beside `dir`, which takes `dir`'s place only once complete
/// (an earlier export there is replaced then, and only then); on any failure
/// the staging folder is removed and `dir` is as it was. A `dir` that holds
/// anything but an earlier export is refused rather than replaced.
pub fn export(gpu: &GpuContext, job: &Job, dir: &Path) -> Result<Manifest, JobError> {
    export_telling(gpu, job, (dir, &[]), |_| {})
}

/// What an export is doing, for a progress line.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum ExportProgress {
    /// Copying the preset's files and rendering every pass.
    Rendering,
    /// Writing pass `pass`, the `done + 1`-th of `total`.
    Writing { pass: String, done: usize, total: usize },
    /// Writing every pass in the languages asked for (`export --as`).
    Languages,
    /// Writing the manifest and moving the folder into place.
    Finishing,
}

/// As `export`, with every pass also written in `languages` for other
/// engines (`engine_export/`), telling `progress` what it is doing.
pub fn export_telling(
    gpu: &GpuContext,
    job: &Job,
    (dir, languages): (&Path, &[TargetLanguage]),
    mut progress: impl FnMut(ExportProgress),
) -> Result<Manifest, JobError> {
    let an_export = |dir: &Path| dir.join("manifest.json").is_file() && dir.join("preset.ron").is_file();
    staged(dir, ("export", an_export), |staging| export_into(gpu, job, (staging, languages), &mut progress))
}

/// Writes the whole export into `dir`.
fn export_into(
    gpu: &GpuContext,
    job: &Job,
    (dir, languages): (&Path, &[TargetLanguage]),
    progress: &mut impl FnMut(ExportProgress),
) -> Result<Manifest, JobError> {
    progress(ExportProgress::Rendering);
    std::fs::create_dir_all(dir).map_err(io_error(dir, "cannot create the folder"))?;
    let portable = self_contained(&job.preset, &job.base_dir, dir)?;
    let exported = dir.join("preset.ron");
    save_preset(&portable, &exported).map_err(io_error(&exported, "cannot write it"))?;

    // Render what was written, not what is in memory: the folder must reproduce itself.
    let preset = load_preset(&exported)?;
    let document = Document::new(preset);
    let passes = document.built()?.enabled_passes();
    let request = RenderRequest { outputs: passes.clone(), ..Default::default() };
    let mut renderer = document
        .build(gpu, dir, &request)
        .map_err(|error| JobError::Build { preset: exported.clone(), error: Box::new(error) })?;
    let report = renderer.render(gpu)?;
    let mut done = 0;
    write_outputs_telling(gpu, &renderer, &passes, &dir.join("passes"), |pass| {
        progress(ExportProgress::Writing { pass: pass.to_string(), done, total: passes.len() });
        done += 1;
    })?;
    let engines = match languages.is_empty() {
        true => None,
        false => {
            progress(ExportProgress::Languages);
            Some(write_for_engines(&renderer, dir, languages, &Validator::installed())?)
        }
    };
    progress(ExportProgress::Finishing);

    let mut manifest_passes = Vec::new();
    for (pass, entry) in renderer.built().passes.iter().zip(&report.passes) {
        if !passes.contains(&pass.name) {
            continue;
        }
        let stats = renderer.read(gpu, &pass.name)?.stats();
        manifest_passes.push(ManifestPass {
            name: pass.name.clone(),
            format: pass.texture_format().name().to_string(),
            status: entry.status,
            ms: entry.ms,
            stats,
        });
    }
    let manifest = Manifest {
        name: document.authored().name.clone(),
        size: document.authored().size,
        adapter: gpu.adapter_name(),
        backend: gpu.backend_name(),
        passes: manifest_passes,
        engines,
    };
    let manifest_path = dir.join("manifest.json");
    let json = serde_json::to_string_pretty(&manifest).map_err(|error| JobError::Io {
        path: manifest_path.clone(),
        action: "cannot encode it",
        reason: error.to_string(),
    })?;
    write_atomically(&manifest_path, |file| std::io::Write::write_all(file, json.as_bytes()))
        .map_err(io_error(&manifest_path, "cannot write it"))?;
    Ok(manifest)
}

/// Copies files into the export folder once each, under names that never
/// overwrite one another.
struct Placer<'a> {
    dir: &'a Path,
    /// By source file: the path it got, relative to `dir`.
    copied: BTreeMap<PathBuf, String>,
}

impl Placer<'_> {
    /// Copies `content` (from `source`) to `relative` in the folder, or under
    /// a numbered name where a different file took that one; returns the path used.
    fn place(&mut self, relative: &str, content: &[u8], source: PathBuf, renumber: bool) -> Result<String, JobError> {
        if let Some(taken) = self.copied.get(&source) {
            return Ok(taken.clone());
        }
        let (folder, file_name) = relative.rsplit_once('/').unwrap_or(("", relative));
        let mut chosen = relative.to_string();
        let mut counter = 2;
        while self.copied.values().any(|taken| *taken == chosen) {
            if !renumber {
                return Err(JobError::Io {
                    path: self.dir.join(relative),
                    action: "cannot export it",
                    reason: "two different files would land at this path".to_string(),
                });
            }
            chosen = format!("{folder}/{counter}-{file_name}");
            counter += 1;
        }
        let target = self.dir.join(&chosen);
        std::fs::create_dir_all(target.parent().unwrap_or(self.dir))
            .map_err(io_error(&target, "cannot create its folder"))?;
        write_atomically(&target, |file| std::io::Write::write_all(file, content))
            .map_err(io_error(&target, "cannot write it"))?;
        self.copied.insert(source, chosen.clone());
        Ok(chosen)
    }

    /// Copies the file at `path` into `folder`, keeping its name.
    fn place_file(&mut self, folder: &str, name: &str, path: PathBuf) -> Result<String, JobError> {
        let bytes = std::fs::read(&path).map_err(io_error(&path, "cannot read it"))?;
        self.place(&format!("{folder}/{}", file_name(name)), &bytes, path, true)
    }

    /// Copies the files of the cube at `path` (`graph::cube_files`: its
    /// faces beside one another, a folder of them, or a cross) into
    /// `folder` (the pass's own), all of them and named as they were, so
    /// they read as the same cube — also where one was copied for another
    /// pass already; the path the preset then gives.
    fn place_cube(&mut self, folder: &str, path: &Path) -> Result<String, JobError> {
        let files = cube_files(path).map_err(|error| JobError::Io {
            path: path.to_path_buf(),
            action: "cannot export it",
            reason: error.reason,
        })?;
        let target_folder = self.dir.join(folder);
        std::fs::create_dir_all(&target_folder).map_err(io_error(&target_folder, "cannot create it"))?;
        let mut first = None;
        for file in files {
            let bytes = std::fs::read(&file).map_err(io_error(&file, "cannot read it"))?;
            let name = file_name(&file.to_string_lossy());
            let target = target_folder.join(&name);
            write_atomically(&target, |out| std::io::Write::write_all(out, &bytes))
                .map_err(io_error(&target, "cannot write it"))?;
            first.get_or_insert(format!("{folder}/{name}"));
        }
        Ok(match path.is_dir() {
            true => folder.to_string(),
            false => first.unwrap_or_default(),
        })
    }

    /// Copies shader `shader` into `shaders/`, with the author's files it
    /// imports at the same places relative to it; the path it got.
    fn place_shader(&mut self, shader: &str, base_dir: &Path) -> Result<String, JobError> {
        let source = load_shader(shader, base_dir).map_err(|error| cannot_export(&base_dir.join(shader), error))?;
        Ok(self.place_composed(&source, (shader, None))?.0)
    }

    /// As `place_shader`, for a scene pass's `shader` with its GLSL vertex
    /// shader `vertex` in the pass's `language`: the two compose as one (a
    /// vertex shader alone is not a shader the engine takes), both are
    /// copied, and the imports of either. The paths they got.
    fn place_scene_shaders(
        &mut self,
        (shader, vertex): (&str, &str),
        language: Language,
        base_dir: &Path,
    ) -> Result<(String, String), JobError> {
        let source = load_pass_shader((shader, language), Some(vertex), None, base_dir)
            .map_err(|error| cannot_export(&base_dir.join(shader), error))?;
        let (placed, vertex_placed) = self.place_composed(&source, (shader, Some(vertex)))?;
        Ok((placed, vertex_placed.unwrap_or_else(|| vertex.to_string())))
    }

    /// Copies `source` (and its vertex shader, where it has one), named
    /// `names` in the preset, into `shaders/`, and the files its composition
    /// imports beside them.
    fn place_composed(
        &mut self,
        source: &ShaderSource,
        names: (&str, Option<&str>),
    ) -> Result<(String, Option<String>), JobError> {
        let origin_of =
            |source: &ShaderSource| source.path.clone().unwrap_or_else(|| PathBuf::from(&source.display_name));
        let origin = origin_of(source);
        let placed =
            self.place(&format!("shaders/{}", file_name(names.0)), source.text.as_bytes(), origin.clone(), true)?;
        let vertex_placed = match (source.vertex(), names.1) {
            (Some(vertex), Some(name)) => Some(self.place(
                &format!("shaders/{}", file_name(name)),
                vertex.text.as_bytes(),
                origin_of(vertex),
                true,
            )?),
            _ => None,
        };
        let composed = ComposedShader::compose(source).map_err(|diagnostic| JobError::Io {
            path: origin.clone(),
            action: "cannot export it",
            reason: diagnostic.render(),
        })?;
        let root_folder = origin.parent().unwrap_or(Path::new(""));
        let placed_folder = placed.rsplit_once('/').map_or("shaders", |(folder, _)| folder).to_string();
        for imported in composed.imported_files() {
            let relative = imported.strip_prefix(root_folder).map_err(|_| JobError::Io {
                path: imported.clone(),
                action: "cannot export it",
                reason: format!(
                    "{} imports it from outside its own folder; an export keeps imports beside the shader",
                    origin.display()
                ),
            })?;
            let bytes = std::fs::read(&imported).map_err(io_error(&imported, "cannot read it"))?;
            let relative = format!("{placed_folder}/{}", relative.to_string_lossy().replace('\\', "/"));
            self.place(&relative, &bytes, imported.clone(), false)?;
        }
        Ok((placed, vertex_placed))
    }
}

fn cannot_export(path: &Path, error: impl std::fmt::Display) -> JobError {
    JobError::Io { path: path.to_path_buf(), action: "cannot export it", reason: error.to_string() }
}

fn file_name(name: &str) -> String {
    Path::new(name).file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_else(|| name.to_string())
}

/// A copy of `preset` whose files all live in `dir`: shaders in `shaders/`,
/// images in `images/`, a model file in `models/`, the paths rewritten.
fn self_contained(preset: &Preset, base_dir: &Path, dir: &Path) -> Result<Preset, JobError> {
    let mut portable = preset.clone();
    let mut placer = Placer { dir, copied: BTreeMap::new() };
    if let Some(common) = preset.common.as_deref() {
        portable.common = Some(placer.place_shader(common, base_dir)?);
    }
    for pass in &mut portable.passes {
        match pass.kind().map_err(GraphError::from)? {
            PassKind::Scene(shader) => match (pass.vertex.as_deref(), pass.shader().map_err(GraphError::from)?) {
                (Some(vertex), Some(PassShader { language, .. })) => {
                    let (placed, vertex_placed) = placer.place_scene_shaders((shader, vertex), language, base_dir)?;
                    (pass.scene, pass.vertex) = (Some(placed), Some(vertex_placed));
                }
                _ => pass.scene = Some(placer.place_shader(shader, base_dir)?),
            },
            PassKind::Filter(shader) => pass.filter = Some(placer.place_shader(shader, base_dir)?),
            PassKind::Shadertoy(shader) => pass.shadertoy = Some(placer.place_shader(shader, base_dir)?),
            PassKind::Sound(shader) => pass.sound = Some(placer.place_shader(shader, base_dir)?),
            PassKind::Compute(shader) => pass.compute = Some(placer.place_shader(shader, base_dir)?),
            PassKind::Image(image) => pass.image = Some(placer.place_file("images", image, base_dir.join(image))?),
            PassKind::Audio(audio) => pass.audio = Some(placer.place_file("audio", audio, base_dir.join(audio))?),
            PassKind::Cubemap(shader) => pass.cubemap = Some(placer.place_shader(shader, base_dir)?),
            PassKind::CubeImage(faces) => {
                let folder = format!("images/cube-{}", pass.name);
                pass.cube_image = Some(placer.place_cube(&folder, &base_dir.join(faces))?);
            }
            PassKind::Volume(volume) => {
                pass.volume = Some(placer.place_file("volumes", volume, base_dir.join(volume))?);
            }
            PassKind::Effect(_) | PassKind::Keyboard => {}
        }
    }
    // A node names no files, but its passes' shaders are found by their bare
    // names in `shaders/`: carried there, the export renders as this project does.
    let document = Document::new(preset.clone());
    document.built()?;
    for pass in document.expansion().passes_of_every_node() {
        if let Ok(Some(PassShader { file: shader, .. })) = pass.shader() {
            let placed = placer.place_shader(shader, base_dir)?;
            if placed != format!("shaders/{shader}") {
                return Err(JobError::Io {
                    path: dir.join("shaders").join(shader),
                    action: "cannot export it",
                    reason: format!(
                        "pass {} needs it under this name, but a different file already took it",
                        pass.name
                    ),
                });
            }
        }
    }
    let model = &preset.scene.model;
    if builtin_mesh(model).is_none() {
        portable.scene.model = placer.place_file("models", model, base_dir.join(model))?;
    }
    Ok(portable)
}
