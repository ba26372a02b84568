// expect: evaluates
// Integer arithmetic as WGSL defines it: truncating division and
// remainder of negatives, wrapping, shifts, bit counts, integer dot,
// min/max/clamp/abs/sign, and float-to-integer conversions.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(source));
    let p = vec2<i32>(uv * vec2<f32>(size));
    let a = p.x - 7;
    let b = p.y + 2;
    let quotient = a / b;
    let remainder = a % b;
    let wrapped = u32(a) * 2654435761u;
    let bits = countOneBits(wrapped) + countOneBits(reverseBits(u32(b)));
    let shifted = (wrapped >> 7u) ^ (u32(b) << 3u);
    let dotted = dot(vec3<i32>(a, b, 3), vec3<i32>(2, -1, quotient));
    let bounded = clamp(a * 3, -5, 9) + min(a, b) - max(abs(a), sign(b));
    let converted = i32(uv.x * -100.7) + i32(u32(uv.y * 50.5));
    return vec4<f32>(
        f32(quotient + 20) / 40.0 + f32(remainder) / 80.0,
        f32(bits) / 64.0 + f32(shifted % 1000u) / 4000.0,
        f32(dotted + 50) / 100.0,
        f32(bounded + converted + 200) / 400.0,
    );
}
