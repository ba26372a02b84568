// What the bloom's final passes share (combine.wgsl, combine_cubic.wgsl):
// the original plus intensity × the weighted sum of three blur levels, over
// the importing file's `params` (`intensity`, `weights`) and bindings
// (`original`, `blur1`…`blur3` with their samplers, combine.wgsl's), the
// second and third levels sampled bilinearly, the first through the
// importing file's
//
//     fn first_level(uv: vec2<f32>) -> vec3<f32>
//
// The levels may have other sizes than the target; the original has the
// target's size and is read texel for texel. `#import shaderlab::combine_levels`.

#import shaderlab::guards

fn combine_levels(uv: vec2<f32>) -> vec4<f32> {
    // The original has the target's size: load its texel, so that a NaN in it
    // cannot leak into its neighbours through the filter before the guard.
    let base = sanitised(texel_under(original, uv));
    // A level of weight 0 is not read (a bloom node binds a level twice to
    // fill a place it does not use): the same sum, one fetch fewer.
    var bloom = vec3<f32>(0.0);
    if params.weights.x != 0.0 {
        bloom += params.weights.x * first_level(uv);
    }
    if params.weights.y != 0.0 {
        bloom += params.weights.y * textureSampleLevel(blur2, blur2_sampler, uv, 0.0).rgb;
    }
    if params.weights.z != 0.0 {
        bloom += params.weights.z * textureSampleLevel(blur3, blur3_sampler, uv, 0.0).rgb;
    }
    return sanitised(vec4<f32>(base.rgb + params.intensity * bloom, base.a));
}
