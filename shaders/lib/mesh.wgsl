// What a scene pass's vertex stage reads: the mesh's vertex buffer as the
// engine lays it out (src/scene/mesh.rs `Vertex`). `#import shaderlab::mesh`.

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
}
