// The seed's Phong lighting terms (section 2) — ambient, diffuse and a
// specular lobe gated by N·L — with their parameters, written once for the
// two shaders that evaluate them: phong.wgsl per fragment, gouraud.wgsl per
// vertex. `#import shaderlab::phong_lighting` (it imports frame and guards).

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

// The light reflected towards the eye by a surface of unit `normal`, seen
// along the unit `to_eye`.
fn phong_lighting(normal: vec3<f32>, to_eye: vec3<f32>) -> vec3<f32> {
    let to_light = frame.light_direction.xyz;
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
    return ambient + diffuse + specular;
}
