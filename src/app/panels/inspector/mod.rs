//! The texture inspector: any passes side by side (by default the seed's
//! Figure 4: original, bright, the three blur levels, combine), sharing one
//! zoom and pan; a click enlarges one. Each view has its own display
//! controls. An A/B split compares two passes, or a pass with a pinned
//! snapshot. The probe shows the float RGBA under the pointer in every pass
//! at once; a click pins it. Statistics per pass, and export of a texture.
//! A cube is shown as the cross of its faces (`shader::cube_faces`), the
//! probe naming the face; a volume one slice at a time, chosen with a slider.

mod difference;
mod exact_error;
mod histogram;
mod tile_overlay;

use std::collections::BTreeMap;

use crate::app::command::EditorCommand;
use crate::app::display::{Channel, DisplaySettings};
use crate::app::image_view::{ZoomPan, fit, image_view};
use crate::app::path_chooser::PathPurpose;
use crate::app::views::{Shown, TextureCanvas, Views};
use crate::app::workbench::Workbench;
use crate::shader::ChannelDimension;
use crate::shader::cube_faces::{CROSS_CELLS, FACE_CELLS};
use difference::Difference;
use exact_error::ExactError;
use histogram::{Histogram, histogram_ui};
use tile_overlay::TileOverlay;

/// The passes shown by default, as in the seed's Figure 4: the bloom's
/// input, bright pass, levels and output, by the hand-wired chain's names
/// and by a bloom node's (a pyramid has no blur1…3: its first level and its
/// last two upsamples stand in).
const DEFAULT_PASSES: [&str; 14] = [
    "original",
    "bright",
    "blur1",
    "blur2",
    "blur3",
    "combine",
    "bloom-bright",
    "bloom-blur1",
    "bloom-blur2",
    "bloom-blur3",
    "bloom-down1",
    "bloom-up2",
    "bloom-up1",
    "bloom",
];

/// The other side of the A/B split.
#[derive(Clone, Debug, PartialEq)]
pub enum Compare {
    Pass(String),
    /// A copy of a pass's texture taken when it was pinned.
    Snapshot,
}

impl Compare {
    /// How the B picker names it.
    fn label(&self) -> String {
        match self {
            Compare::Pass(pass) => pass.clone(),
            Compare::Snapshot => "pinned snapshot".to_string(),
        }
    }
}

/// How the A/B split shows its pair.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SplitMode {
    /// A left of the divider, B right of it.
    Wipe,
    /// |B − A| as a heat map, with the figures and FLIP.
    Difference,
}

/// An A/B split view.
pub struct Split {
    pub a: String,
    pub b: Compare,
    /// Where the divider stands, 0 (all B) … 1 (all A).
    pub divider: f32,
    pub mode: SplitMode,
}

/// The inspector's own state.
pub struct Inspector {
    /// The passes in the grid, in order.
    pub chosen: Vec<String>,
    /// The user picked the passes shown; until then they are the default's
    /// among those built, following the graph as it changes.
    pub customised: bool,
    pub zoom_pan: ZoomPan,
    /// A pass shown alone, large.
    pub enlarged: Option<String>,
    pub settings: BTreeMap<String, DisplaySettings>,
    /// The probe's position in texture coordinates, pinned by a click.
    pub pinned: Option<[f32; 2]>,
    /// Where the pointer hovered this frame, in texture coordinates.
    pub hovered: Option<[f32; 2]>,
    pub split: Option<Split>,
    /// The split's difference mode's figures and maps.
    pub difference: Difference,
    /// Histograms in log scale.
    pub log_histogram: bool,
    /// Each pass's histogram, with the frame and exposure it was counted at.
    histograms: BTreeMap<String, ((u64, u32), Histogram)>,
    snapshot: Option<(String, wgpu::Texture)>,
    /// The selected pass's error against exact arithmetic, on request.
    pub exact: ExactError,
    /// The slice shown of each volume pass.
    pub slices: BTreeMap<String, u32>,
    /// The live tiles outlined over the passes drawn on them.
    pub tiles: TileOverlay,
}

