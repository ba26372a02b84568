// A new filter pass. Input k is @group(2) @binding(2k), its sampler 2k + 1;
// see shaders/README.md for the binding convention.

struct Params {
    /// Scales the input.
    /// @range(0, 2) @default(1)
    gain: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    return vec4<f32>(texel.rgb * params.gain, texel.a);
}
