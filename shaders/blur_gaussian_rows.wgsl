// The compute Gaussian along x: one workgroup of 128 invocations per 128
// texels of a row, the row and the kernel's reach held in workgroup memory
// (lib/gaussian_tile.wgsl). The benchmark's gaussian-compute variant.
//
// @zero_preserving: zero colour in gives zero colour out.

#import shaderlab::gaussian_tile

@compute @workgroup_size(128, 1, 1)
fn cs_main(
    @builtin(global_invocation_id) id: vec3<u32>,
    @builtin(local_invocation_id) local: vec3<u32>,
    @builtin(workgroup_id) group: vec3<u32>,
) {
    blur_tile(vec2<i32>(i32(group.x) * TILE, i32(group.y)), vec2<i32>(1, 0), i32(local.x));
}