impl Inspector {
    /// The inspector without what lives on the device (the pinned snapshot),
    /// for a new device: a split against the snapshot compares with its pass.
    pub(crate) fn without_gpu_objects(mut self) -> Self {
        if let Some((pass, _)) = self.snapshot.take()
            && let Some(split) = &mut self.split
            && split.b == Compare::Snapshot
        {
            split.b = Compare::Pass(pass);
        }
        self
    }

    /// Turns the A/B split on (the first shown pass against the last) or off.
    pub(crate) fn toggle_split(&mut self) {
        self.split = match self.split {
            Some(_) => None,
            None => Some(Split {
                a: self.chosen.first().cloned().unwrap_or_default(),
                b: Compare::Pass(self.chosen.last().cloned().unwrap_or_default()),
                divider: 0.5,
                mode: SplitMode::Wipe,
            }),
        };
    }
}

impl Default for Inspector {
    fn default() -> Self {
        Self {
            chosen: DEFAULT_PASSES.iter().map(|s| s.to_string()).collect(),
            customised: false,
            zoom_pan: ZoomPan::default(),
            enlarged: None,
            settings: BTreeMap::new(),
            pinned: None,
            hovered: None,
            split: None,
            difference: Difference::default(),
            log_histogram: false,
            histograms: BTreeMap::new(),
            snapshot: None,
            exact: ExactError::default(),
            slices: BTreeMap::new(),
            tiles: TileOverlay::default(),
        }
    }
}

/// Where texture coordinate `uv` falls in a texture of `size`.
pub fn texel_at(uv: [f32; 2], size: (u32, u32)) -> (u32, u32) {
    let coordinate = |u: f32, n: u32| ((u * n as f32).floor() as i64).clamp(0, i64::from(n) - 1) as u32;
    (coordinate(uv[0], size.0), coordinate(uv[1], size.1))
}

/// The face (+X … −Z) and its texel that texel (x, y) of a cube's cross
/// of `size` lies on; `None` in a cell without a face.
fn cube_face_texel((x, y): (u32, u32), size: (u32, u32)) -> Option<(&'static str, u32, u32)> {
    const NAMES: [&str; 6] = ["+X", "−X", "+Y", "−Y", "+Z", "−Z"];
    let face = (size.0 / CROSS_CELLS.0).max(1);
    let cell = (x / face, y / face);
    let index = FACE_CELLS.iter().position(|&at| at == cell)?;
    Some((NAMES[index], x % face, y % face))
}

fn format_texel(texel: [f32; 4]) -> [String; 4] {
    texel.map(|v| if v.is_finite() && v.abs() < 1e4 { format!("{v:.5}") } else { format!("{v:e}") })
}

impl Inspector {
    fn display_controls(ui: &mut egui::Ui, pass: &str, settings: &mut DisplaySettings) {
        ui.vertical(|ui| {
            egui::ComboBox::new(("channel", pass), "channel").selected_text(settings.channel.label()).show_ui(
                ui,
                |ui| {
                    for channel in Channel::ALL {
                        ui.selectable_value(&mut settings.channel, channel, channel.label());
                    }
                },
            );
            let exposure = ui.label("exposure");
            ui.add(egui::DragValue::new(&mut settings.exposure).speed(0.05).suffix(" EV")).labelled_by(exposure.id);
            let black = ui.label("black");
            ui.add(egui::DragValue::new(&mut settings.black).speed(0.01)).labelled_by(black.id);
            let white = ui.label("white");
            ui.add(egui::DragValue::new(&mut settings.white).speed(0.01)).labelled_by(white.id);
            ui.checkbox(&mut settings.flag_nan, "NaN");
            ui.checkbox(&mut settings.flag_infinite, "∞");
            ui.checkbox(&mut settings.flag_negative, "<0");
        });
    }

