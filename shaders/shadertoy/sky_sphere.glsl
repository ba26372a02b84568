// A mirror ball in the sky of the Cubemap pass (iChannel0, a samplerCube):
// the background is the cube read along each ray, the ball the cube read
// along the reflected ray. Drag to turn the camera.
vec3 sky(samplerCube cube, vec3 direction) { return texture(cube, direction).rgb; }

void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = (2.0 * fragCoord - iResolution.xy) / iResolution.y;
    float yaw = 0.3 * iTime + (iMouse.z > 0.0 ? 6.0 * iMouse.x / iResolution.x : 0.0);
    vec3 eye = 3.0 * vec3(sin(yaw), 0.25, cos(yaw));
    vec3 forward = normalize(-eye);
    vec3 right = normalize(cross(forward, vec3(0.0, 1.0, 0.0)));
    vec3 up = cross(right, forward);
    vec3 ray = normalize(forward + 0.7 * (uv.x * right + uv.y * up));
    // The unit ball at the origin.
    float b = dot(eye, ray);
    float h = b * b - dot(eye, eye) + 1.0;
    vec3 colour = sky(iChannel0, ray);
    if (h > 0.0) {
        float t = -b - sqrt(h);
        vec3 normal = normalize(eye + t * ray);
        float fresnel = 0.2 + 0.8 * pow(1.0 - max(dot(-ray, normal), 0.0), 5.0);
        colour = mix(vec3(0.05), sky(iChannel0, reflect(ray, normal)), 0.6 + 0.4 * fresnel);
    }
    fragColor = vec4(colour, 1.0);
}
