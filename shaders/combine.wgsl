// The seed's combine (section 4.2.4): the original plus the three blur levels.
// intensity = 1 and weights (1, 1, 1) is the seed's plain sum; the inputs may
// have other sizes than the target and are sampled bilinearly; the original
// has the target's size and is read texel for texel (lib/combine_levels.wgsl).

#import shaderlab::combine_levels

struct Params {
    /// Scale of the whole bloom term (1 = the seed); at 0 the blur levels are
    /// not read, so the engine skips them and combine is a copy.
    /// @range(0, 4) @default(1) @zero_skips_inputs(1, 2, 3)
    intensity: f32,
    /// Weight of each blur level in the bloom term.
    /// @range(0, 4) @default(1, 1, 1)
    weights: vec3<f32>,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var original: texture_2d<f32>;
@group(2) @binding(1) var original_sampler: sampler;
@group(2) @binding(2) var blur1: texture_2d<f32>;
@group(2) @binding(3) var blur1_sampler: sampler;
@group(2) @binding(4) var blur2: texture_2d<f32>;
@group(2) @binding(5) var blur2_sampler: sampler;
@group(2) @binding(6) var blur3: texture_2d<f32>;
@group(2) @binding(7) var blur3_sampler: sampler;

fn first_level(uv: vec2<f32>) -> vec3<f32> {
    return textureSampleLevel(blur1, blur1_sampler, uv, 0.0).rgb;
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return combine_levels(uv);
}
