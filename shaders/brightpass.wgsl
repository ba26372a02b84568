// The seed's bright pass (section 4.2.2): smoothstep(threshold, 1, c) per
// colour channel, alpha passed through. It runs at its input's size, or with
// `average` at half of it, as the first level of a pyramid bloom.

#import shaderlab::guards

struct Params {
    /// Channel value where the ramp to full brightness starts.
    /// @range(0, 1) @default(0.7)
    threshold: f32,
    /// 1 reads the input under this texel with one bilinear tap before the
    /// ramp: at half the input's size, the mean of a 2×2 block (bevy's first
    /// downsample thresholds the same way). A NaN texel then blanks its block.
    /// @range(0, 1) @default(0)
    average: u32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

// WGSL's smoothstep is undefined when the edges meet or cross (threshold >= 1):
// there it is defined as a step at the low edge, 1 where x >= low.
fn bright_ramp(low: f32, high: f32, x: f32) -> f32 {
    if low >= high {
        return select(0.0, 1.0, x >= low);
    }
    let t = clamp((x - low) / (high - low), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    // A texel load, not a filtered sample: a filter would mix a NaN neighbour in
    // (NaN × 0 is NaN) before the guard below could see it — unless averaging
    // was asked for, where a NaN stays inside the block it blanks.
    var texel: vec4<f32>;
    if params.average != 0u {
        texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    } else {
        texel = texel_under(source, uv);
    }
    // The chain starts here, so hostile input stops here: a NaN texel becomes 0
    // instead of spreading through every blur level (bevy clamps its first
    // downsample for the same reason); ±∞ and huge values saturate the ramp as
    // any value above 1 does.
    let t = params.threshold;
    return vec4<f32>(
        bright_ramp(t, 1.0, without_nan(texel.r)),
        bright_ramp(t, 1.0, without_nan(texel.g)),
        bright_ramp(t, 1.0, without_nan(texel.b)),
        clamp(without_nan(texel.a), 0.0, 1.0),
    );
}
