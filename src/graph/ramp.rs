//! The lookup table a scene shader may read at `@group(2) @binding(0)`: a
//! ramp of `levels` intensities (the toon shader's), generated from the
//! shader's `@ramp_levels` parameter and sampled nearest, clamp-to-edge.

use wgpu::util::DeviceExt;

use super::shared::SharedLayouts;
use crate::gpu::GpuContext;

/// The toon ramp: `levels` texels in a row, level i holding (i + 1) / levels,
/// as 8-bit values (what a ramp loaded from a PNG would hold).
pub fn ramp_values(levels: f64) -> Vec<f64> {
    let levels = levels.round().clamp(1.0, 256.0) as usize;
    (0..levels).map(|i| ((i + 1) as f64 / levels as f64 * 255.0).round() / 255.0).collect()
}

/// The ramp's bind group: its texture at binding 0, the nearest sampler at 1.
pub(super) fn ramp_group(
    gpu: &GpuContext,
    shared: &SharedLayouts,
    layout: &wgpu::BindGroupLayout,
    levels: f64,
) -> wgpu::BindGroup {
    let ramp = ramp_texture(&gpu.device, &gpu.queue, levels);
    let view = ramp.create_view(&Default::default());
    gpu.device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("ramp"),
        layout,
        entries: &[
            wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&view) },
            wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(shared.nearest()) },
        ],
    })
}

fn ramp_texture(device: &wgpu::Device, queue: &wgpu::Queue, levels: f64) -> wgpu::Texture {
    let values = ramp_values(levels);
    let texels: Vec<u8> =
        values.iter().flat_map(|&v| [(v * 255.0).round() as u8; 3].into_iter().chain([255])).collect();
    device.create_texture_with_data(
        queue,
        &wgpu::TextureDescriptor {
            label: Some("toon ramp"),
            size: wgpu::Extent3d { width: values.len() as u32, height: 1, depth_or_array_layers: 1 },
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Rgba8Unorm,
            usage: wgpu::TextureUsages::TEXTURE_BINDING,
            view_formats: &[],
        },
        wgpu::util::TextureDataOrder::LayerMajor,
        &texels,
    )
}