    /// The pinned texel of the selected pass (the output where none is), to debug.
    fn debug_request(&self, workbench: &Workbench) -> Option<(String, (u32, u32))> {
        let pinned = self.pinned?;
        let pass = workbench.selected.clone().unwrap_or_else(|| workbench.preset().output.clone());
        let size = workbench.renderer()?.texture(&pass).map(|t| (t.width(), t.height()))?;
        Some((pass, texel_at(pinned, size)))
    }

    pub fn ui(&mut self, ui: &mut egui::Ui, canvas: TextureCanvas<'_>) {
        let TextureCanvas { workbench, views, render_state } = canvas;
        let available = workbench.shown_passes();
        if !self.customised {
            // The default follows the graph: a node's levels change with its method and size.
            self.chosen = available.iter().filter(|pass| DEFAULT_PASSES.contains(&pass.as_str())).cloned().collect();
        }
        self.chosen.retain(|pass| available.contains(pass));
        self.histograms.retain(|pass, _| available.contains(pass));
        if self.chosen.is_empty() {
            self.chosen = available.clone();
        }
        // The tables are laid out before the images: they show where the pointer was last frame.
        let last_hovered = self.hovered.take();
        ui.horizontal_wrapped(|ui| {
            ui.menu_button("Passes shown", |ui| {
                for pass in &available {
                    let mut on = self.chosen.contains(pass);
                    if ui.checkbox(&mut on, pass).changed() {
                        self.customised = true;
                        if on {
                            self.chosen.push(pass.clone());
                            self.chosen.sort_by_key(|p| available.iter().position(|a| a == p));
                        } else {
                            self.chosen.retain(|p| p != pass);
                        }
                    }
                }
            });
            if ui.button("Reset zoom").clicked() {
                self.zoom_pan = ZoomPan::default();
            }
            if self.enlarged.is_some() && ui.button("Back to the grid").clicked() {
                self.enlarged = None;
            }
            let mut split_on = self.split.is_some();
            if ui.checkbox(&mut split_on, "A/B split").changed() {
                self.toggle_split();
            }
            if self.pinned.is_some() && ui.button("Unpin probe").clicked() {
                self.pinned = None;
            }
            if let Some(request) = self.debug_request(workbench)
                && ui
                    .button("Debug this pixel")
                    .on_hover_text(format!("interpret {} at {},{} on the CPU", request.0, request.1.0, request.1.1))
                    .clicked()
            {
                let (pass, texel) = request;
                workbench.commands.send(EditorCommand::DebugTexel { pass, texel });
            }
        });
        self.exact.ui(ui, workbench);
        ui.separator();

        // The tab's background is painted already: a fill per panel cost 10–28 ms a frame on llvmpipe.
        let unfilled = |frame: egui::Frame| frame.fill(egui::Color32::TRANSPARENT);
        let bottom =
            egui::Panel::bottom("probe and statistics").frame(unfilled(egui::Frame::side_top_panel(ui.style())));
        bottom.resizable(true).default_size(180.0).show(ui, |ui| {
            self.tables(ui, workbench, views, self.pinned.or(last_hovered));
        });
        egui::CentralPanel::default().frame(unfilled(egui::Frame::central_panel(ui.style()))).show(ui, |ui| {
            if self.split.is_some() {
                self.split_ui(ui, workbench, views, render_state, &available);
            } else if let Some(pass) = self.enlarged.clone() {
                self.cell(ui, workbench, views, render_state, &pass, ui.available_size() - egui::vec2(0.0, 60.0));
            } else {
                self.grid(ui, workbench, views, render_state);
            }
        });
    }

