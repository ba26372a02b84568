// Phong shading, per fragment: the seed's phong.vert/phong.frag (section 2).
// Lighting is evaluated in world space from the interpolated normal and
// position; the seed's eye-space version gives the same picture.

#import shaderlab::mesh
#import shaderlab::phong_lighting

struct VertexOutput {
    @builtin(position) @invariant clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
}

@vertex
fn vs_main(vertex: VertexInput) -> VertexOutput {
    let world = frame.model * vec4<f32>(vertex.position, 1.0);
    var out: VertexOutput;
    out.clip_position = frame.projection * (frame.view * world);
    out.world_position = world.xyz;
    // The inverse transpose keeps normals perpendicular under non-uniform scale.
    out.world_normal = (frame.normal_matrix * vec4<f32>(vertex.normal, 0.0)).xyz;
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    // Interpolated normals are shorter than one between vertices: renormalise.
    let normal = safe_normalize(in.world_normal);
    let to_eye = safe_normalize(frame.camera_position.xyz - in.world_position);
    return vec4<f32>(phong_lighting(normal, to_eye), 1.0);
}
