//! Where a file or folder the editor asks for comes from: the desktop's own
//! dialog where one can open (rfd: the XDG desktop portal, or zenity),
//! otherwise a path field in a window of the editor's own, offering the
//! names in the folder typed so far as completions. rfd on a desktop with
//! neither returns nothing at all, as if the user had cancelled, and says
//! why only on stderr; the editor says so in its log once and asks in the
//! field instead. What the path is for travels with the question
//! (`PathPurpose`); the editor acts on it once chosen
//! (`EditorApp::on_path_chosen`).

use std::path::{Path, PathBuf};

use super::workbench::{Pending, Workbench};

/// What a path is asked for; the editor does it once one is chosen.
#[derive(Clone, Debug, PartialEq)]
pub enum PathPurpose {
    /// A preset to open.
    OpenPreset,
    /// Where to save the preset, and what waited on the save (the unsaved
    /// changes' question: open another preset, or quit).
    SavePresetAs { then: Option<Pending> },
    /// A folder to export the preset to.
    ExportPreset,
    /// A PNG or EXR file to write a pass's texture to.
    ExportPass(String),
    /// A Shadertoy `.glsl` or the site's JSON to import.
    ImportShadertoyFile,
    /// The folder to import `file` into (a new folder named after it there).
    ImportInto { file: PathBuf },
    /// The folder to create the pasted Shadertoy code's preset folder in.
    CreatePastedIn,
    /// The clip to record: a .gif, an .mp4, or a folder of PNGs.
    RecordClip,
    /// A Wavefront OBJ to show in the scene.
    ModelFile,
}

/// Whether the path is an existing file, a file to write, or a folder.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum PathKind {
    File,
    NewFile,
    Folder,
}

impl PathPurpose {
    /// The question, as the window's title.
    pub fn title(&self) -> String {
        match self {
            PathPurpose::OpenPreset => "Open a preset".to_string(),
            PathPurpose::SavePresetAs { .. } => "Save the preset as".to_string(),
            PathPurpose::ExportPreset => "Export the preset to a folder".to_string(),
            PathPurpose::ExportPass(pass) => format!("Write {pass}'s texture to (PNG or EXR)"),
            PathPurpose::ImportShadertoyFile => "Import a Shadertoy shader or the site's JSON".to_string(),
            PathPurpose::ImportInto { file } => {
                format!("Import {} into a new folder in", file.file_name().unwrap_or_default().to_string_lossy())
            }
            PathPurpose::CreatePastedIn => "Create the preset folder in".to_string(),
            PathPurpose::RecordClip => "Record a clip to (.gif, .mp4, or a folder of PNGs)".to_string(),
            PathPurpose::ModelFile => "Show a Wavefront OBJ".to_string(),
        }
    }

    fn kind(&self) -> PathKind {
        match self {
            PathPurpose::OpenPreset | PathPurpose::ImportShadertoyFile | PathPurpose::ModelFile => PathKind::File,
            PathPurpose::SavePresetAs { .. } | PathPurpose::ExportPass(_) | PathPurpose::RecordClip => {
                PathKind::NewFile
            }
            PathPurpose::ExportPreset | PathPurpose::ImportInto { .. } | PathPurpose::CreatePastedIn => {
                PathKind::Folder
            }
        }
    }

    /// The files the native dialog shows: a name and the extensions.
    fn filter(&self) -> Option<(&'static str, &'static [&'static str])> {
        match self {
            PathPurpose::OpenPreset | PathPurpose::SavePresetAs { .. } => Some(("shaderlab preset", &["ron"])),
            PathPurpose::ExportPass(_) => Some(("EXR or PNG", &["exr", "png"])),
            PathPurpose::ImportShadertoyFile => Some(("Shadertoy shader or JSON", &["glsl", "json"])),
            PathPurpose::RecordClip => Some(("GIF, MP4, or a folder of PNGs", &["gif", "mp4"])),
            PathPurpose::ModelFile => Some(("Wavefront OBJ", &["obj"])),
            PathPurpose::ExportPreset | PathPurpose::ImportInto { .. } | PathPurpose::CreatePastedIn => None,
        }
    }

    /// The name a file to write starts as.
    fn suggested_name(&self) -> Option<String> {
        match self {
            PathPurpose::SavePresetAs { .. } => Some("preset.ron".to_string()),
            PathPurpose::ExportPass(pass) => Some(format!("{pass}.exr")),
            PathPurpose::RecordClip => Some("clip.gif".to_string()),
            _ => None,
        }
    }
}

/// The question asked in the editor's own window: what for, and the path typed so far.
struct Asking {
    purpose: PathPurpose,
    typed: String,
}

/// The editor's source of paths.
pub struct PathChooser {
    /// Whether the desktop's dialog can open here.
    native: bool,
    /// The log has said that it cannot.
    said_why: bool,
    asking: Option<Asking>,
    chosen: Vec<(PathPurpose, PathBuf)>,
}

impl PathChooser {
    /// The desktop's dialog where one can open here, else the path field.
    pub(crate) fn for_this_desktop() -> Self {
        Self::new(native_dialog_available())
    }

