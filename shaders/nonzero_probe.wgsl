// The engine's probe of a pass's texture: sets `found` to 1 where any texel
// has a colour channel that is not zero (NaN and ±∞ count as not zero). It
// decides whether the zero-preserving passes downstream have work to do.

@group(0) @binding(0) var source: texture_2d<f32>;
@group(0) @binding(1) var<storage, read_write> found: atomic<u32>;

// Bits, not comparisons: ±0 are the only zeros, and NaN must not compare as one.
fn not_zero(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) != 0u;
}

@compute @workgroup_size(8, 8)
fn probe(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = textureDimensions(source);
    if id.x >= size.x || id.y >= size.y {
        return;
    }
    let texel = textureLoad(source, vec2<i32>(id.xy), 0);
    if not_zero(texel.r) || not_zero(texel.g) || not_zero(texel.b) {
        atomicOr(&found, 1u);
    }
}
