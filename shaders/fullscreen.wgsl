// The engine's full-screen vertex stage for filter passes. It is a module of
// its own (wgpu takes the vertex and fragment stages from different modules),
// so the line numbers in a filter author's file stay the author's.

struct FullscreenOutput {
    @builtin(position) position: vec4<f32>,
    // (0, 0) at the top-left texel's corner, (1, 1) at the bottom-right's:
    // the same convention as textureSample, so uv samples texel centres.
    @location(0) uv: vec2<f32>,
}

// One triangle that covers the whole target: no diagonal seam, no vertex buffer.
@vertex
fn vs_main(@builtin(vertex_index) index: u32) -> FullscreenOutput {
    let uv = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    var out: FullscreenOutput;
    out.position = vec4<f32>(uv.x * 2.0 - 1.0, 1.0 - uv.y * 2.0, 0.0, 1.0);
    out.uv = uv;
    return out;
}
