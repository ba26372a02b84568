#version 450
// pass: filter 0
// expect-line: 8
// expect-message: 
layout(location = 0) out vec4 colour;
void main() {
    vec2 a = vec2(1.0);
    colour = a + vec3(1.0);
}
