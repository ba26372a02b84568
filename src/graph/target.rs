//! A pass's target: the texture named after the pass, which it writes and
//! its readers, the inspector and the readbacks read. A cube's or a
//! volume's target is two textures: the 2D picture the pass draws, the
//! inspector shows and a readback reads (a cross of a cube's faces, a
//! volume's slice), and the texture of that shape that readers sample.

use super::GraphError;
use super::image_input::smaller_levels;
use crate::gpu::{GpuContext, TextureData};
use crate::shader::ChannelDimension;
use crate::shader::cube_faces::FACE_CELLS;

/// A pass's target texture and the view passes read it through.
#[derive(Clone)]
pub(super) struct Target {
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
    pub format: wgpu::TextureFormat,
    /// The view a pass draws through and its format: the texture's own,
    /// except on a canvas (`Target::canvas`), drawn through its format
    /// without the sRGB step.
    pub drawn: wgpu::TextureView,
    pub drawn_format: wgpu::TextureFormat,
    pub size: (u32, u32),
    /// The cube or volume readers sample, where the picture is not what they read.
    pub sampled: Option<Sampled>,
}

/// A cube of six faces or a volume: the texture a reader of a cube or
/// volume pass samples.
#[derive(Clone)]
pub(super) struct Sampled {
    pub texture: wgpu::Texture,
    pub view: wgpu::TextureView,
    pub dimension: ChannelDimension,
}

impl Target {
    pub fn new(
        gpu: &GpuContext,
        name: &str,
        format: wgpu::TextureFormat,
        size: (u32, u32),
        storage: bool,
    ) -> Result<Self, GraphError> {
        Self::with_levels(gpu, name, (format, format), size, storage, 1)
    }

    /// The target of a pass whose colour is the site's canvas colour,
    /// already sRGB-encoded: an rgba8unorm-srgb texture, as the canvas is,
    /// drawn through an rgba8unorm view so that the colour is stored as it
    /// is written; readers sample it decoded, as linear values.
    pub fn canvas(gpu: &GpuContext, name: &str, size: (u32, u32)) -> Result<Self, GraphError> {
        let formats = (wgpu::TextureFormat::Rgba8UnormSrgb, wgpu::TextureFormat::Rgba8Unorm);
        Self::with_levels(gpu, name, formats, size, false, 1)
    }

