//! The site's volume files (`.bin`) as the texels of a 3D texture. The
//! format, as Shadertoy's player reads it: a 20-byte little-endian header —
//! the magic `BIN\0`, the width, height and depth as u32, the channel count
//! (1 to 4) as u8, a layout byte (0, texels in rows, x fastest, then y,
//! then z), and the texel format as u16 (0: one unsigned byte a channel,
//! read as byte / 255; 10: one f32 a channel) — then the texels. A texel of
//! fewer than four channels reads as the site's R, RG and RGB textures do:
//! the missing colours 0, alpha 1. The file is a stranger's: its header is
//! checked against its length, and the sizes are bounded, before anything
//! is allocated from them.

use std::path::{Path, PathBuf};

/// The magic a volume file begins with, "BIN\0".
const MAGIC: &[u8; 4] = b"BIN\0";
/// The header's length in bytes.
pub const HEADER_BYTES: usize = 20;
/// The largest side a volume may have (WebGPU's least 3D texture limit).
const MAX_SIDE: u32 = 2048;
/// The most texels a volume may have: 256³ (256 MiB as rgba32float).
const MAX_TEXELS: u64 = 1 << 24;

/// How a volume's channels are stored.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum VolumeFormat {
    /// One byte a channel, 0…255 read as 0…1.
    Bytes,
    /// One f32 a channel.
    Floats,
}

impl VolumeFormat {
    /// The code the header gives it.
    fn code(self) -> u16 {
        match self {
            VolumeFormat::Bytes => 0,
            VolumeFormat::Floats => 10,
        }
    }

    fn bytes_per_channel(self) -> u64 {
        match self {
            VolumeFormat::Bytes => 1,
            VolumeFormat::Floats => 4,
        }
    }
}

/// A volume: its size and its texels as RGBA, x fastest, then y, then z.
#[derive(Clone, Debug, PartialEq)]
pub struct Volume {
    pub size: [u32; 3],
    pub channels: u8,
    pub format: VolumeFormat,
    pub texels: Vec<[f32; 4]>,
}

impl Volume {
    /// The texel at (x, y, z).
    pub fn texel(&self, [x, y, z]: [u32; 3]) -> [f32; 4] {
        let [width, height, _] = self.size.map(|side| side as usize);
        self.texels[(z as usize * height + y as usize) * width + x as usize]
    }
}

/// Why a volume file could not be read.
#[derive(Debug, thiserror::Error)]
#[error("{}: {reason}", path.display())]
pub struct VolumeError {
    pub path: PathBuf,
    pub reason: String,
}

/// Reads the volume file at `path`.
pub fn read_volume(path: &Path) -> Result<Volume, VolumeError> {
    let fail = |reason: String| VolumeError { path: path.to_path_buf(), reason };
    let length = std::fs::metadata(path).map_err(|error| fail(error.to_string()))?.len();
    let largest = HEADER_BYTES as u64 + MAX_TEXELS * 4 * 4;
    if length > largest {
        return Err(fail(format!("{length} bytes, past the {largest} a volume file may have")));
    }
    let bytes = std::fs::read(path).map_err(|error| fail(error.to_string()))?;
    parse_volume(&bytes).map_err(fail)
}

