//! The passes a bloom node generates for the size it runs at: a bright
//! pass (`NODE-bright`), the levels its method makes, and the final pass
//! (named as the node) adding input + intensity × the weighted levels.
//! Every number here follows the size: σ in pixels is the node's fraction
//! of the height, a pyramid's depth and weights are fitted for it, a mip
//! level sits where its σ spans two texels (three from a quarter down).

use std::collections::BTreeMap;

use super::bloom::{BLOOM, BloomMethod, BloomSettings};
use super::pyramid::{chain_passes, fit_pyramid, halvings_for, level_scale};
use super::{EffectError, compute, filter, part_name, single_input};
use crate::preset::{LiveTiles, PassDesc};
use crate::reference::PyramidKernel;
use crate::shader::ParamValue;

/// Standard deviation of the seed's 13-tap box in units of its spacing:
/// 13 even taps have variance (13² − 1)/12 = 14 spacings².
const SEED_BOX_SIGMA_PER_SPACING: f64 = 3.741_657_386_773_941_3;

/// The seed's tap spacing in texture coordinates per unit of `sample_distance`.
const SEED_TAP_SPACING: f64 = 0.1;

/// σ (pixels) below which a pyramid method blurs a level exactly, by
/// kernel: the chain ends at half resolution, whose texels are two pixels
/// wide. Measured (`bench --size 320x180 --size 640x360`): the dual chain
/// fits a 1.3 px level worse than the exact blur does (1.75 % against
/// 0.61 % at 640×360) and a 2 px one too (2.8 % against 1.1 % at 320×180);
/// the pyramid's tent fits 1.3 px better alone (1.2 % against 2.1 %).
fn exact_below_pixels(kernel: PyramidKernel) -> f64 {
    match kernel {
        PyramidKernel::Dual => 2.5,
        PyramidKernel::CallOfDuty => 1.0,
    }
}

/// The narrowest σ (pixels) a pyramid's chain makes from a half-size bright
/// pass: its finest level is then a quarter of the size, texels 4 px wide.
const HALF_SIZE_CHAIN_PIXELS: f64 = 4.0;

/// The fewest texels a mip level's σ may span at half size, and a quarter
/// size or smaller: below it the level's grid shows. A lone texel's level
/// at its worst phase, in f64 (`tools/lone_texel_model.py`: tent halvings,
/// the exact Gaussian, the bilinear upsample), is 0.57 % off at half size
/// with 2 texels, and 1.1 % at a quarter or an eighth with 2, 0.45–0.51 %
/// with 3; the bloom term's bound is 0.5 %.
const MIP_TEXELS_PER_SIGMA: [f64; 2] = [2.0, 3.0];

/// The texels per σ under which a gaussian-mip level at half size is
/// upsampled by a cubic B-spline (combine_cubic.wgsl: four bilinear taps at
/// full size) instead of bilinearly. A lone texel's level is 0.57 % off at 2
/// texels with bilinear and 0.40 % with the B-spline, and 0.28 % at 2.5
/// with bilinear (`tools/lone_texel_model.py`). The four taps cost the
/// final pass about half its time again, so only one level takes them.
const CUBIC_BELOW_TEXELS: f64 = 2.5;

fn number(value: f64) -> ParamValue {
    ParamValue::Number(value)
}

fn flag(on: bool) -> ParamValue {
    ParamValue::Number(f64::from(u8::from(on)))
}

/// The seed's `sample_distance` per level: the one whose cascade (each level
/// blurring the one before) has the asked σ vertically — a box of spacing
/// 0.1 × sample_distance × height pixels has σ = √14 of those spacings, and
/// variances add. Independent of the size: the seed's offsets are in
/// texture coordinates, so its look is the same at every size (horizontally
/// its pixels are width/height wider, as the seed's are).
pub(crate) fn seed_sample_distances(sigma: [f64; 3]) -> [f64; 3] {
    let mut before = 0.0;
    sigma.map(|fraction| {
        let added = (fraction * fraction - before * before).max(0.0).sqrt();
        before = fraction.max(before);
        added / (SEED_TAP_SPACING * SEED_BOX_SIGMA_PER_SPACING)
    })
}

