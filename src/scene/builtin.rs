//! The built-in meshes, each already inside the unit sphere and wound
//! counter-clockwise seen from outside. `sphere` and `torus` take a
//! resolution after a colon (`sphere:128`); the default is 64.

use glam::{Vec2, Vec3};

use super::{Mesh, ModelError};

/// The names `--model` and presets accept besides a file path.
pub const BUILTIN_MODELS: [&str; 4] = ["sphere", "torus", "cube", "plane"];

const DEFAULT_RESOLUTION: u32 = 64;
const MAX_RESOLUTION: u32 = 4096;

/// The built-in mesh `name` (`sphere`, `sphere:N`, `torus`, `torus:N`,
/// `cube`, `plane`), or `None` if `name` is not one of them.
pub fn builtin_mesh(name: &str) -> Option<Result<Mesh, ModelError>> {
    let (base, resolution) = match name.split_once(':') {
        Some((base, text)) => (base, Some(text)),
        None => (name, None),
    };
    if !BUILTIN_MODELS.contains(&base) {
        return None;
    }
    let resolution = match resolution {
        None => DEFAULT_RESOLUTION,
        Some(text) => match text.parse::<u32>() {
            Ok(n) if (3..=MAX_RESOLUTION).contains(&n) && matches!(base, "sphere" | "torus") => n,
            Ok(_) if !matches!(base, "sphere" | "torus") => {
                return Some(Err(ModelError::Builtin {
                    name: name.to_string(),
                    reason: format!("the built-in model {base} takes no resolution"),
                }));
            }
            _ => {
                return Some(Err(ModelError::Builtin {
                    name: name.to_string(),
                    reason: format!("the resolution must be a whole number from 3 to {MAX_RESOLUTION}"),
                }));
            }
        },
    };
    Some(Ok(match base {
        "sphere" => uv_sphere(resolution, (resolution / 2).max(2)),
        "torus" => torus(0.7, 0.3, resolution, (resolution / 2).max(3)),
        "cube" => cube(),
        _ => plane(),
    }))
}

/// A uv-sphere of radius 1: `segments` around, `rings` from pole to pole.
fn uv_sphere(segments: u32, rings: u32) -> Mesh {
    let mut mesh = Mesh::default();
    for ring in 0..=rings {
        let theta = std::f32::consts::PI * ring as f32 / rings as f32;
        for segment in 0..=segments {
            let phi = std::f32::consts::TAU * segment as f32 / segments as f32;
            let p = Vec3::new(theta.sin() * phi.sin(), theta.cos(), theta.sin() * phi.cos());
            mesh.positions.push(p);
            mesh.normals.push(p);
            mesh.uvs.push(Vec2::new(segment as f32 / segments as f32, ring as f32 / rings as f32));
        }
    }
    let index = |ring: u32, segment: u32| ring * (segments + 1) + segment;
    for ring in 0..rings {
        for segment in 0..segments {
            let (top_left, top_right) = (index(ring, segment), index(ring, segment + 1));
            let (bottom_left, bottom_right) = (index(ring + 1, segment), index(ring + 1, segment + 1));
            // The triangles that would meet at a pole have no area: leave them out.
            if ring + 1 < rings {
                mesh.indices.extend([top_left, bottom_left, bottom_right]);
            }
            if ring > 0 {
                mesh.indices.extend([top_left, bottom_right, top_right]);
            }
        }
    }
    mesh
}

/// A torus around the y axis with radii `major` and `minor`.
fn torus(major: f32, minor: f32, segments: u32, sides: u32) -> Mesh {
    let mut mesh = Mesh::default();
    for i in 0..=segments {
        let u = std::f32::consts::TAU * i as f32 / segments as f32;
        for j in 0..=sides {
            let v = std::f32::consts::TAU * j as f32 / sides as f32;
            let normal = Vec3::new(v.cos() * u.sin(), v.sin(), v.cos() * u.cos());
            let centre = Vec3::new(major * u.sin(), 0.0, major * u.cos());
            mesh.positions.push(centre + minor * normal);
            mesh.normals.push(normal);
            mesh.uvs.push(Vec2::new(i as f32 / segments as f32, j as f32 / sides as f32));
        }
    }
    let index = |i: u32, j: u32| i * (sides + 1) + j;
    for i in 0..segments {
        for j in 0..sides {
            mesh.indices.extend([index(i, j), index(i + 1, j), index(i + 1, j + 1)]);
            mesh.indices.extend([index(i, j), index(i + 1, j + 1), index(i, j + 1)]);
        }
    }
    mesh
}

