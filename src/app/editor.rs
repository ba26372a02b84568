//! The eframe application: one wgpu device shared between egui and the
//! passes (egui-wgpu's render state), a reactive frame loop that renders and
//! repaints only when something changed, and the `--screenshot` mode.

use std::path::{Path, PathBuf};
use std::sync::{Arc, Mutex};
use std::time::Instant;

use egui_dock::{DockArea, DockState, Style};

use super::clip_recording::{ClipProgress, Clips};
use super::command::EditorCommand;
use super::frame_probe::FrameProbe;
use super::frame_stats::{FrameStatsRequest, FrameStatsRun, FrontTab, first_pictures_shown};
use super::from_shadertoy::FromShadertoy;
use super::layout::{DockedPanels, Tab, default_layout, with_every_tab};
use super::panels::Panels;
use super::path_chooser::PathChooser;
use super::recovery::{MAX_RECOVERIES, PanelState, Recovery, RecoverySlot};
use super::shortcuts::{help_overlay, pressed};
use super::toolbar::{RECENT_KEY, remember, status_bar, toolbar, unsaved_dialog};
use super::views::Views;
use super::workbench::{Pending, Wake, Workbench};
use crate::gpu::GpuContext;

const LAYOUT_KEY: &str = "shaderlab layout";

/// How a scripted run (`--screenshot`, `--frame-stats`) ended, read once the window has closed.
pub type ScreenshotOutcome = Arc<Mutex<Option<Result<(), EditorError>>>>;

