//! The toolbar (files, play/pause, the Record menu, layout) and the status bar (passes run
//! and cached in the last frame), the question asked before unsaved
//! changes are lost, and the file dialogs (a preset saved or exported, a
//! pass's texture written to PNG or EXR).

use std::path::PathBuf;

use super::clip_recording::Clips;
use super::workbench::{Pending, Workbench};

/// The toolbar's requests to the editor.
#[derive(Default)]
pub struct ToolbarActions {
    pub reset_layout: bool,
    /// Render one more frame (Step, while paused).
    pub step: bool,
    /// Time and the frame counter back to 0, feedback textures to zero.
    pub reset_frames: bool,
    /// Open the From Shadertoy window (paste code, or open a file).
    pub from_shadertoy: bool,
    /// Record a clip to this file or folder (the Record menu).
    pub record: Option<PathBuf>,
}

/// Recent presets, newest first, as eframe's storage keeps them.
pub const RECENT_KEY: &str = "shaderlab recent presets";
const RECENT_COUNT: usize = 8;

/// Puts `path` first in `recent`.
pub fn remember(recent: &mut Vec<PathBuf>, path: PathBuf) {
    recent.retain(|p| *p != path);
    recent.insert(0, path);
    recent.truncate(RECENT_COUNT);
}

fn preset_dialog() -> rfd::FileDialog {
    rfd::FileDialog::new().add_filter("shaderlab preset", &["ron"])
}

/// Opens `path`, asking first when there are unsaved changes.
pub fn request_open(workbench: &mut Workbench, path: PathBuf) {
    if workbench.is_modified() {
        workbench.pending = Some(Pending::Open(path));
    } else {
        workbench.load(&path);
    }
}

/// Asks for a preset to open, and opens it (once unsaved changes are settled).
pub fn open_dialog(workbench: &mut Workbench, recent: &mut Vec<PathBuf>) {
    if let Some(path) = preset_dialog().pick_file() {
        remember(recent, path.clone());
        request_open(workbench, path);
    }
}

/// Asks for a folder and exports to it.
pub fn export_dialog(workbench: &mut Workbench) {
    if let Some(dir) = rfd::FileDialog::new().pick_folder()
        && let Err(error) = workbench.export(&dir)
    {
        workbench.error(error.to_string(), None);
    }
}

pub fn save_as(workbench: &mut Workbench) -> bool {
    let Some(path) = preset_dialog().set_file_name("preset.ron").save_file() else { return false };
    match workbench.save(&path) {
        Ok(()) => true,
        Err(error) => {
            workbench.error(error.to_string(), None);
            false
        }
    }
}

/// Saves to the preset's file, or asks for one.
pub fn save(workbench: &mut Workbench) -> bool {
    match workbench.preset_path.clone() {
        Some(path) => match workbench.save(&path) {
            Ok(()) => true,
            Err(error) => {
                workbench.error(error.to_string(), None);
                false
            }
        },
        None => save_as(workbench),
    }
}

pub fn toolbar(
    ui: &mut egui::Ui,
    workbench: &mut Workbench,
    recent: &mut Vec<PathBuf>,
    playing: &mut bool,
    clips: &mut Clips,
) -> ToolbarActions {
    let mut actions = ToolbarActions::default();
    ui.horizontal_wrapped(|ui| {
        if ui.button("Open…").clicked() {
            open_dialog(workbench, recent);
        }
        ui.menu_button("Recent", |ui| {
            if recent.is_empty() {
                ui.label("no recent presets");
            }
            for path in recent.clone() {
                if ui.button(path.display().to_string()).clicked() {
                    request_open(workbench, path);
                    ui.close();
                }
            }
        });
        if ui.button("Save").clicked() {
            save(workbench);
        }
        if ui.button("Save as…").clicked() {
            save_as(workbench);
        }
        if ui.button("Export…").clicked() {
            export_dialog(workbench);
        }
        if ui
            .button("From Shadertoy…")
            .on_hover_text("A new preset from a Shadertoy shader: its code pasted, a .glsl or the site's JSON")
            .clicked()
        {
            actions.from_shadertoy = true;
        }
        ui.separator();
        if ui.add_enabled(workbench.history.can_undo(), egui::Button::new("Undo")).on_hover_text("Ctrl+Z").clicked() {
            workbench.undo();
        }
        if ui
            .add_enabled(workbench.history.can_redo(), egui::Button::new("Redo"))
            .on_hover_text("Ctrl+Shift+Z or Ctrl+Y")
            .clicked()
        {
            workbench.redo();
        }
        ui.separator();
        let label = if *playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("a new frame every frame: the Frame's time and frame counter advance, feedback passes run")
            .clicked()
        {
            *playing = !*playing;
        }
        if ui
            .add_enabled(!*playing, egui::Button::new("Step"))
            .on_hover_text("one more frame: time + 1/60 s, the frame counter + 1")
            .clicked()
        {
            actions.step = true;
        }
        if ui.button("Reset time").on_hover_text("time and the frame counter to 0, feedback textures to zero").clicked()
        {
            actions.reset_frames = true;
        }
        actions.record = clips.menu(ui);
        if ui.button("Reset layout").clicked() {
            actions.reset_layout = true;
        }
        ui.separator();
        let name = workbench
            .preset_path
            .as_ref()
            .and_then(|p| p.file_name())
            .map(|n| n.to_string_lossy().into_owned())
            .unwrap_or_else(|| "untitled".into());
        let full = workbench.preset_path.as_ref().map(|p| p.display().to_string()).unwrap_or_default();
        ui.label(format!("{name}{}", if workbench.is_modified() { " (modified)" } else { "" })).on_hover_text(full);
    });
    actions
}

