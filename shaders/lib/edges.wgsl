// What the bloom's passes read beyond the picture's edge: the picture
// mirrored about it, half-sample symmetric (texel −1 reads texel 0, as
// SciPy's mode "reflect" and a mirrored-repeat sampler do). Of the edge
// rules, only the mirror is the same at every level of a pyramid: a level
// halved from the mirrored picture is the mirrored level. Clamping is not —
// a coarse edge texel repeated outward stands for a whole strip of the
// picture, so a highlight near the edge would bloom up to twice as much
// from a small level as the exact Gaussian gives it. `#import shaderlab::edges`.

// Index `i` of a line `length` texels long, mirrored into it (any distance
// out). One reflection serves every tap within a length of the line; only
// farther ones (a wide blur on a level a few texels long) pay for the
// remainder, which a software rasterizer computes lane by lane.
fn mirrored_index(i: i32, length: i32) -> i32 {
    var folded = i;
    if folded < -length || folded >= 2 * length {
        let period = 2 * length;
        folded = ((folded % period) + period) % period;
    }
    let reflected = select(folded, -1 - folded, folded < 0);
    return select(reflected, 2 * length - 1 - reflected, reflected >= length);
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
