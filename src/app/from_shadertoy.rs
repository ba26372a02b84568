//! *From Shadertoy…*: a new preset from a shader on the site, either its
//! code pasted in (one Image pass, as the site's editor shows it) or a
//! `.glsl` or the site's JSON opened from disk. Both go through `import`
//! (`job::import`), so the folder it writes runs on its own and a stranger's
//! JSON is refused case by case; the new preset is then opened.

use std::path::{Path, PathBuf};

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
    pub fn show(&mut self, ctx: &egui::Context, workbench: &mut Workbench, recent: &mut Vec<PathBuf>) {
        if !self.open {
            return;
        }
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
                if create.clicked()
                    && let Some(parent) = rfd::FileDialog::new().set_title("Create the preset folder in…").pick_folder()
                    && self.create_in(&parent, workbench, recent)
                {
                    self.open = false;
                }
                if ui.button("Open a file…").clicked() && open_file(workbench, recent) {
                    self.open = false;
                }
            });
        });
        self.open &= open;
    }

    /// Imports the pasted code as `parent/NAME` and opens it; whether it did.
    pub fn create_in(&mut self, parent: &Path, workbench: &mut Workbench, recent: &mut Vec<PathBuf>) -> bool {
        let name = self.name.trim();
        if name.contains(['/', '\\']) || name == "." || name == ".." {
            workbench.error(format!("{name:?} is not a folder name: give one without a separator"), None);
            return false;
        }
        let imported = crate::job::import_code(Path::new("the pasted code"), &self.code, name, &parent.join(name));
        opened(workbench, recent, imported)
    }
}

/// Asks for a `.glsl` or the site's JSON and for the folder to import it
/// into (a new folder named after it there), imports it and opens it.
fn open_file(workbench: &mut Workbench, recent: &mut Vec<PathBuf>) -> bool {
    let Some(file) = rfd::FileDialog::new().add_filter("Shadertoy shader or JSON", &["glsl", "json"]).pick_file()
    else {
        return false;
    };
    let Some(parent) = rfd::FileDialog::new().set_title("Import into a new folder in…").pick_folder() else {
        return false;
    };
    let stem = file.file_stem().map_or("shadertoy".into(), |stem| stem.to_string_lossy().into_owned());
    opened(workbench, recent, crate::job::import(&file, &parent.join(stem)))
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
