// The keyboard input, as a shader on the site reads it: iChannel0 is the
// 256x3 keyboard texture, its column a key's keyCode, row 0 held down,
// row 1 pressed this frame, row 2 toggled by each press.
const int KEY_LEFT = 37;
const int KEY_UP = 38;
const int KEY_RIGHT = 39;
const int KEY_DOWN = 40;
const int KEY_SPACE = 32;

float key(int code, int row)
{
    return texelFetch(iChannel0, ivec2(code, row), 0).x;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    // The arrows held push the disc away from the middle.
    vec2 push = vec2(key(KEY_RIGHT, 0) - key(KEY_LEFT, 0), key(KEY_UP, 0) - key(KEY_DOWN, 0));
    float disc = smoothstep(0.32, 0.3, length(uv - 0.5 * push));
    // Space toggles its colour, and rings it on the frame it goes down.
    vec3 colour = mix(vec3(0.95, 0.55, 0.15), vec3(0.2, 0.6, 0.95), key(KEY_SPACE, 2));
    float ring = key(KEY_SPACE, 1) * smoothstep(0.03, 0.0, abs(length(uv - 0.5 * push) - 0.4));
    vec3 background = vec3(0.08, 0.09, 0.12) + 0.05 * uv.y;
    fragColor = vec4(mix(background, colour, disc) + ring, 1.0);
}
