//! The code panel: a shader of the preset (the selected pass's by default,
//! or any file it imports) edited in place, with line numbers, WGSL or GLSL colour,
//! find and go to line. The buffer is validated as you type (naga on the
//! text, debounced, off the UI thread within a budget (`live_check.rs`),
//! nothing written); its error is marked at its line with the message
//! below. Ctrl+S (or Save) writes the file atomically, and the watcher
//! reloads it through the one reload path a save from any editor takes. A change on disk replaces an unmodified buffer, and is asked about
//! when the buffer has changes of its own.

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant, SystemTime};

use egui::text::{CCursor, CCursorRange};
use egui::{Key, Modifiers};

use super::highlight::{ErrorMark, highlight, words_of};
use super::live_check::{BUDGET, CheckOutcome, CheckRequest, LiveCheck};
use super::shown_as::ShownAs;
use crate::app::workbench::Workbench;
use crate::atomic_file::write_atomically;
use crate::preset::PassShader;
use crate::shader::{Companion, Diagnostic, ShaderSource, TargetLanguage, resolve_shader_path, tidy};

/// How long typing must pause before the buffer is validated.
const CHECK_DELAY: Duration = Duration::from_millis(300);

/// The text edit's id, for focus and cursor moves.
const EDITOR_ID: &str = "code panel source";

/// What is known of the file on disk.
#[derive(Default)]
struct OnDisk {
    text: String,
    modified: Option<SystemTime>,
}

/// The code panel's own state.
#[derive(Default)]
pub struct CodePanel {
    /// The file shown.
    pub file: Option<PathBuf>,
    /// The file is one of shaderlab's engine modules, which the panel does
    /// not write (found once, when it is opened).
    read_only: bool,
    /// The text as edited.
    pub text: String,
    disk: OnDisk,
    /// The buffer's error, from the last validation.
    pub diagnostic: Option<Diagnostic>,
    /// When the buffer is due to be validated (it changed, or was opened).
    check_at: Option<Instant>,
    /// The validation in flight.
    live: LiveCheck,
    /// The last validation ran past its budget: the diagnostic shown is the one before.
    abandoned: bool,
    /// Scroll to the cursor next frame (after a jump).
    scroll_to_cursor: bool,
    /// The file changed on disk while the buffer had changes of its own.
    pub conflict: Option<String>,
    find: String,
    goto: String,
    /// Where to put the cursor next frame (a character index).
    jump_to: Option<usize>,
    /// The selected pass the panel last followed: a file picked in the list
    /// stays until the selection changes.
    followed: Option<String>,
    /// *Show as*: the pass in another engine's language instead of the source.
    pub(crate) shown_as: ShownAs,
}

/// How the panel names `path`: from the preset's folder where it is inside it.
fn shown_name(path: &Path, workbench: &Workbench) -> String {
    let base = tidy(&workbench.base_dir);
    let path = tidy(path);
    path.strip_prefix(&base).unwrap_or(&path).display().to_string()
}

fn modified_time(path: &Path) -> Option<SystemTime> {
    std::fs::metadata(path).and_then(|metadata| metadata.modified()).ok()
}

/// The character index where 1-based `line` starts.
fn line_start(text: &str, line: u32) -> usize {
    text.split_inclusive('\n').take(line.saturating_sub(1) as usize).map(|l| l.chars().count()).sum()
}

impl CodePanel {
    /// True when the buffer differs from the file.
    pub fn is_modified(&self) -> bool {
        self.text != self.disk.text
    }

    /// Shows `path` (at 1-based `line`, if given), replacing the buffer.
    pub fn open(&mut self, path: &Path, line: Option<u32>) -> Result<(), std::io::Error> {
        let text = std::fs::read_to_string(path)?;
        self.file = Some(path.to_path_buf());
        self.read_only = crate::shader::is_engine_module(path);
        self.disk = OnDisk { text: text.clone(), modified: modified_time(path) };
        self.jump_to = line.map(|line| line_start(&text, line));
        self.text = text;
        self.conflict = None;
        self.diagnostic = None;
        self.check_at = Some(Instant::now());
        Ok(())
    }

