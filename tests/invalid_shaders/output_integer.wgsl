// pass: filter 1
// expect-line: 8
// expect-message: vec4<uint32>
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<u32> {
    return vec4<u32>(textureSample(source, source_sampler, uv));
}
