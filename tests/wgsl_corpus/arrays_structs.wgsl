// expect: evaluates
// Arrays and structs: a module-scope constant array read at a computed
// index, an array of structs built in a loop, a struct returned from a
// function, and nested member access.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

const PALETTE = array<vec3<f32>, 4>(
    vec3<f32>(0.9, 0.2, 0.1),
    vec3<f32>(0.1, 0.8, 0.3),
    vec3<f32>(0.2, 0.3, 0.9),
    vec3<f32>(0.9, 0.9, 0.2),
);

struct Tap {
    offset: vec2<f32>,
    weight: f32,
}

struct Kernel {
    taps: array<Tap, 3>,
    total: f32,
}

fn kernel(spread: f32) -> Kernel {
    var result: Kernel;
    for (var i = 0; i < 3; i++) {
        let t = f32(i) - 1.0;
        result.taps[i] = Tap(vec2<f32>(t * spread, 0.0), 2.0 - abs(t));
        result.total += result.taps[i].weight;
    }
    return result;
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let k = kernel(0.05);
    var sum = vec4<f32>(0.0);
    for (var i = 0; i < 3; i++) {
        let tap = k.taps[i];
        sum += tap.weight * textureSampleLevel(source, source_sampler, uv + tap.offset, 0.0);
    }
    let index = u32(uv.x * 3.99);
    let tint = PALETTE[index];
    return vec4<f32>(sum.rgb / k.total * tint, k.taps[2].offset.x + 0.5);
}
