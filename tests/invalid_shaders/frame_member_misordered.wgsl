// pass: filter 1
// expect-line: 11
// expect-message: Frame member 2 is `normal_matrix: mat4x4<f32>` at byte 128; the engine's is `model: mat4x4<f32>` at byte 128
// A shader's own Frame with two members swapped: it would read the normal
// matrix where the model matrix is. Refused at the first member out of place.
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
struct Frame {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    model: mat4x4<f32>,
}
@group(0) @binding(0) var<uniform> frame: Frame;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return textureSample(source, source_sampler, uv) * frame.model[0].x;
}
