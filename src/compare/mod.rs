//! Comparing two images, as a renderer's CI or a shader author comparing two
//! passes would: figures on the values (max abs, mean abs, relative RMS,
//! PSNR) and FLIP (Andersson et al. 2020), the perceived difference of the
//! images as a display shows them, with its error map. `shaderlab diff` is
//! its command line.

mod figures;
mod flip;

use std::path::{Path, PathBuf};

pub use figures::Figures;
pub use flip::{FlipMap, flip, magma};

use crate::gpu::TextureData;
use crate::image_file::{ImageError, ImageKind, linear_to_srgb_clamped, read_stored};

/// Why two images could not be compared.
#[derive(Debug, thiserror::Error)]
pub(crate) enum CompareError {
    #[error(transparent)]
    Image(#[from] ImageError),
    #[error("{} is {}×{} and {} is {}×{}: only images of one size can be compared", a.display(), a_size.0, a_size.1, b.display(), b_size.0, b_size.1)]
    Size { a: PathBuf, a_size: (u32, u32), b: PathBuf, b_size: (u32, u32) },
}

/// What a comparison of A (the reference) and B found.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub(crate) struct Comparison {
    pub width: u32,
    pub height: u32,
    /// What the figures were computed on: `"float"` (two EXR files) or
    /// `"display"` (sRGB-encoded values in 0…1, as a PNG stores them).
    pub values: &'static str,
    #[serde(flatten)]
    pub figures: Figures,
    /// FLIP's mean error (LDR-FLIP on the displayed images), 0 … 1.
    pub flip: f64,
}

/// An image as a display shows it: sRGB-encoded values in 0…1, clamped.
pub fn displayed(linear: &TextureData) -> TextureData {
    let texels = linear
        .texels
        .iter()
        .map(|&[r, g, b, a]| [linear_to_srgb_clamped(r), linear_to_srgb_clamped(g), linear_to_srgb_clamped(b), a])
        .collect();
    TextureData { width: linear.width, height: linear.height, texels }
}

/// Compares the images in files `a` and `b` (PNG or EXR). Two EXR files
/// are compared on their float values; otherwise both are compared as
/// displayed (an EXR clamped and sRGB-encoded, a PNG as stored). FLIP is
/// always on the displayed images. Returns FLIP's error map too.
pub(crate) fn compare_files(a: &Path, b: &Path) -> Result<(Comparison, FlipMap), CompareError> {
    let ((a_data, a_kind), (b_data, b_kind)) = (read_stored(a)?, read_stored(b)?);
    let (a_size, b_size) = ((a_data.width, a_data.height), (b_data.width, b_data.height));
    if a_size != b_size {
        return Err(CompareError::Size { a: a.to_path_buf(), a_size, b: b.to_path_buf(), b_size });
    }
    let as_displayed = |data: TextureData, kind| if kind == ImageKind::Exr { displayed(&data) } else { data };
    let floats = a_kind == ImageKind::Exr && b_kind == ImageKind::Exr;
    let figures = floats.then(|| Figures::of(&a_data, &b_data));
    let (a_shown, b_shown) = (as_displayed(a_data, a_kind), as_displayed(b_data, b_kind));
    let map = flip(&a_shown, &b_shown);
    let comparison = Comparison {
        width: a_size.0,
        height: a_size.1,
        values: if floats { "float" } else { "display" },
        figures: figures.unwrap_or_else(|| Figures::of(&a_shown, &b_shown)),
        flip: map.mean(),
    };
    Ok((comparison, map))
}
