// expect: evaluates
// The math built-ins a shader author reaches for, each inside its domain.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    let x = uv.x * 0.9 + 0.05;
    let y = uv.y * 0.9 + 0.05;
    let trig = sin(x * 3.0) * cos(y * 2.0) + tan(x * 0.5) + atan2(y, x) + asin(x - 0.5) + acos(y - 0.5);
    let logs = exp(x) + exp2(y) + log(x + 1.0) + log2(y + 1.0) + pow(x, 2.5) + sqrt(y) + inverseSqrt(x + 0.5);
    let rounding = fract(x * 7.3) + floor(y * 4.7) + ceil(x * 2.2) + round(y * 3.5) + trunc(x * -2.7) + sign(x - 0.5);
    let shaping = step(0.5, x) + smoothstep(0.2, 0.8, y) + mix(x, y, 0.3) + clamp(x * 2.0, 0.2, 0.9) + saturate(y * 3.0);
    let n = normalize(vec3<f32>(x, y, 1.0));
    let geometry = length(texel.rgb) + distance(uv, vec2<f32>(0.5)) + dot(n, vec3<f32>(0.3, 0.6, 0.1))
        + cross(n, vec3<f32>(0.0, 1.0, 0.0)).x + reflect(n, vec3<f32>(0.0, 0.0, 1.0)).z
        + faceForward(n, vec3<f32>(0.0, 0.0, -1.0), n).y + fma(x, y, 0.25);
    let angles = degrees(x) / 90.0 + radians(y * 90.0) + min(x, y) + max(x, y) + abs(x - y);
    return vec4<f32>(trig * 0.25, logs * 0.1, (rounding + shaping) * 0.1, (geometry + angles) * 0.1);
}
