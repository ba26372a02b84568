// The pyramid bloom's upsample (Jimenez, SIGGRAPH 2014): the coarser level
// through a 3×3 tent of bilinear taps one coarse texel apart, plus this
// level with its weight. Carried up the chain, the result is a weighted sum
// of every level; the weights are fitted to the bloom's three Gaussians
// (src/bench/pyramid.rs). The parameters, bindings and weighted sum are
// lib/weighted_upsample.wgsl's.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::weighted_upsample

fn coarse_kernel(uv: vec2<f32>, texel: vec2<f32>) -> vec4<f32> {
    let corners = tap(uv, texel, -1.0, -1.0) + tap(uv, texel, 1.0, -1.0) + tap(uv, texel, -1.0, 1.0)
        + tap(uv, texel, 1.0, 1.0);
    let edges = tap(uv, texel, 0.0, -1.0) + tap(uv, texel, -1.0, 0.0) + tap(uv, texel, 1.0, 0.0)
        + tap(uv, texel, 0.0, 1.0);
    return (corners + 2.0 * edges + 4.0 * tap(uv, texel, 0.0, 0.0)) / 16.0;
}