pub fn status_bar(ui: &mut egui::Ui, workbench: &Workbench) {
    ui.horizontal(|ui| {
        if let Some((done, total)) = workbench.renderer().and_then(|renderer| renderer.frame_progress()) {
            ui.spinner();
            ui.label(format!("rendering a frame: {done} of {total} passes done; the views show the last one"));
            ui.separator();
        }
        match &workbench.last_report {
            Some(report) => {
                let count = |status| report.passes.iter().filter(|p| p.status == status).count();
                let draws: u32 = report.passes.iter().map(|p| p.draws).sum();
                let specialised = report.passes.iter().filter(|p| !p.specialised.is_empty()).count();
                ui.label(format!(
                    "last frame: {} passes run, {} cached, {} skipped, {} culled, {draws} draws, {specialised} specialised",
                    count(crate::graph::PassStatus::Ran),
                    count(crate::graph::PassStatus::Cached),
                    count(crate::graph::PassStatus::Skipped),
                    count(crate::graph::PassStatus::Culled),
                ));
            }
            None => {
                ui.label("no frame yet");
            }
        }
        ui.separator();
        ui.label(format!("{} ({})", workbench.gpu.adapter_name(), workbench.gpu.backend_name()));
        ui.separator();
        ui.label(format!("{} frames rendered", workbench.generation));
    });
}

/// The question asked before unsaved changes are lost; returns true when
/// the window should close now.
pub fn unsaved_dialog(ctx: &egui::Context, workbench: &mut Workbench) -> bool {
    let Some(pending) = workbench.pending.clone() else { return false };
    let mut close = false;
    egui::Modal::new(egui::Id::unique("unsaved changes")).show(ctx, |ui| {
        ui.heading("Unsaved changes");
        ui.label("The preset has changes that are not saved.");
        ui.horizontal(|ui| {
            let mut proceed = false;
            if ui.button("Save").clicked() {
                proceed = save(workbench);
            }
            if ui.button("Discard").clicked() {
                proceed = true;
            }
            if ui.button("Cancel").clicked() {
                workbench.pending = None;
            }
            if proceed {
                workbench.pending = None;
                match pending {
                    Pending::Open(path) => workbench.load(&path),
                    Pending::Quit => close = true,
                }
            }
        });
    });
    close
}

/// Asks for a file and writes pass `pass` to it as PNG or EXR.
pub fn export_pass(workbench: &mut Workbench, pass: &str) {
    let Some(path) = rfd::FileDialog::new()
        .set_file_name(format!("{pass}.exr"))
        .add_filter("EXR or PNG", &["exr", "png"])
        .save_file()
    else {
        return;
    };
    let Some(data) = workbench.texture_data(pass).cloned() else {
        return workbench.error(format!("{pass} has no texture"), None);
    };
    match crate::image_file::write_image(&path, &data) {
        Ok(()) => workbench.info(format!("wrote {pass} to {}", path.display())),
        Err(error) => workbench.error(error.to_string(), None),
    }
}
