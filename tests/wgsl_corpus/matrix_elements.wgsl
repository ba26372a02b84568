// expect: evaluates
// A matrix filled element by element through its variable (`m[c][r] = …`,
// as naga's own inverse polyfill writes its adjugate), a column replaced
// whole, and elements of a matrix inside an array of structs.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

struct Frame3 {
    basis: mat3x3<f32>,
    scale: f32,
}

fn adjugate_2x2(m: mat2x2<f32>) -> mat2x2<f32> {
    var adj: mat2x2<f32>;
    adj[0][0] = m[1][1];
    adj[0][1] = -m[0][1];
    adj[1][0] = -m[1][0];
    adj[1][1] = m[0][0];
    return adj;
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let m = mat2x2<f32>(uv.x + 1.0, 0.25, uv.y, 2.0);
    let inverse = adjugate_2x2(m) * (1.0 / determinant(m));
    let identity = inverse * m;
    var frames: array<Frame3, 2>;
    frames[1].basis[2][1] = uv.x;
    frames[1].basis[0] = vec3<f32>(0.5, uv.y, 0.125);
    frames[1].scale = 3.0;
    let picked = frames[1].basis[2][1] * frames[1].scale + frames[1].basis[0][1];
    return vec4<f32>(identity[0][0], identity[1][0] + 0.5, picked * 0.25, inverse[1][1] * 0.5);
}
