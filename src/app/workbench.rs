//! What the editor edits, apart from any widget: the preset, the renderer
//! built from it, the selection, the log, hot reload, and readbacks for the
//! probe and the statistics. The panels only read and call this; tests can
//! drive it without a window.

use std::collections::{BTreeMap, HashMap, VecDeque};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::Duration;

use crate::commands::render::PreparedPreset;
use crate::gpu::{GpuContext, TextureData, TextureStats};
use crate::graph::{FrameReport, GraphError, PassStatus, RenderRequest, Renderer};
use crate::preset::{PassDesc, Preset, SceneSettings, load_preset, save_preset, to_text};
use crate::reload::{FileChange, ShaderWatcher, canonical};
use crate::shader::ParamValue;

/// How many frames the timings panel keeps.
const TIMING_HISTORY: usize = 240;

/// The debounce of the editor's file watcher.
const DEBOUNCE: Duration = Duration::from_millis(20);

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

/// The editor's state.
pub struct Workbench {
    pub gpu: GpuContext,
    /// Where the preset lives; `None` before the first save of a new one.
    pub preset_path: Option<PathBuf>,
    /// The folder the preset's paths resolve against.
    pub base_dir: PathBuf,
    /// The preset as edited.
    pub preset: Preset,
    /// The text last saved or loaded, to tell whether there are unsaved changes.
    saved_text: String,
    /// The renderer of the last preset that built; `None` if none has.
    pub renderer: Option<Renderer>,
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
    watcher: Option<ShaderWatcher>,
    passes_of_file: BTreeMap<PathBuf, Vec<String>>,
    readbacks: HashMap<String, (u64, TextureData)>,
    wake: Arc<dyn Fn() + Send + Sync>,
}

