#version 450
// pass: filter 1
// expect-line: 7
// expect-message: no such resource
layout(set = 2, binding = 0) uniform texture2D source;
layout(set = 2, binding = 1) uniform sampler source_sampler;
layout(set = 2, binding = 2) uniform texture2D second;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
void main() { colour = texture(sampler2D(source, source_sampler), uv) + texture(sampler2D(second, source_sampler), uv); }
