#version 450
// The seed's bright pass in GLSL 4.50, the twin of brightpass.wgsl:
// smoothstep(threshold, 1, c) per colour channel, alpha
// passed through, a NaN texel turned to 0 so that it cannot spread down the
// chain. A GLSL filter pass: the inputs at set 2 as a texture and a sampler
// each, the parameters in the uniform block at set 1.

layout(set = 1, binding = 0) uniform Params {
    // Channel value where the ramp to full brightness starts.
    // @range(0, 1) @default(0.7)
    float threshold;
} params;

layout(set = 2, binding = 0) uniform texture2D source;
layout(set = 2, binding = 1) uniform sampler source_sampler;

layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;

// GLSL's smoothstep, like WGSL's, is undefined when the edges meet or cross
// (threshold >= 1): there it is a step at the low edge, 1 where x >= low.
float bright_ramp(float low, float high, float x) {
    if (low >= high) {
        return x >= low ? 1.0 : 0.0;
    }
    float t = clamp((x - low) / (high - low), 0.0, 1.0);
    return t * t * (3.0 - 2.0 * t);
}

// A NaN becomes 0; bits, not comparisons, since a compiler may fold x != x away.
float without_nan(float x) {
    return (floatBitsToUint(x) & 0x7fffffffu) > 0x7f800000u ? 0.0 : x;
}

void main() {
    // A texel load under uv, not a filtered sample: a filter would mix a NaN
    // neighbour in before the guard could see it.
    ivec2 size = textureSize(sampler2D(source, source_sampler), 0);
    ivec2 texel_at = clamp(ivec2(floor(uv * vec2(size))), ivec2(0), size - 1);
    vec4 texel = texelFetch(sampler2D(source, source_sampler), texel_at, 0);
    float t = params.threshold;
    colour = vec4(
        bright_ramp(t, 1.0, without_nan(texel.r)),
        bright_ramp(t, 1.0, without_nan(texel.g)),
        bright_ramp(t, 1.0, without_nan(texel.b)),
        clamp(without_nan(texel.a), 0.0, 1.0));
}
