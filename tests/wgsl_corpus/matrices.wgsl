// expect: evaluates
// Matrices: built from columns and from scalars, matrix × vector,
// vector × matrix, matrix × matrix, × scalar, sums, a column and an
// element read by index.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    let angle = uv.x * 3.0;
    let rotation = mat2x2<f32>(cos(angle), sin(angle), -sin(angle), cos(angle));
    let turned = rotation * (uv - 0.5);
    let back = turned * rotation;
    let grade = mat3x3<f32>(
        vec3<f32>(0.8, 0.1, 0.1),
        vec3<f32>(0.1, 0.7, 0.2),
        vec3<f32>(0.05, 0.15, 0.8),
    );
    let twice = grade * grade + grade * 0.25 - mat3x3<f32>(0.1, 0.0, 0.0, 0.0, 0.1, 0.0, 0.0, 0.0, 0.1);
    let graded = twice * texel.rgb;
    let column = twice[1];
    let element = twice[2][0];
    return vec4<f32>(graded.rg * 0.5 + back * 0.25, column.z + element, length(turned));
}
