// Common code of the ripples example: what both passes share.

// A drop of radius 6 px at the pointer while its button is down, or a
// drop that circles the centre when no one has clicked.
float drop(vec2 fragCoord, vec4 mouse, float time, vec2 size)
{
    vec2 at = mouse.z > 0.0 ? mouse.xy : size * (0.5 + 0.3 * vec2(cos(time * 1.3), sin(time * 1.7)));
    return smoothstep(6.0, 0.0, length(fragCoord - at));
}
