//! What the editor edits, apart from any widget: the document (the preset
//! as authored and expanded, the one owner of its values) and the renderer
//! built from it once it builds, the selection, the log, hot
//! reload, and readbacks for the probe and the statistics. The panels only
//! read and call this; tests can drive it without a window.

use std::cell::OnceCell;
use std::collections::{BTreeMap, HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::sync::Arc;

use super::command::CommandQueue;
use super::graph_edits::{self, Refusal};
use super::history::History;
use super::pacing::FramePacing;
use crate::document::Document;
use crate::gpu::{GpuContext, TextureData, TextureStats};
use crate::graph::{FrameReport, GraphError, PassStatus, RenderRequest, Renderer};
use crate::job::{Job, JobError};
use crate::preset::{Preset, SceneSettings, load_preset, save_preset, to_text};
use crate::reload::Reloader;
use crate::shader::{ParamValue, TargetLanguage};

/// How many frames the timings panel keeps.
const TIMING_HISTORY: usize = 240;

/// A filter pass to start from: the input, passed through.
const FILTER_TEMPLATE: &str = include_str!("../../shaders/filter_template.wgsl");

/// Asks the editor for a frame from another thread (a saved shader).
pub(crate) type Wake = Arc<dyn Fn() + Send + Sync>;

/// How serious a log line is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Level {
    Info,
    Warning,
    Error,
}

/// One line of the log, with the shader location where there is one.
#[derive(Clone, Debug, PartialEq)]
pub struct LogEntry {
    pub level: Level,
    pub text: String,
    /// The file, line and column an error points at.
    pub location: Option<(PathBuf, u32, u32)>,
}

/// Something the UI asks the user before it is lost.
#[derive(Clone, Debug, PartialEq)]
pub enum Pending {
    /// Open this preset once the user has decided about unsaved changes.
    Open(PathBuf),
    /// Close the window once the user has decided about unsaved changes.
    Quit,
}

/// Why the editor could not save or export.
#[derive(Debug, thiserror::Error)]
pub enum WorkbenchError {
    #[error("{}: cannot save: {reason}", path.display())]
    Save { path: PathBuf, reason: String },
    #[error(transparent)]
    Export(#[from] Box<JobError>),
}

/// A pass's texels read back for one generation, and their statistics
/// once asked for: the probe table shows them every UI frame.
struct Readback {
    generation: u64,
    data: TextureData,
    stats: OnceCell<TextureStats>,
}

/// The editor's state.
pub struct Workbench {
    pub gpu: GpuContext,
    /// Where the preset lives; `None` before the first save of a new one.
    pub preset_path: Option<PathBuf>,
    /// The folder the preset's paths resolve against.
    pub base_dir: PathBuf,
    /// The preset as edited: every value and scene change goes through it.
    pub(super) document: Document,
    /// The renderer built from the document, once it builds.
    pub(super) renderer: Option<Box<Renderer>>,
    /// The text last saved or loaded, to tell whether there are unsaved changes.
    pub(super) saved_text: String,
    /// The selected pass.
    pub selected: Option<String>,
    pub log: Vec<LogEntry>,
    /// Passes whose shader failed its last reload, with the message.
    pub pass_errors: BTreeMap<String, String>,
    /// The last frame that ran anything.
    pub last_report: Option<FrameReport>,
    /// GPU milliseconds per pass of the recent frames that ran something.
    pub timings: VecDeque<Vec<(String, f64)>>,
    /// Counts the frames that ran something: views and readbacks older than this are stale.
    pub generation: u64,
    /// Asked of the user before it happens.
    pub pending: Option<Pending>,
    /// How much of a frame's GPU work one call of `frame` records.
    pub pacing: FramePacing,
    /// Undo and redo of the changes to the preset.
    pub history: History,
    /// What the editor is asked to do, by any key, button or panel.
    pub commands: CommandQueue,
    /// The languages an export also writes every pass in, for other engines (`export --as`).
    pub export_languages: Vec<TargetLanguage>,
    pub(super) reloader: Option<Reloader>,
    /// The loss of the device has been logged.
    device_lost_reported: bool,
    readbacks: HashMap<String, Readback>,
    wake: Wake,
}

impl Workbench {
    /// Opens the preset at `path`. `wake` is called from other threads when
    /// something (a saved shader) needs a frame.
    pub fn open(gpu: GpuContext, path: &Path, wake: Wake) -> Result<Self, crate::preset::PresetError> {
        let preset = load_preset(path)?;
        let saved_text = to_text(&preset).unwrap_or_default();
        let base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let mut workbench = Self::start(gpu, preset, Some(path.to_path_buf()), base_dir, saved_text, wake);
        workbench.info(format!("opened {}", path.display()));
        Ok(workbench)
    }

