// A tent downsample to half size (lib/tent.wgsl): each input texel spread
// over the output texels around it as a bilinear splat, 4 × 4 texel loads.
// gaussian-mip halves its bright pass this way, step by step, down to the
// level where a Gaussian spans two texels: a box would move a lone texel to
// its block's centre, and that shift is most of a box level's error.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::edges
#import shaderlab::frame
#import shaderlab::tent

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let size = vec2<i32>(textureDimensions(source));
    let at = uv * vec2<f32>(size) - 0.5;
    let ratio = vec2<f32>(size) / frame.resolution;
    let weights_x = tent_axis(at.x, ratio.x);
    let weights_y = tent_axis(at.y, ratio.y);
    let corner = vec2<i32>(tent_first(at.x), tent_first(at.y));
    var sum = vec4<f32>(0.0);
    for (var row = 0; row < 4; row++) {
        var across = vec4<f32>(0.0);
        for (var column = 0; column < 4; column++) {
            let texel = mirrored_texel(corner + vec2<i32>(column, row), size);
            across += weights_x[column] * textureLoad(source, texel, 0);
        }
        sum += weights_y[row] * across;
    }
    return sum;
}