/// Why the editor could not start or take its screenshot.
#[derive(Debug, thiserror::Error)]
pub enum EditorError {
    #[error("eframe has no wgpu render state (the wgpu renderer is required)")]
    NoWgpu,
    #[error(transparent)]
    Preset(#[from] crate::preset::PresetError),
    #[error(transparent)]
    Gpu(#[from] crate::gpu::GpuError),
    #[error("the preset did not build: {0}")]
    NotBuilt(String),
    #[error("{}: cannot save the screenshot: {reason}", path.display())]
    Screenshot { path: PathBuf, reason: String },
    #[error("the window closed before the screenshot was taken")]
    NoScreenshot,
    #[error("{}: cannot write the frame statistics: {reason}", path.display())]
    FrameStats { path: PathBuf, reason: String },
    #[error("the window closed before the frame statistics were recorded")]
    NoFrameStats,
    #[error("the editor window failed: {0}")]
    Window(String),
}

struct Screenshot {
    path: PathBuf,
    requested: bool,
    outcome: ScreenshotOutcome,
}

/// The editor.
pub struct EditorApp {
    pub workbench: Workbench,
    views: Views,
    render_state: egui_wgpu::RenderState,
    pub(super) dock: DockState<Tab>,
    /// The panels' own state, one struct that a device loss carries whole.
    pub panels: Panels,
    pub(super) recent: Vec<PathBuf>,
    /// Play: the Frame's time advances every frame.
    pub playing: bool,
    /// The keyboard shortcuts' overlay is open (F1).
    pub help_open: bool,
    pub(super) started: Instant,
    screenshot: Option<Screenshot>,
    /// The user chose to close despite unsaved changes.
    close_confirmed: bool,
    /// Where the state goes when the device is lost and the window closes
    /// to reopen on a new one (`app::run` reads it).
    pub recovery: RecoverySlot,
    /// Device losses recovered from before this window.
    losses: u32,
    /// Where each UI frame's time goes (the Timings panel shows it).
    pub probe: FrameProbe,
    /// The Record menu and the clip being written.
    pub clips: Clips,
    /// The From Shadertoy window.
    pub from_shadertoy: FromShadertoy,
    /// Where the files and folders the editor asks for come from: the
    /// desktop's dialog, or a path field where none can open.
    pub paths: PathChooser,
    /// A `--frame-stats` recording and where its outcome goes.
    frame_stats: Option<(FrameStatsRun, ScreenshotOutcome)>,
}

impl EditorApp {
    /// Opens `preset` in the window eframe made. With `screenshot`, the
    /// window is captured to that file once every pass has rendered, then closed.
    pub fn new(
        cc: &eframe::CreationContext<'_>,
        preset: &Path,
        screenshot: Option<(PathBuf, ScreenshotOutcome)>,
    ) -> Result<Self, EditorError> {
        let (gpu, wake) = Self::device(cc)?;
        let workbench = Workbench::open(gpu, preset, wake)?;
        let storage = cc.storage;
        let mut recent: Vec<PathBuf> = storage.and_then(|s| eframe::get_value(s, RECENT_KEY)).unwrap_or_default();
        if let Ok(path) = std::path::absolute(preset) {
            remember(&mut recent, path);
        }
        let panels = PanelState {
            dock: storage.and_then(|s| eframe::get_value(s, LAYOUT_KEY)).map_or_else(default_layout, with_every_tab),
            panels: Panels::default(),
            recent,
            playing: false,
            started: Instant::now(),
        };
        Self::assemble(cc, workbench, panels, 0, screenshot)
    }

    /// Reopens what a window whose device was lost kept, on the new device
    /// eframe made for this window: the graph is rebuilt from the preset as edited.
    pub fn recovered(
        cc: &eframe::CreationContext<'_>,
        recovery: Recovery,
        screenshot: Option<(PathBuf, ScreenshotOutcome)>,
    ) -> Result<Self, EditorError> {
        let (gpu, wake) = Self::device(cc)?;
        let workbench = Workbench::recovered(gpu, recovery.workbench, wake);
        Self::assemble(cc, workbench, recovery.panels, recovery.losses, screenshot)
    }

    /// The device eframe made for this window, and how other threads wake it.
    fn device(cc: &eframe::CreationContext<'_>) -> Result<(GpuContext, Wake), EditorError> {
        let render_state = cc.wgpu_render_state.as_ref().ok_or(EditorError::NoWgpu)?;
        let gpu = GpuContext::from_parts(
            render_state.instance.clone(),
            render_state.adapter.clone(),
            render_state.device.clone(),
            render_state.queue.clone(),
        );
        let ctx = cc.egui_ctx.clone();
        Ok((gpu, Arc::new(move || ctx.request_repaint())))
    }

    fn assemble(
        cc: &eframe::CreationContext<'_>,
        workbench: Workbench,
        panels: PanelState,
        losses: u32,
        screenshot: Option<(PathBuf, ScreenshotOutcome)>,
    ) -> Result<Self, EditorError> {
        let render_state = cc.wgpu_render_state.clone().ok_or(EditorError::NoWgpu)?;
        Ok(Self {
            views: Views::new(&workbench)?,
            workbench,
            render_state,
            dock: panels.dock,
            panels: panels.panels,
            recent: panels.recent,
            playing: panels.playing,
            help_open: false,
            started: panels.started,
            screenshot: screenshot.map(|(path, outcome)| Screenshot { path, requested: false, outcome }),
            close_confirmed: false,
            recovery: RecoverySlot::default(),
            losses,
            probe: FrameProbe::default(),
            clips: Clips::default(),
            from_shadertoy: FromShadertoy::default(),
            paths: PathChooser::for_this_desktop(),
            frame_stats: None,
        })
    }

    /// Records UI frames as `request` asks once the first pictures are on
    /// screen, writes them and closes the window (`--frame-stats`).
    pub(crate) fn with_frame_stats(mut self, request: FrameStatsRequest, outcome: ScreenshotOutcome) -> Self {
        if request.tab == FrontTab::Inspector {
            self.show_tab(Tab::Inspector);
        }
        self.frame_stats = Some((FrameStatsRun::new(request), outcome));
        self
    }

    /// True once the state has been handed over for a new window.
    fn closing_for_recovery(&self) -> bool {
        self.recovery.lock().map_or(true, |slot| slot.is_some())
    }

    /// On a lost device, keeps everything in `recovery` and closes the
    /// window so that `app::run` reopens it on a new device. Returns true
    /// when the window is closing for that.
    fn recover_from_loss(&mut self, ctx: &egui::Context) -> bool {
        if self.closing_for_recovery() {
            return true;
        }
        // A frame that renders polls the device anyway (and so hears of a
        // loss); an idle one asks without waiting.
        let rendering = self.workbench.renderer().is_some_and(|renderer| renderer.needs_frame());
        let lost = if rendering { self.workbench.gpu.lost() } else { self.workbench.gpu.poll_lost() };
        let Some(reason) = lost else { return false };
        if self.losses >= MAX_RECOVERIES || self.close_confirmed {
            return false;
        }
        self.workbench.error(format!("the GPU was lost ({reason}); recreating it: the window reopens as it was"), None);
        let panels = PanelState {
            dock: std::mem::replace(&mut self.dock, default_layout()),
            panels: std::mem::take(&mut self.panels).without_gpu_objects(),
            recent: std::mem::take(&mut self.recent),
            playing: self.playing,
            started: self.started,
        };
        let recovery = Recovery { workbench: self.workbench.take_recovery(), panels, losses: self.losses + 1 };
        *self.recovery.lock().unwrap_or_else(|poisoned| poisoned.into_inner()) = Some(Box::new(recovery));
        self.close_confirmed = true;
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        true
    }

    fn take_screenshot_when_ready(&mut self, ctx: &egui::Context) {
        let Some(screenshot) = &mut self.screenshot else { return };
        // Frames keep coming until the capture is done: the loop is otherwise reactive.
        ctx.request_repaint();
        if screenshot.requested {
            return;
        }
        match first_pictures_shown(&self.workbench, ctx) {
            Ok(true) => {}
            Ok(false) => return,
            Err(error) => {
                *screenshot.outcome.lock().unwrap_or_else(|p| p.into_inner()) = Some(Err(error));
                ctx.send_viewport_cmd(egui::ViewportCommand::Close);
                return;
            }
        }
        screenshot.requested = true;
        let (path, outcome, ctx_for_close) = (screenshot.path.clone(), Arc::clone(&screenshot.outcome), ctx.clone());
        ctx.request_screenshot(move |image| {
            let [width, height] = image.size;
            let bytes: Vec<u8> = image.pixels.iter().flat_map(|c| c.to_array()).collect();
            let failed = |reason: String| EditorError::Screenshot { path: path.clone(), reason };
            let result = image::RgbaImage::from_raw(width as u32, height as u32, bytes)
                .ok_or_else(|| failed("the image has the wrong size".to_string()))
                .and_then(|image| image.save(&path).map_err(|e| failed(e.to_string())));
            *outcome.lock().unwrap_or_else(|p| p.into_inner()) = Some(result);
            ctx_for_close.send_viewport_cmd(egui::ViewportCommand::Close);
        });
    }
}

impl EditorApp {
    /// The editor's own work in a UI frame: rendering what changed, then
    /// every panel, each part timed by the frame probe.
    fn update(&mut self, ui: &mut egui::Ui) {
        let ctx = ui.ctx().clone();
        if self.recover_from_loss(&ctx) {
            return;
        }
        for command in pressed(&ctx, self.help_open, self.panels.viewport.keys.held(&ctx)) {
            self.send(command);
        }
        if self.playing
            && let Some(renderer) = self.workbench.renderer_mut()
        {
            renderer.advance_frame(self.started.elapsed().as_secs_f32());
        }
        let started = Instant::now();
        // Render what the panels showed last frame: a pass nobody looks at waits.
        self.workbench.set_demand(self.views.take_shown());
        self.workbench.frame();
        self.probe.add("passes", started);

        if ctx.input(|input| input.viewport().close_requested())
            && self.workbench.is_modified()
            && !self.close_confirmed
        {
            ctx.send_viewport_cmd(egui::ViewportCommand::CancelClose);
            self.workbench.pending = Some(Pending::Quit);
        }

        let started = Instant::now();
        egui::Panel::top("toolbar").show(ui, |ui| {
            toolbar(ui, &mut self.workbench, &self.recent, self.playing, &mut self.clips);
        });
        // What the keys and the toolbar asked for is done before anything
        // else draws, so that it shows this frame.
        self.run_commands(&ctx);
        self.poll_recording(ui.ctx());
        if let Some(purpose) = self.from_shadertoy.show(ui.ctx()) {
            self.send(EditorCommand::Ask(purpose));
        }
        self.probe.add("toolbar", started);
        let started = Instant::now();
        egui::Panel::bottom("status").show(ui, |ui| status_bar(ui, &self.workbench));
        self.probe.add("status bar", started);
        egui::CentralPanel::default().show(ui, |ui| {
            let mut panels = DockedPanels {
                workbench: &mut self.workbench,
                views: &mut self.views,
                render_state: &self.render_state,
                panels: &mut self.panels,
                probe: &mut self.probe,
            };
            let mut style = Style::from_egui(ui.style());
            style.tab.tab_body.bg_fill = egui::Color32::TRANSPARENT;
            DockArea::new(&mut self.dock)
                .style(style)
                .show_leaf_close_all_buttons(false)
                .show_close_buttons(false)
                .show_inside(ui, &mut panels);
        });
        self.views.release_undrawn(&self.render_state);
        help_overlay(&ctx, &mut self.help_open);
        // What the windows and the panels asked for, before the questions
        // (a path field opened now shows this frame).
        if self.run_commands(&ctx) {
            ctx.request_repaint();
        }
        self.questions(&ctx);
        if !self.workbench.commands.is_empty() {
            // The questions' answers are done at the top of the next frame.
            ctx.request_repaint();
        }

        // A drag's changes are one step until the pointer is released.
        if !ctx.input(|input| input.pointer.any_down()) {
            self.workbench.history.close();
        }

        // Reactive: another frame only where something is left to do.
        if self.playing || self.workbench.renderer().is_some_and(|r| r.needs_frame()) {
            ctx.request_repaint();
        }
        if let Some(due) = self.workbench.reload_retry_due() {
            ctx.request_repaint_after(due.saturating_duration_since(Instant::now()));
        }
        self.take_screenshot_when_ready(&ctx);
    }

    /// The questions open this frame (the unsaved changes', a path field)
    /// shown; their answers are sent as commands.
    fn questions(&mut self, ctx: &egui::Context) {
        unsaved_dialog(ctx, &mut self.workbench);
        self.paths.show(ctx);
        for (purpose, path) in self.paths.take_chosen() {
            self.send(EditorCommand::Chosen { purpose, path });
        }
    }

    /// Whether the window is closing, its unsaved changes settled.
    pub fn is_closing(&self) -> bool {
        self.close_confirmed
    }

    /// Closes the window, the unsaved changes settled.
    pub(super) fn close(&mut self, ctx: &egui::Context) {
        self.close_confirmed = true;
        ctx.send_viewport_cmd(egui::ViewportCommand::Close);
    }

    /// One more frame while paused: time + 1/60 s, the frame counter + 1.
    pub(crate) fn step_frame(&mut self) {
        if let Some(renderer) = self.workbench.renderer_mut() {
            let time = renderer.time() + 1.0 / 60.0;
            renderer.advance_frame_by(time, 1.0 / 60.0);
            // Play resumes from here.
            let elapsed = std::time::Duration::try_from_secs_f32(time).unwrap_or_default();
            self.started = Instant::now().checked_sub(elapsed).unwrap_or_else(Instant::now);
        }
    }

    /// Reports a recording that ended, and keeps the UI awake while one runs.
    fn poll_recording(&mut self, ctx: &egui::Context) {
        let Some(recording) = &self.clips.recording else { return };
        match recording.progress() {
            ClipProgress::Rendering { .. } => ctx.request_repaint_after(std::time::Duration::from_millis(100)),
            ClipProgress::Written => {
                let sound = recording.audio.as_ref().map(|audio| format!(", its sound to {}", audio.display()));
                let text = format!(
                    "recorded {} frames to {}{}",
                    recording.frames,
                    recording.output.display(),
                    sound.unwrap_or_default()
                );
                self.workbench.info(text);
                self.clips.recording = None;
            }
            ClipProgress::Failed(error) => {
                self.workbench.error(error, None);
                self.clips.recording = None;
            }
        }
    }

    /// Time and the frame counter to 0, feedback textures to zero.
    pub fn reset_frames(&mut self) {
        self.started = Instant::now();
        let Some(renderer) = self.workbench.renderer.as_deref_mut() else { return };
        if let Err(error) = renderer.reset_frames(&self.workbench.gpu) {
            self.workbench.error(error.to_string(), None);
        }
    }

    /// Puts the panels back where they first were (the toolbar's Reset layout).
    pub fn reset_layout(&mut self) {
        self.dock = default_layout();
    }

    /// Brings `tab` to the front of its dock node.
    pub fn show_tab(&mut self, tab: Tab) {
        if let Some(path) = self.dock.find_tab(&tab) {
            // A path just found is valid; nothing to report otherwise.
            let _ = self.dock.set_active_tab(path);
        }
    }

    /// Brings the inspector to the front of its dock node, or the viewport
    /// back where the inspector is in front.
    pub(super) fn toggle_inspector(&mut self) {
        self.show_tab(if self.inspector_in_front() { Tab::Viewport } else { Tab::Inspector });
    }

    /// Which tab is in front where the inspector is docked.
    pub fn inspector_in_front(&self) -> bool {
        self.dock
            .find_tab(&Tab::Inspector)
            .is_some_and(|path| self.dock.leaf(path.node_path()).is_ok_and(|leaf| leaf.active == path.tab))
    }
}

impl eframe::App for EditorApp {
    fn raw_input_hook(&mut self, _ctx: &egui::Context, raw_input: &mut egui::RawInput) {
        if let Some((run, _)) = &mut self.frame_stats {
            raw_input.events.extend(run.pointer_events(self.panels.viewport.picture_rect));
        }
    }

    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let finished = self.probe.begin(Instant::now(), frame.info().cpu_usage);
        if let Some((run, _)) = &mut self.frame_stats {
            run.frame_started(finished);
            run.change(&mut self.workbench);
        }
        self.update(ui);
        self.probe.end_update(self.workbench.generation);
        if let Some((run, outcome)) = &mut self.frame_stats {
            // The scripted changes are no work of the user's to ask about on closing.
            self.close_confirmed = true;
            ui.ctx().request_repaint();
            if let Some(result) = run.end_of_frame(&self.workbench, ui.ctx()) {
                *outcome.lock().unwrap_or_else(|p| p.into_inner()) = Some(result);
                ui.ctx().send_viewport_cmd(egui::ViewportCommand::Close);
            }
        }
    }

    fn save(&mut self, storage: &mut dyn eframe::Storage) {
        // The layout travels to the next window, which saves it; a scripted
        // run keeps nothing, so that the next one opens on the default layout too.
        if self.closing_for_recovery() || self.screenshot.is_some() || self.frame_stats.is_some() {
            return;
        }
        eframe::set_value(storage, LAYOUT_KEY, &self.dock);
        eframe::set_value(storage, RECENT_KEY, &self.recent);
    }
}
