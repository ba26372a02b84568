//! A render job: a preset with the changes a caller asks for (a size, a
//! model, `--set` values, `--input` textures, the passes to write), ready to
//! build, render and write — what `render`, `watch`, `export`, the benchmark,
//! the stress suite and the editor's export share. The command line only
//! parses its arguments into `JobOptions` and prints what comes back.

mod check;
mod debug;
mod engine_export;
mod export;
mod import;
mod import_channels;
mod import_shaped;
mod key_script;
mod outputs;
mod record;
mod sound;
mod staging;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

pub use check::{CheckReport, check_paths};
pub use debug::{PixelReport, ReferenceReport, debug_error, debug_pixel, fragment_inputs, reference_of_pass};
pub use engine_export::{EngineExport, EngineFile, EngineRefusal};
pub use export::{ExportProgress, Manifest, ManifestPass, export, export_telling};
pub use import::{Imported, import, import_code};
pub use key_script::{KeyEvent, KeyScript, key_code, named_key_code};
pub use outputs::{write_outputs, write_outputs_telling};
pub use record::{ClipKind, record};
pub use sound::{MAX_SECONDS, SAMPLE_RATE, render_sound, write_wav};

use crate::document::Document;
use crate::gpu::GpuContext;
use crate::graph::{GraphError, PassReport, RenderRequest, Renderer, load_image_input, scaled_size};
use crate::image_file::ImageError;
use crate::preset::{Preset, PresetError, SettingError, apply_setting, load_preset};
use crate::scene::BUILTIN_MODELS;
use crate::shader::{ParamValue, ValueSyntaxError};

/// Everything a job takes besides the preset.
#[derive(Clone, Debug, Default)]
pub struct JobOptions {
    pub size: Option<(u32, u32)>,
    /// Pass names to write; `all` for every enabled pass; empty for the output.
    pub passes: Vec<String>,
    /// `KEY=VALUE` settings.
    pub sets: Vec<String>,
    /// `PASS=FILE` inputs.
    pub inputs: Vec<String>,
    /// A built-in model's name, or an OBJ file relative to where the job runs.
    pub model: Option<String>,
    /// Frames to render (time advancing 1/60 s and the frame counter 1 each),
    /// the last written; 0 and 1 both render one.
    pub frames: u32,
    /// The time of the last frame, in seconds (`--time`); `None`: frame i at i/60 s.
    pub time: Option<f32>,
    /// The date the `Frame` carries (`--date`, as `graph::shadertoy_date`); `None`: now.
    pub date: Option<[f32; 4]>,
    /// Key presses for the keyboard passes (`--keys`), each seen from the first frame at its time.
    pub keys: KeyScript,
}

impl JobOptions {
    /// The time of frame `index` of the frames rendered: 1/60 s apart, the
    /// last at `time` where it is given.
    pub(crate) fn frame_time(&self, index: u32) -> f32 {
        let last = self.frames.max(1) - 1;
        match self.time {
            Some(time) => time - last.saturating_sub(index) as f32 / 60.0,
            None => index as f32 / 60.0,
        }
    }
}

/// Renders `options.frames` frames (the first is the renderer's own time),
/// returning the last's report. Where no pass reads a previous frame, the
/// frames before the last leave nothing behind, so only the last is
/// rendered, at its time and frame counter.
pub(crate) fn render_frames(
    gpu: &GpuContext,
    renderer: &mut Renderer,
    options: &JobOptions,
) -> Result<crate::graph::FrameReport, JobError> {
    let last = options.frames.max(1) - 1;
    let mut keys = options.keys.player();
    keys.play_first(renderer, options.frame_time(0), 1.0 / 60.0);
    if !renderer.frames_carry_over() {
        for index in 1..=last {
            renderer.advance_frame_by(options.frame_time(index), 1.0 / 60.0);
            // The frame before was not drawn: what was pressed in it is not pressed in this one.
            renderer.keys_pressed_before();
            keys.play_until(renderer, options.frame_time(index));
        }
        return Ok(renderer.render(gpu)?);
    }
    let mut report = renderer.render(gpu)?;
    for index in 1..=last {
        renderer.advance_frame_by(options.frame_time(index), 1.0 / 60.0);
        keys.play_until(renderer, options.frame_time(index));
        report = renderer.render(gpu)?;
    }
    Ok(report)
}

