// pass: filter 1
// expect-line: 6
// expect-message: return
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
fn helper(x: f32) -> f32 {
    let y = x * 2.0;
}
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return textureSample(source, source_sampler, uv) * helper(1.0);
}
