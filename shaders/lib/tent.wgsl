// The tent a downsample to half size (or a little less) weighs its input
// with: per axis a tent one output texel wide each side, so each input texel
// is spread over the output texels around it as a bilinear splat — at
// exactly half, weights 1, 3, 3, 1 (÷ 8) over four texels. Unlike a 2×2
// mean, it keeps where a lone bright texel lies inside its block: the
// weighted centre of every input texel stays where it was, so a Gaussian
// blurred from the smaller copy is centred where the exact one is
// (tent_down.wgsl; the blurs' `resampled` takes its blur off σ).
// `#import shaderlab::tent`.

// The weights of the four input texels from floor(at) − 1 on, along an
// axis whose output texel centre is at `at` (in input texels, centres at
// integers), summing to 1, under a tent `ratio` input texels wide each
// side: the input's size over the output's, held to 1…2 (four taps reach no
// further; under 1 it is bilinear).
fn tent_axis(at: f32, ratio: f32) -> vec4<f32> {
    let first = floor(at) - 1.0;
    let distance = vec4<f32>(first, first + 1.0, first + 2.0, first + 3.0) - at;
    let weights = max(vec4<f32>(0.0), 1.0 - abs(distance) / clamp(ratio, 1.0, 2.0));
    return weights / (weights.x + weights.y + weights.z + weights.w);
}

// The blur (pixels², at full resolution) of a level `factor` times smaller
// than full size made by tent halvings and upsampled to full size: each
// halving adds ¾ of its input texel², (f² − 1)/4 in all, and the upsample
// (2f² + 1)/12 over its phases if bilinear, f²/3 at every phase if a cubic
// B-spline (lib/bspline.wgsl; reference::mip_sigma). A Gaussian blurred on
// the level takes it off its own variance.
fn resampling_variance(factor: f32, cubic: bool) -> f32 {
    let upsample = select((2.0 * factor * factor + 1.0) / 12.0, factor * factor / 3.0, cubic);
    return (factor * factor - 1.0) / 4.0 + upsample;
}

// A Gaussian blur's σ in texels of a level `factor` times smaller than full
// size, for `sigma` full-resolution pixels; with `resampled` 1 (a level of
// tent halvings the final pass upsamples bilinearly) or 2 (by the B-spline)
// that blur comes off first.
fn level_sigma(sigma: f32, factor: f32, resampled: u32) -> f32 {
    var variance = max(sigma, 0.0) * max(sigma, 0.0);
    if resampled != 0u {
        variance -= resampling_variance(factor, resampled == 2u);
    }
    return sqrt(max(variance, 0.0)) / factor;
}
