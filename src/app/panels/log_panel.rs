//! The log: what was loaded, reloaded, refused and why, shader errors with
//! their file:line:column and source line, shown in the code panel or opened in an external editor.

use crate::app::command::EditorCommand;
use crate::app::workbench::{Level, Workbench};

/// Opens `path` at `line` in `$VISUAL`, `$EDITOR`, or the system's opener.
pub(crate) fn open_in_editor(path: &std::path::Path, line: u32) -> std::io::Result<()> {
    let editor = std::env::var("VISUAL").or_else(|_| std::env::var("EDITOR")).ok().filter(|e| !e.trim().is_empty());
    let mut command = match editor {
        Some(editor) => {
            let mut parts = editor.split_whitespace();
            let mut command = std::process::Command::new(parts.next().unwrap_or("xdg-open"));
            command.args(parts).arg(format!("+{line}")).arg(path);
            command
        }
        None => {
            let mut command = std::process::Command::new(if cfg!(target_os = "macos") { "open" } else { "xdg-open" });
            command.arg(path);
            command
        }
    };
    command.spawn().map(drop)
}

pub fn ui(ui: &mut egui::Ui, workbench: &mut Workbench) {
    ui.horizontal(|ui| {
        if ui.button("Clear").clicked() {
            workbench.log.clear();
        }
        ui.label(format!("{} entries", workbench.log.len()));
    });
    let mut failed = None;
    let mut request = None;
    egui::ScrollArea::vertical().stick_to_bottom(true).auto_shrink([false, false]).show(ui, |ui| {
        for entry in &workbench.log {
            let colour = match entry.level {
                Level::Info => ui.visuals().text_color(),
                Level::Warning => egui::Color32::from_rgb(230, 190, 80),
                Level::Error => egui::Color32::from_rgb(240, 90, 80),
            };
            ui.horizontal(|ui| {
                if let Some((path, line, _)) = &entry.location
                    && ui.small_button("show").on_hover_text(format!("show line {line} in the code panel")).clicked()
                {
                    request = Some((path.clone(), *line));
                }
                if let Some((path, line, _)) = &entry.location
                    && ui
                        .small_button("open")
                        .on_hover_text(format!("open {} at line {line}", path.display()))
                        .clicked()
                    && let Err(error) = open_in_editor(path, *line)
                {
                    failed = Some(format!("cannot open {}: {error}", path.display()));
                }
                ui.label(egui::RichText::new(&entry.text).monospace().color(colour));
            });
        }
    });
    if let Some((file, line)) = request {
        workbench.commands.send(EditorCommand::ShowSource { file, line });
    }
    if let Some(message) = failed {
        workbench.error(message, None);
    }
}
