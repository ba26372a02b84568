//! Parameter widgets built from the selected pass's reflected `Params`
//! (sliders over the declared ranges, colour pickers for `@color`, switches
//! for 0/1 integers, integer drags), and the scene's camera, light and
//! material. Changes apply at once and mark the preset modified.

use crate::app::workbench::Workbench;
use crate::effect::{BloomSettings, is_node};
use crate::shader::{ParamInfo, ParamType, ParamValue, ScalarKind};

fn components(value: &ParamValue, ty: ParamType) -> Vec<f64> {
    match value {
        ParamValue::Vector(values) => values.clone(),
        other => vec![other.as_number().unwrap_or_default(); ty.components as usize],
    }
}

/// The widget for one parameter; returns the new value when it changed.
fn param_widget(ui: &mut egui::Ui, info: &ParamInfo, value: &ParamValue) -> Option<ParamValue> {
    let mut values = components(value, info.ty);
    let integer = info.ty.kind != ScalarKind::F32;
    let label = ui.label(&info.name);
    if !info.doc.is_empty() {
        label.clone().on_hover_text(&info.doc);
    }
    let mut changed = false;
    if info.color && (3..=4).contains(&values.len()) {
        let mut rgb = [values[0] as f32, values[1] as f32, values[2] as f32];
        changed = ui.color_edit_button_rgb(&mut rgb).labelled_by(label.id).changed();
        for (value, channel) in values.iter_mut().zip(rgb) {
            *value = f64::from(channel);
        }
    } else if integer && values.len() == 1 && info.range == Some((0.0, 1.0)) {
        let mut on = values[0] != 0.0;
        changed = ui.checkbox(&mut on, "").labelled_by(label.id).changed();
        values[0] = f64::from(u8::from(on));
    } else {
        ui.horizontal(|ui| {
            for value in &mut values {
                let response = match info.range {
                    Some((low, high)) if values_len_one(info) => {
                        let mut slider = egui::Slider::new(value, low..=high).clamping(egui::SliderClamping::Never);
                        if integer {
                            slider = slider.integer();
                        }
                        ui.add(slider)
                    }
                    _ => {
                        let mut drag = egui::DragValue::new(value).speed(if integer { 1.0 } else { 0.01 });
                        if integer {
                            drag = drag.fixed_decimals(0);
                        }
                        if info.ty.kind == ScalarKind::U32 {
                            drag = drag.range(0.0..=f64::from(u32::MAX));
                        }
                        ui.add(drag)
                    }
                };
                changed |= response.labelled_by(label.id).changed();
            }
        });
    }
    if integer {
        values.iter_mut().for_each(|v| *v = v.round());
    }
    changed.then(|| if values.len() == 1 { ParamValue::Number(values[0]) } else { ParamValue::Vector(values) })
}

fn values_len_one(info: &ParamInfo) -> bool {
    info.ty.components == 1
}

fn vector3(ui: &mut egui::Ui, name: &str, value: &mut [f32; 3], colour: bool) -> bool {
    let label = ui.label(name);
    let changed = if colour {
        ui.color_edit_button_rgb(value).labelled_by(label.id).changed()
    } else {
        ui.horizontal(|ui| {
            let mut changed = false;
            for component in value.iter_mut() {
                changed |= ui.add(egui::DragValue::new(component).speed(0.01)).labelled_by(label.id).changed();
            }
            changed
        })
        .inner
    };
    ui.end_row();
    changed
}

fn slider(ui: &mut egui::Ui, name: &str, value: &mut f32, range: std::ops::RangeInclusive<f32>) -> bool {
    let label = ui.label(name);
    let changed =
        ui.add(egui::Slider::new(value, range).clamping(egui::SliderClamping::Never)).labelled_by(label.id).changed();
    ui.end_row();
    changed
}

pub fn ui(ui: &mut egui::Ui, workbench: &mut Workbench) {
    egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| {
        let selected = workbench.selected.clone();
        let node = selected.as_ref().and_then(|pass| {
            let desc = workbench.preset().pass(pass).filter(|desc| is_node(desc))?;
            Some(BloomSettings::from_params(&desc.params))
        });
        let made_by = selected
            .as_ref()
            .and_then(|pass| workbench.document().node_of(pass).filter(|node| node != pass).map(str::to_string));
        if let (Some(pass), Some(settings)) = (&selected, node) {
            ui.heading(format!("{pass} (bloom node)"));
            match settings {
                Ok(settings) => super::node_parameters::bloom_ui(ui, workbench, pass, &settings),
                Err(reason) => {
                    ui.colored_label(egui::Color32::from_rgb(230, 70, 60), reason);
                }
            }
        } else if let Some(pass) = &selected {
            ui.heading(pass);
            if let Some(node) = &made_by {
                ui.label(format!(
                    "Generated by the node {node} for this size: its values follow the node's parameters."
                ));
            }
            let layout = workbench
                .renderer()
                .and_then(|r| r.params(pass))
                .map(|(layout, values)| (layout.clone(), values.clone()));
            match layout {
                Some((layout, values)) if made_by.is_some() => {
                    egui::Grid::new("params").num_columns(2).show(ui, |ui| {
                        for info in &layout.params {
                            ui.label(&info.name);
                            ui.label(values.get(&info.name).unwrap_or(&info.default).to_string());
                            ui.end_row();
                        }
                    });
                }
                Some((layout, values)) if !layout.params.is_empty() => {
                    let mut changes = Vec::new();
                    egui::Grid::new("params").num_columns(2).show(ui, |ui| {
                        for info in &layout.params {
                            let value = values.get(&info.name).unwrap_or(&info.default);
                            if let Some(new) = param_widget(ui, info, value) {
                                changes.push((info.name.clone(), new));
                            }
                            ui.end_row();
                        }
                    });
                    for (name, value) in changes {
                        workbench.set_param(pass, &name, value);
                    }
                }
                Some(_) => {
                    ui.label("This pass's shader has no parameters.");
                }
                None if workbench.preset().pass(pass).is_some_and(|desc| matches!(desc.shader(), Ok(None))) => {
                    ui.label("This pass runs no shader: its texture is given (an image, the keys, a sound).");
                }
                None => {
                    ui.label("This pass is not built (see the log).");
                }
            }
        }
        ui.separator();
        ui.heading("Scene");
        let mut scene = workbench.preset().scene.clone();
        let mut changed = false;
        egui::Grid::new("scene").num_columns(2).show(ui, |ui| {
            let camera = &mut scene.camera;
            changed |= slider(ui, "camera yaw", &mut camera.yaw, -180.0..=180.0);
            changed |= slider(ui, "camera pitch", &mut camera.pitch, -89.0..=89.0);
            changed |= slider(ui, "camera distance", &mut camera.distance, 0.5..=20.0);
            changed |= slider(ui, "camera fov_y", &mut camera.fov_y, 5.0..=120.0);
            changed |= vector3(ui, "light direction", &mut scene.light.direction, false);
            changed |= vector3(ui, "light ambient", &mut scene.light.ambient, true);
            changed |= vector3(ui, "light diffuse", &mut scene.light.diffuse, true);
            changed |= vector3(ui, "light specular", &mut scene.light.specular, true);
            changed |= vector3(ui, "material ambient", &mut scene.material.ambient, true);
            changed |= vector3(ui, "material diffuse", &mut scene.material.diffuse, true);
            changed |= vector3(ui, "material specular", &mut scene.material.specular, true);
            changed |= slider(ui, "material shininess", &mut scene.material.shininess, 1.0..=256.0);
        });
        if changed {
            workbench.set_scene(scene);
        }
    });
}
