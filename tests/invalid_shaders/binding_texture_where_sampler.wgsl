// pass: filter 1
// expect-line: 5
// expect-message: expected a sampler
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var other: texture_2d<f32>;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return textureLoad(source, vec2<i32>(0), 0) + textureLoad(other, vec2<i32>(0), 0);
}
