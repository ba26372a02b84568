// expect: evaluates
// Every way of reading the input the debugger emulates: textureSample,
// textureSampleLevel at level 0, textureLoad at a clamped texel,
// textureDimensions and textureNumLevels.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(source, 0));
    let levels = textureNumLevels(source);
    let filtered = textureSample(source, source_sampler, uv * 0.9 + 0.03);
    let leveled = textureSampleLevel(source, source_sampler, uv.yx, 0.0);
    let texel = clamp(vec2<i32>(uv * vec2<f32>(size)) + vec2<i32>(1, -1), vec2<i32>(0), size - 1);
    let loaded = textureLoad(source, texel, 0);
    return (filtered + leveled + loaded) / 3.0 + vec4<f32>(0.0, 0.0, 0.0, f32(levels - 1u));
}