    fn grid(
        &mut self,
        ui: &mut egui::Ui,
        workbench: &mut Workbench,
        views: &mut Views,
        render_state: &egui_wgpu::RenderState,
    ) {
        let count = self.chosen.len().max(1);
        let columns = (count as f32).sqrt().ceil() as usize;
        let rows = count.div_ceil(columns);
        let cell = egui::vec2(ui.available_width() / columns as f32 - 8.0, ui.available_height() / rows as f32 - 32.0);
        egui::ScrollArea::vertical().auto_shrink([false, false]).show(ui, |ui| {
            egui::Grid::new("inspector grid").num_columns(columns).show(ui, |ui| {
                for (index, pass) in self.chosen.clone().iter().enumerate() {
                    ui.vertical(|ui| self.cell(ui, workbench, views, render_state, pass, cell));
                    if (index + 1) % columns == 0 {
                        ui.end_row();
                    }
                }
            });
        });
    }

    fn cell(
        &mut self,
        ui: &mut egui::Ui,
        workbench: &mut Workbench,
        views: &mut Views,
        render_state: &egui_wgpu::RenderState,
        pass: &str,
        space: egui::Vec2,
    ) {
        let mut settings = self.settings.get(pass).copied().unwrap_or_default();
        ui.horizontal(|ui| {
            ui.strong(pass);
            ui.menu_button("view", |ui| {
                Self::display_controls(ui, pass, &mut settings);
                self.tiles.controls(ui, workbench, pass);
                ui.separator();
                self.histogram_controls(ui, workbench, pass, &mut settings);
            })
            .response
            .on_hover_text(format!("channel, exposure, range, histogram and overlays of the {pass} view"));
            if ui.small_button("export").on_hover_text(format!("export {pass} to PNG or EXR")).clicked() {
                workbench.commands.send(EditorCommand::Ask(PathPurpose::ExportPass(pass.to_string())));
            }
        });
        self.settings.insert(pass.to_string(), settings);
        if let Some(depth) = workbench.renderer().and_then(|renderer| renderer.volume_depth(pass)) {
            let mut z = self.slices.get(pass).copied().unwrap_or(0).min(depth - 1);
            let label = ui.label("slice z");
            let slider = ui.add(egui::Slider::new(&mut z, 0..=depth - 1)).labelled_by(label.id);
            // A rebuilt volume shows its first slice: it is shown the slider's again.
            let shown = workbench.renderer().and_then(|renderer| renderer.volume_slice(pass));
            if slider.changed() || shown.is_some_and(|shown| shown != z) {
                workbench.show_volume_slice(pass, z);
            }
            self.slices.insert(pass.to_string(), z);
        }
        let Some(shown) = views.show(&format!("inspector {pass}"), pass, &settings, workbench, render_state) else {
            ui.label("no texture");
            return;
        };
        let view = image_view(
            ui,
            shown,
            fit(space.max(egui::vec2(32.0, 32.0)), shown.size),
            &mut self.zoom_pan,
            true,
            &format!("{pass} texture"),
        );
        self.tiles.paint(ui, workbench, pass, (view.response.rect, self.zoom_pan.uv_rect()));
        self.track_probe(&view.response, shown, view.hovered_texel);
        if view.response.clicked() {
            self.pinned = self.hovered;
        }
        if view.response.double_clicked() {
            self.enlarged = if self.enlarged.is_some() { None } else { Some(pass.to_string()) };
        }
    }

    /// The histogram of `pass` (counted once per frame and exposure), its
    /// black and white handles, the log switch and auto-fit.
    fn histogram_controls(
        &mut self,
        ui: &mut egui::Ui,
        workbench: &mut Workbench,
        pass: &str,
        settings: &mut DisplaySettings,
    ) {
        let key = (workbench.generation, settings.exposure.to_bits());
        if self.histograms.get(pass).is_none_or(|(counted, _)| *counted != key) {
            let Some(data) = workbench.texture_data(pass) else { return };
            self.histograms.insert(pass.to_string(), (key, Histogram::of(data, settings.exposure)));
        }
        let Some((_, histogram)) = self.histograms.get(pass) else { return };
        ui.horizontal(|ui| {
            ui.checkbox(&mut self.log_histogram, "log scale");
            if ui.button("auto-fit").on_hover_text("black and white at the smallest and largest value").clicked() {
                histogram.fit(settings);
            }
        });
        histogram_ui(ui, histogram, settings, self.log_histogram);
    }

