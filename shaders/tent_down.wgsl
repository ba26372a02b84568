// A tent downsample to half size (lib/tent.wgsl): each input texel spread
// over the output texels around it as a bilinear splat. The 4 × 4 texels'
// weights are a product of two per axis, and each neighbouring pair of
// them is one bilinear tap at their weighted mean, so four taps read it.
// The first halving below a bloom's bright pass (`NODE-half`, from which a
// pyramid's chain starts) and gaussian-mip's steps down to each level:
// a 2×2 mean would move a lone texel to its block's centre, and that shift
// is most of a box level's error.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::edges
#import shaderlab::frame
#import shaderlab::tent

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

// The bilinear tap at `at` (input texels, centres at integers), mirrored past the edge.
fn tap(at: vec2<f32>, size: vec2<f32>) -> vec4<f32> {
    return textureSampleLevel(source, source_sampler, mirrored_uv((at + 0.5) / size), 0.0);
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = vec2<f32>(textureDimensions(source));
    let at = uv * size - 0.5;
    let ratio = size / frame.resolution;
    let weights_x = tent_axis(at.x, ratio.x);
    let weights_y = tent_axis(at.y, ratio.y);
    let first = floor(at) - 1.0;
    // Each axis's first pair and its second, a tap apiece (a pair weighing 0 reads its first texel).
    let near = max(vec2<f32>(weights_x.x + weights_x.y, weights_y.x + weights_y.y), vec2<f32>(1e-20));
    let far = max(vec2<f32>(weights_x.z + weights_x.w, weights_y.z + weights_y.w), vec2<f32>(1e-20));
    let near_at = first + vec2<f32>(weights_x.y, weights_y.y) / near;
    let far_at = first + 2.0 + vec2<f32>(weights_x.w, weights_y.w) / far;
    return near.x * near.y * tap(near_at, size) + far.x * near.y * tap(vec2<f32>(far_at.x, near_at.y), size)
        + near.x * far.y * tap(vec2<f32>(near_at.x, far_at.y), size) + far.x * far.y * tap(far_at, size);
}
