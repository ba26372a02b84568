// The pyramid blooms' combine: the original plus intensity × the bloom term,
// which their upsample chain already summed over every level (bilinearly
// upsampled from its level to the target's size). combine.wgsl's guards.

#import shaderlab::guards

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

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    // The original has the target's size: load its texel, so that a NaN in it
    // cannot leak into its neighbours through the filter.
    let base = texel_under(original, uv);
    let added = textureSampleLevel(bloom, bloom_sampler, uv, 0.0).rgb;
    return sanitised(vec4<f32>(base.rgb + params.intensity * added, base.a));
}
