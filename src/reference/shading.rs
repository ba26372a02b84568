//! The seed's shading models in f64, evaluated from a captured G-buffer:
//! Phong per pixel from the interpolated position and normal, Gouraud per
//! vertex then interpolated, and the toon ramp lookup.

use glam::DVec3;

use super::{GBuffer, Image64};

/// A shading model with its parameters, as the shaders in shaders/ take them.
#[derive(Clone, Debug, PartialEq)]
pub enum ShadingModel {
    Phong {
        ka: f64,
        kd: f64,
        ks: f64,
    },
    Gouraud {
        ka: f64,
        kd: f64,
        ks: f64,
    },
    /// `ramp` holds the ramp's texel values (see `graph::ramp_values`).
    Toon {
        ramp: Vec<f64>,
        tint: [f64; 3],
    },
}

/// The reference image and which of its pixels can be compared.
pub struct ShadedReference {
    pub image: Image64,
    /// Interior pixels of the model, and for the toon model those whose N·L
    /// is not within 1e-3 of a ramp step (where f32 and f64 may pick
    /// neighbouring levels).
    pub comparable: Vec<bool>,
}

fn v3(values: [f32; 4]) -> DVec3 {
    DVec3::new(f64::from(values[0]), f64::from(values[1]), f64::from(values[2]))
}

fn safe_normalize(v: DVec3) -> DVec3 {
    if v.length_squared() <= 1e-30 { DVec3::ZERO } else { v * v.length_recip() }
}

fn safe_pow(base: f64, exponent: f64) -> f64 {
    if exponent <= 0.0 {
        1.0
    } else if base <= 0.0 {
        0.0
    } else {
        base.powf(exponent)
    }
}

/// The Phong terms of phong.wgsl and gouraud.wgsl at one surface point.
fn phong_terms(gbuffer: &GBuffer, position: DVec3, normal: DVec3, (ka, kd, ks): (f64, f64, f64)) -> DVec3 {
    let frame = &gbuffer.frame;
    let normal = safe_normalize(normal);
    let to_light = v3(frame.light_direction);
    let to_eye = safe_normalize(v3(frame.camera_position) - position);
    let reflected = 2.0 * normal.dot(to_light) * normal - to_light;
    let n_dot_l = normal.dot(to_light);
    let ambient = ka * v3(frame.material_ambient) * v3(frame.light_ambient);
    let diffuse = kd * v3(frame.material_diffuse) * v3(frame.light_diffuse) * n_dot_l.clamp(0.0, 1.0);
    let lobe = safe_pow(reflected.dot(to_eye).clamp(0.0, 1.0), f64::from(frame.shininess));
    let specular = ks * v3(frame.material_specular) * v3(frame.light_specular) * if n_dot_l > 0.0 { lobe } else { 0.0 };
    ambient + diffuse + specular
}

/// Shades every covered pixel of `gbuffer` with `model` in f64.
pub fn shade_gbuffer(gbuffer: &GBuffer, model: &ShadingModel) -> ShadedReference {
    let (width, height) = (gbuffer.data.width, gbuffer.data.height);
    let mut image = Image64::new(width, height);
    let mut comparable = vec![false; (width * height) as usize];
    for y in 0..height {
        for x in 0..width {
            let Some((triangle, barycentric)) = gbuffer.triangle_at(x, y) else { continue };
            let index = (y * width + x) as usize;
            let mut usable = gbuffer.interior(x, y);
            let colour = match model {
                ShadingModel::Phong { ka, kd, ks } => {
                    let (position, normal) = gbuffer.surface_at(triangle, barycentric);
                    phong_terms(gbuffer, position, normal, (*ka, *kd, *ks))
                }
                ShadingModel::Gouraud { ka, kd, ks } => (0..3)
                    .map(|k| {
                        let (position, normal) = gbuffer.vertex(gbuffer.mesh.indices[3 * triangle + k] as usize);
                        barycentric[k] * phong_terms(gbuffer, position, normal, (*ka, *kd, *ks))
                    })
                    .sum(),
                ShadingModel::Toon { ramp, tint } => {
                    let (_, normal) = gbuffer.surface_at(triangle, barycentric);
                    let n_dot_l = safe_normalize(normal).dot(v3(gbuffer.frame.light_direction)).clamp(0.0, 1.0);
                    // Nearest filtering with clamp-to-edge picks texel floor(u × width).
                    let position = n_dot_l * ramp.len() as f64;
                    let level = (position.floor() as usize).min(ramp.len() - 1);
                    let near_step = (position - position.round()).abs() < 1e-3
                        && position > 0.5
                        && position < ramp.len() as f64 - 0.5;
                    usable &= !near_step;
                    DVec3::from_array(*tint) * ramp[level]
                }
            };
            image.texels[index] = [colour.x, colour.y, colour.z, 1.0];
            comparable[index] = usable;
        }
    }
    ShadedReference { image, comparable }
}