    /// A target of `format`, drawn through `drawn_format` (the same, or it
    /// without the sRGB step), with `levels` mip levels (1: level 0 alone);
    /// its view sees them all.
    fn with_levels(
        gpu: &GpuContext,
        name: &str,
        (format, drawn_format): (wgpu::TextureFormat, wgpu::TextureFormat),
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
                view_formats: if drawn_format == format { &[] } else { std::slice::from_ref(&drawn_format) },
            })
        })?;
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let drawn =
            texture.create_view(&wgpu::TextureViewDescriptor { format: Some(drawn_format), ..Default::default() });
        Ok(Self { texture, view, format, drawn, drawn_format, size, sampled: None })
    }

    /// A cube's target: a picture of its faces in a cross (`FACE_CELLS`),
    /// `face` texels a side, and the cube of six layers readers sample,
    /// with `levels` mip levels.
    pub fn cube(
        gpu: &GpuContext,
        name: &str,
        format: wgpu::TextureFormat,
        face: u32,
        levels: u32,
    ) -> Result<Self, GraphError> {
        let (columns, rows) = crate::shader::cube_faces::CROSS_CELLS;
        let mut target = Self::new(gpu, name, format, (columns * face, rows * face), false)?;
        let extent = wgpu::Extent3d { width: face, height: face, depth_or_array_layers: 6 };
        target.sampled = Some(Sampled::new(gpu, name, (extent, wgpu::TextureDimension::D2), format, levels)?);
        Ok(target)
    }

    /// A volume's target: its 3D texture of `size`, with `levels` mip
    /// levels, and a picture of one of its slices.
    pub fn volume(gpu: &GpuContext, name: &str, size: [u32; 3], levels: u32) -> Result<Self, GraphError> {
        let format = wgpu::TextureFormat::Rgba32Float;
        let mut target = Self::new(gpu, name, format, (size[0], size[1]), false)?;
        let extent = wgpu::Extent3d { width: size[0], height: size[1], depth_or_array_layers: size[2] };
        target.sampled = Some(Sampled::new(gpu, name, (extent, wgpu::TextureDimension::D3), format, levels)?);
        Ok(target)
    }

    /// What a reader binds: the cube or volume, else the picture.
    pub fn reader_view(&self) -> &wgpu::TextureView {
        self.sampled.as_ref().map_or(&self.view, |sampled| &sampled.view)
    }

    /// How a reader samples it.
    pub fn dimension(&self) -> ChannelDimension {
        self.sampled.as_ref().map_or(ChannelDimension::D2, |sampled| sampled.dimension)
    }

    /// A texture like this one (its picture, drawn as it is, and what
    /// readers sample; no smaller levels), for what it held the last frame.
    pub fn like(&self, gpu: &GpuContext, name: &str) -> Result<Self, GraphError> {
        let mut copy = Self::with_levels(gpu, name, (self.format, self.drawn_format), self.size, false, 1)?;
        if let Some(sampled) = &self.sampled {
            let shape = (sampled.texture.size(), sampled.texture.dimension());
            copy.sampled = Some(Sampled::new(gpu, name, shape, self.format, 1)?);
        }
        Ok(copy)
    }

    /// Records copying everything this target holds at level 0 into `other`, a texture `like` it.
    pub fn record_copy_to(&self, encoder: &mut wgpu::CommandEncoder, other: &Target) {
        encoder.copy_texture_to_texture(
            self.texture.as_image_copy(),
            other.texture.as_image_copy(),
            self.texture.size(),
        );
        if let (Some(from), Some(to)) = (&self.sampled, &other.sampled) {
            encoder.copy_texture_to_texture(
                from.texture.as_image_copy(),
                to.texture.as_image_copy(),
                from.texture.size(),
            );
        }
    }

    /// Records copying the part of each face's cell of the picture within
    /// `rows` into its layer of the cube: what a Cubemap pass drew, there
    /// for its readers.
    pub fn record_cross_to_cube(&self, encoder: &mut wgpu::CommandEncoder, rows: &std::ops::Range<u32>) {
        let Some(cube) = self.sampled.as_ref().filter(|sampled| sampled.dimension == ChannelDimension::Cube) else {
            return;
        };
        let face = cube.texture.width();
        for (layer, &(column, row)) in FACE_CELLS.iter().enumerate() {
            let (top, bottom) = (row * face, (row + 1) * face);
            let (start, end) = (rows.start.max(top), rows.end.min(bottom));
            if start >= end {
                continue;
            }
            encoder.copy_texture_to_texture(
                wgpu::TexelCopyTextureInfo {
                    origin: wgpu::Origin3d { x: column * face, y: start, z: 0 },
                    ..self.texture.as_image_copy()
                },
                wgpu::TexelCopyTextureInfo {
                    origin: wgpu::Origin3d { x: 0, y: start - top, z: layer as u32 },
                    ..cube.texture.as_image_copy()
                },
                wgpu::Extent3d { width: face, height: end - start, depth_or_array_layers: 1 },
            );
        }
    }

    /// Writes each of a cube's six `faces` (rgba32float, its face size)
    /// into its layer, and the levels made from it where the cube has them,
    /// and the cross of them into the picture.
    pub fn write_faces(&self, gpu: &GpuContext, faces: &[TextureData; 6], cross: &TextureData) {
        self.write(gpu, cross);
        let Some(cube) = &self.sampled else { return };
        for (layer, face) in faces.iter().enumerate() {
            write_layer(gpu, &cube.texture, layer as u32, face);
        }
    }

    /// Writes a volume's `levels` (level 0 first; each its texels x fastest,
    /// then y, then z) into what readers sample.
    pub fn write_volume(&self, gpu: &GpuContext, levels: &[([u32; 3], Vec<[f32; 4]>)]) {
        let Some(volume) = &self.sampled else { return };
        for (level, ([width, height, depth], texels)) in levels.iter().enumerate() {
            gpu.queue.write_texture(
                wgpu::TexelCopyTextureInfo { mip_level: level as u32, ..volume.texture.as_image_copy() },
                bytemuck::cast_slice(texels),
                wgpu::TexelCopyBufferLayout {
                    offset: 0,
                    bytes_per_row: Some(width * 16),
                    rows_per_image: Some(*height),
                },
                wgpu::Extent3d { width: *width, height: *height, depth_or_array_layers: *depth },
            );
        }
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
        let target = Self::with_levels(gpu, name, (format, format), (data.width, data.height), false, count)?;
        target.write(gpu, data);
        Ok(target)
    }

    /// Writes `data` (rgba32float, the target's size) over the texels, and
    /// the levels made from it where the texture has smaller levels.
    pub fn write(&self, gpu: &GpuContext, data: &TextureData) {
        write_layer(gpu, &self.texture, 0, data);
    }

    /// Records a render pass that only clears the texture to transparent black
    /// (a cube's picture, and the cube from it).
    pub(crate) fn record_clear(&self, encoder: &mut wgpu::CommandEncoder, label: &str) {
        super::shared::begin_colour_pass(encoder, label, &self.drawn, wgpu::Color::TRANSPARENT, None, None);
        // The cleared cells, copied into the cube, clear it (a volume is a file's: never cleared).
        self.record_cross_to_cube(encoder, &(0..self.size.1));
    }
}

