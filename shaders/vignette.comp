#version 450
// The compute example in GLSL 4.50, the twin of vignette.wgsl: each texel
// darkened by 1 − strength × d², d its distance from the centre in uv scaled
// so that the corners are at 1. A GLSL compute pass: the engine's Frame
// block at set 0 (declared here member for member as shaders/lib/frame.wgsl
// has it, which the engine checks), the parameters at set 1, the input at
// set 2, the pass's texture as a storage image at set 3.

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

layout(set = 0, binding = 0) uniform Frame {
    mat4 view;
    mat4 projection;
    mat4 model;
    mat4 normal_matrix;
    vec4 camera_position;
    vec4 light_direction;
    vec4 light_ambient;
    vec4 light_diffuse;
    vec4 light_specular;
    vec4 material_ambient;
    vec4 material_diffuse;
    vec4 material_specular;
    vec2 resolution;
    vec2 output_resolution;
    float time;
    float shininess;
    uint frame_index;
    vec4 pointer;
} frame;

layout(set = 1, binding = 0) uniform Params {
    // How dark the corners get: 0 leaves the image as it is.
    // @range(0, 1) @default(0.5)
    float strength;
} params;

layout(set = 2, binding = 0) uniform texture2D source;
layout(set = 2, binding = 1) uniform sampler source_sampler;
layout(set = 3, binding = 0, rgba16f) uniform writeonly image2D destination;

void main() {
    uvec2 id = gl_GlobalInvocationID.xy;
    uvec2 size = uvec2(frame.resolution);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    vec2 centred = (vec2(id) + 0.5) / frame.resolution - 0.5;
    float factor = 1.0 - params.strength * 2.0 * dot(centred, centred);
    vec4 texel = texelFetch(sampler2D(source, source_sampler), ivec2(id), 0);
    imageStore(destination, ivec2(id), vec4(texel.rgb * factor, texel.a));
}
