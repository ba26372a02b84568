// pass: filter 1
// expect-line: 8
// expect-message: must be a fragment entry point
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
@vertex
fn fs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    let p = vec4<f32>(f32(i), 0.0, 0.0, 1.0);
    return p;
}
