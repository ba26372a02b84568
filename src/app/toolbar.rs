//! The toolbar (files, play/pause, the Record menu, layout) and the status bar (passes run
//! and cached in the last frame), the question asked before unsaved
//! changes are lost, and what the file buttons do with the path chosen (a
//! preset opened, saved or exported, a pass's texture written to PNG or
//! EXR); the path itself comes from `path_chooser`.

use std::path::{Path, PathBuf};

use super::clip_recording::Clips;
use super::command::EditorCommand;
use super::path_chooser::PathPurpose;
use super::workbench::{Pending, Workbench};
use crate::shader::TargetLanguage;

/// Recent presets, newest first, as eframe's storage keeps them.
pub(crate) const RECENT_KEY: &str = "shaderlab recent presets";
const RECENT_COUNT: usize = 8;

/// Puts `path` first in `recent`.
pub(crate) fn remember(recent: &mut Vec<PathBuf>, path: PathBuf) {
    recent.retain(|p| *p != path);
    recent.insert(0, path);
    recent.truncate(RECENT_COUNT);
}

/// Opens `path`, asking first when there are unsaved changes.
pub(crate) fn request_open(workbench: &mut Workbench, path: PathBuf) {
    if workbench.is_modified() {
        workbench.pending = Some(Pending::Open(path));
    } else {
        workbench.load(&path);
    }
}

/// The languages an export also writes every pass in, for other engines
/// (what `shaderlab export --as` asks for).
fn export_languages_menu(ui: &mut egui::Ui, workbench: &mut Workbench) {
    let count = workbench.export_languages.len();
    let title = if count == 0 { "For engines".to_string() } else { format!("For engines ({count})") };
    ui.menu_button(title, |ui| {
        ui.label("Export also writes every pass in:");
        for language in TargetLanguage::ALL {
            let mut chosen = workbench.export_languages.contains(&language);
            if ui.checkbox(&mut chosen, language.title()).changed() {
                workbench.export_languages.retain(|kept| *kept != language);
                if chosen {
                    workbench.export_languages.push(language);
                    workbench.export_languages.sort();
                }
            }
        }
        ui.weak("with params.json; WGSL also as preset-wgsl.ron (docs: Taking a shader to your engine)");
    });
}

/// Exports the preset to folder `dir`; an error goes to the log.
pub(crate) fn export_to(workbench: &mut Workbench, dir: &Path) {
    if let Err(error) = workbench.export(dir) {
        workbench.error(error.to_string(), None);
    }
}

/// Saves the preset to `path`; whether it did (an error goes to the log).
pub(crate) fn save_to(workbench: &mut Workbench, path: &Path) -> bool {
    match workbench.save(path) {
        Ok(()) => true,
        Err(error) => {
            workbench.error(error.to_string(), None);
            false
        }
    }
}

/// Saves to the preset's own file: whether it did, or `None` where the
/// preset has no file yet (a path is to be asked for, *Save as…*).
pub fn save(workbench: &mut Workbench) -> Option<bool> {
    let path = workbench.preset_path.clone()?;
    Some(save_to(workbench, &path))
}

