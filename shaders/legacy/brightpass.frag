// The bloom's bright pass in GLSL 1.10: each colour channel through a
// smoothstep from the threshold to 1, alpha kept. gl_TexCoord[0] is the
// filter's uv, the one sampler2D its input.

uniform sampler2D scene;
uniform float threshold; // where the ramp to full brightness starts (0-1) @default(0.8)

void main()
{
    vec4 colour = texture2D(scene, gl_TexCoord[0].st);
    gl_FragColor = vec4(smoothstep(vec3(threshold), vec3(1.0), colour.rgb), colour.a);
}
