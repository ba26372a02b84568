// The seed's lookup-table toon shader (section 3) with its black outline.
// N·L indexes a ramp of a few intensities. The ramp is sampled with nearest
// filtering and clamp-to-edge: the seed's pitfall was linear filtering plus
// repeat, which blends neighbouring levels and wraps the last into the first.
// The outline is an inverted hull: back faces pushed out along the normal in
// clip space, so its width is in pixels (wgpu has no wide lines). The engine
// draws it first, from vs_outline/fs_outline, and skips it at width 0.

#import shaderlab::frame
#import shaderlab::guards
#import shaderlab::mesh

struct Params {
    /// Number of intensity levels in the generated ramp (the seed's Figure 3
    /// uses 7); with one level the pipeline is compiled without the lookup.
    /// @range(1, 16) @default(7) @specialise(RAMP, 1) @ramp_levels
    levels: u32,
    /// Colour multiplied into the ramp (the seed's red, green, blue uniforms).
    /// @color @default(1, 0.55, 0.2)
    tint: vec3<f32>,
    /// Outline width in pixels; 0 skips the outline draw.
    /// @range(0, 16) @default(2) @zero_skips_outline
    outline_width: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
// The ramp this pass owns: a levels×1 texture, level i holding (i + 1) / levels.
@group(2) @binding(0) var ramp: texture_2d<f32>;
@group(2) @binding(1) var ramp_sampler: sampler;

// False in the pipeline the engine compiles while levels is 1: a one-level
// ramp holds 1 everywhere, so there is nothing to look up.
override RAMP: bool = true;

struct VertexOutput {
    @builtin(position) @invariant clip_position: vec4<f32>,
    @location(0) world_normal: vec3<f32>,
}

@vertex
fn vs_main(vertex: VertexInput) -> VertexOutput {
    let world = frame.model * vec4<f32>(vertex.position, 1.0);
    var out: VertexOutput;
    out.clip_position = frame.projection * (frame.view * world);
    out.world_normal = (frame.normal_matrix * vec4<f32>(vertex.normal, 0.0)).xyz;
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    let normal = safe_normalize(in.world_normal);
    let n_dot_l = clamp(dot(normal, frame.light_direction.xyz), 0.0, 1.0);
    var intensity = vec3<f32>(1.0);
    if RAMP {
        intensity = textureSampleLevel(ramp, ramp_sampler, vec2<f32>(n_dot_l, 0.5), 0.0).rgb;
    }
    return vec4<f32>(intensity * params.tint, 1.0);
}

@vertex
fn vs_outline(vertex: VertexInput) -> @builtin(position) vec4<f32> {
    let world = frame.model * vec4<f32>(vertex.position, 1.0);
    let clip = frame.projection * (frame.view * world);
    let normal = safe_normalize((frame.normal_matrix * vec4<f32>(vertex.normal, 0.0)).xyz);
    let clip_normal = (frame.projection * (frame.view * vec4<f32>(normal, 0.0))).xy;
    // A normal pointing straight at the camera has no screen direction: no push.
    let length_squared = dot(clip_normal, clip_normal);
    var direction = vec2<f32>(0.0);
    if length_squared > 1e-30 {
        direction = clip_normal * inverseSqrt(length_squared);
    }
    // Two NDC units span the target, and NDC is clip space divided by w.
    let offset = direction * params.outline_width * 2.0 / frame.resolution * clip.w;
    return vec4<f32>(clip.xy + offset, clip.zw);
}

@fragment
fn fs_outline() -> @location(0) vec4<f32> {
    return vec4<f32>(0.0, 0.0, 0.0, 1.0);
}
