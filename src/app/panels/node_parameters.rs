//! The widgets of a bloom node: its method, its three σ (shown and set in
//! pixels of the size the preset runs at, stored as fractions of the
//! height, so the look stays when the size changes), the levels' weights,
//! the threshold and the intensity. A change goes through
//! `Workbench::set_param` like any other: undoable, and the node's passes
//! follow (rebuilt where their shape changes, the scene kept).

use crate::app::workbench::Workbench;
use crate::effect::{BloomMethod, BloomSettings};
use crate::shader::ParamValue;

/// The widest σ a slider offers, in pixels (the node takes up to the height).
const MAX_SIGMA_PIXELS: f64 = 128.0;

/// The parameters of bloom node `node`, whose values are `settings`.
pub(crate) fn bloom_ui(ui: &mut egui::Ui, workbench: &mut Workbench, node: &str, settings: &BloomSettings) {
    let height = f64::from(workbench.preset().size.1);
    let mut changes: Vec<(&str, ParamValue)> = Vec::new();
    egui::Grid::new("bloom node").num_columns(2).show(ui, |ui| {
        let label = ui.label("method");
        let mut method = settings.method;
        egui::ComboBox::from_id_salt("bloom method")
            .selected_text(method.name())
            .show_ui(ui, |ui| {
                for choice in BloomMethod::ALL {
                    let hint = format!("{}; {}", choice.description(), choice.accuracy());
                    ui.selectable_value(&mut method, choice, choice.name()).on_hover_text(hint);
                }
            })
            .response
            .labelled_by(label.id);
        if method != settings.method {
            changes.push(("method", ParamValue::Name(method.name().to_string())));
        }
        ui.end_row();

        let mut sigma = settings.sigma_pixels(workbench.preset().size.1);
        // A pyramid's weights are fitted for each new σ (a fraction of a
        // second): its sliders apply when let go, not at every step of a drag.
        let fitted = !settings.method.has_separate_levels();
        let mut sigma_changed = false;
        for (level, value) in sigma.iter_mut().enumerate() {
            let dragging = egui::Id::unique(("bloom σ being dragged", level));
            if fitted && let Some(held) = ui.data(|data| data.get_temp::<f64>(dragging)) {
                *value = held;
            }
            let label = ui.label(format!("σ{} (px)", level + 1));
            let slider = egui::Slider::new(value, 0.0..=MAX_SIGMA_PIXELS.min(height))
                .logarithmic(true)
                .smallest_positive(0.1)
                .clamping(egui::SliderClamping::Always);
            let response = ui
                .add(slider)
                .labelled_by(label.id)
                .on_hover_text(format!("{:.5} of the height: the same look at every size", *value / height));
            if fitted && response.dragged() {
                ui.data_mut(|data| data.insert_temp(dragging, *value));
            } else if fitted && response.drag_stopped() {
                ui.data_mut(|data| data.remove::<f64>(dragging));
                sigma_changed = true;
            } else {
                sigma_changed |= response.changed();
            }
            ui.end_row();
        }
        if sigma_changed {
            changes.push(("sigma", ParamValue::Vector(sigma.iter().map(|px| px / height).collect())));
        }

        let mut weights = settings.weights;
        let mut weights_changed = false;
        for (level, weight) in weights.iter_mut().enumerate() {
            let label = ui.label(format!("weight {}", level + 1));
            weights_changed |= ui.add(egui::Slider::new(weight, 0.0..=4.0)).labelled_by(label.id).changed();
            ui.end_row();
        }
        if weights_changed {
            changes.push(("weights", ParamValue::Vector(weights.to_vec())));
        }

        for (name, value, range) in
            [("threshold", settings.threshold, 0.0..=1.5), ("intensity", settings.intensity, 0.0..=4.0)]
        {
            let mut value = value;
            let label = ui.label(name);
            if ui.add(egui::Slider::new(&mut value, range)).labelled_by(label.id).changed() {
                changes.push((name, ParamValue::Number(value)));
            }
            ui.end_row();
        }
    });
    ui.label(format!(
        "{} — its passes are generated for {}×{}.",
        settings.method.description(),
        workbench.preset().size.0,
        workbench.preset().size.1
    ))
    .on_hover_text(format!("{} (`shaderlab bench` measures it on pictures of every kind)", settings.method.accuracy()));
    super::bloom_error::bloom_error_ui(ui, workbench, node, settings);
    for (name, value) in changes {
        workbench.set_param(node, name, value);
    }
}
