#version 450
// pass: filter 0
// expect-line: 5
// expect-message: not in the binding convention
layout(set = 4, binding = 0) uniform Extra { float x; } extra;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(extra.x); }
