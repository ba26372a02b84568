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
