// The engine's live tiles (a pass's `live_tiles`, src/graph/live_tiles.rs).
// Each frame, after pass `of` draws, `fs_mark` writes 1 for each 16×16 tile
// of its texture holding colour (over a table cleared to 0), and `rows`
// then `columns` turn the marks into a summed-area table, so that how many
// marked tiles lie in any rectangle is four reads. A pass drawn on live
// tiles then draws, before its own full-screen triangle, a quad at depth 0
// (the rest cleared to 1) over each of its tiles whose rectangle, widened by `reach` on `of`, holds
// a marked tile (`vs_tile`): its triangle's depth test passes there and
// nowhere else, so the texels drawn are drawn exactly as without tiles and
// the others keep the clear, zero. `count` counts the tiles drawn.

const TILE: u32 = 16u;

// How many tiles cover `size` texels.
fn tiles_of(size: vec2<u32>) -> vec2<u32> {
    return (size + vec2<u32>(TILE - 1u)) / TILE;
}

// ---- The census of pass `of`: group 0 of `vs_census`, `fs_mark`, `rows` and `columns`.

@group(0) @binding(0) var source: texture_2d<f32>;
// (tiles.x + 1) × (tiles.y + 1), row-major; row 0 and column 0 stay 0.
@group(0) @binding(1) var<storage, read_write> table: array<u32>;

// Bits, not comparisons: ±0 are the only zeros, and NaN must not compare as one.
fn not_zero(x: f32) -> bool {
    return (bitcast<u32>(x) & 0x7fffffffu) != 0u;
}

// A triangle over the whole of `of`'s texture.
@vertex
fn vs_census(@builtin(vertex_index) index: u32) -> @builtin(position) vec4<f32> {
    let corner = vec2<f32>(f32((index << 1u) & 2u), f32(index & 2u));
    return vec4<f32>(corner.x * 2.0 - 1.0, 1.0 - corner.y * 2.0, 0.0, 1.0);
}

// Each texel marks its tile where it has colour: a fragment reads its own
// texel, as a pass's fragments do, which a CPU rasterizer does far faster
// than a compute invocation's loop over a tile (10 ms against 2–3 for a
// 1920×1080 rgba16float texture on llvmpipe). The stores race, all of 1.
@fragment
fn fs_mark(@builtin(position) position: vec4<f32>) {
    let at = vec2<u32>(position.xy);
    let texel = textureLoad(source, vec2<i32>(at), 0);
    if not_zero(texel.r) || not_zero(texel.g) || not_zero(texel.b) {
        let tile = at / TILE;
        table[(tile.y + 1u) * (tiles_of(textureDimensions(source)).x + 1u) + tile.x + 1u] = 1u;
    }
}

// The table's entries `first + k × step`, k from 1 to `count`, made their running sum.
fn running_sum(first: u32, step: u32, count: u32) {
    var sum = 0u;
    for (var k = 1u; k <= count; k++) {
        sum += table[first + k * step];
        table[first + k * step] = sum;
    }
}

@compute @workgroup_size(64)
fn rows(@builtin(global_invocation_id) id: vec3<u32>) {
    let tiles = tiles_of(textureDimensions(source));
    if id.x < tiles.y {
        running_sum((id.x + 1u) * (tiles.x + 1u), 1u, tiles.x);
    }
}

@compute @workgroup_size(64)
fn columns(@builtin(global_invocation_id) id: vec3<u32>) {
    let tiles = tiles_of(textureDimensions(source));
    if id.x < tiles.x {
        running_sum(id.x + 1u, tiles.x + 1u, tiles.y);
    }
}

// ---- A pass drawn on live tiles: group 1 of `vs_tile`, `fs_tile` and `count`.

struct Mask {
    // The pass's texture, in texels, and `of`'s.
    size: vec2<u32>,
    of_size: vec2<u32>,
    // How far on `of` (its texels, across and down) a texel of the pass reads.
    reach: vec2<f32>,
}

@group(1) @binding(0) var<storage, read> sums: array<u32>;
@group(1) @binding(1) var<uniform> mask: Mask;
@group(1) @binding(2) var<storage, read_write> live: atomic<u32>;

// Whether tile `tile` of the pass can see a marked tile of `of`.
fn is_live(tile: vec2<u32>) -> bool {
    let scale = vec2<f32>(mask.of_size) / vec2<f32>(mask.size);
    let low = vec2<f32>(tile * TILE) * scale - mask.reach;
    let high = vec2<f32>(min((tile + 1u) * TILE, mask.size)) * scale + mask.reach;
    let of_tiles = tiles_of(mask.of_size);
    let first = vec2<u32>(max(floor(low / f32(TILE)), vec2<f32>(0.0)));
    let end = vec2<u32>(min(ceil(high / f32(TILE)), vec2<f32>(of_tiles)));
    if any(end <= first) {
        return false;
    }
    let width = of_tiles.x + 1u;
    let inside = sums[end.y * width + end.x] + sums[first.y * width + first.x]
        - sums[first.y * width + end.x] - sums[end.y * width + first.x];
    return inside > 0u;
}

@vertex
fn vs_tile(@builtin(vertex_index) vertex: u32, @builtin(instance_index) instance: u32) -> @builtin(position) vec4<f32> {
    let tiles = tiles_of(mask.size);
    let tile = vec2<u32>(instance % tiles.x, instance / tiles.x);
    if !is_live(tile) {
        // Every corner at one point: nothing is drawn.
        return vec4<f32>(0.0, 0.0, 0.0, 1.0);
    }
    var corners = array<vec2<u32>, 6>(
        vec2<u32>(0u, 0u), vec2<u32>(1u, 0u), vec2<u32>(0u, 1u),
        vec2<u32>(1u, 0u), vec2<u32>(1u, 1u), vec2<u32>(0u, 1u),
    );
    let texel = vec2<f32>(min((tile + corners[vertex % 6u]) * TILE, mask.size));
    let size = vec2<f32>(mask.size);
    return vec4<f32>(texel.x / size.x * 2.0 - 1.0, 1.0 - texel.y / size.y * 2.0, 0.0, 1.0);
}

@fragment
fn fs_tile() -> @location(0) vec4<f32> {
    // Its pipeline writes depth alone.
    return vec4<f32>(0.0);
}

@compute @workgroup_size(64)
fn count(@builtin(global_invocation_id) id: vec3<u32>) {
    let tiles = tiles_of(mask.size);
    if id.x < tiles.x * tiles.y && is_live(vec2<u32>(id.x % tiles.x, id.x / tiles.x)) {
        atomicAdd(&live, 1u);
    }
}
