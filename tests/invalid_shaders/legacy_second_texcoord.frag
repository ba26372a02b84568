// pass: filter 1
// expect-line: 7
// expect-message: index 0
uniform sampler2D source;
void main()
{
    gl_FragColor = texture2D(source, gl_TexCoord[1].st);
}