    /// True when the shown file is one of shaderlab's engine modules, which the panel does not write.
    pub fn is_read_only(&self) -> bool {
        self.read_only
    }

    /// Writes the buffer to its file, atomically; the watcher reloads the
    /// passes using it. An engine module is refused.
    pub fn save(&mut self, workbench: &mut Workbench) {
        let Some(path) = self.file.clone() else { return };
        if self.is_read_only() {
            let name = shown_name(&path, workbench);
            return workbench
                .error(format!("{name}: not saved: an engine module of shaderlab is read-only here"), None);
        }
        let written = write_atomically(&path, |file| std::io::Write::write_all(file, self.text.as_bytes()));
        match written {
            Ok(()) => {
                self.disk = OnDisk { text: self.text.clone(), modified: modified_time(&path) };
                self.conflict = None;
                workbench.info(format!("saved {}", shown_name(&path, workbench)));
            }
            Err(error) => workbench.error(format!("{}: cannot save: {error}", shown_name(&path, workbench)), None),
        }
    }

    /// The file of the selected pass's shader, where it has one on disk.
    fn selected_file(workbench: &Workbench) -> Option<PathBuf> {
        let selected = workbench.selected.as_deref()?;
        workbench.renderer()?.shader_root(selected).map(Path::to_path_buf)
    }

    /// Shows `path` at `line` (a log line's or the debugger's "show"); a
    /// file that cannot be read is logged.
    pub(crate) fn show_source(&mut self, workbench: &mut Workbench, path: &Path, line: u32) {
        if let Err(error) = self.open(path, Some(line)) {
            workbench.error(format!("{}: cannot open it: {error}", tidy(path).display()), None);
        }
    }

    /// Follows the selection, takes changes on disk, validates the buffer.
    fn keep_up(&mut self, workbench: &mut Workbench) {
        if !self.is_modified() && workbench.selected != self.followed {
            // An unmodified buffer follows the selected pass when the selection changes.
            self.followed = workbench.selected.clone();
            if let Some(file) = Self::selected_file(workbench).filter(|file| self.file.as_ref() != Some(file))
                && let Err(error) = self.open(&file, None)
            {
                workbench.error(format!("{}: cannot open it: {error}", shown_name(&file, workbench)), None);
            }
        }
        if let Some(path) = self.file.clone()
            && modified_time(&path) != self.disk.modified
            && let Ok(text) = std::fs::read_to_string(&path)
        {
            if !self.is_modified() {
                self.text = text.clone();
                self.check_at = Some(Instant::now());
            } else if text != self.disk.text {
                self.conflict = Some(text.clone());
            }
            self.disk = OnDisk { text, modified: modified_time(&path) };
        }
        if self.check_at.is_some_and(|at| Instant::now() >= at) {
            self.check_at = None;
            match self.check_request(workbench) {
                Some(request) => self.live.request(request),
                None => self.diagnostic = None,
            }
        }
        match self.live.poll() {
            Some(CheckOutcome::Checked(diagnostic)) => {
                self.diagnostic = diagnostic;
                self.abandoned = false;
            }
            Some(CheckOutcome::Abandoned) => self.abandoned = true,
            None => {}
        }
    }

    /// True while the buffer is being validated.
    pub fn is_validating(&self) -> bool {
        self.live.is_busy()
    }

    /// The language the file shown is read in: its pass's (`PassDesc::shader`),
    /// or, for a file no pass names (an imported module), its extension's.
    pub fn language(&self, workbench: &Workbench) -> crate::shader::Language {
        let Some(path) = &self.file else { return crate::shader::Language::Wgsl };
        let of_pass = workbench.renderer().and_then(|renderer| {
            let preset = renderer.built();
            let pass = preset.passes.iter().find(|pass| renderer.shader_root(&pass.name) == Some(path.as_path()))?;
            Some(pass.shader().ok()??.language)
        });
        of_pass.unwrap_or_else(|| crate::shader::Language::of_file(&path.to_string_lossy()))
    }

