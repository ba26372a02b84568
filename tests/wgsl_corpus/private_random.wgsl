// expect: evaluates
// A generator's state in a `var<private>`: a PCG hash in u32 arithmetic
// (wrapping multiplication, shifts, xor) and floats made from its bits.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

var<private> state: u32 = 1u;

fn next() -> u32 {
    state = state * 747796405u + 2891336453u;
    let word = ((state >> ((state >> 28u) + 4u)) ^ state) * 277803737u;
    return (word >> 22u) ^ word;
}

fn unit() -> f32 {
    // 23 random mantissa bits under the exponent of 1.0: a float in [1, 2).
    return bitcast<f32>((next() >> 9u) | 0x3f800000u) - 1.0;
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = textureDimensions(source);
    let pixel = vec2<u32>(uv * vec2<f32>(size));
    state = pixel.x * 1973u + pixel.y * 9277u + 26699u;
    let noise = vec3<f32>(unit(), unit(), unit());
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    return vec4<f32>(mix(texel.rgb, noise, 0.5), f32(state >> 24u) / 255.0);
}
