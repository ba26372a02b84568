#version 450
// pass: filter 0
// expect-line: 7
// expect-message: 
layout(location = 0) out vec4 colour;
void main() {
    colour = vec4(brighten(1.0));
}