    /// The buffer as the pass using the file would compile it: the pass
    /// whose shader the file is, or whose GLSL vertex file it is (then with
    /// the pass's fragment file as it is on disk); `None` where no pass uses it.
    fn check_request(&self, workbench: &Workbench) -> Option<CheckRequest> {
        let path = self.file.as_ref()?;
        let renderer = workbench.renderer()?;
        let buffer = ShaderSource {
            path: Some(path.clone()),
            ..ShaderSource::new(shown_name(path, workbench), self.text.clone())
        };
        let preset = renderer.built();
        for pass in &preset.passes {
            let Ok(Some(PassShader { interface, language, .. })) = pass.shader() else { continue };
            let common = preset
                .common_of(pass)
                .and_then(|common| resolve_shader_path(common, renderer.base_dir()))
                .and_then(|common| ShaderSource::read(&common).ok());
            let root = renderer.shader_root(&pass.name);
            let vertex = pass.vertex.as_deref().and_then(|vertex| resolve_shader_path(vertex, renderer.base_dir()));
            if root == Some(path.as_path()) {
                let vertex = vertex.and_then(|vertex| ShaderSource::read(&vertex).ok());
                let source = ShaderSource { companion: Companion::of(vertex, common), ..buffer }.in_language(language);
                return Some(CheckRequest { source, interface, pass: pass.name.clone() });
            }
            if vertex.as_ref() == Some(path)
                && let Some(fragment) = root.and_then(|root| ShaderSource::read(root).ok())
            {
                let source =
                    ShaderSource { companion: Companion::Vertex(Box::new(buffer)), ..fragment }.in_language(language);
                return Some(CheckRequest { source, interface, pass: pass.name.clone() });
            }
        }
        None
    }

    pub fn ui(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        self.keep_up(workbench);
        if let Some(at) = self.check_at {
            ui.ctx().request_repaint_after(at.saturating_duration_since(Instant::now()));
        }
        if self.live.is_busy() {
            ui.ctx().request_repaint_after(Duration::from_millis(50));
        }
        self.toolbar(ui, workbench);
        if let Some(disk) = self.conflict.clone() {
            ui.horizontal_wrapped(|ui| {
                ui.colored_label(
                    egui::Color32::from_rgb(230, 190, 80),
                    "The file changed on disk, and this buffer has changes of its own.",
                );
                if ui.button("Keep mine").clicked() {
                    self.conflict = None;
                }
                if ui.button("Take the disk's").clicked() {
                    self.text = disk;
                    self.conflict = None;
                    self.check_at = Some(Instant::now() + CHECK_DELAY);
                }
            });
        }
        self.diagnostic_line(ui);
        if self.shown_as.language.is_some() {
            if self.interface_known() {
                let request = self.check_request(workbench);
                // The override constants the pass's values switch off, as the export writes them.
                let switched_off = request
                    .as_ref()
                    .and_then(|request| workbench.renderer()?.params(&request.pass))
                    .map(|(layout, values)| layout.switched_off(values))
                    .unwrap_or_default();
                self.shown_as.update(request, &switched_off);
            }
            self.shown_as_view(ui);
        } else {
            self.editor(ui, workbench);
        }
    }

    /// The pass as *Show as* writes it, read-only.
    fn shown_as_view(&self, ui: &mut egui::Ui) {
        let font = egui::TextStyle::Monospace.resolve(ui.style());
        egui::ScrollArea::both().auto_shrink([false, false]).show(ui, |ui| match &self.shown_as.text {
            Some(Ok(text)) => {
                ui.add(egui::Label::new(egui::RichText::new(text).font(font)).selectable(true).extend());
            }
            Some(Err(reason)) => {
                ui.colored_label(ui.visuals().error_fg_color, reason);
            }
            None => {
                ui.weak("writing…");
            }
        });
    }

