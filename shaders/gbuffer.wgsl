// The engine's capture of what a scene pass's fragments receive, for the f64
// reference in src/reference/: each pixel gets the perspective-correct
// barycentric coordinates of the triangle it sees and that triangle's index
// plus one (0 where no triangle covers it). The mesh is drawn unindexed, each
// triangle's corners carrying (1,0,0), (0,1,0), (0,0,1); the position is
// transformed exactly as the scene shaders do, so coverage matches theirs.

#import shaderlab::frame

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) barycentric: vec3<f32>,
    @location(2) triangle: u32,
}

struct VertexOutput {
    @builtin(position) @invariant clip_position: vec4<f32>,
    @location(0) barycentric: vec3<f32>,
    @location(1) @interpolate(flat) triangle: u32,
}

@vertex
fn vs_main(vertex: VertexInput) -> VertexOutput {
    let world = frame.model * vec4<f32>(vertex.position, 1.0);
    var out: VertexOutput;
    out.clip_position = frame.projection * (frame.view * world);
    out.barycentric = vertex.barycentric;
    out.triangle = vertex.triangle;
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    return vec4<f32>(in.barycentric, f32(in.triangle + 1u));
}
