//! Textures as the host needs them: a pass's target by the format name the
//! export gives, one filled from an EXR (an image pass's texture, as the
//! export wrote it: exactly what shaderlab's texture held), and a texture
//! read back and written as a linear float32 EXR.

use std::path::Path;

use anyhow::{Context as _, bail};

/// The wgpu format the export names (`rgba16float`, `rgba32float`, `rgba8unorm`, `rgba8unormsrgb`).
pub fn format_named(name: &str) -> anyhow::Result<wgpu::TextureFormat> {
    Ok(match name {
        "rgba16float" => wgpu::TextureFormat::Rgba16Float,
        "rgba32float" => wgpu::TextureFormat::Rgba32Float,
        "rgba8unorm" => wgpu::TextureFormat::Rgba8Unorm,
        "rgba8unormsrgb" => wgpu::TextureFormat::Rgba8UnormSrgb,
        other => bail!("a texture format this host does not take: {other}"),
    })
}

/// A texture of `size` and `format` that passes draw into (through a view
/// of `drawn`, its own format or the one the export's `drawn_format` names),
/// read and copy.
pub fn target(
    device: &wgpu::Device,
    label: &str,
    size: [u32; 2],
    (format, drawn): (wgpu::TextureFormat, wgpu::TextureFormat),
) -> wgpu::Texture {
    let mut usage = wgpu::TextureUsages::RENDER_ATTACHMENT
        | wgpu::TextureUsages::TEXTURE_BINDING
        | wgpu::TextureUsages::COPY_SRC
        | wgpu::TextureUsages::COPY_DST;
    // Every format the export names but the sRGB one is a storage format too (a compute pass writes one).
    if !format.is_srgb() {
        usage |= wgpu::TextureUsages::STORAGE_BINDING;
    }
    device.create_texture(&wgpu::TextureDescriptor {
        label: Some(label),
        size: wgpu::Extent3d { width: size[0], height: size[1], depth_or_array_layers: 1 },
        mip_level_count: 1,
        sample_count: 1,
        dimension: wgpu::TextureDimension::D2,
        format,
        usage,
        view_formats: if drawn == format { &[] } else { std::slice::from_ref(&drawn) },
    })
}

/// The sRGB code of a linear value, as a GPU encodes it when it writes an
/// sRGB texture (the IEC 61966-2-1 transfer function).
fn srgb_code(linear: f32) -> u8 {
    let linear = linear.clamp(0.0, 1.0);
    let encoded = if linear <= 0.003_130_8 { 12.92 * linear } else { 1.055 * linear.powf(1.0 / 2.4) - 0.055 };
    (encoded * 255.0).round() as u8
}

/// The linear value of an sRGB code, as a sampler decodes it.
fn srgb_decoded(code: u8) -> f32 {
    let encoded = f32::from(code) / 255.0;
    if encoded <= 0.040_45 { encoded / 12.92 } else { ((encoded + 0.055) / 1.055).powf(2.4) }
}

/// RGBA float texels as `format` stores them.
fn encode(texels: &[f32], format: wgpu::TextureFormat) -> Vec<u8> {
    match format {
        wgpu::TextureFormat::Rgba32Float => texels.iter().flat_map(|value| value.to_le_bytes()).collect(),
        wgpu::TextureFormat::Rgba16Float => {
            texels.iter().flat_map(|value| half::f16::from_f32(*value).to_le_bytes()).collect()
        }
        // Alpha is stored linear in an sRGB texture.
        wgpu::TextureFormat::Rgba8UnormSrgb => texels
            .iter()
            .enumerate()
            .map(
                |(k, value)| if k % 4 == 3 { (value.clamp(0.0, 1.0) * 255.0).round() as u8 } else { srgb_code(*value) },
            )
            .collect(),
        _ => texels.iter().map(|value| (value.clamp(0.0, 1.0) * 255.0).round() as u8).collect(),
    }
}

