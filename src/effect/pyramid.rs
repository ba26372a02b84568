//! The pyramid methods' chains for a size and three σ: how deep the
//! pyramid goes, the level weights fitted in f64 so that the weighted chain
//! approximates the three weighted Gaussians, and the passes that run it.
//! The fit is a least-squares one over the responses to scattered
//! highlights (small Gaussians at every sub-texel phase), so it does not
//! depend on the image.

use std::collections::{BTreeMap, HashMap};
use std::sync::{Arc, LazyLock, Mutex, PoisonError};

use super::filter;
use crate::preset::{PassDesc, scaled_size};
use crate::reference::{Image64, PyramidKernel, bilinear_resample, pyramid_bloom, pyramid_downs, tent_downsample};
use crate::shader::ParamValue;

/// The smallest level side worth a pass: below it a level is a few texels
/// of nearly uniform colour, and a further level adds nothing but a pass.
pub const MIN_LEVEL_TEXELS: u32 = 4;

/// Whether a level `halvings` below full resolution is coarse enough for
/// `sigma_max` (full-resolution pixels): its texels span σ. The pyramid goes
/// one level past it to carry the widest Gaussian's tail.
fn deep_enough(halvings: u32, sigma_max: f64) -> bool {
    f64::from(1u32 << halvings.min(30)) >= sigma_max
}

/// The scale of level `level` (1 = the first downsample) of a chain whose
/// bright pass is `bright_halvings` halvings below full resolution.
pub(super) fn level_scale(bright_halvings: u32, level: usize) -> f32 {
    0.5f32.powi((bright_halvings + level as u32) as i32)
}

/// The sizes of levels 1, 2, … (each half the one before, as the preset's
/// `scale` rounds them, below a bright pass `bright_halvings` halvings down),
/// down to where a level is a few texels or deep enough for `sigma_max`; at
/// least two levels.
pub fn level_sizes((width, height): (u32, u32), sigma_max: f64, bright_halvings: u32) -> Vec<(u32, u32)> {
    let mut sizes = Vec::new();
    for level in 1..=24 {
        let size = scaled_size((width, height), level_scale(bright_halvings, level));
        let coarse_enough = deep_enough(bright_halvings + level as u32 - 1, sigma_max);
        if sizes.len() >= 2 && (size.0.min(size.1) < MIN_LEVEL_TEXELS || coarse_enough) {
            break;
        }
        sizes.push(size);
    }
    sizes
}

/// Fitted level weights and how well they fit.
#[derive(Clone, Debug, PartialEq)]
pub struct PyramidFit {
    /// Halvings from full resolution to the bright pass the chain starts from
    /// (0, or 1 for a chain starting from the bright pass's tent halving, `half`).
    pub bright_halvings: u32,
    pub sizes: Vec<(u32, u32)>,
    pub weights: Vec<f64>,
    /// Relative RMS error of the fitted chain against the target on the impulses.
    pub rel_rms: f64,
}

/// Where a fit's impulses are placed: the output itself where it is small,
/// else a square cut of it wide enough for the widest Gaussian's reach and
/// a grid of impulses, its side a multiple of the coarsest level's texel so
/// that every level halves it exactly, as the output's own levels (nearly)
/// do. The chain is the same everywhere, so its fit is the same on a cut
/// as on the whole, and costs a fraction (a tenth at 4K).
struct FitCanvas {
    size: (u32, u32),
    /// Per axis, whether the canvas is a cut (exact halvings) or the output's own side.
    cut: (bool, bool),
}

/// The impulses' room inside a cut, besides the Gaussian's reach on both sides.
const CUT_ROOM: u32 = 384;

impl FitCanvas {
    fn new(size: (u32, u32), sigma_max: f64, halvings: u32) -> Self {
        let step = 1u32 << halvings.min(16);
        let wanted = ((12.0 * sigma_max).ceil() as u32 + CUT_ROOM).div_ceil(step) * step;
        let side = |full: u32| if wanted < full { (wanted, true) } else { (full, false) };
        let ((width, cut_x), (height, cut_y)) = (side(size.0), side(size.1));
        Self { size: (width, height), cut: (cut_x, cut_y) }
    }

    /// The size on the canvas of the level `level` below a bright pass
    /// `bright_halvings` halvings down (level 0: the bright pass).
    fn level(&self, full: (u32, u32), bright_halvings: u32, level: usize) -> (u32, u32) {
        let real = scaled_size(full, level_scale(bright_halvings, level));
        let halvings = bright_halvings + level as u32;
        let axis = |cut: bool, canvas: u32, real: u32| if cut { (canvas >> halvings).max(1) } else { real };
        (axis(self.cut.0, self.size.0, real.0), axis(self.cut.1, self.size.1, real.1))
    }
}

