// A music channel as the site gives one: iChannel0 is 512x2, row 0 the
// spectrum (bin k at (k + 0.5) / 512, about 21.5 Hz a bin at 44.1 kHz),
// row 1 the waveform. Bars of the spectrum, the waveform over them.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    // 64 bars over the lower quarter of the bins, where a chord's notes are.
    float bar = floor(uv.x * 64.0);
    float level = texture(iChannel0, vec2((bar + 0.5) / 256.0, 0.25)).x;
    float inside = step(uv.y, level) * step(0.15, fract(uv.x * 64.0));
    vec3 colour = mix(vec3(0.06, 0.07, 0.09), mix(vec3(0.2, 0.5, 1.0), vec3(1.0, 0.45, 0.2), uv.y), inside);
    float wave = texture(iChannel0, vec2(uv.x, 0.75)).x;
    colour += vec3(0.9) * smoothstep(2.0 / iResolution.y, 0.0, abs(uv.y - wave));
    fragColor = vec4(colour, 1.0);
}
