// pass: filter 0
// expect-line: 6
// expect-message: MULTIVIEW
// naga gives no span for an entry point's capability error: it is placed at `fn fs_main`.
@fragment
fn fs_main(@builtin(view_index) view: u32) -> @location(0) vec4<f32> {
    return vec4<f32>(f32(view));
}
