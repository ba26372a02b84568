// The Image pass of the ripples example: the height field of Buffer A
// (iChannel0) lit as water, its slope from the neighbouring heights.

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 size = iResolution.xy;
    vec2 step = 1.0 / size;
    vec2 uv = fragCoord / size;
    float left = texture(iChannel0, uv - vec2(step.x, 0.0)).x;
    float right = texture(iChannel0, uv + vec2(step.x, 0.0)).x;
    float down = texture(iChannel0, uv - vec2(0.0, step.y)).x;
    float up = texture(iChannel0, uv + vec2(0.0, step.y)).x;
    vec3 normal = normalize(vec3(left - right, down - up, 0.5));
    float light = clamp(dot(normal, normalize(vec3(0.4, 0.6, 0.7))), 0.0, 1.0);
    vec3 deep = vec3(0.02, 0.12, 0.25);
    vec3 shallow = vec3(0.15, 0.55, 0.75);
    fragColor = vec4(mix(deep, shallow, light) + pow(light, 40.0), 1.0);
}
