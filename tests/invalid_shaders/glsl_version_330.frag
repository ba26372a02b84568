#version 330
// pass: filter 0
// expect-line: 1
// expect-message: not supported
out vec4 colour;
void main() { colour = vec4(1.0); }
