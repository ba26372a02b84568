//! The exact target every variant approximates: the bloom node's look —
//! three Gaussian levels of the bright pass, by default σ = 4, 12 and 36
//! pixels at 1080p (scaled with the height), each with its weight, the sum
//! times the intensity — the picture mirrored past its edges, computed in f64 with the
//! kernel cut at 6σ; and a node's error against it on one picture (the
//! benchmark's, or the editor's on request).

use super::{BloomSettings, DEFAULT_SIGMA};
use crate::gpu::TextureData;
use crate::reference::{ErrorStats, Image64, bright_pass, compare, gaussian_blur_2d};

/// σ of the three default levels in pixels of an image `height` pixels tall.
pub fn level_sigmas(height: u32) -> [f64; 3] {
    DEFAULT_SIGMA.map(|fraction| fraction * f64::from(height))
}

/// The target's levels and their weighted sum, the bloom term.
pub struct BloomTarget {
    pub levels: [Image64; 3],
    pub bloom: Image64,
}

impl BloomTarget {
    /// The target for `original` and the node's `settings` (the method aside).
    pub fn new(original: &Image64, settings: &BloomSettings) -> Self {
        let bright = bright_pass(original, settings.threshold);
        let sigmas = settings.sigma_pixels(original.height);
        let levels = sigmas.map(|sigma| gaussian_blur_2d(&bright, sigma, 6.0));
        let bloom = levels[0].map(|x, y, _| {
            let index = (y * original.width + x) as usize;
            let mut sum = [0.0, 0.0, 0.0, 1.0];
            for (level, weight) in levels.iter().zip(settings.weights) {
                for (total, value) in sum.iter_mut().zip(level.texels[index]).take(3) {
                    *total += settings.intensity * weight * value;
                }
            }
            sum
        });
        Self { levels, bloom }
    }
}

/// The error of a node's `output` over `original` — what it added, the
/// bloom term — against a target's `bloom`; the three sizes agree.
pub fn bloom_term_error(original: &TextureData, output: &TextureData, bloom: &Image64) -> ErrorStats {
    let added = Image64::from(output).map(|x, y, texel| {
        let base = original.texel(x, y).map(f64::from);
        [texel[0] - base[0], texel[1] - base[1], texel[2] - base[2], 1.0]
    });
    compare(&added, bloom, |_, _| true)
}