/// The σ of the highlights the fit is made on, in pixels at 1080p (scaled
/// with the height). Fitted on single-texel impulses, the weights served the
/// finest detail of the response, which pictures do not have: with σ = 2, 8
/// and 64 px at 1080p the pyramid missed its 2 % at 720p (4.4 %, dual
/// 3.9 %) and the CoD pyramid at 4K (2.5 %). Measured on the bench's image
/// for 0, 1, 2, 4, 6, 9 and 12 px, 12 is the first that keeps every size
/// within its bound (see the note on issue #13).
const HIGHLIGHT_SIGMA: f64 = 12.0;

/// A deterministic scatter of unit impulses (red channel), one per cell of
/// a grid, at pseudo-random positions inside, kept `margin` pixels from the
/// edges. Their reaches overlap, as highlights in a picture do.
fn impulses((width, height): (u32, u32), margin: u32) -> Vec<(u32, u32)> {
    let cell = (width.min(height) / 6).clamp(4, 96);
    let mut state: u64 = 0x9e37_79b9_7f4a_7c15;
    let mut next = |limit: u32| {
        state = state.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        ((state >> 33) % u64::from(limit.max(1))) as u32
    };
    let mut points = Vec::new();
    let (inner_w, inner_h) = (width.saturating_sub(2 * margin), height.saturating_sub(2 * margin));
    for cell_y in 0..(inner_h / cell).max(1) {
        for cell_x in 0..(inner_w / cell).max(1) {
            let x = (margin + cell_x * cell + next(cell)).min(width - 1);
            let y = (margin + cell_y * cell + next(cell)).min(height - 1);
            points.push((x, y));
        }
    }
    points
}

/// One level of the target for `points`: a unit, normalised discrete
/// Gaussian of `sigma` around each impulse, cut at 6σ.
fn target_response(size: (u32, u32), points: &[(u32, u32)], sigma: f64) -> Vec<f64> {
    let mut target = vec![0.0; size.0 as usize * size.1 as usize];
    let radius = (6.0 * sigma).ceil() as i64;
    let kernel: Vec<f64> = if sigma <= 1e-3 {
        vec![1.0]
    } else {
        (-radius..=radius).map(|k| (-(k * k) as f64 / (2.0 * sigma * sigma)).exp()).collect()
    };
    let radius = (kernel.len() as i64 - 1) / 2;
    let total: f64 = kernel.iter().sum();
    for &(px, py) in points {
        for (dy, wy) in (-radius..=radius).zip(&kernel) {
            let y = i64::from(py) + dy;
            if y < 0 || y >= i64::from(size.1) {
                continue;
            }
            for (dx, wx) in (-radius..=radius).zip(&kernel) {
                let x = i64::from(px) + dx;
                if x < 0 || x >= i64::from(size.0) {
                    continue;
                }
                target[y as usize * size.0 as usize + x as usize] += wx * wy / (total * total);
            }
        }
    }
    target
}

/// The non-negative x that minimises xᵀ `gram` x − 2 `rhs`ᵀ x (least squares
/// from its normal equations), by coordinate descent: a negative level weight
/// would subtract a ring of darkness around every highlight.
fn non_negative_least_squares(gram: &[Vec<f64>], rhs: &[f64]) -> Vec<f64> {
    let mut x = vec![0.0; rhs.len()];
    for _ in 0..10_000 {
        let mut change: f64 = 0.0;
        for i in 0..x.len() {
            let others: f64 = (0..x.len()).filter(|&j| j != i).map(|j| gram[i][j] * x[j]).sum();
            let next = ((rhs[i] - others) / gram[i][i]).max(0.0);
            change = change.max((next - x[i]).abs());
            x[i] = next;
        }
        if change < 1e-12 {
            break;
        }
    }
    x
}

/// What a fit needs of a chain at one size and three σ, whatever the
/// levels' weights: the products of the chain levels' responses with each
/// other and with each target level. Worth caching: it costs a pyramid of
/// the whole image per level, the weights' solve next to nothing.
#[derive(Debug)]
struct FitBasis {
    sizes: Vec<(u32, u32)>,
    /// Chain level × chain level.
    gram: Vec<Vec<f64>>,
    /// Per target level, its product with each chain level.
    rhs: [Vec<f64>; 3],
    /// Target level × target level.
    targets: [[f64; 3]; 3],
}

