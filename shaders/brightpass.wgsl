// The seed's bright pass (section 4.2.2): smoothstep(threshold, 1, c) per
// colour channel, alpha passed through, at its input's size. (A bloom that
// runs smaller halves it after by tent_down.wgsl: ramping first keeps a lone
// HDR texel's bloom its own, where the ramp of a mean, as bevy's first
// downsample thresholds, lets it light its whole block.)

#import shaderlab::guards

struct Params {
    /// Channel value where the ramp to full brightness starts.
    /// @range(0, 1) @default(0.7)
    threshold: f32,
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

/// The ramp of each channel, and alpha held in 0…1; a NaN is 0 first, so
/// hostile input stops here instead of spreading through every blur level
/// (bevy clamps its first downsample for the same reason); ±∞ and huge values
/// saturate the ramp as any value above 1 does.
fn bright(texel: vec4<f32>) -> vec4<f32> {
    let t = params.threshold;
    return vec4<f32>(
        bright_ramp(t, 1.0, without_nan(texel.r)),
        bright_ramp(t, 1.0, without_nan(texel.g)),
        bright_ramp(t, 1.0, without_nan(texel.b)),
        clamp(without_nan(texel.a), 0.0, 1.0),
    );
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    // A texel load, not a filtered sample: a filter would mix a NaN neighbour
    // in (NaN × 0 is NaN) before the ramp's guard could see it.
    return bright(texel_under(source, uv));
}