/// A volume from a file's `bytes`, or what is wrong with them.
pub fn parse_volume(bytes: &[u8]) -> Result<Volume, String> {
    let header = bytes
        .get(..HEADER_BYTES)
        .ok_or_else(|| format!("{} bytes, shorter than a volume's {HEADER_BYTES}-byte header", bytes.len()))?;
    if &header[..4] != MAGIC {
        return Err(format!("it does not begin with a volume's magic \"BIN\\0\" (it begins {:02x?})", &header[..4]));
    }
    let word = |at: usize| u32::from_le_bytes([header[at], header[at + 1], header[at + 2], header[at + 3]]);
    let size = [word(4), word(8), word(12)];
    let (channels, layout, code) = (header[16], header[17], u16::from_le_bytes([header[18], header[19]]));
    if let Some(side) = size.iter().find(|&&side| !(1..=MAX_SIDE).contains(&side)) {
        return Err(format!("its header gives a side of {side}; a volume's sides are 1 to {MAX_SIDE}"));
    }
    let texels = size.iter().map(|&side| u64::from(side)).product::<u64>();
    if texels > MAX_TEXELS {
        return Err(format!(
            "its header gives {}×{}×{} texels, past the {MAX_TEXELS} a volume may have",
            size[0], size[1], size[2]
        ));
    }
    if !(1..=4).contains(&channels) {
        return Err(format!("its header gives {channels} channels; a volume has 1 to 4"));
    }
    if layout != 0 {
        return Err(format!("its header gives layout {layout}; only layout 0 (x fastest, then y, then z) is known"));
    }
    let format = [VolumeFormat::Bytes, VolumeFormat::Floats]
        .into_iter()
        .find(|format| format.code() == code)
        .ok_or_else(|| format!("its header gives texel format {code}; known are 0 (bytes) and 10 (f32)"))?;
    let expected = texels * u64::from(channels) * format.bytes_per_channel();
    let body = &bytes[HEADER_BYTES..];
    if body.len() as u64 != expected {
        return Err(format!(
            "its header says {}×{}×{} texels of {channels} {} channel(s), {expected} bytes after the header, and it has {}",
            size[0],
            size[1],
            size[2],
            if format == VolumeFormat::Bytes { "byte" } else { "f32" },
            body.len()
        ));
    }
    let channel_bytes = format.bytes_per_channel() as usize;
    let texels = body
        .chunks_exact(channel_bytes * usize::from(channels))
        .map(|texel| {
            let mut rgba = [0.0, 0.0, 0.0, 1.0];
            for (value, bytes) in rgba.iter_mut().zip(texel.chunks_exact(channel_bytes)) {
                *value = match format {
                    VolumeFormat::Bytes => f32::from(bytes[0]) / 255.0,
                    VolumeFormat::Floats => f32::from_le_bytes([bytes[0], bytes[1], bytes[2], bytes[3]]),
                };
            }
            rgba
        })
        .collect();
    Ok(Volume { size, channels, format, texels })
}

/// The bytes of a volume file holding `channels` byte channels of each of
/// `texels` (x fastest, then y, then z) at `size`: what import writes for
/// a volume the site reads black, and what tests make theirs with.
pub fn volume_bytes(size: [u32; 3], channels: u8, texels: &[u8]) -> Vec<u8> {
    let mut bytes = Vec::with_capacity(HEADER_BYTES + texels.len());
    bytes.extend_from_slice(MAGIC);
    for side in size {
        bytes.extend_from_slice(&side.to_le_bytes());
    }
    bytes.extend_from_slice(&[channels, 0]);
    bytes.extend_from_slice(&VolumeFormat::Bytes.code().to_le_bytes());
    bytes.extend_from_slice(texels);
    bytes
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_volume_reads_its_texels_x_fastest_with_missing_channels_filled() {
        let texels: Vec<u8> = (0..2 * 3 * 4 * 2).map(|i| i as u8).collect();
        let volume = parse_volume(&volume_bytes([2, 3, 4], 2, &texels)).expect("a volume");
        assert_eq!(volume.size, [2, 3, 4]);
        // Texel (1, 2, 3) is the 1 + 2·2 + 3·6 = 23rd, its channels bytes 46 and 47.
        assert_eq!(volume.texel([1, 2, 3]), [46.0 / 255.0, 47.0 / 255.0, 0.0, 1.0]);
    }

    #[test]
    fn floats_are_read_as_they_are() {
        let mut bytes = volume_bytes([1, 1, 1], 1, &[]);
        bytes[18] = 10;
        bytes.extend_from_slice(&(-2.5f32).to_le_bytes());
        assert_eq!(parse_volume(&bytes).expect("a volume").texels, [[-2.5, 0.0, 0.0, 1.0]]);
    }

    #[test]
    fn a_header_that_disagrees_with_the_length_or_itself_is_refused_by_what_is_wrong() {
        let short = volume_bytes([4, 4, 4], 1, &[0; 63]);
        assert!(parse_volume(&short).unwrap_err().contains("64 bytes after the header, and it has 63"));
        let huge = volume_bytes([2048, 2048, 2048], 4, &[]);
        assert!(parse_volume(&huge).unwrap_err().contains("past the"));
        assert!(parse_volume(b"BIN").unwrap_err().contains("shorter"));
        assert!(parse_volume(&[b'P'; 24]).unwrap_err().contains("magic"));
        let mut channels = volume_bytes([1, 1, 1], 1, &[0]);
        channels[16] = 5;
        assert!(parse_volume(&channels).unwrap_err().contains("5 channels"));
        let mut zero = volume_bytes([1, 1, 1], 1, &[0]);
        zero[8] = 0;
        assert!(parse_volume(&zero).unwrap_err().contains("side of 0"));
    }
}