/// `format`'s texels as RGBA floats.
fn decode(bytes: &[u8], format: wgpu::TextureFormat) -> Vec<f32> {
    match format {
        wgpu::TextureFormat::Rgba32Float => {
            bytes.chunks_exact(4).map(|word| f32::from_le_bytes([word[0], word[1], word[2], word[3]])).collect()
        }
        wgpu::TextureFormat::Rgba16Float => {
            bytes.chunks_exact(2).map(|half| half::f16::from_le_bytes([half[0], half[1]]).to_f32()).collect()
        }
        wgpu::TextureFormat::Rgba8UnormSrgb => bytes
            .iter()
            .enumerate()
            .map(|(k, &byte)| if k % 4 == 3 { f32::from(byte) / 255.0 } else { srgb_decoded(byte) })
            .collect(),
        _ => bytes.iter().map(|&byte| f32::from(byte) / 255.0).collect(),
    }
}

fn bytes_per_texel(format: wgpu::TextureFormat) -> u32 {
    match format {
        wgpu::TextureFormat::Rgba32Float => 16,
        wgpu::TextureFormat::Rgba16Float => 8,
        _ => 4,
    }
}

/// A texture of `format` holding the EXR at `path`.
pub fn from_exr(
    (device, queue): (&wgpu::Device, &wgpu::Queue),
    path: &Path,
    format: wgpu::TextureFormat,
) -> anyhow::Result<wgpu::Texture> {
    let image = image::open(path).with_context(|| format!("reading {}", path.display()))?.into_rgba32f();
    let texture = target(device, &path.display().to_string(), [image.width(), image.height()], (format, format));
    let bytes = encode(image.as_raw(), format);
    queue.write_texture(
        texture.as_image_copy(),
        &bytes,
        wgpu::TexelCopyBufferLayout {
            offset: 0,
            bytes_per_row: Some(image.width() * bytes_per_texel(format)),
            rows_per_image: None,
        },
        texture.size(),
    );
    Ok(texture)
}

/// The texels of `texture`, as RGBA floats, row by row from the top.
pub fn read_back(device: &wgpu::Device, queue: &wgpu::Queue, texture: &wgpu::Texture) -> anyhow::Result<Vec<f32>> {
    let (width, height, format) = (texture.width(), texture.height(), texture.format());
    let row = width * bytes_per_texel(format);
    let padded = row.div_ceil(wgpu::COPY_BYTES_PER_ROW_ALIGNMENT) * wgpu::COPY_BYTES_PER_ROW_ALIGNMENT;
    let buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("read back"),
        size: u64::from(padded * height),
        usage: wgpu::BufferUsages::COPY_DST | wgpu::BufferUsages::MAP_READ,
        mapped_at_creation: false,
    });
    let mut encoder = device.create_command_encoder(&Default::default());
    encoder.copy_texture_to_buffer(
        texture.as_image_copy(),
        wgpu::TexelCopyBufferInfo {
            buffer: &buffer,
            layout: wgpu::TexelCopyBufferLayout { offset: 0, bytes_per_row: Some(padded), rows_per_image: None },
        },
        texture.size(),
    );
    queue.submit([encoder.finish()]);
    let slice = buffer.slice(..);
    slice.map_async(wgpu::MapMode::Read, |_| {});
    device.poll(wgpu::PollType::wait_indefinitely()).context("waiting for the GPU")?;
    let mapped = slice.get_mapped_range().context("mapping the read-back buffer")?;
    let mut texels = Vec::with_capacity((width * height * 4) as usize);
    for y in 0..height {
        let start = (y * padded) as usize;
        texels.extend(decode(&mapped[start..start + row as usize], format));
    }
    Ok(texels)
}

/// `texels` (`size`) as a linear float32 RGBA EXR at `path`.
pub fn write_exr(path: &Path, size: [u32; 2], texels: Vec<f32>) -> anyhow::Result<()> {
    let image = image::Rgba32FImage::from_raw(size[0], size[1], texels).context("a whole image")?;
    image.save(path).with_context(|| format!("writing {}", path.display()))
}
