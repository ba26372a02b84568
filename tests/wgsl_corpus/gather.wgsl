// expect: refused textureGather
// textureGather reads four texels the debugger does not emulate yet.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return textureGather(0, source, source_sampler, uv);
}