impl Sampled {
    /// A texture of `extent` and `dimension` (six layers of 2D: a cube)
    /// with `levels` mip levels, and its view as readers sample it.
    fn new(
        gpu: &GpuContext,
        name: &str,
        (extent, dimension): (wgpu::Extent3d, wgpu::TextureDimension),
        format: wgpu::TextureFormat,
        levels: u32,
    ) -> Result<Self, GraphError> {
        let (view_dimension, shape, what) = match dimension {
            wgpu::TextureDimension::D3 => (wgpu::TextureViewDimension::D3, ChannelDimension::D3, "volume"),
            _ => (wgpu::TextureViewDimension::Cube, ChannelDimension::Cube, "cube"),
        };
        let bytes = u64::from(extent.width)
            * u64::from(extent.height)
            * u64::from(extent.depth_or_array_layers)
            * u64::from(format.block_copy_size(None).unwrap_or(16));
        let action = format!(
            "creating the {}×{}×{} {format:?} {what} of pass {name} ({:.1} MiB)",
            extent.width,
            extent.height,
            extent.depth_or_array_layers,
            bytes as f64 / (1024.0 * 1024.0)
        );
        let texture = gpu.scoped(&action, |device| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(name),
                size: extent,
                mip_level_count: levels,
                sample_count: 1,
                dimension,
                format,
                usage: wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            })
        })?;
        let view =
            texture.create_view(&wgpu::TextureViewDescriptor { dimension: Some(view_dimension), ..Default::default() });
        Ok(Self { texture, view, dimension: shape })
    }
}

/// Writes `data` (rgba32float, level 0's size) into layer `layer` of
/// `texture`, and the levels made from it where the texture has smaller levels.
fn write_layer(gpu: &GpuContext, texture: &wgpu::Texture, layer: u32, data: &TextureData) {
    let smaller = if texture.mip_level_count() > 1 { smaller_levels(data) } else { Vec::new() };
    for (level, data) in std::iter::once(data).chain(&smaller).enumerate() {
        gpu.queue.write_texture(
            wgpu::TexelCopyTextureInfo {
                mip_level: level as u32,
                origin: wgpu::Origin3d { x: 0, y: 0, z: layer },
                ..texture.as_image_copy()
            },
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
