//! A triangle mesh as the GPU draws it, and the two fixes every loaded mesh
//! gets: smooth normals where the file has none, and fitting into the unit
//! sphere so the default camera frames any model.

use glam::{DVec3, Vec2, Vec3};

/// One vertex as the scene shaders read it: `@location(0)` position,
/// `@location(1)` normal, `@location(2)` uv.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct Vertex {
    pub position: [f32; 3],
    pub normal: [f32; 3],
    pub uv: [f32; 2],
}

/// An indexed triangle list.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Mesh {
    pub positions: Vec<Vec3>,
    pub normals: Vec<Vec3>,
    pub uvs: Vec<Vec2>,
    /// Three indices per triangle, counter-clockwise seen from outside.
    pub indices: Vec<u32>,
}

impl Mesh {
    /// Number of triangles (what the loaders' tests count).
    #[cfg(test)]
    pub(crate) fn triangle_count(&self) -> usize {
        self.indices.len() / 3
    }

    /// The vertices interleaved for a vertex buffer.
    pub fn vertices(&self) -> Vec<Vertex> {
        (0..self.positions.len())
            .map(|i| Vertex {
                position: self.positions[i].to_array(),
                normal: self.normals.get(i).copied().unwrap_or(Vec3::ZERO).to_array(),
                uv: self.uvs.get(i).copied().unwrap_or(Vec2::ZERO).to_array(),
            })
            .collect()
    }

    /// Smooth normals: each triangle's normal, weighted by its area, summed at
    /// every vertex that shares the corner's position. Welding by position
    /// (not by index) keeps texture seams from showing as shading seams.
    /// Zero-area triangles add nothing; a vertex no triangle lights gets +y.
    pub(crate) fn compute_smooth_normals(&mut self) {
        let mut by_position: std::collections::HashMap<[u32; 3], DVec3> = std::collections::HashMap::new();
        let key = |p: Vec3| [p.x.to_bits(), p.y.to_bits(), p.z.to_bits()];
        for triangle in self.indices.chunks_exact(3) {
            let [a, b, c] = [0, 1, 2].map(|k| self.positions[triangle[k] as usize].as_dvec3());
            // The cross product's length is twice the area: area weighting for free.
            let face = (b - a).cross(c - a);
            if !face.is_finite() {
                continue;
            }
            for &index in triangle {
                *by_position.entry(key(self.positions[index as usize])).or_default() += face;
            }
        }
        self.normals = self
            .positions
            .iter()
            .map(|&p| {
                let sum = by_position.get(&key(p)).copied().unwrap_or_default();
                let normal = sum.normalize_or_zero();
                if normal == DVec3::ZERO { Vec3::Y } else { normal.as_vec3() }
            })
            .collect();
    }

    /// Moves the bounding box's centre to the origin and scales the mesh so
    /// its farthest vertex lies on the unit sphere. Done in f64 so that
    /// coordinates near f32's range (1e20 and more) do not overflow.
    pub(crate) fn fit_unit_sphere(&mut self) {
        if self.positions.is_empty() {
            return;
        }
        let (min, max) = self.positions.iter().fold((DVec3::splat(f64::MAX), DVec3::splat(f64::MIN)), |(lo, hi), p| {
            (lo.min(p.as_dvec3()), hi.max(p.as_dvec3()))
        });
        let centre = (min + max) * 0.5;
        let radius = self.positions.iter().map(|p| (p.as_dvec3() - centre).length()).fold(0.0, f64::max);
        let scale = if radius > 0.0 && radius.is_finite() { 1.0 / radius } else { 1.0 };
        for p in &mut self.positions {
            *p = ((p.as_dvec3() - centre) * scale).as_vec3();
        }
    }
}
