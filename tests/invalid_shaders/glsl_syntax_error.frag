#version 450
// pass: filter 0
// expect-line: 6
// expect-message: 
layout(location = 0) out vec4 colour;
void main() { colour = vec4(1.0,; }
