#version 450
// Phong shading per fragment in GLSL 4.50 (a scene pass: `scene:
// "phong.frag", vertex: "phong.vert"`), the twin of phong.wgsl: the seed's
// ambient, diffuse and specular terms from the engine's camera, light and
// material (the Frame block), the specular lobe gated by N·L.

#include <shaderlab/frame.glsl>

layout(set = 1, binding = 0) uniform Params {
    // Ambient coefficient (the seed's Ka).
    // @range(0, 1) @default(0.2)
    float ka;
    // Diffuse coefficient (the seed's Kd).
    // @range(0, 1) @default(0.8)
    float kd;
    // Specular coefficient (the seed's Ks).
    // @range(0, 1) @default(0.6)
    float ks;
} params;

layout(location = 0) in vec3 world_position;
layout(location = 1) in vec3 world_normal;
layout(location = 0) out vec4 colour;

// normalize(0) is undefined: a zero vector stays zero.
vec3 safe_normalize(vec3 v) {
    float length_squared = dot(v, v);
    if (length_squared <= 1e-30) {
        return vec3(0.0);
    }
    return v * inversesqrt(length_squared);
}

// pow(x, y) is undefined for x < 0 and for x = 0 with y <= 0.
float safe_pow(float base, float exponent) {
    if (exponent <= 0.0) {
        return 1.0;
    }
    if (base <= 0.0) {
        return 0.0;
    }
    return pow(base, exponent);
}

void main() {
    vec3 normal = safe_normalize(world_normal);
    vec3 to_eye = safe_normalize(frame.camera_position.xyz - world_position);
    vec3 to_light = frame.light_direction.xyz;
    float n_dot_l = dot(normal, to_light);
    vec3 ambient = params.ka * frame.material_ambient.rgb * frame.light_ambient.rgb;
    vec3 diffuse = params.kd * frame.material_diffuse.rgb * frame.light_diffuse.rgb * clamp(n_dot_l, 0.0, 1.0);
    vec3 reflected = reflect(-to_light, normal);
    float lobe = safe_pow(clamp(dot(reflected, to_eye), 0.0, 1.0), frame.shininess);
    vec3 specular = params.ks * frame.material_specular.rgb * frame.light_specular.rgb * (n_dot_l > 0.0 ? lobe : 0.0);
    colour = vec4(ambient + diffuse + specular, 1.0);
}