/// The toolbar: each button sends its command (`command.rs`).
pub fn toolbar(ui: &mut egui::Ui, workbench: &mut Workbench, recent: &[PathBuf], playing: bool, clips: &mut Clips) {
    let mut sent = Vec::new();
    ui.horizontal_wrapped(|ui| {
        if ui.button("Open…").clicked() {
            sent.push(EditorCommand::Ask(PathPurpose::OpenPreset));
        }
        ui.menu_button("Recent", |ui| {
            if recent.is_empty() {
                ui.label("no recent presets");
            }
            for path in recent.iter().cloned() {
                if ui.button(path.display().to_string()).clicked() {
                    sent.push(EditorCommand::Open(path));
                    ui.close();
                }
            }
        });
        if ui.button("Save").clicked() {
            sent.push(EditorCommand::Save);
        }
        if ui.button("Save as…").clicked() {
            sent.push(EditorCommand::Ask(PathPurpose::SavePresetAs { then: None }));
        }
        if ui.button("Export…").clicked() {
            sent.push(EditorCommand::Ask(PathPurpose::ExportPreset));
        }
        export_languages_menu(ui, workbench);
        if ui
            .button("From Shadertoy…")
            .on_hover_text("A new preset from a Shadertoy shader: its code pasted, a .glsl or the site's JSON")
            .clicked()
        {
            sent.push(EditorCommand::OpenFromShadertoy);
        }
        ui.separator();
        if ui.add_enabled(workbench.history.can_undo(), egui::Button::new("Undo")).on_hover_text("Ctrl+Z").clicked() {
            sent.push(EditorCommand::Undo);
        }
        if ui
            .add_enabled(workbench.history.can_redo(), egui::Button::new("Redo"))
            .on_hover_text("Ctrl+Shift+Z or Ctrl+Y")
            .clicked()
        {
            sent.push(EditorCommand::Redo);
        }
        ui.separator();
        let label = if playing { "Pause" } else { "Play" };
        if ui
            .button(label)
            .on_hover_text("a new frame every frame: the Frame's time and frame counter advance, feedback passes run")
            .clicked()
        {
            sent.push(EditorCommand::PlayPause);
        }
        if ui
            .add_enabled(!playing, egui::Button::new("Step"))
            .on_hover_text("one more frame: time + 1/60 s, the frame counter + 1")
            .clicked()
        {
            sent.push(EditorCommand::Step);
        }
        if ui.button("Reset time").on_hover_text("time and the frame counter to 0, feedback textures to zero").clicked()
        {
            sent.push(EditorCommand::ResetFrames);
        }
        if clips.menu(ui) {
            sent.push(EditorCommand::Ask(PathPurpose::RecordClip));
        }
        if ui.button("Reset layout").clicked() {
            sent.push(EditorCommand::ResetLayout);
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
    sent.into_iter().for_each(|command| workbench.commands.send(command));
}

pub(crate) fn status_bar(ui: &mut egui::Ui, workbench: &Workbench) {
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
                let (drawn, tiles) = report
                    .passes
                    .iter()
                    .filter_map(|p| p.tiles)
                    .fold((0, 0), |(drawn, tiles), [d, t]| (drawn + d, tiles + t));
                let on_tiles = if tiles > 0 { format!(", {drawn} of {tiles} tiles drawn") } else { String::new() };
                ui.label(format!(
                    "last frame: {} passes run, {} cached, {} skipped, {} culled, {draws} draws, {specialised} specialised{on_tiles}",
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

/// The question asked before unsaved changes are lost. Its answer is done
/// here or sent: the window's closing, and, where the preset has no file
/// yet, where to save it (what waited on the answer done once it is saved).
pub(crate) fn unsaved_dialog(ctx: &egui::Context, workbench: &mut Workbench) {
    let Some(pending) = workbench.pending.clone() else { return };
    egui::Modal::new(egui::Id::unique("unsaved changes")).show(ctx, |ui| {
        ui.heading("Unsaved changes");
        ui.label("The preset has changes that are not saved.");
        ui.horizontal(|ui| {
            let mut proceed = false;
            if ui.button("Save").clicked() {
                match save(workbench) {
                    Some(saved) => proceed = saved,
                    None => {
                        workbench.pending = None;
                        let purpose = PathPurpose::SavePresetAs { then: Some(pending.clone()) };
                        workbench.commands.send(EditorCommand::Ask(purpose));
                    }
                }
            }
            if ui.button("Discard").clicked() {
                proceed = true;
            }
            if ui.button("Cancel").clicked() {
                workbench.pending = None;
            }
            if proceed {
                workbench.pending = None;
                if proceed_with(workbench, &pending) {
                    workbench.commands.send(EditorCommand::Close);
                }
            }
        });
    });
}

/// Does what waited on the unsaved changes' question; whether the window is to close.
pub(crate) fn proceed_with(workbench: &mut Workbench, pending: &Pending) -> bool {
    match pending {
        Pending::Open(path) => {
            workbench.load(path);
            false
        }
        Pending::Quit => true,
    }
}

/// Writes pass `pass`'s texture to `path` as PNG or EXR.
pub(crate) fn write_pass(workbench: &mut Workbench, pass: &str, path: &Path) {
    let Some(data) = workbench.texture_data(pass).cloned() else {
        return workbench.error(format!("{pass} has no texture"), None);
    };
    match crate::image_file::write_image(path, &data) {
        Ok(()) => workbench.info(format!("wrote {pass} to {}", path.display())),
        Err(error) => workbench.error(error.to_string(), None),
    }
}
