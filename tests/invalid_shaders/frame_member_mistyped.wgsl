// pass: filter 1
// expect-line: 24
// expect-message: Frame member 12 is `resolution: vec2<u32>`
// A shader's own Frame whose resolution is declared as integers: the bytes
// are the engine's floats. Refused at that member.
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
struct Frame {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    camera_position: vec4<f32>,
    light_direction: vec4<f32>,
    light_ambient: vec4<f32>,
    light_diffuse: vec4<f32>,
    light_specular: vec4<f32>,
    material_ambient: vec4<f32>,
    material_diffuse: vec4<f32>,
    material_specular: vec4<f32>,
    // The engine's are f32: a pass reading these gets
    // the bits of floats as integers.
    //
    resolution: vec2<u32>,
}
@group(0) @binding(0) var<uniform> frame: Frame;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return textureSample(source, source_sampler, uv) * f32(frame.resolution.x);
}
