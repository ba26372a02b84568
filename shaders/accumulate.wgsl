// Temporal accumulation, the feedback example: this frame's input blended
// with what this pass itself left last frame, read as `NAME@prev` (its second
// input). At `history` h a still input converges as (1 − h^N) × input over N
// frames; a moving one leaves trails. The previous frame is `sanitised` (NaN
// to 0, held in ±65504) before it is blended, so a NaN or ∞ that once entered
// the loop is gone the frame after its source is.

#import shaderlab::guards

struct Params {
    /// How much of the previous frame stays: 0 shows only this frame.
    /// @range(0, 1) @default(0.5)
    history: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var current: texture_2d<f32>;
@group(2) @binding(1) var current_sampler: sampler;
@group(2) @binding(2) var previous: texture_2d<f32>;
@group(2) @binding(3) var previous_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let now = texel_under(current, uv);
    let before = sanitised(texel_under(previous, uv));
    return mix(now, before, params.history);
}