/// How many times smaller than the full size gaussian-mip blurs a level of
/// `sigma` pixels: the largest power of two at which σ still spans
/// `MIP_TEXELS_PER_SIGMA` texels, keeping the level at least four texels a side.
pub(crate) fn mip_factor(sigma: f64, size: (u32, u32)) -> u32 {
    let mut factor = 1u32;
    loop {
        let next = factor * 2;
        let texels = MIP_TEXELS_PER_SIGMA[usize::from(next > 2)];
        if sigma / f64::from(next) < texels || size.0.min(size.1) / next < 4 {
            return factor;
        }
        factor = next;
    }
}

/// What the passes of one node are made from.
struct Node<'a> {
    node: &'a PassDesc,
    input: String,
    settings: BloomSettings,
    size: (u32, u32),
    /// σ of the three levels in pixels.
    sigmas: [f64; 3],
    /// The level (0-based) the final pass upsamples by the cubic B-spline:
    /// the first gaussian-mip level under `CUBIC_BELOW_TEXELS` at half size.
    cubic: Option<usize>,
    passes: Vec<PassDesc>,
    /// How far (in pixels, across and down) each gaussian-mip pass made so
    /// far reads the bright pass, through the passes between.
    reach: BTreeMap<String, [f64; 2]>,
}

