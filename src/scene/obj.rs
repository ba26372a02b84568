//! Loading Wavefront OBJ files with tobj. Before tobj sees the text, one scan
//! checks what tobj would reject without a line number (or accept and pass on
//! as garbage): non-finite coordinates and face indices out of range. Every
//! error names the file, and the line where there is one.

use std::path::Path;

use glam::{Vec2, Vec3};

use super::{Mesh, ModelError};

/// Loads `path`, triangulates its polygons, computes smooth normals where the
/// file has none (or has zero ones), and fits the mesh into the unit sphere.
pub fn load_obj(path: &Path) -> Result<Mesh, ModelError> {
    let error = |line: Option<usize>, reason: String| ModelError::Obj { path: path.to_path_buf(), line, reason };
    let bytes = std::fs::read(path).map_err(|e| error(None, format!("cannot read it: {e}")))?;
    let text = std::str::from_utf8(&bytes).map_err(|e| {
        let line = bytes[..e.valid_up_to()].iter().filter(|&&b| b == b'\n').count() + 1;
        error(Some(line), "not a text OBJ file (the bytes are not UTF-8)".to_string())
    })?;
    scan(text).map_err(|(line, reason)| error(Some(line), reason))?;

    let options = tobj::LoadOptions { single_index: true, triangulate: true, ignore_points: true, ignore_lines: true };
    // Materials are not used: the preset's material applies to the whole model.
    let (models, _materials) =
        tobj::load_obj_buf(&mut text.as_bytes(), &options, |_| Err(tobj::LoadError::OpenFileFailed))
            .map_err(|e| error(None, format!("tobj could not parse it: {e}")))?;

    let mut mesh = Mesh::default();
    let mut has_all_normals = true;
    for model in &models {
        let source = &model.mesh;
        let base = mesh.positions.len() as u32;
        let count = source.positions.len() / 3;
        mesh.positions.extend(source.positions.chunks_exact(3).map(|p| Vec3::new(p[0], p[1], p[2])));
        if source.normals.len() == source.positions.len() {
            mesh.normals.extend(source.normals.chunks_exact(3).map(|n| Vec3::new(n[0], n[1], n[2])));
        } else {
            has_all_normals = false;
            mesh.normals.extend(std::iter::repeat_n(Vec3::ZERO, count));
        }
        if source.texcoords.len() / 2 == count {
            // OBJ's v runs upwards, texture rows downwards.
            mesh.uvs.extend(source.texcoords.chunks_exact(2).map(|t| Vec2::new(t[0], 1.0 - t[1])));
        } else {
            mesh.uvs.extend(std::iter::repeat_n(Vec2::ZERO, count));
        }
        mesh.indices.extend(source.indices.iter().map(|&i| base + i));
    }
    if mesh.indices.is_empty() {
        return Err(error(None, "it has no faces (is it an OBJ file?)".to_string()));
    }
    if let Some(&bad) = mesh.indices.iter().find(|&&i| i as usize >= mesh.positions.len()) {
        return Err(error(
            None,
            format!("a face refers to vertex {bad}, beyond the {} there are", mesh.positions.len()),
        ));
    }

    let file_normals = mesh.normals.clone();
    let usable = |n: &Vec3| n.is_finite() && n.length_squared() > 1e-12;
    if !has_all_normals || !file_normals.iter().all(usable) {
        mesh.compute_smooth_normals();
        // Keep every normal the file gives that can be used; replace the others.
        for (computed, given) in mesh.normals.iter_mut().zip(&file_normals) {
            if usable(given) {
                *computed = given.normalize_or_zero();
            }
        }
    }
    mesh.fit_unit_sphere();
    Ok(mesh)
}

