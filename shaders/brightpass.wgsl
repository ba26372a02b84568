// The seed's bright pass (section 4.2.2): smoothstep(threshold, 1, c) per
// colour channel, alpha passed through. It runs at its input's size, or with
// `average` at half of it, as the first level of a pyramid bloom.

#import shaderlab::edges
#import shaderlab::frame
#import shaderlab::guards
#import shaderlab::tent

struct Params {
    /// Channel value where the ramp to full brightness starts.
    /// @range(0, 1) @default(0.7)
    threshold: f32,
    /// 1 ramps each of the 4 × 4 input texels under this one's tent
    /// (lib/tent.wgsl) and weighs them by it: at half the input's size, each
    /// texel's ramp spread as a bilinear splat. (The ramp of the mean, as
    /// bevy's first downsample thresholds, lets a lone HDR texel light its
    /// whole block: four times the bloom a highlight of one texel should
    /// have; a 2×2 mean of the ramps moves it to the block's centre, up to
    /// 0.7 px from where it is.) A NaN texel counts 0.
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

/// The bright texel of the input at `texel`, mirrored at its edge (lib/edges.wgsl).
fn bright_at(texel: vec2<i32>) -> vec4<f32> {
    return bright(textureLoad(source, mirrored_texel(texel, vec2<i32>(textureDimensions(source))), 0));
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    // Texel loads, not a filtered sample: a filter would mix a NaN neighbour in
    // (NaN × 0 is NaN) before the ramp's guard could see it.
    if params.average == 0u {
        return bright(texel_under(source, uv));
    }
    let input = vec2<f32>(textureDimensions(source));
    let at = uv * input - 0.5;
    let ratio = input / frame.resolution;
    let weights_x = tent_axis(at.x, ratio.x);
    let weights_y = tent_axis(at.y, ratio.y);
    let corner = vec2<i32>(tent_first(at.x), tent_first(at.y));
    var sum = vec4<f32>(0.0);
    for (var row = 0; row < 4; row++) {
        var across = vec4<f32>(0.0);
        for (var column = 0; column < 4; column++) {
            across += weights_x[column] * bright_at(corner + vec2<i32>(column, row));
        }
        sum += weights_y[row] * across;
    }
    return sum;
}
