//! The post passes in f64: the bright pass, the seed's box blur (emulating
//! the bilinear taps exactly as the GPU samples them, so it measures the
//! shader and not a different filter), the Gaussian blur, and the combine.

use super::Image64;

/// `smoothstep(low, high, x)`, and a step at `low` where the edges meet or
/// cross — brightpass.wgsl's definition of the case WGSL leaves undefined.
pub fn smoothstep_or_step(low: f64, high: f64, x: f64) -> f64 {
    if low >= high {
        return if x >= low { 1.0 } else { 0.0 };
    }
    let t = ((x - low) / (high - low)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The seed's bright pass: smoothstep(threshold, 1, c) per colour channel,
/// with brightpass.wgsl's guard: a NaN channel counts as 0, alpha is held in 0…1.
pub fn bright_pass(source: &Image64, threshold: f64) -> Image64 {
    let clean = |x: f64| if x.is_nan() { 0.0 } else { x };
    source.map(|_, _, [r, g, b, a]| {
        let ramp = |x: f64| smoothstep_or_step(threshold, 1.0, clean(x));
        [ramp(r), ramp(g), ramp(b), clean(a).clamp(0.0, 1.0)]
    })
}

/// `source` at `size`, one bilinear tap at each texel centre: what a pass
/// sampling its input with a linear sampler sees (a 2×2 box at half the size).
pub fn bilinear_resample(source: &Image64, (width, height): (u32, u32)) -> Image64 {
    if (source.width, source.height) == (width, height) {
        return source.clone();
    }
    Image64::new(width, height).map(|x, y, _| {
        source.sample_bilinear((f64::from(x) + 0.5) / f64::from(width), (f64::from(y) + 0.5) / f64::from(height))
    })
}

/// lib/tent.wgsl's weights along one axis for the output texel whose centre
/// is at `at` input texels: the first of four texels, and their weights.
fn tent_axis(at: f64, ratio: f64) -> (i64, [f64; 4]) {
    let first = at.floor() - 1.0;
    let weights: [f64; 4] = std::array::from_fn(|k| (1.0 - (first + k as f64 - at).abs() / ratio).max(0.0));
    let total: f64 = weights.iter().sum();
    (first as i64, weights.map(|weight| weight / total))
}

/// tent_down.wgsl: `source` at `size`, at
/// most half as large, each output texel the 4 × 4 input texels around it
/// under a tent one output texel wide each side, mirrored past the edge. At
/// the same size it is `source` itself.
pub fn tent_downsample(source: &Image64, (width, height): (u32, u32)) -> Image64 {
    if (source.width, source.height) == (width, height) {
        return source.clone();
    }
    let (scale_x, scale_y) = (f64::from(source.width) / f64::from(width), f64::from(source.height) / f64::from(height));
    let (ratio_x, ratio_y) = (scale_x.clamp(1.0, 2.0), scale_y.clamp(1.0, 2.0));
    Image64::new(width, height).map(|x, y, _| {
        let (first_x, weights_x) = tent_axis((f64::from(x) + 0.5) * scale_x - 0.5, ratio_x);
        let (first_y, weights_y) = tent_axis((f64::from(y) + 0.5) * scale_y - 0.5, ratio_y);
        source.weighted_4x4_mirrored((first_x, first_y), weights_x, weights_y)
    })
}

/// The seed's blur: 13 bilinear taps at (i − 6) × 0.1 × sample_distance in
/// texture coordinates along one axis, averaged.
pub fn box_blur(source: &Image64, sample_distance: f64, horizontal: bool) -> Image64 {
    let (width, height) = (f64::from(source.width), f64::from(source.height));
    source.map(|x, y, _| {
        let (u, v) = ((f64::from(x) + 0.5) / width, (f64::from(y) + 0.5) / height);
        let mut sum = [0.0; 4];
        for i in 0..13 {
            let offset = sample_distance * f64::from(i - 6) * 0.1;
            let tap =
                if horizontal { source.sample_bilinear(u + offset, v) } else { source.sample_bilinear(u, v + offset) };
            for (total, value) in sum.iter_mut().zip(tap) {
                *total += value;
            }
        }
        sum.map(|s| s / 13.0)
    })
}

/// A one-axis Gaussian of `sigma` texels, the image mirrored past its edges, weights
/// normalised, the kernel cut at `radius` texels either side. σ ≤ 1e-3 is
/// the identity, as in blur_gaussian.wgsl.
pub fn gaussian_blur(source: &Image64, sigma: f64, horizontal: bool, radius: i64) -> Image64 {
    if sigma <= 1e-3 {
        return source.clone();
    }
    let weights: Vec<f64> = (-radius..=radius).map(|k| (-(k * k) as f64 / (2.0 * sigma * sigma)).exp()).collect();
    let total: f64 = weights.iter().sum();
    source.map_parallel(|x, y, _| {
        let mut sum = [0.0; 4];
        for (k, weight) in (-radius..=radius).zip(&weights) {
            let tap = if horizontal {
                source.load_mirrored(i64::from(x) + k, i64::from(y))
            } else {
                source.load_mirrored(i64::from(x), i64::from(y) + k)
            };
            for (total, value) in sum.iter_mut().zip(tap) {
                *total += weight * value;
            }
        }
        sum.map(|s| s / total)
    })
}

/// The separable 2D Gaussian of `sigma` texels, its kernel cut at `cut_sigmas` × σ.
pub fn gaussian_blur_2d(source: &Image64, sigma: f64, cut_sigmas: f64) -> Image64 {
    let radius = (cut_sigmas * sigma).ceil() as i64;
    gaussian_blur(&gaussian_blur(source, sigma, true, radius), sigma, false, radius)
}

/// original + intensity × Σ weight_k × blur_k, alpha from the original. A
/// level smaller than the original is sampled bilinearly at the original's
/// texel centres, as combine.wgsl's sampler does (for equal sizes that is
/// the texel itself).
pub fn combine(original: &Image64, blurs: &[&Image64], intensity: f64, weights: &[f64]) -> Image64 {
    combine_levels(original, blurs, intensity, weights, false)
}

/// combine_cubic.wgsl: `combine` with the first level upsampled by the cubic
/// B-spline (`Image64::sample_bspline_mirrored`).
pub fn combine_cubic(original: &Image64, blurs: &[&Image64], intensity: f64, weights: &[f64]) -> Image64 {
    combine_levels(original, blurs, intensity, weights, true)
}

fn combine_levels(original: &Image64, blurs: &[&Image64], intensity: f64, weights: &[f64], cubic: bool) -> Image64 {
    let (width, height) = (f64::from(original.width), f64::from(original.height));
    original.map(|x, y, texel| {
        let (u, v) = ((f64::from(x) + 0.5) / width, (f64::from(y) + 0.5) / height);
        let mut out = texel;
        for (level, (blur, weight)) in blurs.iter().zip(weights).enumerate() {
            let blurred =
                if cubic && level == 0 { blur.sample_bspline_mirrored(u, v) } else { blur.sample_bilinear(u, v) };
            for (value, level) in out[..3].iter_mut().zip(&blurred[..3]) {
                *value += intensity * weight * level;
            }
        }
        out
    })
}

/// blur_gaussian_linear.wgsl: the Gaussian of `sigma` texels cut at ⌈4σ⌉,
/// with taps k and k + 1 merged into one bilinear tap at their weighted
/// mean offset, each tap's coordinate mirrored into the image.
pub fn gaussian_blur_linear(source: &Image64, sigma: f64, horizontal: bool) -> Image64 {
    if sigma <= 1e-3 {
        return source.clone();
    }
    let radius = (4.0 * sigma).ceil() as i64;
    let weight = |k: i64| (-(k * k) as f64 / (2.0 * sigma * sigma)).exp();
    let mut taps = vec![(0.0, 1.0)];
    for k in (1..=radius).step_by(2) {
        let (near, far) = (weight(k), if k < radius { weight(k + 1) } else { 0.0 });
        let offset = (k as f64 * near + (k + 1) as f64 * far) / (near + far);
        taps.push((offset, near + far));
        taps.push((-offset, near + far));
    }
    let total: f64 = taps.iter().map(|(_, w)| w).sum();
    let (width, height) = (f64::from(source.width), f64::from(source.height));
    source.map(|x, y, _| {
        let (u, v) = ((f64::from(x) + 0.5) / width, (f64::from(y) + 0.5) / height);
        let mut sum = [0.0; 4];
        for (offset, weight) in &taps {
            let tap = if horizontal {
                source.sample_bilinear_mirrored(u + offset / width, v)
            } else {
                source.sample_bilinear_mirrored(u, v + offset / height)
            };
            for (total, value) in sum.iter_mut().zip(tap) {
                *total += weight * value;
            }
        }
        sum.map(|s| s / total)
    })
}

/// blur_gaussian.wgsl's σ in texels with `resampled`, on a level `factor`
/// times smaller: what the tent halvings ((f² − 1)/4: ¾ input texel² each)
/// and the upsample contribute comes off the variance of `sigma`
/// (full-resolution pixels) — bilinear (2f² + 1)/12 over its phases, or
/// with `cubic` the B-spline's f²/3 (lib/tent.wgsl's `level_sigma`).
pub fn mip_sigma(sigma: f64, factor: f64, cubic: bool) -> f64 {
    let upsample = if cubic { factor * factor / 3.0 } else { (2.0 * factor * factor + 1.0) / 12.0 };
    let variance = sigma * sigma - (factor * factor - 1.0) / 4.0 - upsample;
    variance.max(0.0).sqrt() / factor
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_threshold_edge_case_is_a_step() {
        assert_eq!(smoothstep_or_step(1.0, 1.0, 0.999), 0.0);
        assert_eq!(smoothstep_or_step(1.0, 1.0, 1.0), 1.0);
        assert_eq!(smoothstep_or_step(0.5, 1.0, 0.75), 0.5);
    }

    #[test]
    fn blurs_keep_a_constant_image_constant() {
        let mut image = Image64::new(9, 7);
        image.texels.iter_mut().for_each(|t| *t = [0.25, 0.5, 1.0, 1.0]);
        for blurred in [box_blur(&image, 0.3, true), gaussian_blur_2d(&image, 2.0, 4.0)] {
            for texel in &blurred.texels {
                for (value, expected) in texel.iter().zip(image.texels[0]) {
                    assert!((value - expected).abs() < 1e-12);
                }
            }
        }
    }
}
