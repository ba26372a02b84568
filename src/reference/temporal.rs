//! The feedback example's accumulation (shaders/accumulate.wgsl) in f64:
//! this frame blended with the previous one, the previous one sanitised as
//! the shader does (NaN to 0, held in ±65504).

use super::Image64;

/// mix(current, sanitised(previous), history), texel by texel.
pub fn accumulate(current: &Image64, previous: &Image64, history: f64) -> Image64 {
    current.map(|x, y, now| {
        let before = previous.load(i64::from(x), i64::from(y));
        std::array::from_fn(|channel| {
            let kept = if before[channel].is_nan() { 0.0 } else { before[channel].clamp(-65504.0, 65504.0) };
            now[channel] * (1.0 - history) + kept * history
        })
    })
}
