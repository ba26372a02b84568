//! A pass's target: the texture named after the pass, which it writes and
//! its readers, the inspector and the readbacks read.

use super::GraphError;
use super::image_input::smaller_levels;
use crate::gpu::{GpuContext, TextureData};

/// A pass's target texture and the view passes read it through.
#[derive(Clone)]
pub(super) struct Target {
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
    pub format: wgpu::TextureFormat,
    pub size: (u32, u32),
}

impl Target {
    pub fn new(
        gpu: &GpuContext,
        name: &str,
        format: wgpu::TextureFormat,
        size: (u32, u32),
        storage: bool,
    ) -> Result<Self, GraphError> {
        Self::with_levels(gpu, name, format, size, storage, 1)
    }

    /// A target with `levels` mip levels (1: level 0 alone); its view sees them all.
    fn with_levels(
        gpu: &GpuContext,
        name: &str,
        format: wgpu::TextureFormat,
        size: (u32, u32),
        storage: bool,
        levels: u32,
    ) -> Result<Self, GraphError> {
        // Only a compute pass's texture is written as storage (which can cost a render target its compression).
        let storage = if storage { wgpu::TextureUsages::STORAGE_BINDING } else { wgpu::TextureUsages::empty() };
        let level_bytes = u64::from(size.0) * u64::from(size.1) * u64::from(format.block_copy_size(None).unwrap_or(16));
        let bytes = if levels > 1 { level_bytes * 4 / 3 } else { level_bytes };
        // An out-of-memory error then says how much was asked for.
        let action = format!(
            "creating the {}×{} {format:?} texture of pass {name} ({:.1} MiB)",
            size.0,
            size.1,
            bytes as f64 / (1024.0 * 1024.0)
        );
        let texture = gpu.scoped(&action, |device| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(name),
                size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
                mip_level_count: levels,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::COPY_DST
                    | storage,
                view_formats: &[],
            })
        })?;
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        Ok(Self { texture, view, format, size })
    }

    /// A target holding `data` exactly, as rgba32float; with `levels`, its
    /// smaller mip levels too, for a reader that samples it with the mipmap filter.
    pub(crate) fn from_data(
        gpu: &GpuContext,
        name: &str,
        data: &TextureData,
        levels: bool,
    ) -> Result<Self, GraphError> {
        let format = wgpu::TextureFormat::Rgba32Float;
        let count = if levels { data.width.max(data.height).max(1).ilog2() + 1 } else { 1 };
        let target = Self::with_levels(gpu, name, format, (data.width, data.height), false, count)?;
        target.write(gpu, data);
        Ok(target)
    }

    /// Writes `data` (rgba32float, the target's size) over the texels, and
    /// the levels made from it where the texture has smaller levels.
    pub fn write(&self, gpu: &GpuContext, data: &TextureData) {
        let smaller = if self.texture.mip_level_count() > 1 { smaller_levels(data) } else { Vec::new() };
        for (level, data) in std::iter::once(data).chain(&smaller).enumerate() {
            gpu.queue.write_texture(
                wgpu::TexelCopyTextureInfo { mip_level: level as u32, ..self.texture.as_image_copy() },
                bytemuck::cast_slice(&data.texels),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(data.width * 16),
                    rows_per_image: Some(data.height),
                },
                wgpu::Extent3d { width: data.width, height: data.height, depth_or_array_layers: 1 },
            );
        }
    }

    /// Records a render pass that only clears the texture to transparent black.
    pub(crate) fn record_clear(&self, encoder: &mut wgpu::CommandEncoder, label: &str) {
        super::shared::begin_colour_pass(encoder, label, &self.view, wgpu::Color::TRANSPARENT, None, None);
    }
}
