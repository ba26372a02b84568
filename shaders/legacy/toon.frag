// Lookup-table toon shading in GLSL 1.10: N·L indexes a ramp texture of a
// few intensities. A scene pass's one sampler2D is the ramp the engine
// generates (nearest, clamped; its level count is the parameter
// ramp_levels the translation adds), so the lookup needs no branch.

uniform sampler2D ramp;
// The colour the ramp's intensity is multiplied into.
// @color @default(1, 0.55, 0.2)
uniform vec3 tint;

varying vec3 eyeNormal;

void main()
{
    float lit = clamp(dot(normalize(eyeNormal), gl_LightSource[0].position.xyz), 0.0, 1.0);
    vec3 level = texture2D(ramp, vec2(lit, 0.5)).rgb;
    gl_FragColor = vec4(level * tint, 1.0);
}
