// pass: filter 1
// expect-line: 6
// expect-message: the engine's is `view: mat4x4<f32>` at byte 0
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
struct Frame { data: array<vec4<f32>, 64> }
@group(0) @binding(0) var<uniform> frame: Frame;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return textureSample(source, source_sampler, uv) * frame.data[0];
}
