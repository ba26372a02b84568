// pass: filter 0
// expect-line: 5
// expect-message: FLOAT64
// An override of a type the device lacks, placed at its declaration.
override SCALE: f64 = 1.0;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(uv, 0.0, f32(SCALE));
}
