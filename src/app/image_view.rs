//! One texture on screen with a zoom and a pan (shared between the cells of
//! the inspector), reporting the texel under the pointer for the probe.

use super::views::Shown;

/// Zoom and pan, in texture coordinates: the visible part of the texture.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct ZoomPan {
    /// 1 shows the whole texture; 2 half of it, twice as large.
    pub zoom: f32,
    /// The centre of the visible part, in texture coordinates (0…1).
    pub centre: [f32; 2],
}

impl Default for ZoomPan {
    fn default() -> Self {
        Self { zoom: 1.0, centre: [0.5, 0.5] }
    }
}

impl ZoomPan {
    /// The visible rectangle of the texture in texture coordinates.
    pub(crate) fn uv_rect(&self) -> egui::Rect {
        let half = 0.5 / self.zoom.max(1.0);
        egui::Rect::from_min_max(
            egui::pos2(self.centre[0] - half, self.centre[1] - half),
            egui::pos2(self.centre[0] + half, self.centre[1] + half),
        )
    }
}

/// What happened in an image view this frame.
pub(crate) struct ImageResponse {
    pub response: egui::Response,
    /// The texel under the pointer, if it hovers the image.
    pub hovered_texel: Option<(u32, u32)>,
}

/// The largest size with `aspect` that fits in `available`; a texture of a
/// few rows (the keyboard's 3, a sound's 2) has each row at least
/// `MIN_ROW_POINTS` tall, as far as `available` allows, or a row would be a
/// line too thin to see or hover.
pub fn fit(available: egui::Vec2, size: (u32, u32)) -> egui::Vec2 {
    let aspect = size.0 as f32 / size.1.max(1) as f32;
    let width = available.x.min(available.y * aspect).max(16.0);
    let height = if size.1 <= FEW_ROWS {
        (width / aspect).max(size.1 as f32 * MIN_ROW_POINTS).min(available.y.max(width / aspect))
    } else {
        width / aspect
    };
    egui::vec2(width, height)
}

/// Up to this many rows a texture is shown with rows of `MIN_ROW_POINTS`.
const FEW_ROWS: u32 = 16;
const MIN_ROW_POINTS: f32 = 12.0;

/// Shows `shown` at `display_size`, with `zoom_pan` (changed by the wheel
/// and by dragging when `navigable`). `label` names it for screen readers.
pub(crate) fn image_view(
    ui: &mut egui::Ui,
    shown: Shown,
    display_size: egui::Vec2,
    zoom_pan: &mut ZoomPan,
    navigable: bool,
    label: &str,
) -> ImageResponse {
    let (rect, response) = ui.allocate_exact_size(display_size, egui::Sense::click_and_drag());
    let label = label.to_string();
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, &label));
    if navigable && response.hovered() {
        let scroll = ui.input(|input| input.smooth_scroll_delta.y);
        if scroll != 0.0 {
            zoom_pan.zoom = (zoom_pan.zoom * (scroll / 200.0).exp()).clamp(1.0, 256.0);
        }
    }
    if navigable && response.dragged_by(egui::PointerButton::Primary) {
        let delta = response.drag_delta() / rect.size() / zoom_pan.zoom;
        zoom_pan.centre[0] -= delta.x;
        zoom_pan.centre[1] -= delta.y;
    }
    let half = 0.5 / zoom_pan.zoom;
    zoom_pan.centre = zoom_pan.centre.map(|c| c.clamp(half, 1.0 - half));
    let uv = zoom_pan.uv_rect();
    ui.painter().image(shown.id, rect, uv, egui::Color32::WHITE);
    let hovered_texel = response.hover_pos().map(|pointer| {
        let local = (pointer - rect.min) / rect.size();
        let u = uv.min.x + local.x * uv.width();
        let v = uv.min.y + local.y * uv.height();
        let x = ((u * shown.size.0 as f32).floor() as i64).clamp(0, i64::from(shown.size.0) - 1) as u32;
        let y = ((v * shown.size.1 as f32).floor() as i64).clamp(0, i64::from(shown.size.1) - 1) as u32;
        (x, y)
    });
    ImageResponse { response, hovered_texel }
}