/// Checks vertex coordinates and face indices line by line; the error is (line, reason).
fn scan(text: &str) -> Result<(), (usize, String)> {
    let (mut positions, mut texcoords, mut normals) = (0i64, 0i64, 0i64);
    for (number, line) in text.lines().enumerate().map(|(i, line)| (i + 1, line.trim())) {
        let mut words = line.split_whitespace();
        match words.next() {
            Some("v") => {
                positions += 1;
                let coordinates: Vec<&str> = words.take(3).collect();
                if coordinates.len() < 3 {
                    return Err((number, "a vertex needs three coordinates".to_string()));
                }
                for word in coordinates {
                    match word.parse::<f32>() {
                        Ok(value) if value.is_finite() => {}
                        Ok(_) => return Err((number, format!("vertex coordinate {word} is not a finite number"))),
                        Err(_) => return Err((number, format!("vertex coordinate {word:?} is not a number"))),
                    }
                }
            }
            Some("vt") => texcoords += 1,
            Some("vn") => normals += 1,
            Some("f") => {
                for corner in words {
                    let mut parts = corner.split('/');
                    for (kind, defined) in
                        [("vertex", positions), ("texture coordinate", texcoords), ("normal", normals)]
                    {
                        let Some(part) = parts.next().filter(|part| !part.is_empty()) else { continue };
                        let index: i64 = part.parse().map_err(|_| {
                            (number, format!("face corner {corner:?} has a {kind} index that is not a number"))
                        })?;
                        // OBJ indices count from 1; negative ones count back from the last defined.
                        let resolved = if index < 0 { defined + index + 1 } else { index };
                        if resolved < 1 || resolved > defined {
                            return Err((
                                number,
                                format!(
                                    "face corner {corner:?} refers to {kind} {index}, but only {defined} are defined above it"
                                ),
                            ));
                        }
                    }
                }
            }
            _ => {}
        }
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A unit cube around the origin as OBJ text: eight corners, six quads
    /// counter-clockwise seen from outside, no normals.
    const CUBE: &str = "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
        f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n";

    fn load(name: &str, text: &str) -> Mesh {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join(name);
        std::fs::write(&path, text).expect("writes");
        load_obj(&path).unwrap_or_else(|error| panic!("{name}: {error}"))
    }

    /// `text` with every face index written relative to the end (OBJ's negative indices).
    fn with_negative_indices(text: &str) -> String {
        let mut defined = 0i64;
        let mut lines = Vec::new();
        for line in text.lines() {
            if line.starts_with("v ") {
                defined += 1;
                lines.push(line.to_string());
            } else if let Some(corners) = line.strip_prefix("f ") {
                let relative: Vec<String> = corners
                    .split_whitespace()
                    .map(|c| (c.parse::<i64>().expect("index") - defined - 1).to_string())
                    .collect();
                lines.push(format!("f {}", relative.join(" ")));
            } else {
                lines.push(line.to_string());
            }
        }
        lines.join("\n")
    }

    #[test]
    fn polygons_of_any_size_are_triangulated() {
        let mesh = load(
            "ngons.obj",
            r#"v 0 0 0
v 1 0 0
v 1.5 1 0
v 0.5 1.6 0
v -0.5 1 0
v 0 0 1
v 1 0 1
v 1 1 1
v 0 1 1
f 1 2 3 4 5
f 6 7 8 9
"#,
        );
        assert_eq!(mesh.triangle_count(), 3 + 2, "a pentagon is three triangles, a quad two");
        assert!(mesh.indices.iter().all(|&i| (i as usize) < mesh.positions.len()));
    }

    #[test]
    fn missing_normals_are_computed_and_point_outwards() {
        let mesh = load("cube.obj", CUBE);
        assert_eq!(mesh.triangle_count(), 12);
        for (position, normal) in mesh.positions.iter().zip(&mesh.normals) {
            assert!((normal.length() - 1.0).abs() < 1e-5, "{normal} is not unit length");
            assert!(normal.dot(*position) > 0.5 * position.length(), "{normal} at {position} points inwards");
        }
        let radius = mesh.positions.iter().map(|p| p.length()).fold(0.0, f32::max);
        assert!((radius - 1.0).abs() < 1e-5, "fitted into the unit sphere: {radius}");
    }

    #[test]
    fn negative_indices_mean_the_same_faces() {
        let negative = with_negative_indices(CUBE);
        assert!(negative.contains("f -8 -5 -6 -7"), "{negative}");
        let (positive, negative) = (load("cube.obj", CUBE), load("negative.obj", &negative));
        assert_eq!(positive.indices, negative.indices);
        assert_eq!(positive.positions, negative.positions);
        assert_eq!(positive.normals, negative.normals);
    }

    #[test]
    fn several_objects_are_one_mesh_each_with_its_own_vertices() {
        let text = "o first\nv 0 0 0\nv 1 0 0\nv 0 1 0\nvt 0 0\nvt 1 0\nvt 0 1\nf 1/1 2/2 3/3\n\
            o second\nv 0 0 2\nv 1 0 2\nv 0 1 2\nvn 0 0 1\nf 4//1 5//1 6//1\n";
        let mesh = load("two.obj", text);
        assert_eq!(mesh.triangle_count(), 2);
        let second: Vec<Vec3> = mesh.indices[3..].iter().map(|&i| mesh.positions[i as usize]).collect();
        assert!(second.iter().all(|p| (p.z - second[0].z).abs() < 1e-6) && second[0].z > 0.0, "{second:?}");
        let first: Vec<u32> = mesh.indices[..3].to_vec();
        assert!(first.iter().all(|i| !mesh.indices[3..].contains(i)), "the objects share no vertex");
        // The second object's normals are the file's; OBJ's v runs up, texture rows down.
        assert!(mesh.indices[3..].iter().all(|&i| mesh.normals[i as usize] == Vec3::Z));
        assert!(mesh.indices[..3].iter().any(|&i| mesh.uvs[i as usize] == Vec2::new(0.0, 0.0)));
        assert!(mesh.indices[..3].iter().any(|&i| mesh.uvs[i as usize] == Vec2::new(0.0, 1.0)));
    }
}
