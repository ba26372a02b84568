//! The node list: one row per pass — enabled, name, kind, inputs, status,
//! GPU time — and the edits of the graph (add, remove, reorder, rename),
//! each refused with its reason when the graph would not build.

use super::workbench::Workbench;
use crate::graph::PassStatus;
use crate::preset::PassKind;

/// The filter shaders offered when adding a pass.
const FILTER_SHADERS: [&str; 4] = ["brightpass.wgsl", "blur_box.wgsl", "blur_gaussian.wgsl", "combine.wgsl"];

/// The pass list's own state.
#[derive(Default)]
pub struct PassList {
    /// The new name being typed for the selected pass.
    rename: Option<String>,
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

impl PassList {
    pub fn ui(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        let statuses: Vec<(String, Option<PassStatus>, Option<f64>)> = workbench
            .preset()
            .passes
            .iter()
            .map(|pass| {
                let report = workbench.last_report.as_ref().and_then(|r| r.passes.iter().find(|p| p.name == pass.name));
                let plan_status = workbench.renderer().and_then(|renderer| {
                    let index = renderer.preset().passes.iter().position(|p| p.name == pass.name)?;
                    Some(renderer.plan().statuses[index])
                });
                (pass.name.clone(), report.map(|r| r.status).or(plan_status), report.and_then(|r| r.ms))
            })
            .collect();
        let mut toggles = Vec::new();
        egui::Grid::new("passes").striped(true).num_columns(6).show(ui, |ui| {
            for header in ["on", "pass", "kind", "inputs", "status", "GPU ms"] {
                ui.strong(header);
            }
            ui.end_row();
            let passes = workbench.preset().passes.clone();
            for (pass, (name, status, ms)) in passes.iter().zip(&statuses) {
                let mut enabled = pass.enabled;
                let checkbox = ui.checkbox(&mut enabled, "");
                checkbox.widget_info(|| {
                    egui::WidgetInfo::selected(egui::Role::CheckBox, true, enabled, format!("enable {name}"))
                });
                if checkbox.on_hover_text(format!("enable {name}")).changed() {
                    toggles.push((name.clone(), enabled));
                }
                let selected = workbench.selected.as_deref() == Some(name.as_str());
                if ui.selectable_label(selected, name).clicked() {
                    workbench.selected = Some(name.clone());
                    self.rename = None;
                }
                ui.label(match pass.kind() {
                    Ok(PassKind::Scene(_)) => "scene",
                    Ok(PassKind::Filter(_)) => "filter",
                    Ok(PassKind::Compute(_)) => "compute",
                    Ok(PassKind::Image(_)) => "image",
                    Err(_) => "?",
                });
                ui.label(pass.inputs.join(", "));
                let error = workbench.pass_errors.get(name);
                let (text, colour) = badge(*status, error.is_some());
                let badge = ui.colored_label(colour, text);
                if let Some(message) = error {
                    badge.on_hover_text(message);
                }
                ui.label(ms.map(|ms| format!("{ms:.2}")).unwrap_or_default());
                ui.end_row();
            }
        });
        for (name, enabled) in toggles {
            workbench.set_enabled(&name, enabled);
        }

        ui.separator();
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
