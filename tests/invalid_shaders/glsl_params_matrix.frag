#version 450
// pass: filter 0
// expect-line: 6
// expect-message: not_a_parameter
layout(set = 1, binding = 0) uniform Params {
    mat4 not_a_parameter;
} params;
layout(location = 0) out vec4 colour;
void main() { colour = params.not_a_parameter[0]; }
