// Bjørge's dual-filter downsample (ARM, SIGGRAPH 2015), one step of the dual
// bloom: the centre tap (weight ½) and four diagonal bilinear taps one source
// texel away (⅛ each) — five taps over a 4×4 texel footprint.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::edges

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

fn tap(uv: vec2<f32>, texel: vec2<f32>, dx: f32, dy: f32) -> vec4<f32> {
    return textureSampleLevel(source, source_sampler, mirrored_uv(uv + vec2<f32>(dx, dy) * texel), 0.0);
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = 1.0 / vec2<f32>(textureDimensions(source));
    let corners = tap(uv, texel, -1.0, -1.0) + tap(uv, texel, 1.0, -1.0) + tap(uv, texel, -1.0, 1.0)
        + tap(uv, texel, 1.0, 1.0);
    return 0.5 * tap(uv, texel, 0.0, 0.0) + 0.125 * corners;
}
