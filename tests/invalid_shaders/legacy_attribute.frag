// pass: filter 0
// expect-line: 4
// expect-message: attribute
attribute vec3 tangent;
void main()
{
    gl_FragColor = vec4(tangent, 1.0);
}