    fn track_probe(&mut self, response: &egui::Response, shown: Shown, texel: Option<(u32, u32)>) {
        if response.hovered()
            && let Some((x, y)) = texel
        {
            self.hovered = Some([(x as f32 + 0.5) / shown.size.0 as f32, (y as f32 + 0.5) / shown.size.1 as f32]);
        }
    }

    fn split_ui(
        &mut self,
        ui: &mut egui::Ui,
        workbench: &mut Workbench,
        views: &mut Views,
        render_state: &egui_wgpu::RenderState,
        available: &[String],
    ) {
        let Some(split) = &mut self.split else { return };
        ui.horizontal_wrapped(|ui| {
            egui::ComboBox::from_label("A").selected_text(&split.a).show_ui(ui, |ui| {
                for pass in available {
                    ui.selectable_value(&mut split.a, pass.clone(), pass);
                }
            });
            egui::ComboBox::from_label("B").selected_text(split.b.label()).show_ui(ui, |ui| {
                for pass in available {
                    ui.selectable_value(&mut split.b, Compare::Pass(pass.clone()), pass);
                }
                if self.snapshot.is_some() {
                    ui.selectable_value(&mut split.b, Compare::Snapshot, "pinned snapshot");
                }
            });
            // A pass the frame under way has still to write would be pinned half drawn.
            let drawn = !workbench.renderer().is_some_and(|r| r.is_pending(&split.a));
            let pin = ui.add_enabled(drawn, egui::Button::new("Pin snapshot of A"));
            if pin.on_disabled_hover_text("A is being rendered").clicked()
                && let Some(texture) = workbench.renderer().and_then(|r| r.texture(&split.a))
            {
                self.snapshot = Some((split.a.clone(), crate::app::views::copy_texture(workbench, texture)));
                split.b = Compare::Snapshot;
            }
            ui.selectable_value(&mut split.mode, SplitMode::Wipe, "wipe");
            ui.selectable_value(&mut split.mode, SplitMode::Difference, "difference");
            if split.mode == SplitMode::Wipe {
                let divider = ui.label("divider");
                ui.add(egui::Slider::new(&mut split.divider, 0.0..=1.0)).labelled_by(divider.id);
            }
        });
        if split.mode == SplitMode::Difference {
            return self.difference_ui(ui, workbench, views);
        }
        let settings = DisplaySettings::default();
        let Some(a) = views.show("split a", &split.a, &settings, workbench, render_state) else { return };
        let b = match &split.b {
            Compare::Pass(pass) => views.show("split b", pass, &settings, workbench, render_state),
            Compare::Snapshot => self.snapshot.as_ref().and_then(|(_, texture)| {
                views.show_texture("split snapshot", "snapshot", texture, &settings, workbench, render_state)
            }),
        };
        let size = fit(ui.available_size() - egui::vec2(0.0, 8.0), a.size);
        let view = image_view(ui, a, size, &mut self.zoom_pan, false, "A/B split");
        if let Some(b) = b {
            let rect = view.response.rect;
            let cut = rect.min.x + rect.width() * split.divider;
            let clip = egui::Rect::from_min_max(egui::pos2(cut, rect.min.y), rect.max);
            ui.painter().with_clip_rect(clip).image(b.id, rect, self.zoom_pan.uv_rect(), egui::Color32::WHITE);
            ui.painter().vline(cut, rect.y_range(), egui::Stroke::new(2.0, egui::Color32::WHITE));
        }
        if view.response.dragged()
            && let Some(pointer) = view.response.interact_pointer_pos()
        {
            split.divider = ((pointer.x - view.response.rect.min.x) / view.response.rect.width()).clamp(0.0, 1.0);
        }
        self.track_probe(&view.response, a, view.hovered_texel);
    }

