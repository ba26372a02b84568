//! A view's histogram, after RenderDoc's range control: the counts of R, G
//! and B (after the view's exposure) over the data's range, linear or log,
//! with the view's black and white points as two handles dragged on it, and
//! an auto-fit that sets them to the smallest and largest value shown.

use crate::gpu::TextureData;

use crate::app::display::DisplaySettings;

/// Bars across the range.
const BINS: usize = 128;

/// The counts of one texture's channels.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Histogram {
    /// The smallest and largest finite RGB value, after exposure.
    pub min: f32,
    pub max: f32,
    /// Per channel (R, G, B), `BINS` counts over `min … max`.
    pub counts: [Vec<u32>; 3],
}

impl Histogram {
    /// The histogram of `data`'s RGB values times 2^`exposure`; NaN and ±∞ are left out.
    pub fn of(data: &TextureData, exposure: f32) -> Self {
        let scale = exposure.exp2();
        let finite = || data.texels.iter().flat_map(|texel| texel[..3].iter().map(move |value| value * scale));
        let (min, max) = finite()
            .filter(|value| value.is_finite())
            .fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), value| (lo.min(value), hi.max(value)));
        let (min, max) = if min <= max { (min, max) } else { (0.0, 0.0) };
        let width = (max - min).max(f32::MIN_POSITIVE);
        let mut counts = [vec![0u32; BINS], vec![0u32; BINS], vec![0u32; BINS]];
        for texel in &data.texels {
            for (channel, value) in texel[..3].iter().map(|value| value * scale).enumerate() {
                if value.is_finite() {
                    let bin = (((value - min) / width) * BINS as f32).floor() as usize;
                    counts[channel][bin.min(BINS - 1)] += 1;
                }
            }
        }
        Self { min, max, counts }
    }

    /// Sets the black and white points to the range of the values shown.
    pub fn fit(&self, settings: &mut DisplaySettings) {
        settings.black = self.min;
        settings.white = if self.max > self.min { self.max } else { self.min + 1.0 };
    }
}

/// Draws `histogram` with the black and white handles of `settings`, which
/// a drag moves. Returns true when they moved.
pub(crate) fn histogram_ui(
    ui: &mut egui::Ui,
    histogram: &Histogram,
    settings: &mut DisplaySettings,
    log: bool,
) -> bool {
    let (rect, response) = ui.allocate_exact_size(egui::vec2(260.0, 90.0), egui::Sense::click_and_drag());
    response.widget_info(|| egui::WidgetInfo::labeled(egui::Role::Image, true, "histogram"));
    let painter = ui.painter_at(rect);
    painter.rect_filled(rect, 2.0, egui::Color32::from_gray(24));
    // The axis covers the data and both handles, so neither can leave it.
    let lo = histogram.min.min(settings.black);
    let hi = histogram.max.max(settings.white).max(lo + f32::MIN_POSITIVE);
    let x_of = |value: f32| rect.left() + (value - lo) / (hi - lo) * rect.width();
    let value_at = |x: f32| lo + (x - rect.left()) / rect.width() * (hi - lo);
    let height = |count: u32| if log { (count as f32 + 1.0).ln() } else { count as f32 };
    let tallest = histogram.counts.iter().flatten().map(|&count| height(count)).fold(1.0f32, f32::max);
    let colours = [
        egui::Color32::from_rgb(230, 80, 80),
        egui::Color32::from_rgb(80, 200, 90),
        egui::Color32::from_rgb(90, 130, 240),
    ];
    let bin_width = (histogram.max - histogram.min) / BINS as f32;
    for (counts, colour) in histogram.counts.iter().zip(colours) {
        let points: Vec<egui::Pos2> = counts
            .iter()
            .enumerate()
            .map(|(bin, &count)| {
                let x = x_of(histogram.min + (bin as f32 + 0.5) * bin_width);
                egui::pos2(x, rect.bottom() - height(count) / tallest * (rect.height() - 4.0))
            })
            .collect();
        painter.add(egui::Shape::line(points, egui::Stroke::new(1.0, colour)));
    }
    for (value, label) in [(settings.black, "black"), (settings.white, "white")] {
        let x = x_of(value);
        painter.vline(x, rect.y_range(), egui::Stroke::new(2.0, egui::Color32::WHITE));
        painter.text(
            egui::pos2(x + 2.0, rect.top() + 2.0),
            egui::Align2::LEFT_TOP,
            label,
            egui::FontId::proportional(10.0),
            egui::Color32::WHITE,
        );
    }
    let Some(pointer) = response.interact_pointer_pos().filter(|_| response.dragged() || response.clicked()) else {
        return false;
    };
    // The handle nearer the pointer follows it; black stays below white.
    let value = value_at(pointer.x);
    if (value - settings.black).abs() <= (value - settings.white).abs() {
        settings.black = value.min(settings.white - f32::EPSILON);
    } else {
        settings.white = value.max(settings.black + f32::EPSILON);
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_histogram_counts_finite_values_and_fits_their_range() {
        let data = TextureData {
            width: 3,
            height: 1,
            texels: vec![[0.0, 0.5, 1.0, 1.0], [2.0, f32::NAN, f32::INFINITY, 1.0], [-1.0, 0.25, 0.75, 0.0]],
        };
        let histogram = Histogram::of(&data, 1.0);
        assert_eq!((histogram.min, histogram.max), (-2.0, 4.0), "after one stop of exposure");
        let counted: u32 = histogram.counts.iter().flatten().sum();
        assert_eq!(counted, 7, "NaN and ∞ are left out");
        let mut settings = DisplaySettings::default();
        histogram.fit(&mut settings);
        assert_eq!((settings.black, settings.white), (-2.0, 4.0));
    }
}
