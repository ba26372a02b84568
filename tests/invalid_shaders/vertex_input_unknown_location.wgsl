// pass: scene
// expect-line: 6
// expect-message: @location(5)
@vertex
fn vs_main(@location(0) position: vec3<f32>, @location(5) colour: vec3<f32>) -> @builtin(position) vec4<f32> {
    return vec4<f32>(position + colour, 1.0);
}
@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0);
}