    fn toolbar(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        ui.horizontal_wrapped(|ui| {
            let files: Vec<PathBuf> =
                workbench.renderer().map(|r| r.shader_files().into_keys().collect()).unwrap_or_default();
            let shown = self.file.as_deref().map_or("no file".to_string(), |file| shown_name(file, workbench));
            let label = ui.label("File");
            egui::ComboBox::from_id_salt("code file")
                .selected_text(if self.is_modified() { format!("{shown} •") } else { shown })
                .show_ui(ui, |ui| {
                    for file in files {
                        if ui
                            .selectable_label(self.file.as_ref() == Some(&file), shown_name(&file, workbench))
                            .clicked()
                            && let Err(error) = self.open(&file, None)
                        {
                            workbench.error(format!("{}: cannot open it: {error}", tidy(&file).display()), None);
                        }
                    }
                })
                .response
                .labelled_by(label.id);
            let read_only = self.is_read_only();
            if ui
                .add_enabled(self.is_modified() && !read_only, egui::Button::new("Save"))
                .on_hover_text("Ctrl+S in the text")
                .on_disabled_hover_text(if read_only { "an engine module: read-only" } else { "nothing to save" })
                .clicked()
            {
                self.save(workbench);
            }
            if read_only {
                ui.weak("engine module: read-only");
            }
            let shown_as = ui.label("Show as");
            let selected = self.shown_as.language.map_or("Source", TargetLanguage::title);
            egui::ComboBox::from_id_salt("code shown as")
                .selected_text(selected)
                .show_ui(ui, |ui| {
                    ui.selectable_value(&mut self.shown_as.language, None, "Source");
                    for language in TargetLanguage::ALL {
                        ui.selectable_value(&mut self.shown_as.language, Some(language), language.title());
                    }
                })
                .response
                .on_hover_text("the pass as naga writes it for another engine (read-only; Export writes the files)")
                .labelled_by(shown_as.id);
            let find = ui.label("Find");
            let searched = ui.add(egui::TextEdit::singleline(&mut self.find).desired_width(100.0)).labelled_by(find.id);
            // Enter is taken here: the text would otherwise get it once the cursor moves there.
            let enter = |ui: &egui::Ui| ui.input_mut(|i| i.consume_key(Modifiers::NONE, Key::Enter));
            if (searched.lost_focus() && enter(ui)) || ui.button("Next").clicked() {
                self.find_next(ui.ctx());
            }
            let goto = ui.label("Line");
            let line = ui.add(egui::TextEdit::singleline(&mut self.goto).desired_width(40.0)).labelled_by(goto.id);
            if line.lost_focus()
                && enter(ui)
                && let Ok(number) = self.goto.trim().parse::<u32>()
            {
                self.jump_to = Some(line_start(&self.text, number.max(1)));
            }
        });
    }

    /// Moves the cursor to the next occurrence of the find text after it.
    fn find_next(&mut self, ctx: &egui::Context) {
        if self.find.is_empty() {
            return;
        }
        let id = egui::Id::unique(EDITOR_ID);
        let cursor = egui::TextEdit::load_state(ctx, id)
            .and_then(|state| state.cursor.char_range())
            .map_or(0, |range| range.primary.index.into());
        let from = self.text.char_indices().nth(cursor).map_or(self.text.len(), |(byte, _)| byte);
        let found = self.text[from..].find(&self.find).map(|at| from + at).or_else(|| self.text.find(&self.find));
        if let Some(byte) = found {
            let start = self.text[..byte].chars().count();
            self.jump_to = Some(start + self.find.chars().count());
        }
    }