    /// A workbench on `preset`, built where it builds; `saved_text` is the
    /// text on disk that tells unsaved changes.
    pub(super) fn start(
        gpu: GpuContext,
        preset: Preset,
        preset_path: Option<PathBuf>,
        base_dir: PathBuf,
        saved_text: String,
        wake: Wake,
    ) -> Self {
        let mut workbench = Self {
            gpu,
            preset_path,
            base_dir,
            saved_text,
            selected: Some(preset.output.clone()),
            log: Vec::new(),
            pass_errors: BTreeMap::new(),
            last_report: None,
            timings: VecDeque::new(),
            generation: 0,
            pending: None,
            pacing: FramePacing::default(),
            history: History::default(),
            commands: CommandQueue::default(),
            export_languages: Vec::new(),
            reloader: None,
            device_lost_reported: false,
            readbacks: HashMap::new(),
            wake,
            document: Document::new(preset),
            renderer: None,
        };
        match workbench.renderer_of(&workbench.document) {
            Ok(renderer) => workbench.show_with(renderer),
            Err(error) => workbench.error(error.to_string(), None),
        }
        workbench
    }

    /// Replaces the current preset with the one at `path`; on failure the
    /// current one stays and the error is logged.
    pub fn load(&mut self, path: &Path) {
        let preset = match load_preset(path) {
            Ok(preset) => preset,
            Err(error) => return self.error(error.to_string(), None),
        };
        let base_dir = path.parent().map(Path::to_path_buf).unwrap_or_default();
        let previous = std::mem::replace(&mut self.base_dir, base_dir);
        match self.build(&preset) {
            Ok((document, renderer)) => {
                self.saved_text = to_text(&preset).unwrap_or_default();
                self.preset_path = Some(path.to_path_buf());
                self.selected = Some(preset.output.clone());
                self.history.clear();
                self.pass_errors.clear();
                self.install(document, renderer);
                self.info(format!("opened {}", path.display()));
            }
            Err(error) => {
                self.base_dir = previous;
                self.error(format!("{}: {error}", path.display()), None);
            }
        }
    }

    /// The preset as edited, parameter values and scene included.
    pub fn preset(&self) -> &Preset {
        self.document.authored()
    }

    /// The preset as authored and as expanded for its size.
    pub fn document(&self) -> &Document {
        &self.document
    }

    /// The renderer of the preset, once it has built.
    pub fn renderer(&self) -> Option<&Renderer> {
        self.renderer.as_deref()
    }

    /// The renderer, to change what is not the document's (the time, the
    /// demand, the pointer).
    pub(crate) fn renderer_mut(&mut self) -> Option<&mut Renderer> {
        self.renderer.as_deref_mut()
    }

    /// True when the preset differs from what was last saved or loaded.
    pub fn is_modified(&self) -> bool {
        to_text(self.preset()).map(|text| text != self.saved_text).unwrap_or(true)
    }

    /// Saves to `path` atomically and makes it the preset's file.
    pub fn save(&mut self, path: &Path) -> Result<(), WorkbenchError> {
        save_preset(self.preset(), path)
            .map_err(|error| WorkbenchError::Save { path: path.to_path_buf(), reason: error.to_string() })?;
        self.saved_text = to_text(self.preset()).unwrap_or_default();
        if self.preset_path.as_deref() != Some(path) {
            // Relative paths were written for the old folder; a save elsewhere keeps them only if the folder is the same.
            self.preset_path = Some(path.to_path_buf());
        }
        self.info(format!("saved {}", path.display()));
        Ok(())
    }

