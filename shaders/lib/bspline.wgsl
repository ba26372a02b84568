// A cubic B-spline sample, for a level so coarse that bilinear filtering's
// kinks between its texels show in the picture: its weights over the 4 × 4
// texels around the point are a product of two per axis, so each axis's two
// pairs merge into one bilinear tap apiece (at the pair's weighted mean) and
// four taps read it. Smoother than bilinear, and the same blur at every
// phase: ⅓ texel² per axis, which a level blurred for it takes off its σ
// (lib/tent.wgsl). The picture is mirrored past its edge (lib/edges.wgsl).
// `#import shaderlab::bspline`.

#import shaderlab::edges

// The weights of the texels from floor(at) − 1 on, `t` the fraction of the
// way from texel floor(at) to the next.
fn bspline_weights(t: f32) -> vec4<f32> {
    let s = 1.0 - t;
    return vec4<f32>(s * s * s, 4.0 - 6.0 * t * t + 3.0 * t * t * t, 4.0 - 6.0 * s * s + 3.0 * s * s * s, t * t * t) / 6.0;
}

fn sample_bspline(source: texture_2d<f32>, source_sampler: sampler, uv: vec2<f32>) -> vec4<f32> {
    let size = vec2<f32>(textureDimensions(source));
    let at = uv * size - 0.5;
    let base = floor(at);
    let weights_x = bspline_weights(at.x - base.x);
    let weights_y = bspline_weights(at.y - base.y);
    // Each pair weighs at least ⅙: no division by zero.
    let near = vec2<f32>(weights_x.x + weights_x.y, weights_y.x + weights_y.y);
    let far = vec2<f32>(weights_x.z + weights_x.w, weights_y.z + weights_y.w);
    let near_uv = (base - 0.5 + vec2<f32>(weights_x.y, weights_y.y) / near) / size;
    let far_uv = (base + 1.5 + vec2<f32>(weights_x.w, weights_y.w) / far) / size;
    let near_far = vec2<f32>(near_uv.x, far_uv.y);
    let far_near = vec2<f32>(far_uv.x, near_uv.y);
    return near.x * near.y * textureSampleLevel(source, source_sampler, mirrored_uv(near_uv), 0.0)
        + far.x * near.y * textureSampleLevel(source, source_sampler, mirrored_uv(far_near), 0.0)
        + near.x * far.y * textureSampleLevel(source, source_sampler, mirrored_uv(near_far), 0.0)
        + far.x * far.y * textureSampleLevel(source, source_sampler, mirrored_uv(far_uv), 0.0);
}
