// expect: evaluates
// The matrix built-ins: transpose of a non-square matrix, and the
// determinant of 2×2, 3×3 and 4×4 matrices.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let wide = mat3x2<f32>(uv.x, uv.y, 0.5, 0.25, 0.125, 1.0);
    let tall = transpose(wide);
    let small = determinant(mat2x2<f32>(uv.x, 0.5, 0.25, uv.y));
    let middle = determinant(mat3x3<f32>(2.0, uv.x, 0.0, 0.5, 1.0, uv.y, 0.25, 0.0, 1.5));
    let large = determinant(mat4x4<f32>(
        vec4<f32>(1.0, uv.x, 0.0, 0.5),
        vec4<f32>(0.0, 2.0, uv.y, 0.0),
        vec4<f32>(0.25, 0.0, 1.5, 0.125),
        vec4<f32>(0.0, 0.5, 0.0, 1.0),
    ));
    return vec4<f32>(tall[0].z + tall[1].x, small + 0.5, middle * 0.25, large * 0.2);
}
