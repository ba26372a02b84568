// The Gaussian of blur_gaussian.wgsl with half the taps: neighbouring taps k
// and k + 1 merge into one bilinear tap at their weighted mean offset, since
// linear filtering then returns exactly their weighted sum (D. Rákos,
// "Efficient Gaussian blur with linear sampling", 2010). A tap past the
// edge reads at its coordinate mirrored (lib/edges.wgsl), which keeps the
// pair exact there too: the mirror and the filter commute.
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
    /// 1 when the pass runs on a level made by tent halvings that the final
    /// pass upsamples bilinearly, 2 by a cubic B-spline (combine_cubic.wgsl):
    /// their blur comes off σ (lib/tent.wgsl).
    /// @range(0, 2) @default(0)
    resampled: u32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(source));
    let horizontal = params.horizontal != 0u;
    let axis = select(vec2<f32>(0.0, 1.0), vec2<f32>(1.0, 0.0), horizontal);
    // Full-resolution pixels per texel of this pass's input.
    let factor = select(frame.output_resolution.y / size.y, frame.output_resolution.x / size.x, horizontal);
    let sigma = level_sigma(params.sigma, factor, params.resampled);
    let centre = (floor(uv * size) + 0.5) / size;
    if !(sigma > 1e-3) {
        return textureSampleLevel(source, source_sampler, centre, 0.0);
    }
    let radius = min(i32(ceil(4.0 * sigma)), i32(max(size.x, size.y)));
    let falloff = -0.5 / (sigma * sigma);
    var sum = textureSampleLevel(source, source_sampler, centre, 0.0);
    var weight_sum = 1.0;
    for (var k = 1; k <= radius; k += 2) {
        let near = exp(falloff * f32(k * k));
        let far = select(0.0, exp(falloff * f32((k + 1) * (k + 1))), k + 1 <= radius);
        let weight = near + far;
        let offset = (f32(k) * near + f32(k + 1) * far) / weight;
        let step = offset * axis / size;
        sum += weight * (textureSampleLevel(source, source_sampler, mirrored_uv(centre + step), 0.0)
            + textureSampleLevel(source, source_sampler, mirrored_uv(centre - step), 0.0));
        weight_sum += 2.0 * weight;
    }
    // weight_sum >= 1: the centre tap alone weighs exp(0).
    return sum / weight_sum;
}
