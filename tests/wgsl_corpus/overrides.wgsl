// expect: evaluates
// Override constants at their defaults, one computed from another.

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

override strength: f32 = 0.75;
override lifted: f32 = strength * 0.2;
override invert: bool = true;
override taps: i32 = 3;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    var sum = vec4<f32>(0.0);
    for (var i = 0; i < taps; i++) {
        sum += textureSampleLevel(source, source_sampler, uv + vec2<f32>(f32(i) * 0.03, 0.0), 0.0);
    }
    let average = sum / f32(taps);
    let shaped = select(average.rgb, 1.0 - average.rgb, invert) * strength + lifted;
    return vec4<f32>(shaped, 1.0);
}
