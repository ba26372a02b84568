// pass: filter 0
// expect-line: 6
// expect-message: FLOAT64
// naga gives no span for a type's error: it is placed where the type is written.
struct Wide {
    value: f64,
}
@group(1) @binding(0) var<uniform> params: Wide;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(uv, 0.0, 1.0);
}
