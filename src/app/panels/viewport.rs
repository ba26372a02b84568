//! The viewport: the output (or the selected pass) at the preset's size,
//! fitted or 1:1, with an orbit camera on the mouse (drag to rotate, wheel to
//! zoom, shift-drag or right-drag to pan), a model picker and a size picker.

use std::path::PathBuf;

use crate::app::command::EditorCommand;
use crate::app::display::DisplaySettings;
use crate::app::image_view::{ImageResponse, ZoomPan, fit, image_view};
use crate::app::panels::viewport_keys::ViewportKeys;
use crate::app::path_chooser::PathPurpose;
use crate::app::views::TextureCanvas;
use crate::scene::{BUILTIN_MODELS, OrbitCamera};

/// Output sizes the size picker offers.
const SIZES: [(u32, u32); 5] = [(256, 256), (512, 512), (1280, 720), (1920, 1080), (640, 360)];

/// The viewport's own state.
#[derive(Default)]
pub struct Viewport {
    /// Show the selected pass instead of the preset's output.
    pub show_selected: bool,
    /// Show texels 1:1 instead of fitting the panel.
    pub one_to_one: bool,
    pub settings: DisplaySettings,
    /// Where the picture was drawn last frame (a scripted drag aims there).
    pub picture_rect: Option<egui::Rect>,
    /// The keys it hands to the preset's keyboard passes.
    pub keys: ViewportKeys,
}

/// OBJ files in the project's `assets/` folder.
fn asset_models() -> Vec<PathBuf> {
    let folder = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("assets");
    let mut models: Vec<PathBuf> = std::fs::read_dir(folder)
        .map(|entries| {
            entries.flatten().map(|e| e.path()).filter(|p| p.extension().is_some_and(|e| e == "obj")).collect()
        })
        .unwrap_or_default();
    models.sort();
    models
}

/// The `Frame`'s pointer: where the button is held down over the image, in
/// output pixels (y down), z = 1 while down, 0 once released.
fn track_pointer(
    workbench: &mut crate::app::workbench::Workbench,
    response: &egui::Response,
    texel: Option<(u32, u32)>,
    shown: (u32, u32),
) {
    let output = workbench.preset().size;
    let Some(renderer) = workbench.renderer_mut() else { return };
    let mut pointer = renderer.pointer();
    match (response.is_pointer_button_down_on(), texel) {
        (true, Some((x, y))) => {
            let scale =
                |texel: u32, shown: u32, output: u32| (texel as f32 + 0.5) * output as f32 / shown.max(1) as f32;
            pointer = [scale(x, shown.0, output.0), scale(y, shown.1, output.1), 1.0, 0.0];
        }
        (false, _) => pointer[2] = 0.0,
        (true, None) => {}
    }
    renderer.set_pointer(pointer);
}

/// Orbits, zooms and pans `camera` from the pointer over `response`.
fn orbit(ui: &egui::Ui, response: &egui::Response, camera: &mut OrbitCamera) -> bool {
    let mut changed = false;
    let shift = ui.input(|input| input.modifiers.shift);
    let delta = response.drag_delta();
    if delta != egui::Vec2::ZERO {
        if response.dragged_by(egui::PointerButton::Secondary)
            || (shift && response.dragged_by(egui::PointerButton::Primary))
        {
            let view = camera.view();
            let right = glam::Vec3::new(view.x_axis.x, view.y_axis.x, view.z_axis.x);
            let up = glam::Vec3::new(view.x_axis.y, view.y_axis.y, view.z_axis.y);
            let scale = camera.distance * 0.002;
            let target = glam::Vec3::from(camera.target) - right * delta.x * scale + up * delta.y * scale;
            camera.target = target.to_array();
        } else if response.dragged_by(egui::PointerButton::Primary) {
            camera.yaw -= delta.x * 0.4;
            camera.pitch = (camera.pitch + delta.y * 0.4).clamp(-89.0, 89.0);
        }
        changed = true;
    }
    if response.hovered() {
        let scroll = ui.input(|input| input.smooth_scroll_delta.y);
        if scroll != 0.0 {
            camera.distance = (camera.distance * (-scroll / 300.0).exp()).clamp(0.05, 500.0);
            changed = true;
        }
    }
    changed
}

