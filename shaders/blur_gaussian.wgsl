// A true separable Gaussian blur along one axis: one textureLoad per texel,
// the picture mirrored past its edge (lib/edges.wgsl), weights exp(-k²/2σ²) normalised to sum to 1, the kernel cut
// at 4σ (the tail beyond holds 6e-5 of the weight). σ is given in pixels of
// the full-resolution output, so a half-resolution pass blurs the same amount;
// on a downsampled level (`resampled`) the resampling's own blur comes off σ,
// which is how the gaussian-mip variant (bloom-mip.ron) blurs its levels.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::edges
#import shaderlab::frame
#import shaderlab::tent

struct Params {
    /// Standard deviation in full-resolution pixels; 0 copies the input.
    /// @range(0, 64) @default(4)
    sigma: f32,
    /// 1 blurs along x, 0 along y.
    /// @range(0, 1) @default(1)
    horizontal: u32,
    /// 1 when the pass runs on a level made by tent halvings (tent_down.wgsl)
    /// that the final pass upsamples: their own blur is taken off σ (lib/tent.wgsl).
    /// @range(0, 1) @default(0)
    resampled: u32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(source));
    let centre = clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - 1);
    let horizontal = params.horizontal != 0u;
    let axis = select(vec2<i32>(0, 1), vec2<i32>(1, 0), horizontal);
    // Full-resolution pixels per texel of this pass's input.
    let factor = select(frame.output_resolution.y / f32(size.y), frame.output_resolution.x / f32(size.x), horizontal);
    let sigma = level_sigma(params.sigma, factor, params.resampled);
    // A vanishing σ is the identity, not a division by zero.
    if !(sigma > 1e-3) {
        return textureLoad(source, centre, 0);
    }
    // Taps beyond the edge read the picture mirrored (lib/edges.wgsl).
    let radius = min(i32(ceil(4.0 * sigma)), max(size.x, size.y));
    let falloff = -0.5 / (sigma * sigma);
    var sum = vec4<f32>(0.0);
    var weight_sum = 0.0;
    for (var k = -radius; k <= radius; k++) {
        let weight = exp(falloff * f32(k * k));
        let tap = mirrored_texel(centre + k * axis, size);
        sum += weight * textureLoad(source, tap, 0);
        weight_sum += weight;
    }
    // weight_sum >= 1: the centre tap alone weighs exp(0).
    return sum / weight_sum;
}
