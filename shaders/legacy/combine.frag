// The bloom's last pass in GLSL 1.10: the scene and three blurred levels
// summed, four sampler2D inputs declared on one line, in input order.

uniform sampler2D original, blur1, blur2, blur3;

void main()
{
    vec2 uv = gl_TexCoord[0].st;
    vec4 scene = texture2D(original, uv);
    vec3 glow = texture2D(blur1, uv).rgb + texture2D(blur2, uv).rgb + texture2D(blur3, uv).rgb;
    gl_FragColor = vec4(scene.rgb + glow, scene.a);
}
