// expect: evaluates
// Vectors and booleans: swizzles in several orders and sizes, a
// component assigned through a var, vector comparisons with any, all and
// a per-component select, splats, negation and logic.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    var colour = texel.bgra;
    colour.y = texel.x * 0.5;
    colour.w = 1.0;
    let bright = texel.rgb > vec3<f32>(0.3);
    let mixed = select(vec3<f32>(0.1), colour.zyx, bright);
    let any_bright = any(bright);
    let all_bright = all(bright);
    let both = any_bright && !all_bright;
    let either = uv.x < 0.5 || uv.y < 0.25;
    let flags = vec2<bool>(both, either);
    let picked = select(-uv.yx, uv, flags);
    let spread = vec4<f32>(picked, mixed.xy) + vec4<f32>(0.5);
    return vec4<f32>(spread.xyz * 0.5, select(0.25, 0.75, both != either));
}
