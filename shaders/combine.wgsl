// The seed's combine (section 4.2.4): the original plus the three blur levels.
// intensity = 1 and weights (1, 1, 1) is the seed's plain sum; the inputs may
// have other sizes than the target and are sampled bilinearly; the original
// has the target's size and is read texel for texel.

#import shaderlab::guards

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

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    // The original has the target's size: load its texel, so that a NaN in it
    // cannot leak into its neighbours through the filter before the guard.
    let base = sanitised(texel_under(original, uv));
    // A level of weight 0 is not read (a bloom node binds a level twice to
    // fill a place it does not use): the same sum, one fetch fewer.
    var bloom = vec3<f32>(0.0);
    if params.weights.x != 0.0 {
        bloom += params.weights.x * textureSampleLevel(blur1, blur1_sampler, uv, 0.0).rgb;
    }
    if params.weights.y != 0.0 {
        bloom += params.weights.y * textureSampleLevel(blur2, blur2_sampler, uv, 0.0).rgb;
    }
    if params.weights.z != 0.0 {
        bloom += params.weights.z * textureSampleLevel(blur3, blur3_sampler, uv, 0.0).rgb;
    }
    return sanitised(vec4<f32>(base.rgb + params.intensity * bloom, base.a));
}