    /// Exports the preset as edited to `dir` (see `shaderlab export`), every
    /// pass also in `export_languages`; a pass a writer refused is a warning.
    pub fn export(&mut self, dir: &Path) -> Result<(), WorkbenchError> {
        let job = Job { preset: self.preset().clone(), base_dir: self.base_dir.clone() };
        let languages = self.export_languages.clone();
        let manifest = crate::job::export_telling(&self.gpu, &job, (dir, &languages), |_| {}).map_err(Box::new)?;
        for refusal in manifest.engines.iter().flat_map(|engines| &engines.refused) {
            self.warning(format!("pass {}: not exported as {}: {}", refusal.pass, refusal.language, refusal.reason));
        }
        self.info(format!("exported to {}", dir.display()));
        Ok(())
    }

    /// The document of `preset` and its renderer.
    pub(super) fn build(&self, preset: &Preset) -> Result<(Document, Renderer), GraphError> {
        let document = Document::new(preset.clone());
        let renderer = self.renderer_of(&document)?;
        Ok((document, renderer))
    }

    /// The editor's renderer of `document`: every enabled pass is built (a
    /// node's too), since the inspector may show any of them; each frame's
    /// demand is what the panels showed (`set_demand`).
    fn renderer_of(&self, document: &Document) -> Result<Renderer, GraphError> {
        let outputs = document.built()?.enabled_passes();
        let request = RenderRequest { outputs, skip_zero_chains: true, ..Default::default() };
        document.build(&self.gpu, &self.base_dir, &request)
    }

    /// Makes `document` the one edited, shown by `renderer`, built from it.
    pub(super) fn install(&mut self, document: Document, renderer: Renderer) {
        self.document = document;
        self.show_with(renderer);
    }

    /// Shows the document through `renderer`, built from it, watching its shaders.
    fn show_with(&mut self, renderer: Renderer) {
        self.reloader = match Reloader::new(&renderer, Arc::clone(&self.wake)) {
            Ok(reloader) => Some(reloader),
            Err(error) => {
                self.warning(format!("hot reload is off: {error}"));
                None
            }
        };
        self.renderer = Some(Box::new(renderer));
        self.readbacks.clear();
    }

    /// Applies a structural edit (passes, size): the graph is rebuilt from
    /// the edited preset; an edit that does not build is refused with the reason.
    pub fn edit(&mut self, change: impl FnOnce(&mut Preset) -> Result<(), Refusal>) -> Result<(), Refusal> {
        let before = self.preset().clone();
        let mut candidate = before.clone();
        change(&mut candidate)?;
        if candidate == before {
            return Ok(());
        }
        let (document, renderer) = self.build(&candidate)?;
        self.history.record(&before, None);
        self.pass_errors.clear();
        self.install(document, renderer);
        if self.selected.as_ref().is_some_and(|selected| !self.knows_pass(selected)) {
            self.selected = Some(self.preset().output.clone());
        }
        Ok(())
    }

    /// Logs a refused edit.
    pub fn edit_or_log(&mut self, what: &str, change: impl FnOnce(&mut Preset) -> Result<(), Refusal>) {
        if let Err(reason) = self.edit(change) {
            self.error(format!("{what} refused: {reason}"), None);
        }
    }

    /// Enables or disables a pass.
    pub(crate) fn set_enabled(&mut self, pass: &str, enabled: bool) {
        let what = format!("{} {pass}", if enabled { "enabling" } else { "disabling" });
        self.edit_or_log(&what, |preset| graph_edits::set_enabled(preset, pass, enabled));
    }

    /// Renames a pass and every reference to it.
    pub(crate) fn rename_pass(&mut self, old: &str, new: &str) {
        let new = new.trim();
        self.edit_or_log(&format!("renaming {old} to {new}"), |preset| graph_edits::rename(preset, old, new));
        if self.selected.as_deref() == Some(old) && self.preset().pass(new).is_some() {
            self.selected = Some(new.to_string());
        }
    }

