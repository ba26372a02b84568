// What the pyramid blooms' upsamples share (pyramid_up.wgsl, dual_up.wgsl):
// their parameters and bindings, and the weighted sum of the coarser level,
// filtered up by the importing file's `coarse_kernel`, and this level's own
// texel. An upsample shader imports this module and gives only its kernel:
//
//     fn coarse_kernel(uv: vec2<f32>, texel: vec2<f32>) -> vec4<f32>
//
// built from `tap(uv, texel, dx, dy)`, a bilinear tap of the coarser level
// (dx, dy) of its texels away. The kernel is compiled into each shader, so
// sharing this costs no branch.

#import shaderlab::edges
#import shaderlab::guards

struct Params {
    /// Weight of the coarser input (1 inside the chain; the coarsest level's
    /// own weight on the first step up).
    /// @range(0, 4) @default(1)
    coarse_weight: f32,
    /// Weight of this level.
    /// @range(0, 4) @default(1)
    fine_weight: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var coarse: texture_2d<f32>;
@group(2) @binding(1) var coarse_sampler: sampler;
@group(2) @binding(2) var fine: texture_2d<f32>;
@group(2) @binding(3) var fine_sampler: sampler;

fn tap(uv: vec2<f32>, texel: vec2<f32>, dx: f32, dy: f32) -> vec4<f32> {
    return textureSampleLevel(coarse, coarse_sampler, mirrored_uv(uv + vec2<f32>(dx, dy) * texel), 0.0);
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = 1.0 / vec2<f32>(textureDimensions(coarse));
    let upsampled = coarse_kernel(uv, texel);
    // This level has the target's size: its texel, not a filtered sample.
    let here = texel_under(fine, uv);
    return params.coarse_weight * upsampled + params.fine_weight * here;
}
