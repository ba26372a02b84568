//! The node list: one row per pass — enabled, name, kind, inputs, status,
//! GPU time — an effect node's generated passes under it (folded until
//! opened), and the edits of the graph (add, remove, reorder, rename), each
//! refused with its reason when the graph would not build.

use std::collections::BTreeSet;

use crate::app::workbench::Workbench;
use crate::effect::{BLOOM, BloomSettings, is_node};
use crate::graph::PassStatus;
use crate::preset::{PassDesc, PassKind};

/// The filter shaders offered when adding a pass.
const FILTER_SHADERS: [&str; 4] = ["brightpass.wgsl", "blur_box.wgsl", "blur_gaussian.wgsl", "combine.wgsl"];

/// The pass list's own state.
#[derive(Default)]
pub struct PassList {
    /// The new name being typed for the selected pass.
    rename: Option<String>,
    /// The effect nodes whose generated passes are shown under them.
    open_nodes: BTreeSet<String>,
}

fn badge(status: Option<PassStatus>, error: bool) -> (&'static str, egui::Color32) {
    if error {
        return ("error", egui::Color32::from_rgb(230, 70, 60));
    }
    match status {
        Some(PassStatus::Ran) => ("ok", egui::Color32::from_rgb(90, 190, 90)),
        Some(PassStatus::Cached) => ("cached", egui::Color32::from_rgb(120, 160, 220)),
        Some(PassStatus::Culled) => ("culled", egui::Color32::GRAY),
        Some(PassStatus::Skipped) => ("skipped", egui::Color32::GRAY),
        Some(PassStatus::Input) => ("input", egui::Color32::from_rgb(200, 170, 90)),
        Some(PassStatus::Disabled) => ("disabled", egui::Color32::DARK_GRAY),
        None => ("not built", egui::Color32::DARK_GRAY),
    }
}

/// The live tiles pass `name` drew in the last frame, of how many, where it is drawn on them.
fn tiles_drawn(workbench: &Workbench, name: &str) -> Option<[u32; 2]> {
    workbench.last_report.as_ref()?.passes.iter().find(|p| p.name == name)?.tiles
}

/// What a row shows of a pass as it ran: its status and GPU time.
fn row_status(workbench: &Workbench, name: &str) -> (Option<PassStatus>, Option<f64>) {
    let report = workbench.last_report.as_ref().and_then(|r| r.passes.iter().find(|p| p.name == name));
    let plan_status = workbench.renderer().and_then(|renderer| {
        let index = renderer.built().passes.iter().position(|p| p.name == name)?;
        Some(renderer.plan().statuses[index])
    });
    (report.map(|r| r.status).or(plan_status), report.and_then(|r| r.ms))
}

fn kind_label(pass: &PassDesc) -> String {
    match pass.kind() {
        Ok(PassKind::Scene(_)) => "scene".to_string(),
        Ok(PassKind::Filter(_)) => "filter".to_string(),
        Ok(PassKind::Shadertoy(_)) => "shadertoy".to_string(),
        Ok(PassKind::Sound(_)) => "sound".to_string(),
        Ok(PassKind::Cubemap(_)) => "cubemap".to_string(),
        Ok(PassKind::CubeImage(_)) => "cube image".to_string(),
        Ok(PassKind::Volume(_)) => "volume".to_string(),
        Ok(PassKind::Compute(_)) => "compute".to_string(),
        Ok(PassKind::Image(_)) => "image".to_string(),
        Ok(PassKind::Audio(_)) => "audio".to_string(),
        Ok(PassKind::Keyboard) => "keyboard".to_string(),
        Ok(PassKind::Effect(effect)) => match BloomSettings::from_params(&pass.params) {
            Ok(settings) if effect == BLOOM => format!("{effect}: {}", settings.method.name()),
            _ => effect.to_string(),
        },
        Err(_) => "?".to_string(),
    }
}

impl PassList {
    /// The status and GPU time cells of pass `name`.
    fn status_cells(ui: &mut egui::Ui, workbench: &Workbench, name: &str, ms: Option<f64>, status: Option<PassStatus>) {
        let error = workbench.pass_errors.get(name);
        let (text, colour) = badge(status, error.is_some());
        let badge = ui.colored_label(colour, text);
        if let Some(message) = error {
            badge.on_hover_text(message);
        }
        let ms = ms.map(|ms| format!("{ms:.2}")).unwrap_or_default();
        match tiles_drawn(workbench, name) {
            Some([drawn, of]) => {
                ui.label(format!("{ms} ({drawn}/{of} tiles)"))
                    .on_hover_text(format!("drawn on {drawn} of its {of} tiles: the others are zero"));
            }
            None => {
                ui.label(ms);
            }
        }
    }

