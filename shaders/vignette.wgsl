// The compute example: a vignette, each texel darkened by 1 − strength × d²,
// d its distance from the centre in uv scaled so the corners are at 1.
// `cs_main` runs once per texel in 8×8 workgroups; the last workgroups reach
// past the edge and skip what lies there.

#import shaderlab::frame

struct Params {
    /// How dark the corners get: 0 leaves the image as it is.
    /// @range(0, 1) @default(0.5)
    strength: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
@group(3) @binding(0) var output: texture_storage_2d<rgba16float, write>;

@compute @workgroup_size(8, 8, 1)
fn cs_main(@builtin(global_invocation_id) id: vec3<u32>) {
    let size = vec2<u32>(frame.resolution);
    if (id.x >= size.x || id.y >= size.y) {
        return;
    }
    let centred = (vec2<f32>(id.xy) + 0.5) / frame.resolution - 0.5;
    let factor = 1.0 - params.strength * 2.0 * dot(centred, centred);
    let texel = textureLoad(source, id.xy, 0);
    textureStore(output, id.xy, vec4<f32>(texel.rgb * factor, texel.a));
}
