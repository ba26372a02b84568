// Phong shading, per fragment: the seed's phong.vert/phong.frag (section 2).
// Lighting is evaluated in world space from the interpolated normal and
// position; the seed's eye-space version gives the same picture.

#import shaderlab::frame
#import shaderlab::guards

struct Params {
    /// Ambient coefficient (the seed's Ka).
    /// @range(0, 1) @default(0.2)
    ka: f32,
    /// Diffuse coefficient (the seed's Kd).
    /// @range(0, 1) @default(0.8)
    kd: f32,
    /// Specular coefficient (the seed's Ks); at 0 the pipeline is compiled
    /// without the specular term.
    /// @range(0, 1) @default(0.6) @specialise(SPECULAR)
    ks: f32,
}

@group(1) @binding(0) var<uniform> params: Params;

// False in the pipeline the engine compiles while ks is 0: no reflection, no pow.
override SPECULAR: bool = true;

struct VertexInput {
    @location(0) position: vec3<f32>,
    @location(1) normal: vec3<f32>,
    @location(2) uv: vec2<f32>,
}

struct VertexOutput {
    @builtin(position) @invariant clip_position: vec4<f32>,
    @location(0) world_position: vec3<f32>,
    @location(1) world_normal: vec3<f32>,
}

@vertex
fn vs_main(vertex: VertexInput) -> VertexOutput {
    let world = frame.model * vec4<f32>(vertex.position, 1.0);
    var out: VertexOutput;
    out.clip_position = frame.projection * (frame.view * world);
    out.world_position = world.xyz;
    // The inverse transpose keeps normals perpendicular under non-uniform scale.
    out.world_normal = (frame.normal_matrix * vec4<f32>(vertex.normal, 0.0)).xyz;
    return out;
}

@fragment
fn fs_main(in: VertexOutput) -> @location(0) vec4<f32> {
    // Interpolated normals are shorter than one between vertices: renormalise.
    let normal = safe_normalize(in.world_normal);
    let to_light = frame.light_direction.xyz;
    let to_eye = safe_normalize(frame.camera_position.xyz - in.world_position);
    // The seed's pitfall: reflect() wants the light travelling towards the surface.
    let n_dot_l = dot(normal, to_light);

    let ambient = params.ka * frame.material_ambient.rgb * frame.light_ambient.rgb;
    let diffuse = params.kd * frame.material_diffuse.rgb * frame.light_diffuse.rgb
        * clamp(n_dot_l, 0.0, 1.0);
    // The seed lets a highlight appear on the unlit side; it is gated by N·L here.
    var specular = vec3<f32>(0.0);
    if SPECULAR {
        let reflected = reflect(-to_light, normal);
        let lobe = safe_pow(clamp(dot(reflected, to_eye), 0.0, 1.0), frame.shininess);
        specular = params.ks * frame.material_specular.rgb * frame.light_specular.rgb
            * select(0.0, lobe, n_dot_l > 0.0);
    }
    return vec4<f32>(ambient + diffuse + specular, 1.0);
}
