//! The compute example's vignette (shaders/vignette.wgsl) in f64: each texel
//! darkened by 1 − strength × d², d its distance from the centre in uv,
//! scaled so that the corners are at 1.

use super::Image64;

/// `original` through the vignette of `strength`; alpha is kept.
pub fn vignette(original: &Image64, strength: f64) -> Image64 {
    let (width, height) = (f64::from(original.width), f64::from(original.height));
    original.map(|x, y, texel| {
        let (u, v) = ((f64::from(x) + 0.5) / width - 0.5, (f64::from(y) + 0.5) / height - 0.5);
        let d_squared = 2.0 * (u * u + v * v);
        let factor = 1.0 - strength * d_squared;
        [texel[0] * factor, texel[1] * factor, texel[2] * factor, texel[3]]
    })
}
