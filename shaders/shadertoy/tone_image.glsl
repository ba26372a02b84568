// The chord's waveform over 20 ms from iTime: left in orange, right in blue.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    vec2 value = chord(iTime + uv.x * 0.02);
    float y = 2.0 * uv.y - 1.0;
    float line = 3.0 / iResolution.y;
    vec3 colour = vec3(0.06, 0.07, 0.09);
    colour = mix(colour, vec3(1.0, 0.55, 0.15), smoothstep(line, 0.0, abs(y - value.x)));
    colour = mix(colour, vec3(0.25, 0.6, 1.0), smoothstep(line, 0.0, abs(y - value.y)));
    fragColor = vec4(colour, 1.0);
}
