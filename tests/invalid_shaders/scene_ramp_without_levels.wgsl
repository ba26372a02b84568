// pass: scene
// expect-line: 11
// expect-message: must be marked `@ramp_levels`
// A scene shader that reads a ramp must say which parameter sets its levels.
#import shaderlab::frame
struct Params {
    /// @default(4)
    steps: u32,
}
@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var ramp: texture_2d<f32>;
@group(2) @binding(1) var ramp_sampler: sampler;
@vertex
fn vs_main(@location(0) position: vec3<f32>) -> @builtin(position) vec4<f32> {
    return frame.projection * frame.view * vec4<f32>(position, 1.0);
}
@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return textureSampleLevel(ramp, ramp_sampler, vec2<f32>(0.5, 0.5), 0.0) * f32(params.steps);
}
