// pass: filter 1
// expect-line: 8
// expect-message: transform
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
struct Params {
    gain: f32,
    transform: mat4x4<f32>,
}
@group(1) @binding(0) var<uniform> params: Params;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return params.transform * textureSample(source, source_sampler, uv) * params.gain;
}