    fn diagnostic_line(&self, ui: &mut egui::Ui) {
        if self.abandoned {
            ui.colored_label(
                egui::Color32::from_rgb(230, 190, 80),
                format!(
                    "validating this text took longer than {} s and was abandoned: the result below is the last one",
                    BUDGET.as_secs()
                ),
            );
        }
        let Some(diagnostic) = &self.diagnostic else {
            if self.interface_known() {
                ui.label("no errors");
            }
            return;
        };
        // Every error the parser reported, each at its place.
        for diagnostic in diagnostic.all() {
            let place = match (diagnostic.line, diagnostic.column) {
                (Some(line), Some(column)) => format!("{}:{line}:{column}: ", diagnostic.path),
                _ => format!("{}: ", diagnostic.path),
            };
            ui.colored_label(egui::Color32::from_rgb(240, 90, 80), format!("{place}{}", diagnostic.message));
            if let (Some(source), Some(column)) = (&diagnostic.source_line, diagnostic.column) {
                let caret = format!(
                    "{}{}",
                    " ".repeat(column.saturating_sub(1) as usize),
                    "^".repeat(diagnostic.length.max(1) as usize)
                );
                ui.monospace(format!("{source}\n{caret}"));
            }
        }
    }

    fn interface_known(&self) -> bool {
        self.file.is_some() && self.check_at.is_none() && !self.live.is_busy()
    }

    fn editor(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        let id = egui::Id::unique(EDITOR_ID);
        let font = egui::TextStyle::Monospace.resolve(ui.style());
        let dark = ui.visuals().dark_mode;
        // The errors' lines, in the shown file only (an error may be in an import).
        let shown = self.file.as_deref().map(|file| shown_name(file, workbench));
        let errors: Vec<ErrorMark> = self
            .diagnostic
            .iter()
            .flat_map(Diagnostic::all)
            .filter(|d| shown.as_deref() == Some(d.path.as_str()))
            .filter_map(|d| Some(ErrorMark { line: d.line?, column: d.column.unwrap_or(1), length: d.length }))
            .collect();
        let language = words_of(&self.language(workbench));
        let mut layouter = |ui: &egui::Ui, text: &dyn egui::TextBuffer, wrap_width: f32| {
            let mut job = highlight(text.as_str(), language, font.clone(), dark, &errors);
            job.wrap.max_width = wrap_width;
            ui.fonts_mut(|fonts| fonts.layout_job(job))
        };
        if let Some(index) = self.jump_to.take()
            && let Some(mut state) = egui::TextEdit::load_state(ui.ctx(), id)
        {
            state.cursor.set_char_range(Some(CCursorRange::one(CCursor::new(index))));
            state.store(ui.ctx(), id);
            ui.memory_mut(|memory| memory.request_focus(id));
            self.scroll_to_cursor = true;
        }
        let editable = !self.is_read_only();
        let lines = self.text.lines().count().max(1);
        let numbers: String = (1..=lines).map(|n| format!("{n}\n")).collect();
        egui::ScrollArea::both().auto_shrink([false, false]).show(ui, |ui| {
            ui.horizontal_top(|ui| {
                ui.add(egui::Label::new(egui::RichText::new(numbers).font(font.clone()).weak()).selectable(false));
                let output = egui::TextEdit::multiline(&mut self.text)
                    .id(id)
                    .interactive(editable)
                    .code_editor()
                    .desired_width(f32::INFINITY)
                    .desired_rows(20)
                    .layouter(&mut layouter)
                    .show(ui);
                let response = output.response;
                response
                    .widget_info(|| egui::WidgetInfo::labeled(egui::Role::MultilineTextInput, true, "shader source"));
                if response.changed() {
                    self.check_at = Some(Instant::now() + CHECK_DELAY);
                }
                if std::mem::take(&mut self.scroll_to_cursor)
                    && let Some(range) = output.cursor_range
                {
                    let rect = output.galley.pos_from_cursor(range.primary);
                    ui.scroll_to_rect(rect.translate(output.galley_pos.to_vec2()), Some(egui::Align::Center));
                }
                if response.has_focus() && ui.input_mut(|input| input.consume_key(Modifiers::COMMAND, Key::S)) {
                    self.save(workbench);
                }
            });
        });
    }
}
