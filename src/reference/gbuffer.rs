//! What a scene pass's fragments receive, captured on the GPU
//! (`crate::graph::capture_gbuffer`), so the shading models can be evaluated
//! in f64 from the very same interpolated inputs: every pixel holds the
//! perspective-correct barycentric coordinates of the triangle it sees and
//! the triangle's index; with the mesh and the scene's numbers as the
//! `Frame` uniform carried them, each pixel's surface follows.

use glam::{DVec3, Vec3};

use crate::gpu::TextureData;
use crate::scene::Mesh;

/// The captured G-buffer and what it was captured from.
pub struct GBuffer {
    /// Per pixel: barycentric (b0, b1, b2) and triangle index + 1 (0: background).
    pub data: TextureData,
    pub mesh: Mesh,
    pub frame: SceneFrame,
}

/// The scene's numbers as the scene passes read them from their `Frame`
/// uniform (f32, as the GPU had them; vectors padded to four).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SceneFrame {
    pub model: [[f32; 4]; 4],
    pub normal_matrix: [[f32; 4]; 4],
    pub camera_position: [f32; 4],
    pub light_direction: [f32; 4],
    pub light_ambient: [f32; 4],
    pub light_diffuse: [f32; 4],
    pub light_specular: [f32; 4],
    pub material_ambient: [f32; 4],
    pub material_diffuse: [f32; 4],
    pub material_specular: [f32; 4],
    pub shininess: f32,
}

impl GBuffer {
    /// The triangle index and barycentrics at (x, y), where a triangle covers it.
    pub(crate) fn triangle_at(&self, x: u32, y: u32) -> Option<(usize, [f64; 3])> {
        let [b0, b1, b2, id] = self.data.texel(x, y);
        (id >= 1.0).then(|| ((id - 1.0).round() as usize, [f64::from(b0), f64::from(b1), f64::from(b2)]))
    }

    /// True where (x, y) and its four neighbours are all covered: pixels on a
    /// silhouette may be covered differently by two pipelines, interior ones not.
    pub fn interior(&self, x: u32, y: u32) -> bool {
        let covered = |x: i64, y: i64| {
            x >= 0
                && y >= 0
                && x < i64::from(self.data.width)
                && y < i64::from(self.data.height)
                && self.data.texel(x as u32, y as u32)[3] >= 1.0
        };
        let (x, y) = (i64::from(x), i64::from(y));
        covered(x, y) && covered(x - 1, y) && covered(x + 1, y) && covered(x, y - 1) && covered(x, y + 1)
    }

    /// The world-space position and (unnormalised) normal interpolated at (x, y).
    pub(crate) fn surface_at(&self, triangle: usize, barycentric: [f64; 3]) -> (DVec3, DVec3) {
        let corners = [0, 1, 2].map(|k| self.mesh.indices[3 * triangle + k] as usize);
        let model = glam::Mat4::from_cols_array_2d(&self.frame.model).as_dmat4();
        let normal_matrix = glam::Mat4::from_cols_array_2d(&self.frame.normal_matrix).as_dmat4();
        let mut position = DVec3::ZERO;
        let mut normal = DVec3::ZERO;
        for (k, &corner) in corners.iter().enumerate() {
            position += barycentric[k] * model.transform_point3(self.mesh.positions[corner].as_dvec3());
            normal += barycentric[k] * normal_matrix.transform_vector3(self.mesh.normals[corner].as_dvec3());
        }
        (position, normal)
    }

    /// The world-space position and normal of vertex `index`.
    pub fn vertex(&self, index: usize) -> (DVec3, DVec3) {
        let model = glam::Mat4::from_cols_array_2d(&self.frame.model).as_dmat4();
        let normal_matrix = glam::Mat4::from_cols_array_2d(&self.frame.normal_matrix).as_dmat4();
        let normal: Vec3 = self.mesh.normals[index];
        (
            model.transform_point3(self.mesh.positions[index].as_dvec3()),
            normal_matrix.transform_vector3(normal.as_dvec3()),
        )
    }
}
