// A compute pass written from the book's binding convention (docs/languages/wgsl.md) alone: one minus
// its input's colour, alpha kept, in 8×8 workgroups.

#import shaderlab::frame

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
@group(3) @binding(0) var output: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(8, 8, 1)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    if (f32(id.x) >= frame.resolution.x || f32(id.y) >= frame.resolution.y) {
        return;
    }
    let texel = textureLoad(source, id.xy, 0);
    textureStore(output, id.xy, vec4<f32>(1.0 - texel.rgb, texel.a));
}
