// What the compute Gaussian blurs share (blur_gaussian_rows.wgsl,
// blur_gaussian_columns.wgsl): the same blur as blur_gaussian.wgsl — one
// texel per tap, the picture mirrored past its edge, weights exp(-k²/2σ²) normalised, the kernel
// cut at 4σ, σ in full-resolution pixels — but each workgroup of TILE
// invocations first loads its line of texels and the kernel's reach on both
// sides into workgroup memory once, and every tap then reads from there
// instead of the texture. A workgroup whose loaded texels have no colour
// (every red, green and blue ±0) stores transparent black and takes no tap:
// its colour would be +0 all the same, and alpha is no part of the promise
// (a zero-preserving pass promises its colour, as the engine's live tiles
// do), so on a picture whose colour is a few spots most of a level costs
// its loads alone. The importing file gives only the entry point: its
// workgroup's shape and the axis it blurs along.

#import shaderlab::edges
#import shaderlab::frame

/// Texels one workgroup blurs: its invocations, along the axis.
const TILE: i32 = 128;
/// The widest reach the workgroup's line holds, in this pass's texels: 4σ
/// at σ = 64, the top of σ's range, at full resolution.
const MAX_RADIUS: i32 = 256;

struct Params {
    /// Standard deviation in full-resolution pixels; 0 copies the input.
    /// @range(0, 64) @default(4)
    sigma: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;
@group(3) @binding(0) var output: texture_storage_2d<rgba16float, write>;

var<workgroup> line: array<vec4<f32>, 640>;
/// Non-zero once an invocation has loaded a texel with colour (workgroup
/// memory starts at zero).
var<workgroup> colour_seen: atomic<u32>;

/// Whether `texel` has colour: its red, green or blue is not ±0 (a NaN is
/// colour). Bits, not comparisons, as the engine's live tiles test a texel
/// (shaders/live_tiles.wgsl): a NaN must not compare as a zero.
fn has_colour(texel: vec4<f32>) -> bool {
    return any((bitcast<vec3<u32>>(texel.rgb) & vec3<u32>(0x7fffffffu)) != vec3<u32>(0u));
}

/// Blurs along `axis` the TILE texels from `origin`, this invocation the
/// `local`-th of them. Every invocation of the workgroup calls it.
fn blur_tile(origin: vec2<i32>, axis: vec2<i32>, local: i32) {
    let size = vec2<i32>(textureDimensions(source));
    let across = vec2<i32>(1) - axis;
    let length = dot(size, axis);
    // Full-resolution pixels per texel of the input, along the axis.
    let factor = dot(frame.output_resolution, vec2<f32>(axis)) / f32(length);
    let sigma = max(params.sigma, 0.0) / factor;
    // A vanishing σ is the identity: no taps but the centre.
    let reach = min(i32(ceil(4.0 * sigma)), max(size.x, size.y));
    let radius = select(0, min(reach, MAX_RADIUS), sigma > 1e-3);
    let start = dot(origin, axis) - radius;
    let line_of = clamp(dot(origin, across), 0, dot(size, across) - 1);
    for (var i = local; i < TILE + 2 * radius; i += TILE) {
        let along = mirrored_index(start + i, length);
        let texel = textureLoad(source, line_of * across + along * axis, 0);
        line[i] = texel;
        if has_colour(texel) {
            atomicStore(&colour_seen, 1u);
        }
    }
    workgroupBarrier();
    let centre = dot(origin, axis) + local;
    if centre >= length || dot(origin, across) >= dot(size, across) {
        return;
    }
    let texel = line_of * across + centre * axis;
    if atomicLoad(&colour_seen) == 0u {
        textureStore(output, texel, vec4<f32>(0.0));
        return;
    }
    let falloff = -0.5 / max(sigma * sigma, 1e-12);
    var sum = vec4<f32>(0.0);
    var weight_sum = 0.0;
    for (var k = -radius; k <= radius; k++) {
        let weight = exp(falloff * f32(k * k));
        sum += weight * line[local + radius + k];
        weight_sum += weight;
    }
    // weight_sum >= 1: the centre tap alone weighs exp(0).
    textureStore(output, texel, sum / weight_sum);
}
