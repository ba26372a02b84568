//! A volume pass's texture from its file (`crate::volume_file`): its mip
//! levels where a reader samples it with the mipmap filter, and the slice
//! its picture shows.

use crate::gpu::TextureData;
use crate::volume_file::Volume;

/// One level of a volume: its size and texels, x fastest, then y, then z.
pub(crate) type VolumeLevel = ([u32; 3], Vec<[f32; 4]>);

/// The levels of `volume`, level 0 first, down to 1×1×1 where `levels`,
/// each side half the one above (rounded down, at least one): every texel
/// the mean of the 2×2×2 above it, a side of one texel counted once — a
/// box filter, as the site's `generateMipmap` gives a 3D texture of
/// power-of-two sides (its volumes' sides).
pub(crate) fn volume_levels(volume: &Volume, levels: bool) -> Vec<VolumeLevel> {
    let mut all = vec![(volume.size, volume.texels.clone())];
    while levels && let Some((size, texels)) = all.last().filter(|(size, _)| size.iter().any(|&side| side > 1)) {
        let smaller = half_level(*size, texels);
        all.push(smaller);
    }
    all
}

/// The level below one of `size`: each side halved, each texel the mean
/// of the (up to) 2×2×2 above it.
fn half_level(size: [u32; 3], texels: &[[f32; 4]]) -> VolumeLevel {
    let half = size.map(|side| (side / 2).max(1));
    let at = |[x, y, z]: [u32; 3]| texels[((z * size[1] + y) * size[0] + x) as usize];
    let span = |i: usize, n: u32| if size[i] == 1 { 0..1 } else { 2 * n..2 * n + 2 };
    let mut smaller = Vec::with_capacity(half.iter().map(|&side| side as usize).product());
    for z in 0..half[2] {
        for y in 0..half[1] {
            for x in 0..half[0] {
                let mut sum = [0.0f32; 4];
                let mut count = 0.0;
                for dz in span(2, z) {
                    for dy in span(1, y) {
                        for dx in span(0, x) {
                            let texel = at([dx.min(size[0] - 1), dy.min(size[1] - 1), dz.min(size[2] - 1)]);
                            sum.iter_mut().zip(texel).for_each(|(total, value)| *total += value);
                            count += 1.0;
                        }
                    }
                }
                smaller.push(sum.map(|total| total / count));
            }
        }
    }
    (half, smaller)
}

/// The slice `z` of `volume` (clamped to its depth) as a picture, row 0 first.
pub(crate) fn volume_slice(volume: &Volume, z: u32) -> TextureData {
    let [width, height, depth] = volume.size;
    let z = z.min(depth - 1);
    let start = (z * width * height) as usize;
    TextureData { width, height, texels: volume.texels[start..start + (width * height) as usize].to_vec() }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::volume_file::VolumeFormat;

    #[test]
    fn each_level_halves_every_side_and_averages_the_eight_texels_above() {
        let texels = (0..4 * 2 * 2).map(|i| [i as f32, 0.0, 0.0, 1.0]).collect();
        let volume = Volume { size: [4, 2, 2], channels: 1, format: VolumeFormat::Bytes, texels };
        let levels = volume_levels(&volume, true);
        let sizes: Vec<[u32; 3]> = levels.iter().map(|(size, _)| *size).collect();
        assert_eq!(sizes, [[4, 2, 2], [2, 1, 1], [1, 1, 1]]);
        // Texels 0, 1, 4, 5, 8, 9, 12, 13: their mean is 6.5.
        assert_eq!(levels[1].1[0], [6.5, 0.0, 0.0, 1.0]);
        assert_eq!(levels[2].1[0], [7.5, 0.0, 0.0, 1.0]);
        assert_eq!(volume_levels(&volume, false).len(), 1);
        assert_eq!(volume_slice(&volume, 1).texels[0], [8.0, 0.0, 0.0, 1.0]);
    }
}
