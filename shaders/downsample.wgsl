// A box downsample: each output texel is the mean of the input texels whose
// centres fall inside it (an f × f block when the sizes divide). The first
// step of gaussian-mip: blurring at a coarser level costs a fraction of the taps.
//
// @zero_preserving: zero colour in gives zero colour out, so the engine may skip
// this pass (its texture cleared) while everything it reads is known to be zero.

#import shaderlab::frame
#import shaderlab::guards

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let input = vec2<i32>(textureDimensions(source));
    let ratio = vec2<f32>(input) / frame.resolution;
    let texel = floor(uv * frame.resolution);
    // Input texel i lies inside when its centre i + 0.5 is in [texel, texel + 1) × ratio.
    let first = clamp(vec2<i32>(ceil(texel * ratio - 0.5)), vec2<i32>(0), input);
    let last = clamp(vec2<i32>(ceil((texel + 1.0) * ratio - 0.5)), vec2<i32>(0), input);
    var sum = vec4<f32>(0.0);
    for (var y = first.y; y < last.y; y++) {
        for (var x = first.x; x < last.x; x++) {
            sum += textureLoad(source, vec2<i32>(x, y), 0);
        }
    }
    let count = (last.x - first.x) * (last.y - first.y);
    // An output texel holding no input centre (upsampling) takes the nearest one.
    if count == 0 {
        return texel_under(source, uv);
    }
    return sum / f32(count);
}
