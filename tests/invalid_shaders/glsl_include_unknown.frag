#version 450
// pass: filter 0
// expect-line: 5
// expect-message: no engine module
#include <shaderlab/lighting.glsl>
layout(location = 0) out vec4 colour;
void main() { colour = vec4(1.0); }