    /// The difference mode: the pair read back (once per frame that changed
    /// them), the figures, and |B − A| or FLIP's map under one zoom and pan.
    fn difference_ui(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench, views: &mut Views) {
        let Some(split) = &self.split else { return };
        views.mark_shown(&split.a);
        if let Compare::Pass(pass) = &split.b {
            views.mark_shown(pass);
        }
        let snapshot = &self.snapshot;
        let key = (workbench.generation, split.a.clone(), split.b.label());
        self.difference.update(ui.ctx(), key, || {
            let a = workbench.texture_data(&split.a)?.clone();
            let b = match &split.b {
                Compare::Pass(pass) => workbench.texture_data(pass)?.clone(),
                Compare::Snapshot => crate::gpu::read_texture(&workbench.gpu, &snapshot.as_ref()?.1).ok()?,
            };
            Some((a, b))
        });
        let Some(id) = self.difference.ui(ui) else { return };
        let Some(size) = workbench.renderer().and_then(|r| r.texture(&split.a)).map(|t| (t.width(), t.height())) else {
            return;
        };
        let shown = Shown { id, size };
        let display = fit(ui.available_size() - egui::vec2(0.0, 8.0), size);
        let view = image_view(ui, shown, display, &mut self.zoom_pan, true, "difference of B against A");
        self.track_probe(&view.response, shown, view.hovered_texel);
    }

    /// The probe and statistics of every pass: they show every pass, so every
    /// pass is demanded while they are on screen.
    fn tables(&self, ui: &mut egui::Ui, workbench: &mut Workbench, views: &mut Views, probe: Option<[f32; 2]>) {
        egui::ScrollArea::both().auto_shrink([false, false]).show(ui, |ui| {
            ui.strong(match (probe, self.pinned.is_some()) {
                (Some(uv), true) => format!("Probe (pinned) at uv ({:.4}, {:.4})", uv[0], uv[1]),
                (Some(uv), false) => format!("Probe at uv ({:.4}, {:.4}) — click to pin", uv[0], uv[1]),
                (None, _) => "Probe: hover a texture".to_string(),
            });
            egui::Grid::new("probe").striped(true).num_columns(10).show(ui, |ui| {
                for header in ["pass", "texel", "R", "G", "B", "A", "min RGBA", "max RGBA", "mean RGBA", "NaN / ∞"] {
                    ui.strong(header);
                }
                ui.end_row();
                for pass in workbench.shown_passes() {
                    views.mark_shown(&pass);
                    let cube = workbench.renderer().is_some_and(|r| r.sampled_as(&pass) == ChannelDimension::Cube);
                    let Some(data) = workbench.texture_data(&pass) else { continue };
                    let size = (data.width, data.height);
                    ui.label(&pass);
                    match probe {
                        Some(uv) => {
                            let (x, y) = texel_at(uv, size);
                            match cube.then(|| cube_face_texel((x, y), size)).flatten() {
                                Some((face, fx, fy)) => ui.label(format!("{face} ({fx}, {fy})")),
                                None => ui.label(format!("({x}, {y})")),
                            };
                            for value in format_texel(data.texel(x, y)) {
                                ui.monospace(value);
                            }
                        }
                        None => {
                            for _ in 0..5 {
                                ui.label("");
                            }
                        }
                    }
                    let Some(stats) = workbench.stats(&pass) else { continue };
                    ui.monospace(stats.min.map(|v| format!("{v:.3}")).join(" "));
                    ui.monospace(stats.max.map(|v| format!("{v:.3}")).join(" "));
                    ui.monospace(stats.mean.map(|v| format!("{v:.3}")).join(" "));
                    ui.monospace(format!("{} / {}", stats.nan_count, stats.infinite_count));
                    ui.end_row();
                }
            });
        });
    }
}
