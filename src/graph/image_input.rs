//! Textures that come from files: image passes, and `--input NAME=FILE`,
//! which replaces a pass's output with a file's pixels (the seed: the first
//! pass "could easily be any other input"). A file of another size than the
//! pass is resampled bilinearly to it.

use std::path::Path;

use crate::gpu::TextureData;
use crate::image_file::{ImageError, read_image};

/// Reads `path` and resamples it to `size` where it differs.
pub fn load_image_input(path: &Path, size: (u32, u32)) -> Result<TextureData, ImageError> {
    let data = read_image(path)?;
    Ok(if (data.width, data.height) == size { data } else { resample_bilinear(&data, size) })
}

/// Bilinear resampling with clamp-to-edge, texel centres aligned.
pub fn resample_bilinear(data: &TextureData, (width, height): (u32, u32)) -> TextureData {
    let sample = |x: f32, y: f32| -> [f32; 4] {
        let x = (x - 0.5).clamp(0.0, (data.width - 1) as f32);
        let y = (y - 0.5).clamp(0.0, (data.height - 1) as f32);
        let (x0, y0) = (x.floor() as u32, y.floor() as u32);
        let (x1, y1) = ((x0 + 1).min(data.width - 1), (y0 + 1).min(data.height - 1));
        let (fx, fy) = (x - x0 as f32, y - y0 as f32);
        let [a, b, c, d] = [data.texel(x0, y0), data.texel(x1, y0), data.texel(x0, y1), data.texel(x1, y1)];
        std::array::from_fn(|i| (a[i] * (1.0 - fx) + b[i] * fx) * (1.0 - fy) + (c[i] * (1.0 - fx) + d[i] * fx) * fy)
    };
    let (scale_x, scale_y) = (data.width as f32 / width as f32, data.height as f32 / height as f32);
    let texels = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|(x, y)| sample((x as f32 + 0.5) * scale_x, (y as f32 + 0.5) * scale_y))
        .collect();
    TextureData { width, height, texels }
}