/// Renders the first frame `rounds` times, every pass rerun, then starts
/// the frames again from zero (`Renderer::reset_frames`: what feedback
/// passes read is zero again), so what follows renders as without it. A
/// software driver compiles a pipeline for the state of its first draw
/// (llvmpipe: 6 ms for a bare pass, 30–50 ms for a Shadertoy pass, in
/// Vulkan as in OpenGL): after a round, a pass's timed figure is what
/// each later frame pays.
pub(crate) fn warm_up(
    gpu: &GpuContext,
    renderer: &mut Renderer,
    options: &JobOptions,
    rounds: u32,
) -> Result<(), JobError> {
    if rounds == 0 {
        return Ok(());
    }
    for _ in 0..rounds {
        renderer.set_time(options.frame_time(0));
        renderer.render(gpu)?;
    }
    renderer.reset_frames(gpu)?;
    renderer.set_time(options.frame_time(0));
    Ok(())
}

/// Why a job could not be prepared, run or written.
#[derive(Debug, thiserror::Error)]
pub enum JobError {
    #[error(transparent)]
    Preset(#[from] PresetError),
    #[error("--set {setting}: expected KEY=VALUE")]
    SettingSyntax { setting: String },
    #[error("--set {key}: {error}")]
    SettingValue { key: String, error: ValueSyntaxError },
    #[error(transparent)]
    Setting(#[from] SettingError),
    #[error("--input {input}: {reason}")]
    Input { input: String, reason: String },
    #[error("model path {model}: {reason}")]
    ModelPath { model: String, reason: String },
    /// The preset did not build: `preset` names its file.
    #[error("{}: {error}", preset.display())]
    Build { preset: PathBuf, error: Box<GraphError> },
    #[error(transparent)]
    Graph(Box<GraphError>),
    #[error(transparent)]
    Image(#[from] ImageError),
    #[error("{}: one file takes one pass, but {count} were asked for; give a folder instead", path.display())]
    OneFileManyPasses { path: PathBuf, count: usize },
    #[error("{}: {action}: {reason}", path.display())]
    Io { path: PathBuf, action: &'static str, reason: String },
    #[error("pass {pass}: {error}")]
    Debug { pass: String, error: Box<crate::debug::DebugError> },
    /// The preset's sound cannot be rendered: `preset` names its file.
    #[error("{}: {reason}", preset.display())]
    Sound { preset: PathBuf, reason: String },
}

impl JobError {
    /// The GPU error behind this one, where there is one.
    pub fn gpu(&self) -> Option<&crate::gpu::GpuError> {
        match self {
            JobError::Graph(error) | JobError::Build { error, .. } => error.gpu(),
            _ => None,
        }
    }
}

impl From<GraphError> for JobError {
    fn from(error: GraphError) -> Self {
        JobError::Graph(Box::new(error))
    }
}

/// A preset with the caller's changes, and the folder its paths resolve against.
#[derive(Clone, Debug)]
pub struct Job {
    pub preset: Preset,
    pub base_dir: PathBuf,
}

impl Job {
    /// Loads `path` and applies `options`' size, model and settings.
    pub fn prepare(path: &Path, options: &JobOptions) -> Result<Self, JobError> {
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
                std::path::absolute(model)
                    .map_err(|error| JobError::ModelPath { model: model.clone(), reason: error.to_string() })?
                    .display()
                    .to_string()
            };
        }
        for setting in &options.sets {
            let (key, value) =
                setting.split_once('=').ok_or_else(|| JobError::SettingSyntax { setting: setting.clone() })?;
            let value =
                ParamValue::parse(value).map_err(|error| JobError::SettingValue { key: key.to_string(), error })?;
            apply_setting(&mut preset, key, &value)?;
        }
        Ok(Self { preset, base_dir })
    }

    /// The document of the job's preset: as authored and expanded.
    pub fn document(&self) -> Document {
        Document::new(self.preset.clone())
    }

    /// The preset's passes as they are built: its effect nodes expanded for its size.
    pub fn expanded(&self) -> Result<Preset, JobError> {
        Ok(self.document().built()?.clone())
    }

    /// The enabled passes as they are built, by name (`--pass all`).
    pub fn enabled_passes(&self) -> Result<Vec<String>, JobError> {
        let built = self.expanded()?;
        Ok(built.enabled_passes())
    }

    /// The passes whose textures `options` ask for.
    pub(crate) fn selected_passes(&self, options: &JobOptions) -> Result<Vec<String>, JobError> {
        if options.passes.iter().any(|pass| pass == "all") {
            return self.enabled_passes();
        }
        Ok(if options.passes.is_empty() { vec![self.preset.output.clone()] } else { options.passes.clone() })
    }

    /// The render request `options` make: outputs and `--input` textures.
    pub fn request(&self, options: &JobOptions) -> Result<RenderRequest, JobError> {
        let mut injected = BTreeMap::new();
        let built = self.expanded()?;
        for input in &options.inputs {
            let input_error = |reason: String| JobError::Input { input: input.clone(), reason };
            let (pass, file) = input.split_once('=').ok_or_else(|| input_error("expected PASS=FILE".into()))?;
            let desc = built.pass(pass).ok_or_else(|| {
                let names: Vec<&str> = built.passes.iter().map(|p| p.name.as_str()).collect();
                input_error(format!("there is no pass {pass:?} (the passes: {})", names.join(", ")))
            })?;
            let data = load_image_input(Path::new(file), scaled_size(self.preset.size, desc.scale))?;
            injected.insert(pass.to_string(), data);
        }
        Ok(RenderRequest {
            outputs: self.selected_passes(options)?,
            injected,
            time: options.frame_time(0),
            date: options.date,
            ..Default::default()
        })
    }

    /// Builds the renderer for `request`; an error names the preset file `origin`.
    pub fn build(&self, gpu: &GpuContext, request: &RenderRequest, origin: &Path) -> Result<Renderer, JobError> {
        self.document()
            .build(gpu, &self.base_dir, request)
            .map_err(|error| JobError::Build { preset: origin.to_path_buf(), error: Box::new(error) })
    }
}

/// What a render did, for `--json`.
#[derive(Debug, serde::Serialize)]
pub(crate) struct RenderSummary {
    pub adapter: String,
    pub backend: String,
    pub size: (u32, u32),
    pub passes: Vec<PassReport>,
    pub outputs: Vec<PathBuf>,
}

/// Renders the preset at `preset_path` with `options` once (after `warm`
/// untimed rounds, `warm_up`) and writes the selected passes to `output`
/// (a `.png`/`.exr` file for one pass, else a folder).
pub(crate) fn render_to_files(
    gpu: &GpuContext,
    preset_path: &Path,
    output: &Path,
    options: &JobOptions,
    warm: u32,
) -> Result<RenderSummary, JobError> {
    let job = Job::prepare(preset_path, options)?;
    let request = job.request(options)?;
    let mut renderer = job.build(gpu, &request, preset_path)?;
    warm_up(gpu, &mut renderer, options, warm)?;
    let report = render_frames(gpu, &mut renderer, options)?;
    let outputs = write_outputs(gpu, &renderer, &request.outputs, output)?;
    Ok(RenderSummary {
        adapter: gpu.adapter_name(),
        backend: gpu.backend_name(),
        size: job.preset.size,
        passes: report.passes,
        outputs,
    })
}
