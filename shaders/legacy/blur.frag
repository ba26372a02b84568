// One direction of the bloom's blur in GLSL 1.10: 13 evenly weighted taps
// 0.1 × spacing apart along the axis a bool uniform picks (a parameter the
// preset sets to 1 or 0).

uniform sampler2D source;
uniform float spacing; // uv distance the 13 taps span, divided by 1.2 (0-0.1) @default(0.01)
uniform bool horizontal; // @range(0, 1) @default(1)

void main()
{
    vec2 axis = horizontal ? vec2(1.0, 0.0) : vec2(0.0, 1.0);
    vec4 total = vec4(0.0);
    for (int k = -6; k <= 6; k++)
        total += texture2D(source, gl_TexCoord[0].st + spacing * (float(k) * 0.1) * axis);
    gl_FragColor = total / 13.0;
}
