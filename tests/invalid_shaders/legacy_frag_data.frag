// pass: filter 0
// expect-line: 6
// expect-message: gl_FragData
void main()
{
    gl_FragData[0] = vec4(1.0);
}
