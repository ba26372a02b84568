#version 450
// The compute example in GLSL 4.50, the twin of vignette.wgsl: each texel
// darkened by 1 − strength × d², d its distance from the centre in uv scaled
// so that the corners are at 1. A GLSL compute pass: the engine's Frame
// block at set 0 (included), the parameters at set 1, the input at set 2,
// the pass's texture as a storage image at set 3.

layout(local_size_x = 8, local_size_y = 8, local_size_z = 1) in;

#include <shaderlab/frame.glsl>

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
