// The pyramid bloom's upsample (Jimenez, SIGGRAPH 2014): the coarser level
// through a 3×3 tent of bilinear taps one coarse texel apart, plus this
// level with its weight. Carried up the chain, the result is a weighted sum
// of every level; the weights are fitted to the bloom's three Gaussians
// (src/bench/pyramid.rs).
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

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
    return textureSampleLevel(coarse, coarse_sampler, uv + vec2<f32>(dx, dy) * texel, 0.0);
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = 1.0 / vec2<f32>(textureDimensions(coarse));
    let corners = tap(uv, texel, -1.0, -1.0) + tap(uv, texel, 1.0, -1.0) + tap(uv, texel, -1.0, 1.0)
        + tap(uv, texel, 1.0, 1.0);
    let edges = tap(uv, texel, 0.0, -1.0) + tap(uv, texel, -1.0, 0.0) + tap(uv, texel, 1.0, 0.0)
        + tap(uv, texel, 0.0, 1.0);
    let tent = (corners + 2.0 * edges + 4.0 * tap(uv, texel, 0.0, 0.0)) / 16.0;
    // This level has the target's size: its texel, not a filtered sample.
    let size = vec2<i32>(textureDimensions(fine));
    let here = textureLoad(fine, clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - 1), 0);
    return params.coarse_weight * tent + params.fine_weight * here;
}