fn basis(kernel: PyramidKernel, size: (u32, u32), sigmas: [f64; 3], bright_halvings: u32) -> FitBasis {
    let sigma_max = sigmas.iter().copied().fold(0.0, f64::max);
    let sizes = level_sizes(size, sigma_max, bright_halvings);
    let canvas = FitCanvas::new(size, sigma_max, sizes.len() as u32 + bright_halvings);
    let margin = ((6.0 * sigma_max).ceil() as u32).min(canvas.size.0.min(canvas.size.1) / 4);
    let points = impulses(canvas.size, margin);
    // Highlights, not single texels: each a small Gaussian, and the target
    // each level's Gaussian of it (σ's add in quadrature).
    let highlight = HIGHLIGHT_SIGMA * f64::from(size.1) / 1080.0;
    let mut image = Image64::new(canvas.size.0, canvas.size.1);
    for (texel, value) in image.texels.iter_mut().zip(target_response(canvas.size, &points, highlight)) {
        *texel = [value, 0.0, 0.0, 1.0];
    }
    let targets = sigmas.map(|sigma| target_response(canvas.size, &points, sigma.hypot(highlight)));
    let bright = tent_downsample(&image, canvas.level(size, bright_halvings, 0));
    let chain_sizes: Vec<(u32, u32)> =
        (1..=sizes.len()).map(|level| canvas.level(size, bright_halvings, level)).collect();
    let downs = pyramid_downs(&bright, kernel, &chain_sizes, false);
    let size = canvas.size;
    // The chain is linear in its weights: each level's response with weight 1 alone.
    let responses: Vec<Vec<f64>> = (0..sizes.len())
        .map(|level| {
            let mut unit = vec![0.0; sizes.len()];
            unit[level] = 1.0;
            // Upsampled to the full size as the final pass samples it.
            let bloom = bilinear_resample(&pyramid_bloom(&downs, kernel, &unit), size);
            bloom.texels.iter().map(|texel| texel[0]).collect()
        })
        .collect();
    let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
    let gram = responses.iter().map(|a| responses.iter().map(|b| dot(a, b)).collect()).collect();
    let rhs = std::array::from_fn(|k| responses.iter().map(|a| dot(a, &targets[k])).collect());
    let targets = std::array::from_fn(|i| std::array::from_fn(|j| dot(&targets[i], &targets[j])));
    FitBasis { sizes, gram, rhs, targets }
}

type BasisKey = (PyramidKernel, (u32, u32), [u64; 3], u32);

/// Fits made so far, by (kernel, size, σ, bright pass's halvings): a size
/// or σ seen before costs nothing the second time.
static BASES: LazyLock<Mutex<HashMap<BasisKey, Arc<FitBasis>>>> = LazyLock::new(Default::default);

/// Most fits kept; beyond it the cache starts again (a σ drag visits many).
const MAX_CACHED_FITS: usize = 256;

fn cached_basis(kernel: PyramidKernel, size: (u32, u32), sigmas: [f64; 3], bright_halvings: u32) -> Arc<FitBasis> {
    let key = (kernel, size, sigmas.map(f64::to_bits), bright_halvings);
    if let Some(found) = BASES.lock().unwrap_or_else(PoisonError::into_inner).get(&key) {
        return Arc::clone(found);
    }
    let made = Arc::new(basis(kernel, size, sigmas, bright_halvings));
    let mut bases = BASES.lock().unwrap_or_else(PoisonError::into_inner);
    if bases.len() >= MAX_CACHED_FITS {
        bases.clear();
    }
    bases.insert(key, Arc::clone(&made));
    made
}

/// The level weights that make the pyramid of `kernel` at `size` closest
/// (non-negative least squares) to the three Gaussians of `sigmas`
/// (full-resolution pixels) weighted by `weights`, its chain starting from
/// a bright pass `bright_halvings` halvings below full resolution
/// (its tent halving, tent_down.wgsl).
pub fn fit_pyramid(
    kernel: PyramidKernel,
    size: (u32, u32),
    sigmas: [f64; 3],
    weights: [f64; 3],
    bright_halvings: u32,
) -> PyramidFit {
    let basis = cached_basis(kernel, size, sigmas, bright_halvings);
    let rhs: Vec<f64> =
        (0..basis.sizes.len()).map(|level| (0..3).map(|k| weights[k] * basis.rhs[k][level]).sum()).collect();
    let level_weights = non_negative_least_squares(&basis.gram, &rhs);
    let target: f64 = (0..3)
        .flat_map(|i| (0..3).map(move |j| (i, j)))
        .map(|(i, j)| weights[i] * weights[j] * basis.targets[i][j])
        .sum();
    let fitted: f64 = (0..level_weights.len())
        .flat_map(|i| (0..level_weights.len()).map(move |j| (i, j)))
        .map(|(i, j)| level_weights[i] * level_weights[j] * basis.gram[i][j])
        .sum();
    let cross: f64 = level_weights.iter().zip(&rhs).map(|(w, r)| w * r).sum();
    let rel_rms = if target > 0.0 { ((fitted - 2.0 * cross + target).max(0.0) / target).sqrt() } else { 0.0 };
    // A coarsest level the fit gives no weight adds passes and nothing else.
    let (mut sizes, mut level_weights) = (basis.sizes.clone(), level_weights);
    while sizes.len() > 2 && level_weights.last().is_some_and(|&weight| weight < 1e-9) {
        sizes.pop();
        level_weights.pop();
    }
    PyramidFit { bright_halvings, sizes, weights: level_weights, rel_rms }
}