impl Viewport {
    pub fn ui(&mut self, ui: &mut egui::Ui, canvas: TextureCanvas<'_>) {
        let TextureCanvas { workbench, views, render_state } = canvas;
        ui.horizontal_wrapped(|ui| {
            ui.checkbox(&mut self.show_selected, "Show selected pass");
            ui.checkbox(&mut self.one_to_one, "1:1");
            if ui.button("Reset camera").clicked() {
                let mut scene = workbench.preset().scene.clone();
                scene.camera = OrbitCamera::default();
                workbench.set_scene(scene);
            }
            let model = workbench.preset().scene.model.clone();
            let mut chosen = None;
            let label = ui.label("Model");
            egui::ComboBox::from_id_salt("model")
                .selected_text(&model)
                .show_ui(ui, |ui| {
                    for builtin in BUILTIN_MODELS {
                        if ui.selectable_label(model == builtin, builtin).clicked() {
                            chosen = Some(builtin.to_string());
                        }
                    }
                    for path in asset_models() {
                        let name = path.file_name().map(|n| n.to_string_lossy().into_owned()).unwrap_or_default();
                        if ui.selectable_label(false, name).clicked() {
                            chosen = Some(path.display().to_string());
                        }
                    }
                    if ui.button("OBJ file…").clicked() {
                        workbench.commands.send(EditorCommand::Ask(PathPurpose::ModelFile));
                    }
                })
                .response
                .labelled_by(label.id);
            if let Some(model) = chosen {
                let mut scene = workbench.preset().scene.clone();
                scene.model = model;
                workbench.set_scene(scene);
            }
            let (width, height) = workbench.preset().size;
            let mut size = None;
            let label = ui.label("Size");
            egui::ComboBox::from_id_salt("size")
                .selected_text(format!("{width}×{height}"))
                .show_ui(ui, |ui| {
                    for (w, h) in SIZES {
                        if ui.selectable_label((w, h) == (width, height), format!("{w}×{h}")).clicked() {
                            size = Some((w, h));
                        }
                    }
                })
                .response
                .labelled_by(label.id);
            if let Some(size) = size {
                workbench.edit_or_log("changing the size", |preset| {
                    preset.size = size;
                    Ok(())
                });
            }
            if workbench.preset().passes.iter().any(|pass| pass.keyboard) {
                ui.label(if self.keys.held(ui.ctx()) {
                    "Keys go to the shader (Esc gives them back)"
                } else {
                    "Click the picture to give the shader the keys"
                });
            }
        });
        let pass = if self.show_selected { workbench.selected.clone() } else { None }
            .unwrap_or_else(|| workbench.preset().output.clone());
        let Some(shown) = views.show("viewport", &pass, &self.settings, workbench, render_state) else {
            ui.label(format!("{pass} has no picture yet (see the log)."));
            return;
        };
        let mut zoom_pan = ZoomPan::default();
        let label = format!("viewport showing {pass}");
        let ImageResponse { response, hovered_texel } = if self.one_to_one {
            let size = egui::vec2(shown.size.0 as f32, shown.size.1 as f32) / ui.ctx().pixels_per_point();
            egui::ScrollArea::both().show(ui, |ui| image_view(ui, shown, size, &mut zoom_pan, false, &label)).inner
        } else {
            image_view(ui, shown, fit(ui.available_size(), shown.size), &mut zoom_pan, false, &label)
        };
        self.picture_rect = Some(response.rect);
        track_pointer(workbench, &response, hovered_texel, shown.size);
        let takes_keys = workbench.preset().passes.iter().any(|pass| pass.keyboard);
        if let Some(renderer) = workbench.renderer_mut() {
            self.keys.follow(ui, &response, takes_keys, renderer);
        }
        let mut camera = workbench.preset().scene.camera.clone();
        if orbit(ui, &response, &mut camera) {
            let mut scene = workbench.preset().scene.clone();
            scene.camera = camera;
            workbench.set_scene(scene);
        }
    }
}