impl Node<'_> {
    fn name(&self, part: &str) -> String {
        part_name(&self.node.name, part)
    }

    /// The bright pass at full size and, with `halvings` 1, its tent halving
    /// `half` (the ramp first, then the mean: the ramp of a mean would let a
    /// lone HDR texel light its whole block); returns the last of them.
    fn bright(&mut self, halvings: u32) -> String {
        let name = self.name("bright");
        let params = BTreeMap::from([("threshold".to_string(), number(self.settings.threshold))]);
        self.passes.push(filter(name.clone(), "brightpass.wgsl", vec![self.input.clone()], params, 1.0));
        if halvings == 0 {
            return name;
        }
        let half = self.name("half");
        let scale = level_scale(halvings, 0);
        self.passes.push(filter(half.clone(), "tent_down.wgsl", vec![name], BTreeMap::new(), scale));
        half
    }

    /// A separable pair `blur<level>_h`, `blur<level>` of `shader` over
    /// `source`, each with `params` and its axis; returns the vertical one.
    fn blur_pair(
        &mut self,
        level: usize,
        shader: &str,
        source: String,
        params: &BTreeMap<String, ParamValue>,
        scale: f32,
    ) -> String {
        let (horizontal, vertical) = (self.name(&format!("blur{level}_h")), self.name(&format!("blur{level}")));
        let axis = |on: bool| {
            let mut params = params.clone();
            params.insert("horizontal".to_string(), flag(on));
            params
        };
        self.passes.push(filter(horizontal.clone(), shader, vec![source], axis(true), scale));
        self.passes.push(filter(vertical.clone(), shader, vec![horizontal], axis(false), scale));
        vertical
    }

    /// The three levels of a method that has them as passes; returns them.
    fn separate_levels(&mut self) -> Vec<String> {
        let method = self.settings.method;
        let bright = self.bright(0);
        let distances = seed_sample_distances(self.settings.sigma);
        let mut levels = Vec::new();
        for level in 1..=3 {
            let sigma = self.sigmas[level - 1];
            let sigma_params = BTreeMap::from([("sigma".to_string(), number(sigma))]);
            let made = match method {
                BloomMethod::Seed => {
                    // Each level blurs the one before: the seed's "small kernel applied multiple times".
                    let source = levels.last().cloned().unwrap_or_else(|| bright.clone());
                    let params = BTreeMap::from([("sample_distance".to_string(), number(distances[level - 1]))]);
                    let vertical = self.blur_pair(level, "blur_box.wgsl", source.clone(), &params, 1.0);
                    // Its taps reach 0.6 × sample_distance of the texture across (and down), and a
                    // bilinear tap a texel more (two, to spare).
                    let along = |extent: u32| (0.6 * distances[level - 1] * f64::from(extent)).ceil() + 2.0;
                    let (width, height) = self.size;
                    self.on_live_tiles_of_pair(&bright, (level, &source, &vertical), [along(width), along(height)]);
                    vertical
                }
                BloomMethod::GaussianCompute => {
                    let (horizontal, vertical) =
                        (self.name(&format!("blur{level}_h")), self.name(&format!("blur{level}")));
                    let rows = compute(
                        horizontal.clone(),
                        "blur_gaussian_rows.wgsl",
                        vec![bright.clone()],
                        sigma_params.clone(),
                        1.0,
                    );
                    let columns =
                        compute(vertical.clone(), "blur_gaussian_columns.wgsl", vec![horizontal], sigma_params, 1.0);
                    self.passes.extend([rows, columns]);
                    vertical
                }
                BloomMethod::GaussianMip => self.mip_level(level, &bright),
                _ => {
                    let shader = match method {
                        BloomMethod::GaussianLinear => "blur_gaussian_linear.wgsl",
                        _ => "blur_gaussian.wgsl",
                    };
                    let vertical = self.blur_pair(level, shader, bright.clone(), &sigma_params, 1.0);
                    // Both shaders' taps reach ceil(4σ) texels, and a bilinear one a texel more (two, to spare).
                    let along = (4.0 * sigma).ceil() + 2.0;
                    self.on_live_tiles_of_pair(&bright, (level, &bright, &vertical), [along, along]);
                    vertical
                }
            };
            levels.push(made);
        }
        levels
    }

    /// A gaussian-mip level: `bright` halved by tents (`down1`, `down2`, …,
    /// shared by the levels) to where σ spans `MIP_TEXELS_PER_SIGMA` texels,
    /// blurred there with bilinear pairs of taps, the halvings' and the
    /// upsample's own blur taken off σ (the B-spline's, for one level under
    /// `CUBIC_BELOW_TEXELS` at half size).
    fn mip_level(&mut self, level: usize, bright: &str) -> String {
        let sigma = self.sigmas[level - 1];
        let factor = mip_factor(sigma, self.size);
        let mut source = bright.to_string();
        for step in 1..=factor.trailing_zeros() {
            let name = self.name(&format!("down{step}"));
            if !self.passes.iter().any(|pass| pass.name == name) {
                let scale = level_scale(0, step as usize);
                self.passes.push(filter(name.clone(), "tent_down.wgsl", vec![source.clone()], BTreeMap::new(), scale));
                // Its tents and their bilinear taps read within 3 texels of its input (4, to spare).
                let texels = 4.0 * f64::from(1u32 << (step - 1));
                self.on_live_tiles(bright, &name, &source, [texels, texels]);
            }
            source = name;
        }
        let cubic = factor == 2 && sigma / 2.0 < CUBIC_BELOW_TEXELS && self.cubic.is_none();
        if cubic {
            self.cubic = Some(level - 1);
        }
        let resampled = if cubic { 2.0 } else { f64::from(u8::from(factor > 1)) };
        let params =
            BTreeMap::from([("sigma".to_string(), number(sigma)), ("resampled".to_string(), number(resampled))]);
        let vertical = self.blur_pair(level, "blur_gaussian_linear.wgsl", source.clone(), &params, 1.0 / factor as f32);
        // The shader's taps reach ceil(4σ) texels of the level, σ in its texels at most σ / factor
        // (`level_sigma`), and a bilinear tap one texel more (two, to spare).
        let texels = f64::from(factor);
        let along = ((4.0 * sigma / texels).ceil() + 2.0) * texels;
        self.on_live_tiles_of_pair(bright, (level, &source, &vertical), [along, along]);
        vertical
    }

    /// Draws level `level`'s separable pair over `source` (its vertical
    /// half `vertical`) on the live tiles of `bright`, the horizontal half
    /// reading `reach[0]` pixels across, the vertical one `reach[1]` down.
    fn on_live_tiles_of_pair(&mut self, bright: &str, (level, source, vertical): (usize, &str, &str), reach: [f64; 2]) {
        let horizontal = self.name(&format!("blur{level}_h"));
        self.on_live_tiles(bright, &horizontal, source, [reach[0], 0.0]);
        self.on_live_tiles(bright, vertical, &horizontal, [0.0, reach[1]]);
    }

    /// Draws the pass called `name`, which reads `source` within `added`
    /// pixels, on the live tiles of `bright` (where the node asks for them).
    fn on_live_tiles(&mut self, bright: &str, name: &str, source: &str, added: [f64; 2]) {
        let before = self.reach.get(source).copied().unwrap_or([0.0; 2]);
        let reach = [before[0] + added[0], before[1] + added[1]];
        self.reach.insert(name.to_string(), reach);
        if !self.settings.live_tiles {
            return;
        }
        if let Some(pass) = self.passes.iter_mut().find(|pass| pass.name == name) {
            // A pixel more, for the rounding of the tiles' edges in f32.
            let reach = reach.map(|pixels| (pixels + 1.0) as f32);
            pass.live_tiles = Some(LiveTiles { of: bright.to_string(), reach });
        }
    }

    /// A pyramid method's passes: the levels too narrow for its chain blurred
    /// exactly, the chain fitted to the others. Returns what the final pass
    /// adds and, where more than the chain, their weights.
    fn pyramid(&mut self, kernel: PyramidKernel) -> (Vec<String>, Option<Vec<f64>>) {
        let narrow = |sigma: f64| sigma < exact_below_pixels(kernel);
        let any_narrow = self.sigmas.iter().any(|&sigma| narrow(sigma));
        // The dual filter, with no level too narrow for half resolution, runs
        // its bright pass there; a level its chain could not make from it (σ
        // under 4 px) is blurred exactly at half resolution instead. Measured
        // (`bench --size 1280x720`): 0.61 % against 1.6 % for the chain from a
        // full-size bright pass, at the same cost; the pyramid's tent chain
        // fits worse so (2.3 % against 1.3 %) and keeps its full-size bright pass.
        // Where a level is too narrow even for that (small images, small σ),
        // the bright pass stays at full size and every level under 4 px is
        // blurred exactly there: with σ 2, 8, 64 px at 1080p that took 640×360
        // from 4.6 % to 1.7 % (dual) and from 5.3 % to 0.71 % (pyramid).
        let half_size = !any_narrow && kernel == PyramidKernel::Dual;
        let exact_here = |sigma: f64| {
            if half_size || any_narrow { sigma < HALF_SIZE_CHAIN_PIXELS } else { narrow(sigma) }
        };
        let exact: Vec<usize> = (0..3).filter(|&level| exact_here(self.sigmas[level])).collect();
        let widest = self.sigmas[2];
        let chain_sigmas = self.sigmas.map(|sigma| if exact_here(sigma) { widest } else { sigma });
        let mut chain_weights = self.settings.weights;
        for &level in &exact {
            chain_weights[level] = 0.0;
        }
        let halvings = if half_size || !any_narrow { halvings_for(chain_sigmas) } else { 0 };
        let bright = self.bright(halvings);
        let mut levels = Vec::new();
        let mut weights = Vec::new();
        for &level in &exact {
            let mut params = BTreeMap::from([("sigma".to_string(), number(self.sigmas[level]))]);
            // At half size the tent's and the upsample's own blur come off σ, as gaussian-mip's do.
            params.insert("resampled".to_string(), flag(halvings > 0));
            let scale = level_scale(halvings, 0);
            levels.push(self.blur_pair(level + 1, "blur_gaussian.wgsl", bright.clone(), &params, scale));
            weights.push(self.settings.weights[level]);
        }
        if exact.len() < 3 {
            let fit = fit_pyramid(kernel, self.size, chain_sigmas, chain_weights, halvings);
            let node = self.node.name.clone();
            let karis = kernel == PyramidKernel::CallOfDuty;
            self.passes.extend(chain_passes(kernel, &fit, karis, &bright, |part| part_name(&node, part)));
            levels.push(self.name("up1"));
            weights.push(1.0);
        }
        if exact.is_empty() {
            return (levels, None);
        }
        // combine.wgsl takes three levels: the last one repeated with weight 0 fills a place left.
        while levels.len() < 3 {
            levels.push(levels[levels.len() - 1].clone());
            weights.push(0.0);
        }
        (levels, Some(weights))
    }
}

