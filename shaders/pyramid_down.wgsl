// Call of Duty: Advanced Warfare's downsample (Jimenez, SIGGRAPH 2014), one
// step of the pyramid bloom: 13 bilinear taps over a 6×6 texel footprint,
// grouped into five boxes of four — the inner one weighs ½, the four
// overlapping outer ones ⅛ each — which keeps the chain from aliasing.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::edges

struct Params {
    /// 1 weights each box by 1 / (1 + luma) and renormalises (the Karis
    /// average): a lone very bright texel cannot flicker through every level.
    /// The first step of the chain uses it.
    /// @range(0, 1) @default(0)
    karis: u32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

fn tap(uv: vec2<f32>, texel: vec2<f32>, dx: f32, dy: f32) -> vec4<f32> {
    return textureSampleLevel(source, source_sampler, mirrored_uv(uv + vec2<f32>(dx, dy) * texel), 0.0);
}

// The weight of a box in the Karis average; max() keeps a negative colour
// from dividing by zero.
fn karis_weight(colour: vec4<f32>) -> f32 {
    return 1.0 / (1.0 + max(dot(colour.rgb, vec3<f32>(0.2126, 0.7152, 0.0722)), 0.0));
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = 1.0 / vec2<f32>(textureDimensions(source));
    let a = tap(uv, texel, -2.0, -2.0);
    let b = tap(uv, texel, 0.0, -2.0);
    let c = tap(uv, texel, 2.0, -2.0);
    let d = tap(uv, texel, -1.0, -1.0);
    let e = tap(uv, texel, 1.0, -1.0);
    let f = tap(uv, texel, -2.0, 0.0);
    let g = tap(uv, texel, 0.0, 0.0);
    let h = tap(uv, texel, 2.0, 0.0);
    let i = tap(uv, texel, -1.0, 1.0);
    let j = tap(uv, texel, 1.0, 1.0);
    let k = tap(uv, texel, -2.0, 2.0);
    let l = tap(uv, texel, 0.0, 2.0);
    let m = tap(uv, texel, 2.0, 2.0);
    let inner = (d + e + i + j) * 0.25;
    let top_left = (a + b + f + g) * 0.25;
    let top_right = (b + c + g + h) * 0.25;
    let bottom_left = (f + g + k + l) * 0.25;
    let bottom_right = (g + h + l + m) * 0.25;
    if params.karis == 0u {
        return 0.5 * inner + 0.125 * (top_left + top_right + bottom_left + bottom_right);
    }
    let w_inner = 0.5 * karis_weight(inner);
    let w_tl = 0.125 * karis_weight(top_left);
    let w_tr = 0.125 * karis_weight(top_right);
    let w_bl = 0.125 * karis_weight(bottom_left);
    let w_br = 0.125 * karis_weight(bottom_right);
    let sum = w_inner * inner + w_tl * top_left + w_tr * top_right + w_bl * bottom_left + w_br * bottom_right;
    // The weights are positive: each is at least its box's share over 1 + the largest luma.
    return sum / (w_inner + w_tl + w_tr + w_bl + w_br);
}
