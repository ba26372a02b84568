// The compute Gaussian along y: one workgroup of 128 invocations per 128
// texels of a column, the column and the kernel's reach held in workgroup
// memory (lib/gaussian_tile.wgsl). The benchmark's gaussian-compute variant.
//
// @zero_preserving: zero colour in gives zero colour out.

#import shaderlab::gaussian_tile

@compute @workgroup_size(1, 128, 1)
fn cs_main(
    @builtin(global_invocation_id) id: vec3<u32>,
    @builtin(local_invocation_id) local: vec3<u32>,
    @builtin(workgroup_id) group: vec3<u32>,
) {
    blur_tile(vec2<i32>(i32(group.x), i32(group.y) * TILE), vec2<i32>(0, 1), i32(local.y));
}
