// pass: filter 0
// expect-line: 4
// expect-message: scene pass
varying vec2 position;
void main()
{
    gl_FragColor = vec4(position, 0.0, 1.0);
}
