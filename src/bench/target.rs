//! The exact target every variant approximates: three Gaussian levels of the
//! bright pass, σ = 4, 12 and 36 pixels at 1080p (scaled with the height),
//! with clamp-to-edge, computed in f64 with the kernel cut at 6σ.

use crate::reference::{Image64, bright_pass, gaussian_blur_2d};

/// The bright pass's threshold in every bloom preset.
pub const THRESHOLD: f64 = 0.8;

/// σ of the three levels in pixels of an image `height` pixels tall.
pub fn level_sigmas(height: u32) -> [f64; 3] {
    [4.0, 12.0, 36.0].map(|sigma| sigma * f64::from(height) / 1080.0)
}

/// The target's levels and their sum, the bloom term.
pub struct BloomTarget {
    pub levels: [Image64; 3],
    pub bloom: Image64,
}

impl BloomTarget {
    /// The target for `original`.
    pub fn new(original: &Image64) -> Self {
        let bright = bright_pass(original, THRESHOLD);
        let sigmas = level_sigmas(original.height);
        let levels = sigmas.map(|sigma| gaussian_blur_2d(&bright, sigma, 6.0));
        let bloom = levels[0].map(|x, y, texel| {
            let index = (y * original.width + x) as usize;
            let mut sum = texel;
            for level in &levels[1..] {
                for (total, value) in sum.iter_mut().zip(level.texels[index]).take(3) {
                    *total += value;
                }
            }
            sum
        });
        Self { levels, bloom }
    }
}
