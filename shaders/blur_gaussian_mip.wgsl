// The Gaussian of blur_gaussian.wgsl, run on a coarser level (a pass with a
// scale below 1, fed by downsample.wgsl) so that σ spans a few texels. The
// box downsample (variance (f² − 1)/12 in full-resolution pixels, f the
// level's factor) and the bilinear upsample in combine (a tent, variance
// f²/6) blur too: σ here is reduced so the three add up to the σ asked for.

struct Frame {
    view: mat4x4<f32>,
    projection: mat4x4<f32>,
    model: mat4x4<f32>,
    normal_matrix: mat4x4<f32>,
    camera_position: vec4<f32>,
    light_direction: vec4<f32>,
    light_ambient: vec4<f32>,
    light_diffuse: vec4<f32>,
    light_specular: vec4<f32>,
    material_ambient: vec4<f32>,
    material_diffuse: vec4<f32>,
    material_specular: vec4<f32>,
    resolution: vec2<f32>,
    output_resolution: vec2<f32>,
    time: f32,
    shininess: f32,
}

struct Params {
    /// Standard deviation of the whole level in full-resolution pixels.
    /// @range(0, 64) @default(4)
    sigma: f32,
    /// 1 blurs along x, 0 along y.
    /// @range(0, 1) @default(1)
    horizontal: u32,
}

@group(0) @binding(0) var<uniform> frame: Frame;
@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(source));
    let centre = clamp(vec2<i32>(floor(uv * vec2<f32>(size))), vec2<i32>(0), size - 1);
    let horizontal = params.horizontal != 0u;
    let axis = select(vec2<i32>(0, 1), vec2<i32>(1, 0), horizontal);
    let factor = select(frame.output_resolution.y / f32(size.y), frame.output_resolution.x / f32(size.x), horizontal);
    // What the resampling already contributes comes off the variance; never below zero.
    let variance = params.sigma * params.sigma - (factor * factor - 1.0) / 12.0 - factor * factor / 6.0;
    let sigma = sqrt(max(variance, 0.0)) / factor;
    if !(sigma > 1e-3) {
        return textureLoad(source, centre, 0);
    }
    let radius = min(i32(ceil(4.0 * sigma)), max(size.x, size.y));
    let falloff = -0.5 / (sigma * sigma);
    var sum = vec4<f32>(0.0);
    var weight_sum = 0.0;
    for (var k = -radius; k <= radius; k++) {
        let weight = exp(falloff * f32(k * k));
        sum += weight * textureLoad(source, clamp(centre + k * axis, vec2<i32>(0), size - 1), 0);
        weight_sum += weight;
    }
    return sum / weight_sum;
}
