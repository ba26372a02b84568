// expect: fault division by zero
// An integer division by zero: a fault in the trace, and the value WGSL
// defines for it (the dividend), which the GPU gives too.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let divisor = i32(uv.x * 0.5);
    let quotient = 37 / divisor;
    return vec4<f32>(f32(quotient) / 64.0, uv, 1.0);
}