    /// Removes a pass; refused while another pass reads it.
    pub(crate) fn remove_pass(&mut self, name: &str) {
        self.edit_or_log(&format!("removing {name}"), |preset| graph_edits::remove(preset, name));
    }

    /// Moves a pass one place up or down in the list; the graph's order follows its inputs.
    pub(crate) fn move_pass(&mut self, name: &str, up: bool) {
        self.edit_or_log(&format!("moving {name}"), |preset| graph_edits::move_pass(preset, name, up));
    }

    /// Adds a filter pass running `shader` over `input`.
    pub(crate) fn add_filter_pass(&mut self, shader: &str, input: &str) {
        let name = graph_edits::free_name(self.preset(), shader);
        self.edit_or_log(&format!("adding {name}"), |preset| graph_edits::add_filter(preset, &name, shader, input));
        if self.preset().pass(&name).is_some() {
            self.selected = Some(name);
        }
    }

    /// Writes a new filter shader from the template into the preset's
    /// `shaders/` folder and adds a pass running it over `input`.
    pub(crate) fn add_pass_from_template(&mut self, input: &str) {
        let folder = self.base_dir.join("shaders");
        let Some(file) = (1..).map(|n| folder.join(format!("filter{n}.wgsl"))).find(|path| !path.exists()) else {
            return;
        };
        let written = std::fs::create_dir_all(&folder).and_then(|()| {
            crate::atomic_file::write_atomically(&file, |f| std::io::Write::write_all(f, FILTER_TEMPLATE.as_bytes()))
        });
        match written {
            Ok(()) => {
                let relative = format!(
                    "shaders/{}",
                    file.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default()
                );
                self.info(format!("wrote {}", file.display()));
                self.add_filter_pass(&relative, input);
            }
            Err(error) => self.error(format!("{}: cannot write the template: {error}", file.display()), None),
        }
    }

    /// Sets a parameter of a pass; it applies at once.
    pub fn set_param(&mut self, pass: &str, name: &str, value: ParamValue) {
        let Some(renderer) = self.renderer.as_deref_mut() else { return };
        let before = self.document.authored().clone();
        match self.document.set_param(renderer, &self.gpu, pass, name, value) {
            Ok(()) => self.history.record(&before, Some(&format!("parameter {pass}.{name}"))),
            Err(error) => return self.error(error.to_string(), None),
        }
        // An effect node's parameter may have rebuilt its passes from other shaders.
        if let (Some(reloader), Some(renderer)) = (&mut self.reloader, &self.renderer)
            && let Err(error) = reloader.follow(renderer)
        {
            self.warning(format!("hot reload is off: {error}"));
            self.reloader = None;
        }
    }

    /// Changes the camera, light, material or model; it applies at once.
    pub fn set_scene(&mut self, scene: SceneSettings) {
        let Some(renderer) = self.renderer.as_deref_mut() else { return };
        if scene == self.document.authored().scene {
            return;
        }
        let before = self.document.authored().clone();
        match self.document.set_scene(renderer, &self.gpu, scene) {
            Ok(()) => self.history.record(&before, Some("scene")),
            Err(error) => self.error(error.to_string(), None),
        }
    }

    /// The passes the panels show: only they, and what they depend on, run.
    /// Empty (nothing drawn yet) demands every enabled pass.
    pub fn set_demand(&mut self, shown: std::collections::BTreeSet<String>) {
        if let Some(renderer) = self.renderer_mut() {
            renderer.set_demand(shown.iter().map(String::as_str));
        }
    }

