//! FLIP (Andersson et al. 2020, "FLIP: A Difference Evaluator for
//! Alternating Images"), LDR variant, through NVIDIA's own implementation
//! (the `nv-flip` crate builds it): the per-pixel perceived difference of
//! two displayed images, at FLIP's default viewing condition (0.7 m from a
//! 0.7 m wide 4K monitor: 67 pixels per degree).

use std::path::Path;

use crate::atomic_file::write_atomically;
use crate::gpu::TextureData;
use crate::image_file::{ImageError, to_byte};

/// FLIP's per-pixel error, 0 … 1, row by row.
#[derive(Clone, Debug, PartialEq)]
pub struct FlipMap {
    pub width: u32,
    pub height: u32,
    pub errors: Vec<f32>,
}

impl FlipMap {
    /// The mean error: the one figure FLIP's authors recommend.
    pub fn mean(&self) -> f64 {
        self.errors.iter().map(|&error| f64::from(error)).sum::<f64>() / self.errors.len().max(1) as f64
    }

    /// The error map through FLIP's magma colour map, as 8-bit RGB rows.
    pub fn heatmap(&self) -> Vec<u8> {
        let map = nv_flip::FlipImageFloat::with_data(self.width, self.height, &self.errors);
        map.apply_color_lut(&nv_flip::magma_lut()).to_vec()
    }

    /// Writes the heat map to `path` as a PNG, atomically.
    pub(crate) fn write_heatmap(&self, path: &Path) -> Result<(), ImageError> {
        let failed = |reason: String| ImageError { path: path.to_path_buf(), reason };
        let image = image::RgbImage::from_raw(self.width, self.height, self.heatmap())
            .ok_or_else(|| failed("the error map has the wrong size".to_string()))?;
        let mut bytes = Vec::new();
        image
            .write_to(&mut std::io::Cursor::new(&mut bytes), image::ImageFormat::Png)
            .map_err(|error| failed(format!("cannot encode it: {error}")))?;
        write_atomically(path, |file| std::io::Write::write_all(file, &bytes))
            .map_err(|error| failed(format!("cannot write it: {error}")))
    }
}

/// FLIP's magma colour map, 256 entries of 8-bit RGB, black (0) to yellow (1).
pub fn magma() -> Vec<[u8; 3]> {
    nv_flip::magma_lut().to_vec().chunks_exact(3).map(|rgb| [rgb[0], rgb[1], rgb[2]]).collect()
}

/// The 8-bit RGB of an image of displayed values (sRGB-encoded, 0…1).
fn rgb8(image: &TextureData) -> nv_flip::FlipImageRgb8 {
    let bytes: Vec<u8> = image.texels.iter().flat_map(|texel| [texel[0], texel[1], texel[2]].map(to_byte)).collect();
    nv_flip::FlipImageRgb8::with_data(image.width, image.height, &bytes)
}

/// FLIP's error map of `test` against `reference`, both displayed images of one size.
pub fn flip(reference: &TextureData, test: &TextureData) -> FlipMap {
    let map = nv_flip::flip(rgb8(reference), rgb8(test), nv_flip::DEFAULT_PIXELS_PER_DEGREE);
    FlipMap { width: map.width(), height: map.height(), errors: map.to_vec() }
}
