// pass: filter 1
// expect-line: 8
// expect-message: Operation Add
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let c = textureSample(source, source_sampler, uv) + vec4<u32>(1u);
    return c;
}