    /// Handles saved shaders and renders what changed, as much as the
    /// pacing allows: a frame heavier than that goes on in the next calls,
    /// with the values it began with. Returns true when a frame ended (the views then
    /// need redrawing).
    pub fn frame(&mut self) -> bool {
        if let Some(reason) = self.gpu.lost() {
            // Nothing runs on a lost device; say so once. The editor recovers
            // on a new device (`recovery`) until the device has failed too often.
            if !self.device_lost_reported {
                self.device_lost_reported = true;
                self.error(
                    format!("the GPU was lost ({reason}); rendering has stopped: save your work and restart shaderlab"),
                    None,
                );
            }
            return false;
        }
        self.poll_reload();
        let Some(renderer) = self.renderer.as_deref_mut() else { return false };
        if !renderer.needs_frame() {
            return false;
        }
        let rendered = renderer.render_within(&self.gpu, self.pacing.budget_ms());
        self.pacing.recorded(matches!(rendered, Ok(None)));
        match rendered {
            Ok(None) => false,
            Ok(Some(report)) => {
                let ran: Vec<(String, f64)> = report
                    .passes
                    .iter()
                    .filter(|p| p.status == PassStatus::Ran)
                    .map(|p| (p.name.clone(), p.ms.unwrap_or(0.0)))
                    .collect();
                if !ran.is_empty() {
                    self.generation += 1;
                    self.timings.push_back(ran);
                    while self.timings.len() > TIMING_HISTORY {
                        self.timings.pop_front();
                    }
                }
                self.last_report = Some(report);
                true
            }
            Err(error) => {
                self.error(error.to_string(), None);
                false
            }
        }
    }

    /// The texels of pass `name` as of the current generation (read back
    /// once per generation). While a frame under way has still to write the
    /// pass, the texels last read stay (none if there are none).
    pub fn texture_data(&mut self, name: &str) -> Option<&TextureData> {
        let renderer = self.renderer()?;
        let fresh = self.readbacks.get(name).is_some_and(|readback| readback.generation == self.generation);
        if !fresh && !renderer.is_pending(name) {
            let data = renderer.read(&self.gpu, name).ok()?;
            let readback = Readback { generation: self.generation, data, stats: OnceCell::new() };
            self.readbacks.insert(name.to_string(), readback);
        }
        self.readbacks.get(name).map(|readback| &readback.data)
    }

    /// Shows slice `z` of volume pass `pass` in its picture (the
    /// inspector's slider): the views and the probe read it afresh.
    pub(crate) fn show_volume_slice(&mut self, pass: &str, z: u32) {
        if self.renderer().is_some_and(|renderer| renderer.show_volume_slice(&self.gpu, pass, z)) {
            self.generation += 1;
        }
    }

    /// The float value of pass `name` at texel (x, y), if it has one there.
    pub fn texel(&mut self, name: &str, x: u32, y: u32) -> Option<[f32; 4]> {
        let data = self.texture_data(name)?;
        (x < data.width && y < data.height).then(|| data.texel(x, y))
    }

    /// Min, max, mean and NaN/∞ counts of pass `name`, computed once per readback.
    pub fn stats(&mut self, name: &str) -> Option<&TextureStats> {
        self.texture_data(name)?;
        self.readbacks.get(name).map(|readback| readback.stats.get_or_init(|| readback.data.stats()))
    }

    /// Whether `name` is a pass of the preset or one its effect nodes generate.
    pub(crate) fn knows_pass(&self, name: &str) -> bool {
        self.document.pass(name).is_some()
    }

    /// The names of the passes that have a texture now, in preset order.
    pub(crate) fn shown_passes(&self) -> Vec<String> {
        let Some(renderer) = self.renderer() else { return Vec::new() };
        self.document
            .expansion()
            .preset
            .passes
            .iter()
            .filter(|pass| renderer.texture(&pass.name).is_some())
            .map(|pass| pass.name.clone())
            .collect()
    }

    pub fn info(&mut self, text: String) {
        self.log.push(LogEntry { level: Level::Info, text, location: None });
    }

    pub fn warning(&mut self, text: String) {
        log::warn!("{text}");
        self.log.push(LogEntry { level: Level::Warning, text, location: None });
    }

    pub fn error(&mut self, text: String, location: Option<(PathBuf, u32, u32)>) {
        log::error!("{text}");
        self.log.push(LogEntry { level: Level::Error, text, location });
    }
}
