//! The pyramid blooms in f64, tap for tap as their shaders sample: a chain
//! of downsamples from the bright pass, then a chain of upsamples that adds
//! each level with its weight on the way back up. Two kernels: Call of Duty:
//! Advanced Warfare's 13-tap downsample (with the Karis average against
//! fireflies on the first step) and 3×3 tent upsample (pyramid_down.wgsl,
//! pyramid_up.wgsl), and Bjørge's dual filter (dual_down.wgsl, dual_up.wgsl).

use super::Image64;

/// Which downsample and upsample kernels a pyramid uses.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum PyramidKernel {
    /// 13-tap downsample, 3×3 tent upsample (Jimenez, SIGGRAPH 2014).
    CallOfDuty,
    /// 5-tap downsample, 8-tap upsample (Bjørge, SIGGRAPH 2015).
    Dual,
}

/// Luma weights (Rec. 709) of the Karis average.
const LUMA: [f64; 3] = [0.2126, 0.7152, 0.0722];

/// The bilinear sample `dx`, `dy` source texels from the centre of output texel (x, y).
fn tap(source: &Image64, (width, height): (u32, u32), x: u32, y: u32, dx: f64, dy: f64) -> [f64; 4] {
    let u = (f64::from(x) + 0.5) / f64::from(width) + dx / f64::from(source.width);
    let v = (f64::from(y) + 0.5) / f64::from(height) + dy / f64::from(source.height);
    source.sample_bilinear_mirrored(u, v)
}

fn weighted_sum(samples: impl IntoIterator<Item = (f64, [f64; 4])>) -> [f64; 4] {
    let mut sum = [0.0; 4];
    for (weight, sample) in samples {
        for (total, value) in sum.iter_mut().zip(sample) {
            *total += weight * value;
        }
    }
    sum
}

/// pyramid_down.wgsl: the 13-tap downsample to `size`. Five boxes of four
/// taps — the inner one (weight ½) and four overlapping outer ones (⅛ each);
/// with `karis`, each box is weighted by 1 / (1 + its luma) and the sum
/// renormalised, so that a lone very bright texel cannot dominate its level.
pub fn cod_downsample(source: &Image64, size: (u32, u32), karis: bool) -> Image64 {
    Image64::new(size.0, size.1).map(|x, y, _| {
        let at = |dx: f64, dy: f64| tap(source, size, x, y, dx, dy);
        let (a, b, c) = (at(-2.0, -2.0), at(0.0, -2.0), at(2.0, -2.0));
        let (d, e) = (at(-1.0, -1.0), at(1.0, -1.0));
        let (f, g, h) = (at(-2.0, 0.0), at(0.0, 0.0), at(2.0, 0.0));
        let (i, j) = (at(-1.0, 1.0), at(1.0, 1.0));
        let (k, l, m) = (at(-2.0, 2.0), at(0.0, 2.0), at(2.0, 2.0));
        let boxes = [
            (0.5, [d, e, i, j]),
            (0.125, [a, b, f, g]),
            (0.125, [b, c, g, h]),
            (0.125, [f, g, k, l]),
            (0.125, [g, h, l, m]),
        ]
        .map(|(weight, taps)| (weight, weighted_sum(taps.map(|t| (0.25, t)))));
        if !karis {
            return weighted_sum(boxes);
        }
        let weighted = boxes.map(|(weight, colour)| {
            let luma: f64 = colour.iter().zip(LUMA).map(|(c, w)| c * w).sum();
            (weight / (1.0 + luma.max(0.0)), colour)
        });
        let total: f64 = weighted.iter().map(|(weight, _)| weight).sum();
        weighted_sum(weighted).map(|value| value / total)
    })
}

