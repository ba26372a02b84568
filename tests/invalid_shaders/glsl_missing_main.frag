#version 450
// pass: filter 0
// expect-line: 1
// expect-message: Missing entry point
layout(location = 0) out vec4 colour;
void helper() { colour = vec4(1.0); }