impl Workbench {
    /// Opens the preset at `path`. `wake` is called from other threads when
    /// something (a saved shader) needs a frame.
    pub fn open(gpu: GpuContext, path: &Path, wake: Arc<dyn Fn() + Send + Sync>) -> Result<Self, String> {
        let preset = load_preset(path).map_err(|e| e.to_string())?;
        let mut workbench = Self {
            gpu,
            preset_path: Some(path.to_path_buf()),
            base_dir: path.parent().map(Path::to_path_buf).unwrap_or_default(),
            saved_text: to_text(&preset).unwrap_or_default(),
            preset: preset.clone(),
            renderer: None,
            selected: Some(preset.output.clone()),
            log: Vec::new(),
            pass_errors: BTreeMap::new(),
            last_report: None,
            timings: VecDeque::new(),
            generation: 0,
            pending: None,
            watcher: None,
            passes_of_file: BTreeMap::new(),
            readbacks: HashMap::new(),
            wake,
        };
        match workbench.build(&preset) {
            Ok(renderer) => workbench.install(renderer),
            Err(error) => workbench.error(error.to_string(), None),
        }
        workbench.info(format!("opened {}", path.display()));
        Ok(workbench)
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
            Ok(renderer) => {
                self.saved_text = to_text(&preset).unwrap_or_default();
                self.preset = preset;
                self.preset_path = Some(path.to_path_buf());
                self.selected = Some(self.preset.output.clone());
                self.pass_errors.clear();
                self.install(renderer);
                self.info(format!("opened {}", path.display()));
            }
            Err(error) => {
                self.base_dir = previous;
                self.error(format!("{}: {error}", path.display()), None);
            }
        }
    }

    /// True when the preset differs from what was last saved or loaded.
    pub fn is_modified(&self) -> bool {
        to_text(&self.preset).map(|text| text != self.saved_text).unwrap_or(true)
    }

    /// Saves to `path` atomically and makes it the preset's file.
    pub fn save(&mut self, path: &Path) -> Result<(), String> {
        save_preset(&self.preset, path).map_err(|e| format!("{}: cannot save: {e}", path.display()))?;
        self.saved_text = to_text(&self.preset).unwrap_or_default();
        if self.preset_path.as_deref() != Some(path) {
            // Relative paths were written for the old folder; a save elsewhere keeps them only if the folder is the same.
            self.preset_path = Some(path.to_path_buf());
        }
        self.info(format!("saved {}", path.display()));
        Ok(())
    }

    /// Exports the preset as edited to `dir` (see `shaderlab export`).
    pub fn export(&mut self, dir: &Path) -> Result<(), String> {
        let prepared = PreparedPreset { preset: self.preset.clone(), base_dir: self.base_dir.clone() };
        crate::commands::export::export(&self.gpu, &prepared, dir).map_err(|e| format!("{e:#}"))?;
        self.info(format!("exported to {}", dir.display()));
        Ok(())
    }

    fn build(&self, preset: &Preset) -> Result<Renderer, GraphError> {
        // Every enabled pass is built, since the inspector may show any of them;
        // each frame's demand is what the panels showed (`set_demand`).
        let outputs = preset.passes.iter().filter(|pass| pass.enabled).map(|pass| pass.name.clone()).collect();
        Renderer::new(
            &self.gpu,
            preset,
            &self.base_dir,
            &RenderRequest { outputs, skip_zero_chains: true, ..Default::default() },
        )
    }

    fn install(&mut self, renderer: Renderer) {
        self.passes_of_file =
            renderer.shader_files().into_iter().map(|(file, passes)| (canonical(&file), passes)).collect();
        let wake = Arc::clone(&self.wake);
        self.watcher = match ShaderWatcher::with_wakeup(self.passes_of_file.keys().cloned(), DEBOUNCE, move || wake()) {
            Ok(watcher) => Some(watcher),
            Err(error) => {
                self.warning(format!("hot reload is off: {error}"));
                None
            }
        };
        self.renderer = Some(renderer);
        self.readbacks.clear();
    }

    /// Applies a structural edit (passes, size): the graph is rebuilt from
    /// the edited preset; an edit that does not build is refused with the reason.
    pub fn edit(&mut self, change: impl FnOnce(&mut Preset) -> Result<(), String>) -> Result<(), String> {
        let mut candidate = self.preset.clone();
        change(&mut candidate)?;
        let renderer = self.build(&candidate).map_err(|error| error.to_string())?;
        self.preset = candidate;
        self.pass_errors.clear();
        self.install(renderer);
        if self.selected.as_ref().is_some_and(|selected| self.preset.pass(selected).is_none()) {
            self.selected = Some(self.preset.output.clone());
        }
        Ok(())
    }

    /// Logs a refused edit.
    pub fn edit_or_log(&mut self, what: &str, change: impl FnOnce(&mut Preset) -> Result<(), String>) {
        if let Err(reason) = self.edit(change) {
            self.error(format!("{what} refused: {reason}"), None);
        }
    }

    /// Enables or disables a pass.
    pub fn set_enabled(&mut self, pass: &str, enabled: bool) {
        let name = pass.to_string();
        self.edit_or_log(&format!("{} {pass}", if enabled { "enabling" } else { "disabling" }), move |preset| {
            preset.pass_mut(&name).ok_or("no such pass")?.enabled = enabled;
            Ok(())
        });
    }

    /// Renames a pass and every reference to it.
    pub fn rename_pass(&mut self, old: &str, new: &str) {
        let (old, new) = (old.to_string(), new.trim().to_string());
        self.edit_or_log(&format!("renaming {old} to {new}"), |preset| {
            if new.is_empty() || new.contains(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-')) {
                return Err("a pass name is letters, digits, _ and -".to_string());
            }
            if preset.pass(&new).is_some() {
                return Err(format!("a pass called {new} exists already"));
            }
            for pass in &mut preset.passes {
                if pass.name == old {
                    pass.name = new.clone();
                }
                for input in &mut pass.inputs {
                    if *input == old {
                        *input = new.clone();
                    }
                }
            }
            if preset.output == old {
                preset.output = new.clone();
            }
            Ok(())
        });
        if self.selected.as_deref() == Some(old.as_str()) && self.preset.pass(&new).is_some() {
            self.selected = Some(new);
        }
    }

    /// Removes a pass; refused while another pass reads it.
    pub fn remove_pass(&mut self, name: &str) {
        let name = name.to_string();
        self.edit_or_log(&format!("removing {name}"), |preset| {
            if preset.output == name {
                return Err(format!("{name} is the preset's output"));
            }
            if let Some(reader) = preset.passes.iter().find(|pass| pass.inputs.contains(&name)) {
                return Err(format!("{} reads it", reader.name));
            }
            preset.passes.retain(|pass| pass.name != name);
            Ok(())
        });
    }

    /// Moves a pass one place up or down in the list; the graph's order follows its inputs.
    pub fn move_pass(&mut self, name: &str, up: bool) {
        let name = name.to_string();
        self.edit_or_log(&format!("moving {name}"), |preset| {
            let index = preset.passes.iter().position(|pass| pass.name == name).ok_or("no such pass")?;
            let other = if up { index.checked_sub(1) } else { Some(index + 1).filter(|&i| i < preset.passes.len()) };
            let other = other.ok_or("it is already at the end")?;
            if (up && preset.passes[index].inputs.contains(&preset.passes[other].name))
                || (!up && preset.passes[other].inputs.contains(&name))
            {
                return Err("a pass stays after the passes it reads".to_string());
            }
            preset.passes.swap(index, other);
            Ok(())
        });
    }

    /// Adds a filter pass running `shader` over `input`.
    pub fn add_filter_pass(&mut self, shader: &str, input: &str) {
        let stem =
            Path::new(shader).file_stem().map(|s| s.to_string_lossy().into_owned()).unwrap_or_else(|| "pass".into());
        let name =
            (1..).map(|n| format!("{stem}{n}")).find(|name| self.preset.pass(name).is_none()).unwrap_or_default();
        let (shader, input) = (shader.to_string(), input.to_string());
        let added = name.clone();
        self.edit_or_log(&format!("adding {name}"), move |preset| {
            let at = preset.passes.iter().position(|pass| pass.name == input).map_or(preset.passes.len(), |i| i + 1);
            preset.passes.insert(
                at,
                PassDesc {
                    name,
                    scene: None,
                    filter: Some(shader),
                    image: None,
                    inputs: vec![input],
                    params: BTreeMap::new(),
                    enabled: true,
                    format: Default::default(),
                    scale: 1.0,
                },
            );
            Ok(())
        });
        if self.preset.pass(&added).is_some() {
            self.selected = Some(added);
        }
    }

    /// Writes a new filter shader from the template into the preset's
    /// `shaders/` folder and adds a pass running it over `input`.
    pub fn add_pass_from_template(&mut self, input: &str) {
        let folder = self.base_dir.join("shaders");
        let Some(file) = (1..).map(|n| folder.join(format!("filter{n}.wgsl"))).find(|path| !path.exists()) else {
            return;
        };
        let written = std::fs::create_dir_all(&folder).and_then(|()| {
            crate::preset::write_atomically(&file, |f| std::io::Write::write_all(f, FILTER_TEMPLATE.as_bytes()))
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
        let Some(renderer) = &mut self.renderer else { return };
        match renderer.set_param(&self.gpu, pass, name, value.clone()) {
            Ok(()) => {
                if let Some(desc) = self.preset.pass_mut(pass) {
                    desc.params.insert(name.to_string(), value);
                }
            }
            Err(error) => self.error(error.to_string(), None),
        }
    }

    /// Changes the camera, light, material or model; it applies at once.
    pub fn set_scene(&mut self, scene: SceneSettings) {
        let Some(renderer) = &mut self.renderer else { return };
        match renderer.set_scene(&self.gpu, scene.clone()) {
            Ok(()) => self.preset.scene = scene,
            Err(error) => self.error(error.to_string(), None),
        }
    }

    /// The passes the panels show: only they, and what they depend on, run.
    /// Empty (nothing drawn yet) demands every enabled pass.
    pub fn set_demand(&mut self, shown: std::collections::BTreeSet<String>) {
        if let Some(renderer) = &mut self.renderer {
            renderer.set_demand(shown.iter().map(String::as_str));
        }
    }

    /// Handles saved shaders and renders what changed. Returns true when a
    /// pass ran (the views then need redrawing).
    pub fn frame(&mut self) -> bool {
        self.poll_reload();
        let Some(renderer) = &mut self.renderer else { return false };
        if !renderer.needs_frame() {
            return false;
        }
        match renderer.render(&self.gpu) {
            Ok(report) => {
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

    fn poll_reload(&mut self) {
        let Some(watcher) = &self.watcher else { return };
        let changes = match watcher.wait(Duration::ZERO) {
            Ok(changes) => changes,
            Err(error) => return self.error(error, None),
        };
        for (path, change) in changes {
            for pass in self.passes_of_file.get(&path).cloned().unwrap_or_default() {
                if change == FileChange::Deleted {
                    let message =
                        format!("{} was deleted; the last good pipeline is kept until it is back", path.display());
                    self.pass_errors.insert(pass.clone(), message.clone());
                    self.error(message, None);
                    continue;
                }
                let Some(renderer) = &mut self.renderer else { return };
                match renderer.reload_pass(&self.gpu, &pass) {
                    Ok(warnings) => {
                        // Values dropped or reset by a changed `Params` leave the preset too.
                        let values = renderer.params(&pass).map(|(_, values)| values.clone());
                        if let (Some(values), Some(desc)) = (values, self.preset.pass_mut(&pass)) {
                            desc.params = values;
                        }
                        self.pass_errors.remove(&pass);
                        for warning in warnings {
                            self.warning(warning);
                        }
                        self.info(format!("reloaded {pass} from {}", path.display()));
                    }
                    Err(error) => {
                        let location = match &error {
                            GraphError::Shader { diagnostic, .. } => diagnostic
                                .line
                                .map(|line| (PathBuf::from(&diagnostic.path), line, diagnostic.column.unwrap_or(1))),
                            _ => None,
                        };
                        let text = match &error {
                            GraphError::Shader { pass, diagnostic } => format!("pass {pass}: {}", diagnostic.render()),
                            other => other.to_string(),
                        };
                        self.pass_errors.insert(pass.clone(), text.clone());
                        self.error(text, location);
                    }
                }
            }
        }
    }

    /// The texels of pass `name` as of the current generation (read back once per generation).
    pub fn texture_data(&mut self, name: &str) -> Option<&TextureData> {
        let renderer = self.renderer.as_ref()?;
        let fresh = self.readbacks.get(name).is_some_and(|(generation, _)| *generation == self.generation);
        if !fresh {
            let data = renderer.read(&self.gpu, name).ok()?;
            self.readbacks.insert(name.to_string(), (self.generation, data));
        }
        self.readbacks.get(name).map(|(_, data)| data)
    }

    /// The float value of pass `name` at texel (x, y), if it has one there.
    pub fn texel(&mut self, name: &str, x: u32, y: u32) -> Option<[f32; 4]> {
        let data = self.texture_data(name)?;
        (x < data.width && y < data.height).then(|| data.texel(x, y))
    }

    /// Min, max, mean and NaN/∞ counts of pass `name`.
    pub fn stats(&mut self, name: &str) -> Option<TextureStats> {
        self.texture_data(name).map(TextureData::stats)
    }

    /// The names of the passes that have a texture now, in preset order.
    pub fn shown_passes(&self) -> Vec<String> {
        let Some(renderer) = &self.renderer else { return Vec::new() };
        self.preset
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

/// A filter pass to start from: the input, passed through.
const FILTER_TEMPLATE: &str = r#"// A new filter pass. Input k is @group(2) @binding(2k), its sampler 2k + 1;
// see shaders/README.md for the binding convention.

struct Params {
    /// Scales the input.
    /// @range(0, 2) @default(1)
    gain: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    return vec4<f32>(texel.rgb * params.gain, texel.a);
}
"#;
