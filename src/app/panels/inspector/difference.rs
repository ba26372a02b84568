//! The A/B split's difference mode: |B − A| as a heat map, the figures of B
//! against A (max abs, mean abs, relative RMS, PSNR) on the textures' float
//! values as read back, and FLIP on the images as displayed, with its error
//! map. The figures are computed once per frame that changed A or B; FLIP,
//! which takes long on large images, runs on a thread and shows when done,
//! so the UI never waits for it.

use std::sync::mpsc::{Receiver, TryRecvError, channel};

use crate::compare::{Figures, FlipMap, displayed, flip, magma};
use crate::gpu::TextureData;

/// What a difference was computed from: the frame, A's name and B's.
type Key = (u64, String, String);

/// FLIP of the current pair: on its way, or done.
enum FlipState {
    None,
    Running(Receiver<FlipMap>),
    Done { mean: f64, map: egui::TextureHandle },
}

/// The difference of the current A/B pair, and how it is shown.
pub struct Difference {
    key: Option<Key>,
    /// B against A, as computed for the current pair.
    pub figures: Option<Figures>,
    heat: Option<egui::TextureHandle>,
    flip: FlipState,
    /// Show FLIP's error map instead of |B − A|.
    pub show_flip: bool,
}

impl Default for Difference {
    fn default() -> Self {
        Self { key: None, figures: None, heat: None, flip: FlipState::None, show_flip: false }
    }
}

/// Values 0…1 through the magma map, as an egui image.
fn colour_mapped(width: u32, height: u32, values: impl Iterator<Item = f32>) -> egui::ColorImage {
    let lut = magma();
    let pixels = values
        .map(|value| {
            let index = (if value.is_nan() { 1.0 } else { value.clamp(0.0, 1.0) } * 255.0).round() as usize;
            let [r, g, b] = lut[index];
            egui::Color32::from_rgb(r, g, b)
        })
        .collect();
    egui::ColorImage::new([width as usize, height as usize], pixels)
}

/// The largest |B − A| over RGB of each texel.
fn abs_difference(a: &TextureData, b: &TextureData) -> Vec<f32> {
    a.texels
        .iter()
        .zip(&b.texels)
        .map(|(a, b)| (0..3).map(|channel| (b[channel] - a[channel]).abs()).fold(0.0, f32::max))
        .collect()
}

impl Difference {
    /// Recomputes for `a` and `b` if the pair or its frame changed; `fetch`
    /// reads the two textures back only then.
    pub fn update(
        &mut self,
        ctx: &egui::Context,
        key: Key,
        fetch: impl FnOnce() -> Option<(TextureData, TextureData)>,
    ) {
        self.poll_flip(ctx);
        if self.key.as_ref() == Some(&key) {
            return;
        }
        self.key = Some(key);
        self.figures = None;
        self.heat = None;
        self.flip = FlipState::None;
        let Some((a, b)) = fetch() else { return };
        if (a.width, a.height) != (b.width, b.height) {
            return;
        }
        let figures = Figures::of(&a, &b);
        let scale = if figures.max_abs > 0.0 { figures.max_abs as f32 } else { 1.0 };
        let heat = colour_mapped(a.width, a.height, abs_difference(&a, &b).into_iter().map(|value| value / scale));
        self.heat = Some(ctx.load_texture("difference heat map", heat, egui::TextureOptions::NEAREST));
        self.figures = Some(figures);
        let (sender, receiver) = channel();
        let repaint = ctx.clone();
        std::thread::spawn(move || {
            // The receiver may be gone (the pair changed): nothing to deliver then.
            let _ = sender.send(flip(&displayed(&a), &displayed(&b)));
            repaint.request_repaint();
        });
        self.flip = FlipState::Running(receiver);
    }

    fn poll_flip(&mut self, ctx: &egui::Context) {
        let FlipState::Running(receiver) = &self.flip else { return };
        match receiver.try_recv() {
            Ok(map) => {
                let image = colour_mapped(map.width, map.height, map.errors.iter().copied());
                let texture = ctx.load_texture("FLIP error map", image, egui::TextureOptions::NEAREST);
                self.flip = FlipState::Done { mean: map.mean(), map: texture };
            }
            Err(TryRecvError::Empty) => {}
            Err(TryRecvError::Disconnected) => self.flip = FlipState::None,
        }
    }

    /// FLIP's mean for the current pair, once computed.
    pub fn flip_mean(&self) -> Option<f64> {
        match &self.flip {
            FlipState::Done { mean, .. } => Some(*mean),
            _ => None,
        }
    }

    /// The figures' row, and the map to show (the heat map or FLIP's).
    pub fn ui(&mut self, ui: &mut egui::Ui) -> Option<egui::TextureId> {
        let Some(figures) = self.figures else {
            ui.label("A and B differ in size: no difference to show");
            return None;
        };
        ui.horizontal_wrapped(|ui| {
            let psnr = if figures.psnr.is_finite() { format!("{:.2} dB", figures.psnr) } else { "∞".to_string() };
            ui.monospace(format!(
                "max abs {:.6}   mean abs {:.6}   rel RMS {:.6}   PSNR {psnr}",
                figures.max_abs, figures.mean_abs, figures.rel_rms
            ));
            match &self.flip {
                FlipState::Done { mean, .. } => ui.monospace(format!("FLIP {mean:.6}")),
                FlipState::Running(_) => ui.spinner().on_hover_text("FLIP is being computed"),
                FlipState::None => ui.label(""),
            };
            ui.checkbox(&mut self.show_flip, "FLIP error map");
        });
        ui.label(if self.show_flip {
            "FLIP's error map (magma: black none, yellow most)".to_string()
        } else {
            format!("|B − A|, largest over RGB, 0 … {:.4} (magma)", figures.max_abs)
        });
        match (&self.flip, self.show_flip) {
            (FlipState::Done { map, .. }, true) => Some(map.id()),
            _ => self.heat.as_ref().map(egui::TextureHandle::id),
        }
    }
}
