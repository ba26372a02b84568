//! Images on disk as linear float RGBA. PNG is 8-bit and sRGB-encoded
//! (clamped to 0…1 on write, decoded to linear on read); EXR is linear
//! float32 RGBA, exactly the texture's values both ways. Files are written
//! atomically, so an interrupted write never leaves half an image.

use std::io::Cursor;
use std::path::{Path, PathBuf};

use crate::atomic_file::write_atomically;
use crate::gpu::TextureData;
use crate::srgb::{linear_to_srgb, srgb_to_linear};

/// Why an image could not be read or written: the file and the reason.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{}: {reason}", path.display())]
pub struct ImageError {
    pub path: PathBuf,
    pub reason: String,
}

impl ImageError {
    pub(crate) fn new(path: &Path, reason: impl Into<String>) -> Self {
        Self { path: path.to_path_buf(), reason: reason.into() }
    }
}

/// The file formats images are read from and written to.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum ImageKind {
    Png,
    Exr,
    /// Read only (Shadertoy's stock textures are JPEGs).
    Jpeg,
}

impl ImageKind {
    /// The kind a path's extension names.
    pub fn of(path: &Path) -> Option<Self> {
        match path.extension()?.to_str()?.to_ascii_lowercase().as_str() {
            "png" => Some(ImageKind::Png),
            "exr" => Some(ImageKind::Exr),
            "jpg" | "jpeg" => Some(ImageKind::Jpeg),
            _ => None,
        }
    }
}

/// A linear value as a display shows it: clamped to 0…1 (NaN as 0, ±∞ at
/// the ends) and sRGB-encoded.
pub(crate) fn linear_to_srgb_clamped(linear: f32) -> f32 {
    linear_to_srgb(if linear.is_nan() { 0.0 } else { linear.clamp(0.0, 1.0) })
}

/// A value in 0…1 as an 8-bit code (NaN as 0, out-of-range values clamped).
pub(crate) fn to_byte(value: f32) -> u8 {
    ((if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) }) * 255.0).round() as u8
}

/// Writes `data` to `path` as PNG or EXR, chosen by the extension.
pub fn write_image(path: &Path, data: &TextureData) -> Result<(), ImageError> {
    let refused = || ImageError::new(path, "the file name must end in .png or .exr");
    let kind = ImageKind::of(path).ok_or_else(refused)?;
    let mut bytes = Vec::new();
    let result = match kind {
        ImageKind::Exr => {
            let raw: Vec<f32> = data.texels.iter().flatten().copied().collect();
            image::Rgba32FImage::from_raw(data.width, data.height, raw)
                .ok_or_else(|| ImageError::new(path, "texel count does not match the size"))?
                .write_to(&mut Cursor::new(&mut bytes), image::ImageFormat::OpenExr)
        }
        ImageKind::Png => {
            let raw: Vec<u8> = data
                .texels
                .iter()
                .flat_map(|texel| {
                    let [r, g, b, a] = *texel;
                    [
                        to_byte(linear_to_srgb_clamped(r)),
                        to_byte(linear_to_srgb_clamped(g)),
                        to_byte(linear_to_srgb_clamped(b)),
                        to_byte(a),
                    ]
                })
                .collect();
            image::RgbaImage::from_raw(data.width, data.height, raw)
                .ok_or_else(|| ImageError::new(path, "texel count does not match the size"))?
                .write_to(&mut Cursor::new(&mut bytes), image::ImageFormat::Png)
        }
        ImageKind::Jpeg => return Err(refused()),
    };
    result.map_err(|e| ImageError::new(path, format!("cannot encode it: {e}")))?;
    if let Some(parent) = path.parent().filter(|parent| !parent.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent)
            .map_err(|e| ImageError::new(parent, format!("cannot create the folder: {e}")))?;
    }
    write_atomically(path, |file| std::io::Write::write_all(file, &bytes))
        .map_err(|e| ImageError::new(path, format!("cannot write it: {e}")))
}

/// Reads a PNG or JPEG (decoded from sRGB to linear) or EXR (as stored) file.
pub fn read_image(path: &Path) -> Result<TextureData, ImageError> {
    let (mut data, kind) = read_stored(path)?;
    if kind != ImageKind::Exr {
        for texel in &mut data.texels {
            for channel in &mut texel[..3] {
                *channel = srgb_to_linear(*channel);
            }
        }
    }
    Ok(data)
}

/// Reads a PNG, JPEG or EXR file's values as stored: 8-bit codes over 255
/// (still sRGB-encoded), an EXR's floats.
pub(crate) fn read_stored(path: &Path) -> Result<(TextureData, ImageKind), ImageError> {
    let kind =
        ImageKind::of(path).ok_or_else(|| ImageError::new(path, "only .png, .jpg and .exr images can be read"))?;
    let image = image::ImageReader::open(path)
        .map_err(|e| ImageError::new(path, format!("cannot open it: {e}")))?
        .with_guessed_format()
        .map_err(|e| ImageError::new(path, format!("cannot read it: {e}")))?
        .decode()
        .map_err(|e| {
            let format = match kind {
                ImageKind::Png => "PNG",
                ImageKind::Exr => "EXR",
                ImageKind::Jpeg => "JPEG",
            };
            ImageError::new(path, format!("not a readable {format} image: {e}"))
        })?;
    let (width, height) = (image.width(), image.height());
    if width == 0 || height == 0 {
        return Err(ImageError::new(path, "the image is empty"));
    }
    let texels = image.to_rgba32f().pixels().map(|pixel| pixel.0).collect();
    Ok((TextureData { width, height, texels }, kind))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exr_round_trips_exactly_and_png_to_8_bits() {
        let dir = tempfile::tempdir().expect("temp dir");
        let texels =
            vec![[0.0, 0.5, 1.0, 1.0], [2.5, -1.0, 1e-3, 0.25], [65504.0, 0.1, 0.2, 0.3], [0.7, 0.7, 0.7, 1.0]];
        let data = TextureData { width: 2, height: 2, texels };
        let exr = dir.path().join("a.exr");
        write_image(&exr, &data).expect("writes");
        assert_eq!(read_image(&exr).expect("reads"), data);
        let png = dir.path().join("a.png");
        write_image(&png, &data).expect("writes");
        let back = read_image(&png).expect("reads");
        for (read, written) in back.texel(1, 1).iter().zip(data.texel(1, 1)).take(3) {
            assert!((read - written).abs() < 4e-3);
        }
        assert_eq!(back.texel(1, 0)[0], 1.0, "values above 1 clamp");
    }
}
