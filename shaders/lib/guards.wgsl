// The guards shaders share against hostile values, each once: NaN and
// infinity told apart by their bits, the half-float range, normalize and pow
// where WGSL leaves them undefined, and the clamped texel load that reads an
// input texel for texel (a filtered sample would mix a NaN neighbour in
// before any guard could see it). `#import shaderlab::guards`.

// The largest finite half float: the default target format's range.
const HALF_MAX: f32 = 65504.0;

// Bits, not comparisons: a compiler may fold x != x away under fast maths.
fn is_nan(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) > 0x7f800000u;
}

fn is_infinite(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) == 0x7f800000u;
}

// A NaN becomes 0; every other value stays as it is.
fn without_nan(x: f32) -> f32 {
    return select(x, 0.0, is_nan(x));
}

// NaN components become 0, and values beyond the half-float range are held
// at its edge instead of overflowing to ±∞.
fn sanitised(value: vec4<f32>) -> vec4<f32> {
    let cleaned = vec4<f32>(without_nan(value.r), without_nan(value.g), without_nan(value.b), without_nan(value.a));
    return clamp(cleaned, vec4<f32>(-HALF_MAX), vec4<f32>(HALF_MAX));
}

// normalize(0) is undefined (a NaN on most drivers): a zero vector stays zero.
fn safe_normalize(v: vec3<f32>) -> vec3<f32> {
    let length_squared = dot(v, v);
    if length_squared <= 1e-30 {
        return vec3<f32>(0.0);
    }
    return v * inverseSqrt(length_squared);
}

// pow(x, y) is undefined for x < 0 and for x = 0 with y <= 0: take x^0 = 1 and 0^y = 0.
fn safe_pow(base: f32, exponent: f32) -> f32 {
    if exponent <= 0.0 {
        return 1.0;
    }
    if base <= 0.0 {
        return 0.0;
    }
    return pow(base, exponent);
}

// The texel of `source` under `uv`, loaded, not filtered; uv outside 0…1
// takes the edge texel.
fn texel_under(source: texture_2d<f32>, uv: vec2<f32>) -> vec4<f32> {
    let size = vec2<i32>(textureDimensions(source));
    return textureLoad(source, clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - 1), 0);
}
