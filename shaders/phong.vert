#version 450
// The vertex stage of the Phong scene pass in GLSL 4.50, the twin of
// phong.wgsl's vs_main: the mesh's position and normal at locations 0 and 1
// (as the engine lays its vertex buffer out), the world-space position and
// normal out to the fragment stage (phong.frag) at locations 0 and 1.

#include <shaderlab/frame.glsl>

layout(location = 0) in vec3 position;
layout(location = 1) in vec3 normal;

layout(location = 0) out vec3 world_position;
layout(location = 1) out vec3 world_normal;

void main() {
    vec4 world = frame.model * vec4(position, 1.0);
    gl_Position = frame.projection * (frame.view * world);
    world_position = world.xyz;
    // The inverse transpose keeps normals perpendicular under non-uniform scale.
    world_normal = (frame.normal_matrix * vec4(normal, 0.0)).xyz;
}
