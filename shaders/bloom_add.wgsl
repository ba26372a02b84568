// The pyramid blooms' combine: the original plus intensity × the bloom term,
// which their upsample chain already summed over every level (bilinearly
// upsampled from its level to the target's size). combine.wgsl's guards.

struct Params {
    /// Scale of the bloom term; at 0 the bloom is not read, so the engine
    /// skips its chain and this is a copy.
    /// @range(0, 4) @default(1) @zero_skips_inputs(1)
    intensity: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var original: texture_2d<f32>;
@group(2) @binding(1) var original_sampler: sampler;
@group(2) @binding(2) var bloom: texture_2d<f32>;
@group(2) @binding(3) var bloom_sampler: sampler;

// The largest finite half float: the default target format's range.
const HALF_MAX: f32 = 65504.0;

fn is_nan(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u;
}

// A NaN in the sum (from the original: the bloom has none) becomes 0; values
// beyond the half float range are held at its edge instead of overflowing
// to ±∞. Once, on the sum: this pass is most of the chain's cost.
fn sanitised(value: vec4<f32>) -> vec4<f32> {
    let cleaned = vec4<f32>(
        select(value.r, 0.0, is_nan(value.r)),
        select(value.g, 0.0, is_nan(value.g)),
        select(value.b, 0.0, is_nan(value.b)),
        select(value.a, 0.0, is_nan(value.a)),
    );
    return clamp(cleaned, vec4<f32>(-HALF_MAX), vec4<f32>(HALF_MAX));
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    // The original has the target's size: load its texel, so that a NaN in it
    // cannot leak into its neighbours through the filter.
    let size = vec2<i32>(textureDimensions(original));
    let base = textureLoad(original, clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - 1), 0);
    let added = textureSampleLevel(bloom, bloom_sampler, uv, 0.0).rgb;
    return sanitised(vec4<f32>(base.rgb + params.intensity * added, base.a));
}
