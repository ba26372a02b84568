//! Surviving a lost GPU (a driver reset, a timeout, an unplugged GPU). egui
//! and the passes share one device, and eframe cannot swap the device under a
//! running window, so on a loss the editor keeps everything it holds apart
//! from the device — the preset as edited with its unsaved changes, undo
//! history, selection, log, time and the panels' state — closes the window,
//! and `app::run` opens a new one on a new device, where the graph is rebuilt
//! from that state: the same preset, parameters and selection, the same picture.

use std::path::PathBuf;
use std::sync::{Arc, Mutex};
use std::time::Instant;

use egui_dock::DockState;

use super::history::History;
use super::layout::Tab;
use super::panels::Panels;
use super::workbench::{LogEntry, Wake, Workbench};
use crate::gpu::GpuContext;
use crate::graph::Renderer;
use crate::preset::Preset;

/// How many losses one run of the editor recovers from; after that the
/// device is taken to be failing and rendering stops (the work can be saved).
pub const MAX_RECOVERIES: u32 = 3;

/// Where the editor leaves what it kept when it closes for a new device.
pub type RecoverySlot = Arc<Mutex<Option<Box<Recovery>>>>;

/// What the workbench holds apart from the device.
pub struct WorkbenchRecovery {
    preset: Preset,
    preset_path: Option<PathBuf>,
    base_dir: PathBuf,
    saved_text: String,
    selected: Option<String>,
    log: Vec<LogEntry>,
    history: History,
    time: f32,
}

/// The editor's state around the workbench, kept across a new window: the
/// layout, the panels (whole), the recent presets and Play's clock.
pub struct PanelState {
    pub dock: DockState<Tab>,
    pub panels: Panels,
    pub recent: Vec<PathBuf>,
    pub playing: bool,
    /// When Play's clock started.
    pub started: Instant,
}

/// Everything the editor kept from a window whose device was lost.
pub struct Recovery {
    pub workbench: WorkbenchRecovery,
    pub panels: PanelState,
    /// Losses recovered from so far, this one included.
    pub losses: u32,
}

impl Recovery {
    /// The preset as it was edited when the device was lost.
    pub fn preset(&self) -> &Preset {
        &self.workbench.preset
    }
}

impl Workbench {
    /// Takes what survives the device out of the workbench, as its window closes.
    pub(super) fn take_recovery(&mut self) -> WorkbenchRecovery {
        WorkbenchRecovery {
            preset: self.preset().clone(),
            preset_path: self.preset_path.clone(),
            base_dir: self.base_dir.clone(),
            saved_text: std::mem::take(&mut self.saved_text),
            selected: self.selected.clone(),
            log: std::mem::take(&mut self.log),
            history: std::mem::take(&mut self.history),
            time: self.renderer().map_or(0.0, Renderer::time),
        }
    }

    /// The workbench rebuilt on `gpu`, a new device, from what survived the
    /// old one. A build that fails now (a shader broken on disk since) is
    /// logged, and the preset is kept unbuilt as when opening it.
    pub fn recovered(gpu: GpuContext, kept: WorkbenchRecovery, wake: Wake) -> Self {
        let adapter = gpu.adapter_name();
        let mut workbench = Self::start(gpu, kept.preset, kept.preset_path, kept.base_dir, kept.saved_text, wake);
        let rebuilt = std::mem::replace(&mut workbench.log, kept.log);
        workbench.log.extend(rebuilt);
        workbench.history = kept.history;
        if kept.selected.as_ref().is_some_and(|name| workbench.knows_pass(name)) {
            workbench.selected = kept.selected;
        }
        if let Some(renderer) = workbench.renderer_mut() {
            renderer.set_time(kept.time);
            workbench.info(format!(
                "a new device was created on {adapter}: the preset, its parameters and the selection are as they were"
            ));
        }
        workbench
    }
}
