// Gouraud shading: the seed's Figure 1 comparison. The same lighting terms as
// phong.wgsl, evaluated once per vertex and interpolated across the triangle,
// so highlights smaller than a triangle are lost or smeared.

#import shaderlab::mesh
#import shaderlab::phong_lighting

struct VertexOutput {
    @builtin(position) @invariant clip_position: vec4<f32>,
    @location(0) colour: vec3<f32>,
}

@vertex
fn vs_main(vertex: VertexInput) -> VertexOutput {
    let world = frame.model * vec4<f32>(vertex.position, 1.0);
    let normal = safe_normalize((frame.normal_matrix * vec4<f32>(vertex.normal, 0.0)).xyz);
    let to_eye = safe_normalize(frame.camera_position.xyz - world.xyz);
    var out: VertexOutput;
    out.clip_position = frame.projection * (frame.view * world);
    out.colour = phong_lighting(normal, to_eye);
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4<f32>(in.colour, 1.0);
}
