// Buffer A of the ripples example: a damped wave equation on the grid, the
// height in x and the last frame's height in y, read from the buffer's own
// previous frame (iChannel0 = buffer_a@prev).

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 size = iResolution.xy;
    vec2 here = texelFetch(iChannel0, ivec2(fragCoord), 0).xy;
    float sum = 0.0;
    sum += texelFetch(iChannel0, ivec2(fragCoord) + ivec2(1, 0), 0).x;
    sum += texelFetch(iChannel0, ivec2(fragCoord) - ivec2(1, 0), 0).x;
    sum += texelFetch(iChannel0, ivec2(fragCoord) + ivec2(0, 1), 0).x;
    sum += texelFetch(iChannel0, ivec2(fragCoord) - ivec2(0, 1), 0).x;
    float next = (0.5 * sum - here.y) * 0.985;
    if (iFrame % 20 == 0 || iMouse.z > 0.0)
        next += drop(fragCoord, iMouse, iTime, size);
    fragColor = vec4(next, here.x, 0.0, 1.0);
}
