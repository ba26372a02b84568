//! *From Shadertoy…*: a new preset from a shader on the site, either its
//! code pasted in (one Image pass, as the site's editor shows it) or a
//! `.glsl` or the site's JSON opened from disk. Both go through `import`
//! (`job::import`), so the folder it writes runs on its own and a stranger's
//! JSON is refused case by case; the new preset is then opened.

use std::path::{Path, PathBuf};

use super::path_chooser::PathPurpose;
use super::toolbar::{remember, request_open};
use super::workbench::Workbench;

/// The window's state: open or not, the code pasted and the new preset's name.
pub struct FromShadertoy {
    pub open: bool,
    pub code: String,
    pub name: String,
}

impl Default for FromShadertoy {
    fn default() -> Self {
        Self { open: false, code: String::new(), name: "shadertoy".to_string() }
    }
}

impl FromShadertoy {
    /// The window, while open; a path it needs (where to create the
    /// preset, which file to import) is returned to be asked for.
    pub fn show(&mut self, ctx: &egui::Context) -> Option<PathPurpose> {
        if !self.open {
            return None;
        }
        let mut ask = None;
        let mut open = self.open;
        egui::Window::new("From Shadertoy").open(&mut open).default_width(520.0).show(ctx, |ui| {
            ui.label("Paste a shader's code as the site shows it (mainImage), or open a .glsl or the site's JSON.");
            egui::ScrollArea::vertical().max_height(320.0).show(ui, |ui| {
                ui.add(
                    egui::TextEdit::multiline(&mut self.code)
                        .code_editor()
                        .desired_rows(14)
                        .desired_width(f32::INFINITY)
                        .hint_text("void mainImage(out vec4 fragColor, in vec2 fragCoord) { … }"),
                );
            });
            ui.horizontal(|ui| {
                ui.label("Name");
                ui.text_edit_singleline(&mut self.name);
                let can_create = self.code.contains("mainImage") && !self.name.trim().is_empty();
                let create = ui.add_enabled(can_create, egui::Button::new("Create in…")).on_hover_text(
                    "a new preset folder NAME in the folder you choose, with the code as its Image pass",
                );
                if create.clicked() {
                    ask = Some(PathPurpose::CreatePastedIn);
                }
                if ui.button("Open a file…").clicked() {
                    ask = Some(PathPurpose::ImportShadertoyFile);
                }
            });
        });
        self.open &= open;
        ask
    }

    /// Imports the pasted code as `parent/NAME` and opens it, closing the
    /// window; whether it did.
    pub fn create_in(&mut self, parent: &Path, workbench: &mut Workbench, recent: &mut Vec<PathBuf>) -> bool {
        let name = self.name.trim();
        if name.contains(['/', '\\']) || name == "." || name == ".." {
            workbench.error(format!("{name:?} is not a folder name: give one without a separator"), None);
            return false;
        }
        let imported = crate::job::import_code(Path::new("the pasted code"), &self.code, name, &parent.join(name));
        let done = opened(workbench, recent, imported);
        self.open &= !done;
        done
    }

    /// Imports `file` (a `.glsl` or the site's JSON) into a new folder
    /// named after it in `parent` and opens it, closing the window; whether it did.
    pub(crate) fn import_into(
        &mut self,
        file: &Path,
        parent: &Path,
        workbench: &mut Workbench,
        recent: &mut Vec<PathBuf>,
    ) -> bool {
        let stem = file.file_stem().map_or("shadertoy".into(), |stem| stem.to_string_lossy().into_owned());
        let done = opened(workbench, recent, crate::job::import(file, &parent.join(stem)));
        self.open &= !done;
        done
    }
}

/// Opens what an import wrote; its warnings and errors go to the log.
fn opened(
    workbench: &mut Workbench,
    recent: &mut Vec<PathBuf>,
    imported: Result<crate::job::Imported, crate::job::JobError>,
) -> bool {
    match imported {
        Ok(imported) => {
            for warning in &imported.warnings {
                workbench.error(format!("import: {warning}"), None);
            }
            remember(recent, imported.preset.clone());
            request_open(workbench, imported.preset);
            true
        }
        Err(error) => {
            workbench.error(error.to_string(), None);
            false
        }
    }
}
