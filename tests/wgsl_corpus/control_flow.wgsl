// expect: evaluates
// Every kind of control flow: a for loop with continue, a while loop, a
// loop with a continuing block and break if, a switch with shared cases
// and a default, and a function returning early.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

fn classify(value: f32) -> f32 {
    if value < 0.1 {
        return 0.0;
    }
    if value > 0.9 {
        return 1.0;
    }
    return 0.5;
}

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let texel = textureSampleLevel(source, source_sampler, uv, 0.0);
    var odd_sum = 0.0;
    for (var i = 0; i < 9; i++) {
        if i % 2 == 0 {
            continue;
        }
        odd_sum += f32(i) * texel.r;
    }
    var halvings = 0;
    var value = 1000.0 * uv.x + 1.0;
    while value > 1.0 {
        value *= 0.5;
        halvings += 1;
    }
    var steps = 0u;
    loop {
        steps += 1u;
        continuing {
            break if steps >= u32(uv.y * 10.0) + 1u;
        }
    }
    var picked: f32;
    switch halvings % 5 {
        case 0, 1: {
            picked = 0.1;
        }
        case 2: {
            picked = 0.2;
        }
        default: {
            picked = 0.3 + classify(texel.g);
        }
    }
    return vec4<f32>(odd_sum / 16.0, f32(halvings) / 16.0, f32(steps) / 16.0, picked);
}