/// pyramid_up.wgsl: `coarse` through a 3×3 tent of bilinear taps one coarse
/// texel apart, times `coarse_weight`, plus `fine` (this level, read texel
/// for texel) times `fine_weight`. The result has `fine`'s size.
pub fn tent_upsample(coarse: &Image64, fine: &Image64, coarse_weight: f64, fine_weight: f64) -> Image64 {
    let size = (fine.width, fine.height);
    fine.map(|x, y, texel| {
        let taps = (-1..=1).flat_map(|dy: i32| {
            (-1..=1).map(move |dx: i32| {
                let weight = f64::from((2 - dx.abs()) * (2 - dy.abs())) / 16.0;
                (weight, tap(coarse, size, x, y, f64::from(dx), f64::from(dy)))
            })
        });
        let taps: Vec<_> = taps.collect();
        weighted_sum([(coarse_weight, weighted_sum(taps)), (fine_weight, texel)])
    })
}

/// dual_down.wgsl: Bjørge's downsample, the centre tap (weight ½) and four
/// diagonal taps one source texel away (⅛ each).
pub fn dual_downsample(source: &Image64, size: (u32, u32)) -> Image64 {
    Image64::new(size.0, size.1).map(|x, y, _| {
        let at = |dx: f64, dy: f64| tap(source, size, x, y, dx, dy);
        weighted_sum([
            (0.5, at(0.0, 0.0)),
            (0.125, at(-1.0, -1.0)),
            (0.125, at(1.0, -1.0)),
            (0.125, at(-1.0, 1.0)),
            (0.125, at(1.0, 1.0)),
        ])
    })
}

/// dual_up.wgsl: Bjørge's upsample of `coarse` — four taps one coarse texel
/// away along the axes (1/12 each) and four diagonal ones half a texel away
/// (2/12 each) — times `coarse_weight`, plus `fine` times `fine_weight`.
pub fn dual_upsample(coarse: &Image64, fine: &Image64, coarse_weight: f64, fine_weight: f64) -> Image64 {
    let size = (fine.width, fine.height);
    fine.map(|x, y, texel| {
        let at = |dx: f64, dy: f64| tap(coarse, size, x, y, dx, dy);
        let axis = 1.0 / 12.0;
        let diagonal = 2.0 / 12.0;
        let upsampled = weighted_sum([
            (axis, at(-1.0, 0.0)),
            (axis, at(1.0, 0.0)),
            (axis, at(0.0, -1.0)),
            (axis, at(0.0, 1.0)),
            (diagonal, at(-0.5, -0.5)),
            (diagonal, at(0.5, -0.5)),
            (diagonal, at(-0.5, 0.5)),
            (diagonal, at(0.5, 0.5)),
        ]);
        weighted_sum([(coarse_weight, upsampled), (fine_weight, texel)])
    })
}

/// The downsample chain from `bright` through `sizes` (level 1 first); Karis
/// average on the first step of the Call of Duty kernel when `karis`.
pub fn pyramid_downs(bright: &Image64, kernel: PyramidKernel, sizes: &[(u32, u32)], karis: bool) -> Vec<Image64> {
    let mut downs: Vec<Image64> = Vec::with_capacity(sizes.len());
    for (level, &size) in sizes.iter().enumerate() {
        let source = downs.last().unwrap_or(bright);
        downs.push(match kernel {
            PyramidKernel::CallOfDuty => cod_downsample(source, size, karis && level == 0),
            PyramidKernel::Dual => dual_downsample(source, size),
        });
    }
    downs
}

/// The upsample chain over `downs` with level weights `weights` (one per
/// level): the result has level 1's size and holds Σ weight_L × level L
/// carried up. With one level it is that level times its weight.
pub fn pyramid_bloom(downs: &[Image64], kernel: PyramidKernel, weights: &[f64]) -> Image64 {
    let upsample = match kernel {
        PyramidKernel::CallOfDuty => tent_upsample,
        PyramidKernel::Dual => dual_upsample,
    };
    let last = downs.len() - 1;
    if last == 0 {
        return downs[0].map(|_, _, texel| texel.map(|value| value * weights[0]));
    }
    let mut up = upsample(&downs[last], &downs[last - 1], weights[last], weights[last - 1]);
    for level in (0..last - 1).rev() {
        up = upsample(&up, &downs[level], 1.0, weights[level]);
    }
    up
}
