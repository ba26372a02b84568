// pass: scene
// expect-line: 6
// expect-message: @location(1) as vec4
@vertex
fn vs_main(@location(1) normal: vec4<f32>) -> @builtin(position) vec4<f32> {
    return normal;
}
@fragment
fn fs_main() -> @location(0) vec4<f32> {
    return vec4<f32>(1.0);
}
