// The seed's bright pass (section 4.2.2): smoothstep(threshold, 1, c) per
// colour channel, alpha passed through.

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

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    let t = params.threshold;
    return vec4<f32>(
        bright_ramp(t, 1.0, texel.r),
        bright_ramp(t, 1.0, texel.g),
        bright_ramp(t, 1.0, texel.b),
        texel.a,
    );
}
