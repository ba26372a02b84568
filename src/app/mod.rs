//! The editor: an eframe workbench with the viewport, the node list of the
//! passes, a side-by-side texture inspector with a pixel probe, parameter
//! widgets built from the shaders, and live shader errors. One panel per
//! file in `panels/`; the state they edit lives in `workbench`, what they
//! ask of the editor travels as a command (`command.rs`, `execute.rs`).

mod clip_recording;
mod command;
mod display;
mod editor;
mod execute;
mod frame_probe;
mod frame_stats;
mod from_shadertoy;
mod graph_edits;
mod history;
mod image_view;
mod layout;
mod pacing;
mod panels;
mod path_chooser;
mod recovery;
mod reloading;
mod shortcuts;
mod toolbar;
mod views;
mod workbench;

use std::path::{Path, PathBuf};
use std::sync::Arc;

pub use clip_recording::{ClipProgress, ClipRecording, Clips};
pub use command::{CommandQueue, EditorCommand};
pub use display::{Channel, DisplaySettings};
pub use editor::{EditorApp, EditorError, ScreenshotOutcome};
pub use frame_probe::{DRAWING_PART, EGUI_PART, FrameMedians, FrameProbe, FrameRecord, median};
pub use frame_stats::{FrameStatsRequest, FrameStatsRun, FrontTab, RecordingContext, Scenario, write_frames};
pub use from_shadertoy::FromShadertoy;
pub use graph_edits::Refusal;
pub use history::History;
pub use layout::Tab;
pub use pacing::{FRAME_BUDGET_MS, FramePacing};
pub use panels::code_panel::CodePanel;
pub use panels::highlight::{GLSL, Language, WGSL, words_of};
pub use panels::inspector::{Compare, Inspector, Split, SplitMode, texel_at};
pub use path_chooser::{PathChooser, PathPurpose};
pub use recovery::{MAX_RECOVERIES, PanelState, Recovery, RecoverySlot, WorkbenchRecovery};
pub use shortcuts::{SHORTCUTS, Shortcut};
pub use workbench::{Level, LogEntry, Pending, Workbench, WorkbenchError};

/// eframe's wgpu setup: the same device features and limits the headless
/// renderer asks for, so every pass runs in the editor as on the command line.
pub fn wgpu_configuration() -> egui_wgpu::WgpuConfiguration {
    let mut setup = egui_wgpu::WgpuSetupCreateNew::without_display_handle();
    setup.device_descriptor = Arc::new(crate::gpu::device_descriptor);
    egui_wgpu::WgpuConfiguration { wgpu_setup: egui_wgpu::WgpuSetup::CreateNew(setup), ..Default::default() }
}

/// The window's size in points, as the editor opens (and as `--frame-stats` measures it).
pub const WINDOW_SIZE: [f32; 2] = [1400.0, 900.0];

/// Opens the editor on `preset`; with `screenshot`, captures the window to
/// that PNG once every pass has rendered, and closes; with `frame_stats`,
/// records UI frames as it asks, writes them and closes. A window whose
/// device is lost closes with its state kept, and a new one opens on a new device.
pub fn run(
    preset: &Path,
    screenshot: Option<PathBuf>,
    frame_stats: Option<FrameStatsRequest>,
) -> Result<(), EditorError> {
    let outcome: ScreenshotOutcome = Arc::default();
    let scripted = screenshot.is_some() || frame_stats.is_some();
    let mut resumed: Option<Box<Recovery>> = None;
    loop {
        let options = eframe::NativeOptions {
            viewport: egui::ViewportBuilder::default().with_title("shaderlab").with_inner_size(WINDOW_SIZE),
            renderer: eframe::Renderer::Wgpu,
            wgpu_options: wgpu_configuration(),
            // A scripted run must not pick up (or overwrite) a user's saved layout.
            persist_window: !scripted,
            persistence_path: scripted.then(|| std::env::temp_dir().join("shaderlab-scripted-run")),
            ..Default::default()
        };
        let slot = RecoverySlot::default();
        let (preset, capture, handed_over) = (preset.to_path_buf(), screenshot.clone(), Arc::clone(&slot));
        let capture = capture.map(|path| (path, Arc::clone(&outcome)));
        let recording = frame_stats.clone().map(|request| (request, Arc::clone(&outcome)));
        let kept = resumed.take();
        eframe::run_native(
            "shaderlab",
            options,
            Box::new(move |cc| {
                let mut app = match kept {
                    Some(recovery) => EditorApp::recovered(cc, *recovery, capture)?,
                    None => EditorApp::new(cc, &preset, capture)?,
                };
                if let Some((request, outcome)) = recording {
                    app = app.with_frame_stats(request, outcome);
                }
                app.recovery = handed_over;
                Ok(Box::new(app) as Box<dyn eframe::App>)
            }),
        )
        .map_err(|error| EditorError::Window(error.to_string()))?;
        resumed = slot.lock().unwrap_or_else(|poisoned| poisoned.into_inner()).take();
        if resumed.is_none() {
            break;
        }
    }
    if scripted {
        // A poisoned lock still holds the outcome the run wrote.
        let missing = if screenshot.is_some() { EditorError::NoScreenshot } else { EditorError::NoFrameStats };
        return outcome.lock().unwrap_or_else(|poisoned| poisoned.into_inner()).take().unwrap_or(Err(missing));
    }
    Ok(())
}