/// The shaders of a kernel's downsample and upsample passes.
fn shaders(kernel: PyramidKernel) -> (&'static str, &'static str) {
    match kernel {
        PyramidKernel::CallOfDuty => ("pyramid_down.wgsl", "pyramid_up.wgsl"),
        PyramidKernel::Dual => ("dual_down.wgsl", "dual_up.wgsl"),
    }
}

/// The passes of the chain from the pass `bright`: `down1`…`downN`, then
/// `up{N−1}`…`up1` carrying the weighted levels back up (each name made
/// by `name`); `up1` is what the final pass adds.
pub(super) fn chain_passes(
    kernel: PyramidKernel,
    fit: &PyramidFit,
    karis: bool,
    bright: &str,
    name: impl Fn(&str) -> String,
) -> Vec<PassDesc> {
    let (down_shader, up_shader) = shaders(kernel);
    let levels = fit.sizes.len();
    let scale = |level: usize| level_scale(fit.bright_halvings, level);
    let down = |level: usize| name(&format!("down{level}"));
    let up = |level: usize| name(&format!("up{level}"));
    let mut passes = Vec::new();
    for level in 1..=levels {
        let source = if level == 1 { bright.to_string() } else { down(level - 1) };
        let mut params = BTreeMap::new();
        if kernel == PyramidKernel::CallOfDuty {
            params.insert("karis".to_string(), ParamValue::Number(f64::from(u8::from(karis && level == 1))));
        }
        passes.push(filter(down(level), down_shader, vec![source], params, scale(level)));
    }
    for level in (1..levels).rev() {
        let coarse = if level + 1 == levels { down(levels) } else { up(level + 1) };
        let coarse_weight = if level + 1 == levels { fit.weights[levels - 1] } else { 1.0 };
        let params = BTreeMap::from([
            ("coarse_weight".to_string(), ParamValue::Number(coarse_weight)),
            ("fine_weight".to_string(), ParamValue::Number(fit.weights[level - 1])),
        ]);
        passes.push(filter(up(level), up_shader, vec![coarse, down(level)], params, scale(level)));
    }
    passes
}

/// Where the chain's bright pass sits for `sigmas` (full-resolution pixels):
/// as many halvings as keep the chain's finest level (one below the bright
/// pass, where the upsamples end) at texels no wider than the narrowest σ.
/// At most one: the bright pass's tent reaches four texels, a halving.
/// At 1080p (σ = 4 px) that is one — the bright pass at half size, the chain
/// ending at a quarter; at 720p (σ = 2.7 px) none.
pub fn halvings_for(sigmas: [f64; 3]) -> u32 {
    u32::from(sigmas.iter().all(|&sigma| sigma >= 4.0))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_bright_pass_moves_to_half_size_where_the_narrowest_sigma_allows() {
        assert_eq!(halvings_for([4.0, 12.0, 36.0]), 1, "1080p");
        assert_eq!(halvings_for([8.0 / 3.0, 8.0, 24.0]), 0, "720p");
        assert_eq!(halvings_for([64.0; 3]), 1, "the bright pass's tent halves once, no more");
        assert_eq!(halvings_for([f64::NAN; 3]), 0);
    }

    #[test]
    fn the_pyramid_stops_at_a_few_texels_and_where_sigma_is_covered() {
        // 1080p, σ up to 36 px: down to 1/64 (texels of 64 px ≥ 36), one past 1/32.
        let sizes = level_sizes((1920, 1080), 36.0, 0);
        assert_eq!(sizes.last(), Some(&(30, 17)), "{sizes:?}");
        // A small image stops where a level would be under four texels a side.
        let small = level_sizes((64, 48), 1000.0, 0);
        assert!(small.iter().all(|&(w, h)| w.min(h) >= MIN_LEVEL_TEXELS), "{small:?}");
        assert_eq!(small.last(), Some(&(8, 6)));
        // Never fewer than two levels, however small.
        assert_eq!(level_sizes((1, 1), 4.0, 0).len(), 2);
    }
}
