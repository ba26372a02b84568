// pass: filter 1
// expect-line: 8
// expect-message: expected to be `f32`, but got `u32`
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let x: f32 = 1u;
    return textureSample(source, source_sampler, uv) * x;
}
