// What the bloom's passes read beyond the picture's edge: the picture
// mirrored about it, half-sample symmetric (texel −1 reads texel 0, as
// SciPy's mode "reflect" and a mirrored-repeat sampler do). Of the edge
// rules, only the mirror is the same at every level of a pyramid: a level
// halved from the mirrored picture is the mirrored level. Clamping is not —
// a coarse edge texel repeated outward stands for a whole strip of the
// picture, so a highlight near the edge would bloom up to twice as much
// from a small level as the exact Gaussian gives it. `#import shaderlab::edges`.

// Index `i` of a line `length` texels long, mirrored into it (any distance
// out): `i` taken modulo the mirror's period, twice the length, then the
// second half of the period read backwards. The quotient is a float
// division and one correction either way, not an integer remainder, which a
// software rasterizer computes lane by lane (and wgpu wraps in checks): the
// bloom's taps and loads call this once or twice each.
fn mirrored_index(i: i32, length: i32) -> i32 {
    let period = 2 * length;
    // f32 holds any index under 2^24 exactly, and the floor of its quotient is then within one.
    var folded = i - period * i32(floor(f32(i) / f32(period)));
    folded = select(folded, folded + period, folded < 0);
    folded = select(folded, folded - period, folded >= period);
    return select(folded, period - 1 - folded, folded >= length);
}

fn mirrored_texel(texel: vec2<i32>, size: vec2<i32>) -> vec2<i32> {
    return vec2<i32>(mirrored_index(texel.x, size.x), mirrored_index(texel.y, size.y));
}

// A texture coordinate mirrored into 0…1: a bilinear tap there reads what a
// mirrored-repeat sampler would read here (the filter and the mirror commute).
fn mirrored_uv(uv: vec2<f32>) -> vec2<f32> {
    let folded = uv - 2.0 * floor(uv * 0.5);
    return select(folded, 2.0 - folded, folded > vec2<f32>(1.0));
}