/// The passes of bloom node `node` at output size `size`.
pub(super) fn passes(node: &PassDesc, size: (u32, u32)) -> Result<Vec<PassDesc>, EffectError> {
    let input = single_input(node, BLOOM)?.to_string();
    let settings = BloomSettings::from_params(&node.params).map_err(|reason| EffectError::node(&node.name, reason))?;
    if node.scale != 1.0 {
        return Err(EffectError::node(
            &node.name,
            format!("a bloom node has its preset's size (scale 1, not {}); it blooms an input of any size", node.scale),
        ));
    }
    let sigmas = settings.sigma_pixels(size.1);
    let mut made = Node {
        node,
        input: input.clone(),
        settings,
        size,
        sigmas,
        cubic: None,
        passes: Vec::new(),
        reach: BTreeMap::new(),
    };
    let (mut levels, mut weights) = match made.settings.method {
        BloomMethod::Pyramid => made.pyramid(PyramidKernel::CallOfDuty),
        BloomMethod::Dual => made.pyramid(PyramidKernel::Dual),
        _ => {
            let levels = made.separate_levels();
            (levels, Some(made.settings.weights.to_vec()))
        }
    };
    // The cubic level is the final pass's first input: the sum's order is free.
    let combine = match (made.cubic, weights.as_mut()) {
        (Some(level), Some(weights)) => {
            levels.swap(0, level);
            weights.swap(0, level);
            "combine_cubic.wgsl"
        }
        _ => "combine.wgsl",
    };
    let intensity = ("intensity".to_string(), number(made.settings.intensity));
    let inputs: Vec<String> = std::iter::once(input).chain(levels).collect();
    let mut output = match weights {
        Some(weights) => {
            let params = BTreeMap::from([intensity, ("weights".to_string(), ParamValue::Vector(weights))]);
            filter(node.name.clone(), combine, inputs, params, 1.0)
        }
        None => filter(node.name.clone(), "bloom_add.wgsl", inputs, BTreeMap::from([intensity]), 1.0),
    };
    output.format = node.format;
    let mut passes = made.passes;
    passes.push(output);
    for pass in &mut passes {
        pass.enabled = node.enabled;
    }
    Ok(passes)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_seed_distances_give_the_default_sigma() {
        // The default σ (4, 12, 36 px at 1080p) asks for about the seed's own first distance, 0.01.
        let distances = seed_sample_distances(super::super::DEFAULT_SIGMA);
        assert!((distances[0] - 0.0099).abs() < 1e-4, "{distances:?}");
        assert!(distances[1] > distances[0] && distances[2] > distances[1], "{distances:?}");
    }

    #[test]
    fn a_mip_level_is_where_sigma_spans_two_texels_at_half_size_and_three_below() {
        let size = (1280, 720);
        // 720p's σ: 2.7 px stays at full size, 8 px at half (4 texels; 2 at a quarter), 24 px at an eighth (3).
        assert_eq!([8.0 / 3.0, 8.0, 24.0].map(|sigma| mip_factor(sigma, size)), [1, 2, 8]);
        // 1080p's 4 px at half size (2 texels).
        assert_eq!(mip_factor(4.0, (1920, 1080)), 2);
        assert_eq!(mip_factor(0.5, size), 1, "too narrow to downsample");
        assert_eq!(mip_factor(1000.0, (64, 32)), 8, "a level keeps four texels a side");
    }

    /// The gaussian-mip node's passes at `size` with σ of `sigma` fractions of the height.
    fn mip_node(size: (u32, u32), sigma: [f64; 3]) -> Vec<PassDesc> {
        let params = BTreeMap::from([
            ("method".to_string(), ParamValue::Name("gaussian-mip".to_string())),
            ("sigma".to_string(), ParamValue::Vector(sigma.to_vec())),
        ]);
        let node = PassDesc {
            effect: Some(BLOOM.to_string()),
            inputs: vec!["original".to_string()],
            params,
            ..PassDesc::named(BLOOM)
        };
        passes(&node, size).expect("builds")
    }

    #[test]
    fn a_narrow_half_size_level_is_the_cubic_final_pass_first_input() {
        let final_pass = |passes: &[PassDesc]| passes.last().cloned().expect("a final pass");
        // 1080p's 4 px level: 2 texels at half size.
        let default = final_pass(&mip_node((1920, 1080), super::super::DEFAULT_SIGMA));
        assert_eq!(default.filter.as_deref(), Some("combine_cubic.wgsl"));
        assert_eq!(default.inputs[1], "bloom-blur1");
        // The same level second: it moves to the front, its weight with it.
        let fractions = super::super::DEFAULT_SIGMA;
        let swapped = final_pass(&mip_node((1920, 1080), [fractions[1], fractions[0], fractions[2]]));
        assert_eq!(swapped.inputs[1..], ["bloom-blur2", "bloom-blur1", "bloom-blur3"]);
        // 720p: the narrowest level is at full size, the next spans 4 texels at half: bilinear.
        assert_eq!(final_pass(&mip_node((1280, 720), fractions)).filter.as_deref(), Some("combine.wgsl"));
    }
}
