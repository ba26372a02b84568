//! The debug panel: one texel of a filter pass, interpreted on the CPU
//! (`crate::debug`) when the inspector's "Debug this pixel" asks for it —
//! the path taken, stepped forward and back, each named value in f32 and
//! exactly, the source around the current line with that line marked, the
//! colour both ways beside the GPU's texel, and the first fault.

use std::collections::BTreeMap;
use std::path::PathBuf;

use crate::app::command::EditorCommand;
use crate::app::workbench::Workbench;
use crate::debug::{PixelDebug, TraceEntry, debug_filter_pixel};
use crate::job::{debug_error, fragment_inputs};

/// Lines shown above and below the current one.
const CONTEXT_LINES: u32 = 4;

/// A texel debugged.
pub struct Debugged {
    pub pass: String,
    pub texel: (u32, u32),
    pub debug: PixelDebug,
    /// What the GPU wrote there.
    pub gpu: [f32; 4],
    /// The files the trace names, by line.
    sources: BTreeMap<String, Vec<String>>,
}

/// The panel's own state.
#[derive(Default)]
pub struct DebugPanel {
    pub debugged: Option<Debugged>,
    /// The trace entry shown as current.
    pub step: usize,
}

impl DebugPanel {
    /// Interprets `texel` of `pass` as it last rendered; a refusal goes to the log.
    pub fn debug(&mut self, workbench: &mut Workbench, pass: &str, texel: (u32, u32)) {
        match Self::interpret(workbench, pass, texel) {
            Ok(debugged) => {
                self.step = debugged.debug.trace.len().saturating_sub(1);
                self.debugged = Some(debugged);
            }
            // The convention of a refused edit: what was asked, then why not.
            Err(message) => {
                workbench.error(format!("debugging {pass} at {},{} refused: {message}", texel.0, texel.1), None)
            }
        }
    }

    fn interpret(workbench: &mut Workbench, pass: &str, texel: (u32, u32)) -> Result<Debugged, String> {
        let renderer = workbench.renderer().ok_or("nothing is built to debug")?;
        let (inputs, source) =
            fragment_inputs(&workbench.gpu, renderer, pass, &workbench.base_dir).map_err(|error| error.to_string())?;
        let debug =
            debug_filter_pixel(&source, &inputs, texel).map_err(|error| debug_error(pass)(error).to_string())?;
        let gpu = workbench.texture_data(pass).map(|data| data.texel(texel.0, texel.1)).unwrap_or_default();
        let mut sources = BTreeMap::new();
        for entry in &debug.trace {
            sources.entry(entry.at.file.clone()).or_insert_with(|| read_lines(&entry.at.file, &source.text));
        }
        Ok(Debugged { pass: pass.to_string(), texel, debug, gpu, sources })
    }

    pub fn ui(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        let Some(debugged) = &self.debugged else {
            ui.label(
                "Pin a texel in the inspector and press \"Debug this pixel\" to see how the selected pass computes it.",
            );
            return;
        };
        let count = debugged.debug.trace.len();
        ui.heading(format!("{} at {},{}", debugged.pass, debugged.texel.0, debugged.texel.1));
        egui::Grid::new("debug result").num_columns(2).show(ui, |ui| {
            ui.label("result (f32)");
            ui.label(debugged.debug.result.as_ref().map_or("discarded".to_string(), |v| v.display(false)));
            ui.end_row();
            ui.label("result (exact)");
            ui.label(debugged.debug.result.as_ref().map_or("discarded".to_string(), |v| v.display(true)));
            ui.end_row();
            ui.label("GPU texel");
            ui.label(format!("({})", debugged.gpu.map(|v| v.to_string()).join(", ")));
            ui.end_row();
            ui.label("first fault");
            match &debugged.debug.fault {
                Some(fault) => ui.colored_label(
                    egui::Color32::from_rgb(230, 70, 60),
                    format!("{}:{}: {}: {}", fault.at.file, fault.at.line, fault.kind, fault.message),
                ),
                None => ui.label("none"),
            };
            ui.end_row();
        });
        let mut step = self.step.min(count.saturating_sub(1));
        let mut open_in_code: Option<(PathBuf, u32)> = None;
        ui.horizontal(|ui| {
            if ui.add_enabled(step > 0, egui::Button::new("Back")).clicked() {
                step -= 1;
            }
            if ui.add_enabled(step + 1 < count, egui::Button::new("Next")).clicked() {
                step += 1;
            }
            ui.label(format!("step {} of {count}", step + 1));
            if let Some(entry) = debugged.debug.trace.get(step)
                && ui.button("Show in the code panel").clicked()
            {
                open_in_code = Some((PathBuf::from(&entry.at.file), entry.at.line));
            }
        });
        if let Some(entry) = debugged.debug.trace.get(step) {
            ui.monospace(format!(
                "{} = {}   (exactly {})",
                entry.name,
                entry.value.display(false),
                entry.value.display(true)
            ));
            source_excerpt(ui, debugged, entry);
        }
        ui.separator();
        egui::ScrollArea::vertical().id_salt("debug trace").show(ui, |ui| {
            for (index, entry) in debugged.debug.trace.iter().enumerate() {
                let text = format!(
                    "{}:{}  {} = {}",
                    short(&entry.at.file),
                    entry.at.line,
                    entry.name,
                    entry.value.display(false)
                );
                if ui.selectable_label(index == step, egui::RichText::new(text).monospace()).clicked() {
                    step = index;
                }
            }
        });
        self.step = step;
        if let Some((file, line)) = open_in_code {
            workbench.commands.send(EditorCommand::ShowSource { file, line });
        }
    }
}

/// The lines around `entry`'s, its own marked.
fn source_excerpt(ui: &mut egui::Ui, debugged: &Debugged, entry: &TraceEntry) {
    let Some(lines) = debugged.sources.get(&entry.at.file) else { return };
    let first = entry.at.line.saturating_sub(CONTEXT_LINES).max(1);
    let last = (entry.at.line + CONTEXT_LINES).min(lines.len() as u32);
    ui.label(short(&entry.at.file));
    for number in first..=last {
        let text = lines.get(number as usize - 1).map_or("", String::as_str);
        let line = egui::RichText::new(format!("{number:>4} {text}")).monospace();
        if number == entry.at.line {
            ui.label(line.background_color(egui::Color32::from_rgb(70, 70, 20)).strong());
        } else {
            ui.label(line);
        }
    }
}

/// A file's name without its folders.
fn short(path: &str) -> &str {
    path.rsplit(['/', '\\']).next().unwrap_or(path)
}

/// The lines of `file` as the trace names it: read from disk, or the root
/// shader's own text where it is not a file (an embedded shader).
fn read_lines(file: &str, root_text: &str) -> Vec<String> {
    let text = std::fs::read_to_string(file).unwrap_or_else(|_| root_text.to_string());
    text.lines().map(str::to_string).collect()
}
