//! A cube image pass's six faces from files, in the layouts a cube comes
//! in: the site's six files (`NAME.png`, then `NAME_1.png` … `NAME_5.png`
//! beside it, +X −X +Y −Y +Z −Z), a folder of `px nx py ny pz nz` images,
//! or one image of the faces in a cross (`shader::cube_faces`). Every face
//! is square and of one size, or the error names the file that is not.

use std::path::{Path, PathBuf};

use crate::gpu::TextureData;
use crate::image_file::{ImageError, read_image, read_stored};
use crate::shader::cube_faces::{CROSS_CELLS, FACE_CELLS};

/// A folder's face names, in the faces' order.
const FOLDER_FACES: [&str; 6] = ["px", "nx", "py", "ny", "pz", "nz"];
/// The extensions a folder's faces may have.
const FACE_EXTENSIONS: [&str; 3] = ["png", "jpg", "exr"];

/// A cube's six faces, each `size` texels a side, in the faces' order.
#[derive(Clone, Debug, PartialEq)]
pub struct CubeFaces {
    pub size: u32,
    pub faces: [TextureData; 6],
}

impl CubeFaces {
    /// The faces of `path` (a file or a folder, as the module says), read
    /// as stored (8-bit codes over 255) or decoded to linear.
    pub fn read(path: &Path, as_stored: bool) -> Result<Self, ImageError> {
        let read = |file: &Path| if as_stored { read_stored(file).map(|(data, _)| data) } else { read_image(file) };
        let files = face_files(path)?;
        match files {
            Some(files) => {
                let read: Vec<TextureData> = files.iter().map(|file| read(file)).collect::<Result<_, _>>()?;
                let size = read[0].width;
                for (file, face) in files.iter().zip(&read) {
                    if (face.width, face.height) != (size, size) {
                        return Err(ImageError::new(
                            file,
                            format!(
                                "a cube's faces are square and of one size: this one is {}×{}, and {} is {size}×{size}",
                                face.width,
                                face.height,
                                files[0].display()
                            ),
                        ));
                    }
                }
                let faces = read.try_into().map_err(|_| ImageError::new(path, "a cube has six faces"))?;
                Ok(Self { size, faces })
            }
            None => Self::from_cross(&read(path)?).map_err(|reason| ImageError::new(path, reason)),
        }
    }

    /// The faces of a cross of them, or why `cross` is not one.
    pub fn from_cross(cross: &TextureData) -> Result<Self, String> {
        let (columns, rows) = CROSS_CELLS;
        let size = cross.width / columns;
        if size == 0 || cross.width != columns * size || cross.height != rows * size {
            return Err(format!(
                "it is {}×{}, not a cross of six square faces ({columns} faces wide and {rows} tall), and no {{NAME}}_1 … _5 faces lie beside it",
                cross.width, cross.height
            ));
        }
        let faces = FACE_CELLS.map(|(column, row)| {
            let texels = (0..size)
                .flat_map(|y| (0..size).map(move |x| (column * size + x, row * size + y)))
                .map(|(x, y)| cross.texel(x, y))
                .collect();
            TextureData { width: size, height: size, texels }
        });
        Ok(Self { size, faces })
    }

    /// The faces laid in a cross, the cells no face has transparent black.
    pub fn cross(&self) -> TextureData {
        let (columns, rows) = CROSS_CELLS;
        let mut cross = TextureData::filled(columns * self.size, rows * self.size, [0.0; 4]);
        for (face, &(column, row)) in self.faces.iter().zip(&FACE_CELLS) {
            for y in 0..self.size {
                let start = ((row * self.size + y) * cross.width + column * self.size) as usize;
                let from = (y * self.size) as usize;
                cross.texels[start..start + self.size as usize]
                    .copy_from_slice(&face.texels[from..from + self.size as usize]);
            }
        }
        cross
    }

    /// Each face with its rows in the other order (`upside_down`).
    pub fn rows_reversed(self) -> Self {
        Self { faces: self.faces.map(|face| super::image_input::rows_reversed(&face)), ..self }
    }
}

/// The files a cube at `path` is read from: its six faces' or its cross.
pub fn cube_files(path: &Path) -> Result<Vec<PathBuf>, ImageError> {
    Ok(face_files(path)?.unwrap_or_else(|| vec![path.to_path_buf()]))
}

/// The six files of a cube at `path`: a folder's `px` … `nz`, or the
/// site's `NAME_1` … `NAME_5` beside `NAME`; `None` where `path` is one
/// image of them all (a cross).
fn face_files(path: &Path) -> Result<Option<Vec<PathBuf>>, ImageError> {
    if path.is_dir() {
        let files = FOLDER_FACES
            .iter()
            .map(|face| {
                FACE_EXTENSIONS
                    .iter()
                    .map(|extension| path.join(format!("{face}.{extension}")))
                    .find(|file| file.is_file())
                    .ok_or_else(|| {
                        ImageError::new(
                            path,
                            format!("a cube's folder holds px, nx, py, ny, pz and nz images; {face} is not there"),
                        )
                    })
            })
            .collect::<Result<Vec<_>, _>>()?;
        return Ok(Some(files));
    }
    let (Some(stem), Some(extension)) = (path.file_stem().and_then(|s| s.to_str()), path.extension()) else {
        return Ok(None);
    };
    let sibling = |k: usize| path.with_file_name(format!("{stem}_{k}.{}", extension.to_string_lossy()));
    if !sibling(1).is_file() {
        return Ok(None);
    }
    let mut files = vec![path.to_path_buf()];
    for k in 1..6 {
        let file = sibling(k);
        if !file.is_file() {
            return Err(ImageError::new(
                &file,
                "a cube's six faces are NAME and NAME_1 … NAME_5; this one is not there",
            ));
        }
        files.push(file);
    }
    Ok(Some(files))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn coloured(size: u32) -> CubeFaces {
        let faces = std::array::from_fn(|k| TextureData {
            width: size,
            height: size,
            texels: (0..size * size).map(|i| [k as f32, i as f32, 0.0, 1.0]).collect(),
        });
        CubeFaces { size, faces }
    }

    #[test]
    fn a_cross_gives_back_the_faces_laid_in_it() {
        let cube = coloured(3);
        let cross = cube.cross();
        assert_eq!((cross.width, cross.height), (12, 9));
        // +X lies in column 2, row 1: its texel (1, 2) is the cross's (7, 5).
        assert_eq!(cross.texel(7, 5), [0.0, 7.0, 0.0, 1.0]);
        assert_eq!(cross.texel(0, 0), [0.0; 4]);
        assert_eq!(CubeFaces::from_cross(&cross).expect("a cross"), cube);
        let wrong = TextureData::filled(12, 8, [0.0; 4]);
        assert!(CubeFaces::from_cross(&wrong).unwrap_err().contains("12×8, not a cross"));
    }
}
