#version 450
// pass: compute 0
// expect-line: 1
// expect-message: global_invocation_id
layout(local_size_x = 8, local_size_y = 8) in;
void main() { }