    /// The desktop's dialog (`native`) or always the path field.
    pub fn new(native: bool) -> Self {
        Self { native, said_why: false, asking: None, chosen: Vec::new() }
    }

    /// Asks for a path for `purpose`: the desktop's dialog, now, or the
    /// field, from the next frame on (a question already open is replaced).
    pub(crate) fn ask(&mut self, purpose: PathPurpose, workbench: &mut Workbench) {
        if self.native {
            if let Some(path) = native_dialog(&purpose) {
                self.chosen.push((purpose, path));
            }
            return;
        }
        if !self.said_why {
            self.said_why = true;
            workbench.info(
                "no file dialog can open on this desktop (no XDG desktop portal, no zenity): \
                 the editor asks for paths in a field of its own"
                    .to_string(),
            );
        }
        let folder = std::env::current_dir().map(|dir| format!("{}/", dir.display())).unwrap_or_default();
        let typed = format!("{folder}{}", purpose.suggested_name().unwrap_or_default());
        self.asking = Some(Asking { purpose, typed });
    }

    /// Whether the path field's window is open (what it asks, if so).
    pub fn asking(&self) -> Option<&PathPurpose> {
        self.asking.as_ref().map(|asking| &asking.purpose)
    }

    /// The paths chosen since the last call, with what each is for.
    pub(crate) fn take_chosen(&mut self) -> Vec<(PathPurpose, PathBuf)> {
        std::mem::take(&mut self.chosen)
    }

