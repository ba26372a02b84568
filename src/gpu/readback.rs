//! Reading a texture back to the CPU as linear float RGBA, whatever its
//! format: the inspector's probe, the f64 comparisons and the file writers
//! all see exactly what the texture holds.

use super::{GpuContext, GpuError};

/// A texture's texels as f32 RGBA, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct TextureData {
    pub width: u32,
    pub height: u32,
    /// `width × height` texels, each `[r, g, b, a]`.
    pub texels: Vec<[f32; 4]>,
}

impl TextureData {
    /// A texture of one value everywhere.
    pub fn filled(width: u32, height: u32, value: [f32; 4]) -> Self {
        Self { width, height, texels: vec![value; width as usize * height as usize] }
    }

    /// The texel at column `x`, row `y`.
    pub fn texel(&self, x: u32, y: u32) -> [f32; 4] {
        self.texels[y as usize * self.width as usize + x as usize]
    }
}

/// Per-channel figures of a texture, over its finite texels.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct TextureStats {
    pub min: [f32; 4],
    pub max: [f32; 4],
    pub mean: [f64; 4],
    /// Channel values that are NaN, and that are ±∞, across all channels.
    pub nan_count: usize,
    pub infinite_count: usize,
}

impl TextureData {
    /// Min, max and mean per channel (NaN and ∞ counted apart, not mixed in).
    pub fn stats(&self) -> TextureStats {
        let mut stats = TextureStats {
            min: [f32::INFINITY; 4],
            max: [f32::NEG_INFINITY; 4],
            mean: [0.0; 4],
            nan_count: 0,
            infinite_count: 0,
        };
        let mut finite = [0usize; 4];
        for texel in &self.texels {
            for (channel, &value) in texel.iter().enumerate() {
                if value.is_nan() {
                    stats.nan_count += 1;
                } else if value.is_infinite() {
                    stats.infinite_count += 1;
                } else {
                    stats.min[channel] = stats.min[channel].min(value);
                    stats.max[channel] = stats.max[channel].max(value);
                    stats.mean[channel] += f64::from(value);
                    finite[channel] += 1;
                }
            }
        }
        for (channel, &count) in finite.iter().enumerate() {
            if count == 0 {
                (stats.min[channel], stats.max[channel]) = (f32::NAN, f32::NAN);
                stats.mean[channel] = f64::NAN;
            } else {
                stats.mean[channel] /= count as f64;
            }
        }
        stats
    }
}

/// Bytes per texel of the colour formats a pass may write.
fn bytes_per_texel(format: wgpu::TextureFormat) -> Option<u32> {
    match format {
        wgpu::TextureFormat::Rgba8Unorm | wgpu::TextureFormat::Rgba8UnormSrgb => Some(4),
        wgpu::TextureFormat::Rgba16Float => Some(8),
        wgpu::TextureFormat::Rgba32Float => Some(16),
        _ => None,
    }
}

/// Maps the first `bytes` of `buffer` (MAP_READ, its copy submitted), waits
/// for the GPU, and hands them to `read`; the buffer is unmapped after.
pub fn read_mapped<T>(
    gpu: &GpuContext,
    buffer: &wgpu::Buffer,
    bytes: u64,
    read: impl FnOnce(&[u8]) -> T,
) -> Result<T, GpuError> {
    let slice = buffer.slice(..bytes);
    let (sender, receiver) = std::sync::mpsc::channel();
    slice.map_async(wgpu::MapMode::Read, move |result| {
        // The receiver waits below; a failed send only means it gave up.
        let _ = sender.send(result);
    });
    gpu.wait_idle()?;
    receiver
        .recv()
        .map_err(|error| GpuError::Readback(error.to_string()))?
        .map_err(|error| GpuError::Readback(error.to_string()))?;
    let value = {
        let mapped = slice.get_mapped_range().map_err(|error| GpuError::Readback(error.to_string()))?;
        read(&mapped)
    };
    buffer.unmap();
    Ok(value)
}

/// Copies mip level 0 of `texture` to the CPU and converts it to f32.
pub fn read_texture(gpu: &GpuContext, texture: &wgpu::Texture) -> Result<TextureData, GpuError> {
    let format = texture.format();
    let texel_size = bytes_per_texel(format)
        .ok_or_else(|| GpuError::Readback(format!("reading back {format:?} textures is not supported")))?;
    let (width, height) = (texture.width(), texture.height());
    let unpadded_row = width * texel_size;
    let padded_row = unpadded_row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;

    let buffer = gpu.scoped("copying a texture for readback", |device| {
        let buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("readback"),
            size: u64::from(padded_row) * u64::from(height),
            usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
            mapped_at_creation: false,
        });
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("readback") });
        encoder.copy_texture_to_buffer(
            texture.as_image_copy(),
            wgpu::TexelCopyBufferInfo {
                buffer: &buffer,
                layout: wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(padded_row),
                    rows_per_image: Some(height),
                },
            },
            wgpu::Extent3d { width, height, depth_or_array_layers: 1 },
        );
        gpu.queue.submit([encoder.finish()]);
        buffer
    })?;

    let texels = read_mapped(gpu, &buffer, u64::from(padded_row) * u64::from(height), |mapped| {
        let mut texels = Vec::with_capacity(width as usize * height as usize);
        for row in mapped.chunks_exact(padded_row as usize) {
            let row = &row[..unpadded_row as usize];
            match format {
                wgpu::TextureFormat::Rgba8Unorm => {
                    texels.extend(
                        row.chunks_exact(4).map(|t| [t[0], t[1], t[2], t[3]].map(|byte| f32::from(byte) / 255.0)),
                    );
                }
                wgpu::TextureFormat::Rgba8UnormSrgb => {
                    let decoded = crate::srgb::decoded_codes();
                    texels.extend(row.chunks_exact(4).map(|t| {
                        [
                            decoded[usize::from(t[0])],
                            decoded[usize::from(t[1])],
                            decoded[usize::from(t[2])],
                            f32::from(t[3]) / 255.0,
                        ]
                    }));
                }
                wgpu::TextureFormat::Rgba16Float => texels.extend(row.chunks_exact(8).map(|t| {
                    let channel = |i: usize| half::f16::from_le_bytes([t[2 * i], t[2 * i + 1]]).to_f32();
                    [channel(0), channel(1), channel(2), channel(3)]
                })),
                _ => texels.extend(row.chunks_exact(16).map(|t| {
                    let channel = |i: usize| f32::from_le_bytes([t[4 * i], t[4 * i + 1], t[4 * i + 2], t[4 * i + 3]]);
                    [channel(0), channel(1), channel(2), channel(3)]
                })),
            }
        }
        texels
    })?;
    Ok(TextureData { width, height, texels })
}
