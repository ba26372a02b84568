// expect: evaluates
// Pointers into the caller's variables: a whole struct written through
// its pointer, a member's pointer, and a function taking a pointer that
// calls another with it.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

struct Accumulator {
    total: vec3<f32>,
    count: f32,
}

fn add_to(acc: ptr<function, Accumulator>, colour: vec3<f32>) {
    (*acc).total += colour;
    (*acc).count += 1.0;
}

fn scale(value: ptr<function, f32>, by: f32) {
    *value = *value * by;
}

fn scale_twice(value: ptr<function, f32>) {
    scale(value, 0.5);
    scale(value, 3.0);
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    var acc = Accumulator(vec3<f32>(0.0), 0.0);
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    add_to(&acc, texel.rgb);
    add_to(&acc, vec3<f32>(0.25, 0.5, 0.75));
    var weight = uv.x + 1.0;
    scale_twice(&weight);
    return vec4<f32>(acc.total / acc.count, weight);
}
