// pass: filter 1
// expect-line: 8
// expect-message: 
uniform sampler2D source;
uniform float gain; // (0-4)
void main()
{
    vec3 c = texture2D(source, gl_TexCoord[0].st) * gain;
    gl_FragColor = vec4(c, 1.0);
}