    /// The path field's window, while a question is open.
    pub fn show(&mut self, ctx: &egui::Context) {
        let Some(asking) = &mut self.asking else { return };
        let mut open = true;
        let mut answer = None;
        let mut cancelled = false;
        egui::Window::new(asking.purpose.title()).id(egui::Id::unique("path chooser")).open(&mut open).show(
            ctx,
            |ui| {
                let field_id = egui::Id::unique("path field");
                // Tab completes, before the field sees it (it keeps the focus: `lock_focus`).
                let tab = ui.memory(|memory| memory.has_focus(field_id))
                    && ui.input_mut(|input| input.consume_key(egui::Modifiers::NONE, egui::Key::Tab));
                if tab
                    && let Some(completed) =
                        common_completion(&asking.typed, &completions(&asking.typed, asking.purpose.kind()))
                {
                    asking.typed = completed;
                }
                let label = ui.label("Path");
                let field = ui
                    .add(
                        egui::TextEdit::singleline(&mut asking.typed)
                            .id(field_id)
                            .lock_focus(true)
                            .desired_width(480.0)
                            .hint_text("a path; Tab completes from the folder typed"),
                    )
                    .labelled_by(label.id);
                let names = completions(&asking.typed, asking.purpose.kind());
                egui::ScrollArea::vertical().max_height(160.0).show(ui, |ui| {
                    for name in names.iter().take(40) {
                        if ui.selectable_label(false, name).clicked() {
                            asking.typed = completed_with(&asking.typed, name);
                        }
                    }
                });
                let problem = refusal(Path::new(asking.typed.trim()), asking.purpose.kind());
                if let Some(problem) = &problem {
                    ui.weak(problem);
                }
                ui.horizontal(|ui| {
                    let enter = field.lost_focus() && ui.input(|input| input.key_pressed(egui::Key::Enter));
                    if ui.add_enabled(problem.is_none(), egui::Button::new("OK")).clicked()
                        || (enter && problem.is_none())
                    {
                        answer = Some(PathBuf::from(asking.typed.trim()));
                    }
                    cancelled = ui.button("Cancel").clicked();
                });
            },
        );
        if let Some(path) = answer
            && let Some(asking) = self.asking.take()
        {
            self.chosen.push((asking.purpose, path));
        } else if cancelled || !open {
            self.asking = None;
        }
    }
}

/// Why `path` cannot answer a question for a `kind` of path, if it cannot.
fn refusal(path: &Path, kind: PathKind) -> Option<String> {
    if path.as_os_str().is_empty() {
        return Some("type a path".to_string());
    }
    match kind {
        PathKind::File if !path.is_file() => Some(format!("{} is not a file", path.display())),
        PathKind::Folder if !path.is_dir() => Some(format!("{} is not a folder", path.display())),
        PathKind::NewFile if path.is_dir() => Some(format!("{} is a folder: give a file's name", path.display())),
        PathKind::NewFile if !path.parent().is_some_and(|parent| parent.as_os_str().is_empty() || parent.is_dir()) => {
            Some(format!("{} is in no folder that exists", path.display()))
        }
        _ => None,
    }
}

/// The names in the folder `typed` names (up to its last `/`) that begin
/// with what follows it, folders first and ending in `/`; for a folder's
/// question, folders only. Hidden names only when the part typed starts with a dot.
fn completions(typed: &str, kind: PathKind) -> Vec<String> {
    let (folder, start) = match typed.rfind('/') {
        Some(at) => (&typed[..=at], &typed[at + 1..]),
        None => ("./", typed),
    };
    let Ok(entries) = std::fs::read_dir(folder) else { return Vec::new() };
    let mut folders = Vec::new();
    let mut files = Vec::new();
    for entry in entries.flatten() {
        let name = entry.file_name().to_string_lossy().into_owned();
        if !name.starts_with(start) || (name.starts_with('.') && !start.starts_with('.')) {
            continue;
        }
        if entry.path().is_dir() {
            folders.push(format!("{name}/"));
        } else if kind != PathKind::Folder {
            files.push(name);
        }
    }
    folders.sort();
    files.sort();
    folders.extend(files);
    folders
}

/// `typed` with its last part replaced by `name`.
fn completed_with(typed: &str, name: &str) -> String {
    match typed.rfind('/') {
        Some(at) => format!("{}{name}", &typed[..=at]),
        None => name.to_string(),
    }
}

/// `typed` completed as far as every name of `names` agrees (Tab).
fn common_completion(typed: &str, names: &[String]) -> Option<String> {
    let first = names.first()?;
    let common = names.iter().skip(1).fold(first.as_str(), |common, name| {
        let agreed = common.char_indices().zip(name.chars()).take_while(|((_, a), b)| a == b).count();
        let end = common.char_indices().nth(agreed).map_or(common.len(), |(at, _)| at);
        &common[..end]
    });
    Some(completed_with(typed, common))
}

/// Whether rfd's dialog can open on this desktop: the XDG desktop portal
/// (a D-Bus session and the portal's service installed, which D-Bus starts
/// on demand) or zenity, rfd's fallback.
fn native_dialog_available() -> bool {
    let on_path = |program: &str| {
        std::env::var_os("PATH")
            .is_some_and(|paths| std::env::split_paths(&paths).any(|folder| folder.join(program).is_file()))
    };
    let data_dirs = std::env::var("XDG_DATA_DIRS").unwrap_or_else(|_| "/usr/local/share:/usr/share".to_string());
    let portal_installed = data_dirs
        .split(':')
        .any(|dir| Path::new(dir).join("dbus-1/services/org.freedesktop.portal.Desktop.service").is_file());
    (std::env::var_os("DBUS_SESSION_BUS_ADDRESS").is_some() && portal_installed) || on_path("zenity")
}

/// The desktop's dialog for `purpose`; `None` when the user cancels it.
fn native_dialog(purpose: &PathPurpose) -> Option<PathBuf> {
    let mut dialog = rfd::FileDialog::new().set_title(purpose.title());
    if let Some((name, extensions)) = purpose.filter() {
        dialog = dialog.add_filter(name, extensions);
    }
    if let Some(name) = purpose.suggested_name() {
        dialog = dialog.set_file_name(name);
    }
    match purpose.kind() {
        PathKind::File => dialog.pick_file(),
        PathKind::NewFile => dialog.save_file(),
        PathKind::Folder => dialog.pick_folder(),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn completions_come_from_the_folder_typed_folders_first() {
        let dir = tempfile::tempdir().expect("temp dir");
        std::fs::create_dir(dir.path().join("presets")).expect("creates");
        std::fs::write(dir.path().join("preview.png"), "").expect("writes");
        std::fs::write(dir.path().join("other.ron"), "").expect("writes");
        std::fs::write(dir.path().join(".hidden"), "").expect("writes");
        let typed = format!("{}/pre", dir.path().display());
        assert_eq!(completions(&typed, PathKind::File), ["presets/", "preview.png"]);
        assert_eq!(completions(&typed, PathKind::Folder), ["presets/"]);
        assert_eq!(
            common_completion(&typed, &completions(&typed, PathKind::File)),
            Some(format!("{}/pre", dir.path().display()))
        );
        assert_eq!(
            common_completion(&typed, &completions(&typed, PathKind::Folder)),
            Some(format!("{}/presets/", dir.path().display()))
        );
        assert!(
            completions(&format!("{}/", dir.path().display()), PathKind::File)
                .iter()
                .all(|name| !name.starts_with('.'))
        );
    }

    #[test]
    fn a_path_that_cannot_answer_the_question_says_why() {
        let dir = tempfile::tempdir().expect("temp dir");
        let file = dir.path().join("a.ron");
        std::fs::write(&file, "").expect("writes");
        assert_eq!(refusal(&file, PathKind::File), None);
        assert!(refusal(dir.path(), PathKind::File).is_some_and(|why| why.ends_with("is not a file")));
        assert!(refusal(&file, PathKind::Folder).is_some_and(|why| why.ends_with("is not a folder")));
        assert_eq!(refusal(&dir.path().join("new.ron"), PathKind::NewFile), None);
        assert!(refusal(&dir.path().join("no/such/new.ron"), PathKind::NewFile).is_some());
        assert!(refusal(Path::new(""), PathKind::Folder).is_some());
    }
}
