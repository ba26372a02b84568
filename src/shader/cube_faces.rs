//! The engine's cube: six square faces in OpenGL's and Vulkan's order (+X,
//! −X, +Y, −Y, +Z, −Z, a cube texture's layers), each face's texel (s, t)
//! — t down its rows, row 0 first — the direction that the cube lookup of
//! both APIs maps to it (the OpenGL 4.6 specification, table 8.19: the
//! major axis picks the face, the other two give s and t). A cube is shown
//! and stored as a picture in a cross of its faces, four wide and three tall:
//!
//! ```text
//!       +Y
//!   −X  +Z  +X  −Z
//!       −Y
//! ```
//!
//! each face upright as seen from inside, so edges that meet in the cube
//! meet in the cross. A Cubemap pass draws into that cross
//! (`glsl/shadertoy/cubemap.rs` reads the same tables), the graph copies
//! its cells into a cube's layers, an image cube is laid into one, and the
//! debugger samples a cube by them.

use std::fmt::Write as _;

/// Where face k lies in the cross: its column and row.
pub const FACE_CELLS: [(u32, u32); 6] = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];

/// The cross's size in faces.
pub const CROSS_CELLS: (u32, u32) = (4, 3);

/// Face k's axes: the major axis, and the directions u = 2s − 1 and
/// v = 2t − 1 point along; the texel (s, t) looks along `major + u·U + v·V`.
const FACE_AXES: [[[f64; 3]; 3]; 6] = [
    [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, -1.0, 0.0]],
    [[-1.0, 0.0, 0.0], [0.0, 0.0, 1.0], [0.0, -1.0, 0.0]],
    [[0.0, 1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, 1.0]],
    [[0.0, -1.0, 0.0], [1.0, 0.0, 0.0], [0.0, 0.0, -1.0]],
    [[0.0, 0.0, 1.0], [1.0, 0.0, 0.0], [0.0, -1.0, 0.0]],
    [[0.0, 0.0, -1.0], [-1.0, 0.0, 0.0], [0.0, -1.0, 0.0]],
];

/// The direction (not normalised) that face `face`'s point (s, t), each
/// 0…1 across the face, looks along.
pub fn face_direction(face: usize, s: f64, t: f64) -> [f64; 3] {
    let [major, u_axis, v_axis] = FACE_AXES[face % 6];
    let (u, v) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    std::array::from_fn(|i| major[i] + u * u_axis[i] + v * v_axis[i])
}

/// The face `direction` meets and the point (s, t) on it, as the cube
/// lookup picks them: the axis of the largest magnitude (x before y before
/// z where two tie), its sign the face. `None` for the zero direction.
pub fn face_at(direction: [f64; 3]) -> Option<(usize, f64, f64)> {
    let [x, y, z] = direction.map(f64::abs);
    let axis = if x >= y && x >= z {
        0
    } else if y >= z {
        1
    } else {
        2
    };
    let major = direction[axis];
    if major == 0.0 || !major.is_finite() {
        return None;
    }
    let face = 2 * axis + usize::from(major < 0.0);
    let [_, u_axis, v_axis] = FACE_AXES[face];
    let dot = |a: [f64; 3]| (a[0] * direction[0] + a[1] * direction[1] + a[2] * direction[2]) / major.abs();
    Some((face, (dot(u_axis) + 1.0) / 2.0, (dot(v_axis) + 1.0) / 2.0))
}

/// GLSL: `sl_cube_face(vec2 cell)`, the face of a cross's cell (−1 where
/// none lies), and `sl_cube_direction(int face, vec2 st)`, from the same tables.
pub(crate) fn glsl_functions() -> String {
    let mut cells = vec![-1i32; (CROSS_CELLS.0 * CROSS_CELLS.1) as usize];
    for (face, (column, row)) in FACE_CELLS.iter().enumerate() {
        cells[(row * CROSS_CELLS.0 + column) as usize] = face as i32;
    }
    let cells: Vec<String> = cells.iter().map(i32::to_string).collect();
    let axes: Vec<String> =
        FACE_AXES.iter().flatten().map(|[x, y, z]| format!("vec3({x:.1}, {y:.1}, {z:.1})")).collect();
    let mut text = String::new();
    let _ = write!(
        text,
        "// The cube's faces in a cross {columns} wide and {rows} tall: the face of each cell, row after row.\n\
         int sl_cube_face(vec2 cell) {{\n\
         \x20   int sl_cells[{count}] = int[]({cells});\n\
         \x20   return sl_cells[int(cell.y) * {columns} + int(cell.x)];\n\
         }}\n\
         // Face k's major axis and the axes of u = 2s - 1 and v = 2t - 1 (t down the face).\n\
         vec3 sl_cube_direction(int face, vec2 st) {{\n\
         \x20   vec3 sl_axes[18] = vec3[]({axes});\n\
         \x20   vec2 uv = 2.0 * st - 1.0;\n\
         \x20   return sl_axes[3 * face] + uv.x * sl_axes[3 * face + 1] + uv.y * sl_axes[3 * face + 2];\n\
         }}\n",
        columns = CROSS_CELLS.0,
        rows = CROSS_CELLS.1,
        count = cells.len(),
        cells = cells.join(", "),
        axes = axes.join(", "),
    );
    text
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_texel_direction_looks_back_at_its_own_face_and_point() {
        for face in 0..6 {
            for (s, t) in [(0.5, 0.5), (0.1, 0.8), (0.9, 0.2), (0.3, 0.3)] {
                let (found, s2, t2) = face_at(face_direction(face, s, t)).expect("a direction");
                assert_eq!(found, face);
                assert!((s - s2).abs() < 1e-12 && (t - t2).abs() < 1e-12, "face {face} ({s}, {t}) → ({s2}, {t2})");
            }
        }
        assert_eq!(face_at([0.0; 3]), None);
    }

    #[test]
    fn faces_that_meet_in_the_cube_meet_in_the_cross() {
        // The right edge of a face and the left edge of the face beside it in the cross's row look the same way.
        for (left, right) in [(1, 4), (4, 0), (0, 5)] {
            let a = face_direction(left, 1.0, 0.5);
            let b = face_direction(right, 0.0, 0.5);
            assert_eq!(a, b, "faces {left} and {right}");
        }
        // +Y's bottom edge meets +Z's top, and +Z's bottom −Y's top.
        assert_eq!(face_direction(2, 0.5, 1.0), face_direction(4, 0.5, 0.0));
        assert_eq!(face_direction(4, 0.5, 1.0), face_direction(3, 0.5, 0.0));
    }
}
