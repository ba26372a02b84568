//! Textures that come from files: image passes, and `--input NAME=FILE`,
//! which replaces a pass's output with a file's pixels (the seed: the first
//! pass "could easily be any other input"). A file of another size than the
//! pass is resampled bilinearly to it. An image a pass samples with the
//! mipmap filter gets its smaller levels here, and one a Shadertoy channel
//! reads with `vflip: false` its rows turned over.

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

/// The levels below `data`, each half the one above (rounded down, at least
/// one texel) down to 1×1: every texel the mean of the 2×2 above it where the
/// sizes halve exactly, the bilinear value at its centre where a side is odd —
/// a blit with linear filtering, as OpenGL drivers make `glGenerateMipmap`'s
/// levels (Mesa among them).
pub(crate) fn smaller_levels(data: &TextureData) -> Vec<TextureData> {
    let mut levels: Vec<TextureData> = Vec::new();
    loop {
        let above = levels.last().unwrap_or(data);
        if above.width == 1 && above.height == 1 {
            return levels;
        }
        let size = ((above.width / 2).max(1), (above.height / 2).max(1));
        levels.push(resample_bilinear(above, size));
    }
}

/// `data` with its rows in the other order: a Shadertoy texture read with
/// `vflip: false`, its file's first row at the bottom of the shader's y-up
/// coordinates.
pub fn rows_reversed(data: &TextureData) -> TextureData {
    let width = data.width as usize;
    let texels = data.texels.chunks(width.max(1)).rev().flatten().copied().collect();
    TextureData { texels, ..*data }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_level_halves_down_to_one_texel_and_averages_the_texels_above() {
        let data = TextureData { width: 4, height: 2, texels: (0..8).map(|i| [i as f32, 1.0, 0.0, 1.0]).collect() };
        let levels = smaller_levels(&data);
        let sizes: Vec<_> = levels.iter().map(|level| (level.width, level.height)).collect();
        assert_eq!(sizes, [(2, 1), (1, 1)]);
        // Texels 0, 1, 4, 5 and 2, 3, 6, 7; then the mean of both.
        assert_eq!(levels[0].texels, [[2.5, 1.0, 0.0, 1.0], [4.5, 1.0, 0.0, 1.0]]);
        assert_eq!(levels[1].texels, [[3.5, 1.0, 0.0, 1.0]]);
        assert!(smaller_levels(&TextureData::filled(1, 1, [1.0; 4])).is_empty());
        assert_eq!(smaller_levels(&TextureData::filled(5, 3, [1.0; 4])).len(), 2);
    }

    #[test]
    fn rows_reversed_puts_the_first_row_last() {
        let data = TextureData { width: 2, height: 3, texels: (0..6).map(|i| [i as f32; 4]).collect() };
        let firsts: Vec<f32> = rows_reversed(&data).texels.iter().map(|texel| texel[0]).collect();
        assert_eq!(firsts, [4.0, 5.0, 2.0, 3.0, 0.0, 1.0]);
    }
}
