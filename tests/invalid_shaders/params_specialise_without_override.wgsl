// pass: filter 1
// expect-line: 9
// expect-message: needs `override GLOW: bool = true;`
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
override GLOWING: bool = true;
struct Params {
    /// @specialise(GLOW)
    gain: f32,
}
@group(1) @binding(0) var<uniform> params: Params;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    if GLOWING {
        return textureSample(source, source_sampler, uv) * params.gain;
    }
    return vec4<f32>(0.0);
}