    /// A selectable pass name.
    fn name_cell(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench, name: &str) {
        let selected = workbench.selected.as_deref() == Some(name);
        if ui.selectable_label(selected, name).clicked() {
            workbench.selected = Some(name.to_string());
            self.rename = None;
        }
    }

    pub fn ui(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        let passes = workbench.preset().passes.clone();
        // Each node's parts but the last, which is the node's own output, shown on its row.
        let parts_of = |node: &str| -> Vec<PassDesc> {
            workbench.document().expansion().passes_of(node).filter(|part| part.name != node).cloned().collect()
        };
        let parts: Vec<Vec<PassDesc>> =
            passes.iter().map(|pass| if is_node(pass) { parts_of(&pass.name) } else { Vec::new() }).collect();
        let mut toggles = Vec::new();
        egui::Grid::new("passes").striped(true).num_columns(6).show(ui, |ui| {
            for header in ["on", "pass", "kind", "inputs", "status", "GPU ms"] {
                ui.strong(header);
            }
            ui.end_row();
            for (pass, parts) in passes.iter().zip(&parts) {
                let name = &pass.name;
                let mut enabled = pass.enabled;
                let checkbox = ui.checkbox(&mut enabled, "");
                checkbox.widget_info(|| {
                    egui::WidgetInfo::selected(egui::Role::CheckBox, true, enabled, format!("enable {name}"))
                });
                if checkbox.on_hover_text(format!("enable {name}")).changed() {
                    toggles.push((name.clone(), enabled));
                }
                let open = self.open_nodes.contains(name);
                ui.horizontal(|ui| {
                    if !parts.is_empty() {
                        let arrow = if open { "-" } else { "+" };
                        let what = format!("{} the passes of {name}", if open { "hide" } else { "show" });
                        let toggle = ui.small_button(arrow);
                        toggle.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Button, true, &what));
                        let toggle = toggle.on_hover_text(what);
                        if toggle.clicked() {
                            if open {
                                self.open_nodes.remove(name);
                            } else {
                                self.open_nodes.insert(name.clone());
                            }
                        }
                    }
                    self.name_cell(ui, workbench, name);
                });
                ui.label(kind_label(pass));
                ui.label(pass.inputs.join(", "));
                let (status, mut ms) = row_status(workbench, name);
                if !parts.is_empty() {
                    // The node's time is all of its passes'.
                    let parts_ms: f64 = parts.iter().filter_map(|part| row_status(workbench, &part.name).1).sum();
                    ms = ms.map(|own| own + parts_ms);
                }
                Self::status_cells(ui, workbench, name, ms, status);
                ui.end_row();
                if !open {
                    continue;
                }
                for part in parts {
                    ui.label("");
                    ui.horizontal(|ui| {
                        ui.add_space(16.0);
                        self.name_cell(ui, workbench, &part.name);
                    });
                    ui.label(kind_label(part));
                    ui.label(part.inputs.join(", "));
                    let (status, ms) = row_status(workbench, &part.name);
                    Self::status_cells(ui, workbench, &part.name, ms, status);
                    ui.end_row();
                }
            }
        });
        for (name, enabled) in toggles {
            workbench.set_enabled(&name, enabled);
        }

        ui.separator();
        self.edits(ui, workbench);
    }

    /// The graph's edits, on the selected pass.
    fn edits(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        let selected = workbench.selected.clone().unwrap_or_else(|| workbench.preset().output.clone());
        ui.horizontal_wrapped(|ui| {
            ui.menu_button("Add pass", |ui| {
                for shader in FILTER_SHADERS {
                    if ui.button(shader).clicked() {
                        workbench.add_filter_pass(shader, &selected);
                        ui.close();
                    }
                }
                if ui.button("New filter from template").clicked() {
                    workbench.add_pass_from_template(&selected);
                    ui.close();
                }
            });
            if ui.button("Remove").on_hover_text(format!("remove {selected}")).clicked() {
                workbench.remove_pass(&selected);
            }
            if ui.button("Up").on_hover_text(format!("move {selected} up")).clicked() {
                workbench.move_pass(&selected, true);
            }
            if ui.button("Down").on_hover_text(format!("move {selected} down")).clicked() {
                workbench.move_pass(&selected, false);
            }
        });
        ui.horizontal(|ui| {
            let name = self.rename.get_or_insert_with(|| selected.clone());
            ui.add(egui::TextEdit::singleline(name).desired_width(120.0)).labelled_by(ui.label("Name").id);
            if ui.button("Rename").clicked() {
                let new = name.clone();
                workbench.rename_pass(&selected, &new);
                self.rename = None;
            }
        });
    }
}
