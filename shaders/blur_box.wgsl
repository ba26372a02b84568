// The seed's blur (section 4.2.3, blureffect.frag), as its code has it: 13
// evenly weighted bilinear taps at -0.6 … 0.6 × sample_distance in texture
// coordinates, along one axis. The seed's text calls it Gaussian; the code is
// a box, kept here on purpose. blur_gaussian.wgsl is the true Gaussian.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

struct Params {
    /// Spread of the taps in texture coordinates (the tap span is 1.2 × this).
    /// @range(0, 0.1) @default(0.01)
    sample_distance: f32,
    /// 1 blurs along x, 0 along y.
    /// @range(0, 1) @default(1)
    horizontal: u32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

const TAP_COUNT: i32 = 13;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let axis = select(vec2<f32>(0.0, 1.0), vec2<f32>(1.0, 0.0), params.horizontal != 0u);
    var sum = vec4<f32>(0.0);
    for (var i = 0; i < TAP_COUNT; i++) {
        let offset = f32(i - TAP_COUNT / 2) * 0.1;
        sum += textureSampleLevel(source, source_sampler, uv + params.sample_distance * offset * axis, 0.0);
    }
    return sum / f32(TAP_COUNT);
}
