// Bjørge's dual-filter upsample (ARM, SIGGRAPH 2015): the coarser level
// through four bilinear taps one coarse texel away along the axes (1/12
// each) and four diagonal ones half a texel away (2/12 each), plus this
// level with its weight — the same weighted chain as pyramid_up.wgsl, with
// weights fitted to the bloom's three Gaussians (src/bench/pyramid.rs). The
// parameters, bindings and weighted sum are lib/weighted_upsample.wgsl's.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::weighted_upsample

fn coarse_kernel(uv: vec2<f32>, texel: vec2<f32>) -> vec4<f32> {
    let axes = tap(uv, texel, -1.0, 0.0) + tap(uv, texel, 1.0, 0.0) + tap(uv, texel, 0.0, -1.0)
        + tap(uv, texel, 0.0, 1.0);
    let diagonals = tap(uv, texel, -0.5, -0.5) + tap(uv, texel, 0.5, -0.5) + tap(uv, texel, -0.5, 0.5)
        + tap(uv, texel, 0.5, 0.5);
    return (axes + 2.0 * diagonals) / 12.0;
}
