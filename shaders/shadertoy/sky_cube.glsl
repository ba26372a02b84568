// A sky drawn once on the six faces of a cube: a Cubemap pass, as the
// site's "Cube A" tab. rayDir is the direction this texel of the cube
// looks along; a later pass reads it back with texture(iChannelN, rayDir).
void mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3 rayOri, in vec3 rayDir)
{
    vec3 d = normalize(rayDir);
    vec3 horizon = vec3(0.85, 0.75, 0.65);
    vec3 zenith = vec3(0.15, 0.35, 0.75);
    vec3 ground = vec3(0.25, 0.22, 0.2);
    vec3 colour = d.y > 0.0 ? mix(horizon, zenith, pow(d.y, 0.6)) : mix(horizon, ground, pow(-d.y, 0.4));
    vec3 sun = normalize(vec3(0.6, 0.35, -0.7));
    colour += vec3(1.0, 0.85, 0.6) * pow(max(dot(d, sun), 0.0), 400.0) * 4.0;
    // A ring of posts on the horizon, every 30 degrees, so each face shows where it lies.
    float around = atan(d.z, d.x) / 6.2831853 * 12.0;
    float post = step(abs(fract(around) - 0.5), 0.03) * step(abs(d.y), 0.08);
    colour = mix(colour, vec3(0.1), post);
    fragColor = vec4(colour, 1.0);
}
