//! The seed's light and material terms (gl_LightSource[0], gl_FrontMaterial):
//! one directional light with ambient, diffuse and specular colours, and a
//! material with the same three colours and a shininess.

use glam::Vec3;
use serde::{Deserialize, Serialize};

/// A directional light.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Light {
    /// Direction from the surface towards the light, world space; need not be
    /// unit length. A zero vector means no directional light (ambient only).
    pub direction: [f32; 3],
    pub ambient: [f32; 3],
    pub diffuse: [f32; 3],
    pub specular: [f32; 3],
}

impl Default for Light {
    fn default() -> Self {
        Self { direction: [0.4, 0.7, 0.6], ambient: [1.0; 3], diffuse: [1.0; 3], specular: [1.0; 3] }
    }
}

impl Light {
    /// The unit direction towards the light, or zero where none is given.
    pub(crate) fn unit_direction(&self) -> Vec3 {
        let direction = Vec3::from(self.direction);
        if direction.is_finite() { direction.normalize_or_zero() } else { Vec3::ZERO }
    }
}

/// A surface material.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct Material {
    pub ambient: [f32; 3],
    pub diffuse: [f32; 3],
    pub specular: [f32; 3],
    /// The exponent of the specular lobe; larger is sharper.
    pub shininess: f32,
}

impl Default for Material {
    fn default() -> Self {
        Self { ambient: [0.25, 0.3, 0.45], diffuse: [0.35, 0.5, 0.9], specular: [1.0; 3], shininess: 32.0 }
    }
}