/// A cube with flat faces, its corners on the unit sphere.
fn cube() -> Mesh {
    let half = 1.0 / 3f32.sqrt();
    // (normal, u, v) with u × v = normal, so (-u-v, u-v, u+v) winds outward.
    let faces = [
        (Vec3::X, Vec3::Y, Vec3::Z),
        (Vec3::NEG_X, Vec3::Z, Vec3::Y),
        (Vec3::Y, Vec3::Z, Vec3::X),
        (Vec3::NEG_Y, Vec3::X, Vec3::Z),
        (Vec3::Z, Vec3::X, Vec3::Y),
        (Vec3::NEG_Z, Vec3::Y, Vec3::X),
    ];
    let mut mesh = Mesh::default();
    for (normal, u, v) in faces {
        let base = mesh.positions.len() as u32;
        for (du, dv) in [(-1.0, -1.0), (1.0, -1.0), (1.0, 1.0), (-1.0, 1.0)] {
            mesh.positions.push(half * (normal + du * u + dv * v));
            mesh.normals.push(normal);
            mesh.uvs.push(Vec2::new((du + 1.0) / 2.0, (1.0 - dv) / 2.0));
        }
        mesh.indices.extend([base, base + 1, base + 2, base, base + 2, base + 3]);
    }
    mesh
}

/// A square in the xz plane facing +y, its corners on the unit sphere.
fn plane() -> Mesh {
    let s = std::f32::consts::FRAC_1_SQRT_2;
    Mesh {
        positions: vec![Vec3::new(-s, 0.0, s), Vec3::new(s, 0.0, s), Vec3::new(s, 0.0, -s), Vec3::new(-s, 0.0, -s)],
        normals: vec![Vec3::Y; 4],
        uvs: vec![Vec2::new(0.0, 1.0), Vec2::new(1.0, 1.0), Vec2::new(1.0, 0.0), Vec2::new(0.0, 0.0)],
        indices: vec![0, 1, 2, 0, 2, 3],
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Every triangle's geometric normal points away from the origin: the
    /// winding is counter-clockwise seen from outside, as back-face culling needs.
    #[test]
    fn builtins_wind_outwards_and_fit_the_unit_sphere() {
        for name in BUILTIN_MODELS {
            let mesh = builtin_mesh(name).expect("a built-in").expect("valid");
            assert!(mesh.triangle_count() > 0, "{name}");
            for p in &mesh.positions {
                assert!(p.length() <= 1.0 + 1e-5, "{name}: {p} outside the unit sphere");
            }
            for triangle in mesh.indices.chunks_exact(3) {
                let [a, b, c] = [0, 1, 2].map(|k| mesh.positions[triangle[k] as usize]);
                let face = (b - a).cross(c - a);
                let centroid = (a + b + c) / 3.0;
                assert!(face.length() > 0.0, "{name}: a degenerate triangle");
                if name == "torus" {
                    // Outward from the tube's centre line, not from the origin.
                    let ring = Vec3::new(centroid.x, 0.0, centroid.z).normalize_or_zero() * 0.7;
                    assert!(face.dot(centroid - ring) > 0.0, "{name}: inward triangle");
                } else if name == "plane" {
                    assert!(face.y > 0.0);
                } else {
                    assert!(face.dot(centroid) > 0.0, "{name}: inward triangle");
                }
            }
        }
    }

    #[test]
    fn resolution_is_parsed_and_checked() {
        let coarse = builtin_mesh("sphere:8").expect("built-in").expect("valid");
        let fine = builtin_mesh("sphere:128").expect("built-in").expect("valid");
        assert!(fine.triangle_count() > 100 * coarse.triangle_count());
        assert!(builtin_mesh("sphere:2").expect("built-in").is_err());
        assert!(builtin_mesh("cube:9").expect("built-in").is_err());
        assert!(builtin_mesh("teapot").is_none());
    }
}
