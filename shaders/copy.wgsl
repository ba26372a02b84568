// One texel load per pixel: the cheapest full-screen pass, the unit the
// benchmark counts other passes in ("copies").

#import shaderlab::guards

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return texel_under(source, uv);
}
