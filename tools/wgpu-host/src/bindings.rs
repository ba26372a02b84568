//! A pass's bind groups by the binding convention: `Frame` at group 0,
//! `Params` at group 1, the inputs as texture and sampler pairs at group 2
//! (a scene pass's ramp there instead), a compute pass's output at group 3 —
//! each input sampled as its entry in `params.json` says.

use wgpu::util::DeviceExt as _;

use crate::export_dir::{Pass, block_bytes};
use crate::passes::Frame;

/// The pipeline layout of a pass and the bind groups that fill it.
pub struct Bindings {
    pub layout: wgpu::PipelineLayout,
    pub groups: Vec<wgpu::BindGroup>,
}

impl Bindings {
    pub fn new(frame: &Frame<'_>, pass: &Pass, target: &wgpu::Texture, inputs: &[&wgpu::Texture]) -> Self {
        let device = frame.device;
        let compute = pass.kind == "compute";
        let visibility = if compute { wgpu::ShaderStages::COMPUTE } else { wgpu::ShaderStages::VERTEX_FRAGMENT };
        let buffer = |bytes: Vec<u8>| {
            device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: None,
                contents: &bytes,
                usage: wgpu::BufferUsages::UNIFORM,
            })
        };
        let frame_buffer = buffer(frame.export.frame_bytes(pass.size));
        let params_buffer = buffer(block_bytes(pass.params_size, &pass.params));

        // Group 2: each input's texture and sampler, or a scene pass's ramp.
        let ramp = pass.ramp.as_ref().map(|values| ramp_texture(frame, values));
        let mut textures: Vec<(wgpu::TextureView, wgpu::Sampler, bool)> = Vec::new();
        for (input, texture) in pass.inputs.iter().zip(inputs) {
            let filterable = texture.format() != wgpu::TextureFormat::Rgba32Float || frame.float32_filterable;
            let view = texture.create_view(&Default::default());
            textures.push((view, sampler(device, &input.filter, &input.wrap, filterable), filterable));
        }
        if let Some(ramp) = &ramp {
            textures.push((ramp.create_view(&Default::default()), sampler(device, "nearest", "clamp", true), true));
        }
        let mut layout_entries = Vec::new();
        for (k, (_, _, filterable)) in textures.iter().enumerate() {
            let binding = 2 * k as u32;
            layout_entries.push(wgpu::BindGroupLayoutEntry {
                binding,
                visibility,
                ty: wgpu::BindingType::Texture {
                    sample_type: wgpu::TextureSampleType::Float { filterable: *filterable },
                    view_dimension: wgpu::TextureViewDimension::D2,
                    multisampled: false,
                },
                count: None,
            });
            let kind =
                if *filterable { wgpu::SamplerBindingType::Filtering } else { wgpu::SamplerBindingType::NonFiltering };
            layout_entries.push(wgpu::BindGroupLayoutEntry {
                binding: binding + 1,
                visibility,
                ty: wgpu::BindingType::Sampler(kind),
                count: None,
            });
        }
        let layout = |entries: &[wgpu::BindGroupLayoutEntry]| {
            device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: None, entries })
        };
        let mut layouts = vec![
            layout(&[uniform_entry(0, visibility)]),
            layout(&[uniform_entry(0, visibility)]),
            layout(&layout_entries),
        ];
        let target_view = target.create_view(&Default::default());
        if compute {
            layouts.push(layout(&[wgpu::BindGroupLayoutEntry {
                binding: 0,
                visibility,
                ty: wgpu::BindingType::StorageTexture {
                    access: wgpu::StorageTextureAccess::WriteOnly,
                    format: target.format(),
                    view_dimension: wgpu::TextureViewDimension::D2,
                },
                count: None,
            }]));
        }
        let group = |layout: &wgpu::BindGroupLayout, entries: &[wgpu::BindGroupEntry<'_>]| {
            device.create_bind_group(&wgpu::BindGroupDescriptor { label: None, layout, entries })
        };
        let mut group_entries = Vec::new();
        for (k, (view, sampler, _)) in textures.iter().enumerate() {
            group_entries.push(wgpu::BindGroupEntry {
                binding: 2 * k as u32,
                resource: wgpu::BindingResource::TextureView(view),
            });
            group_entries.push(wgpu::BindGroupEntry {
                binding: 2 * k as u32 + 1,
                resource: wgpu::BindingResource::Sampler(sampler),
            });
        }
        let mut groups = vec![
            group(&layouts[0], &[wgpu::BindGroupEntry { binding: 0, resource: frame_buffer.as_entire_binding() }]),
            group(&layouts[1], &[wgpu::BindGroupEntry { binding: 0, resource: params_buffer.as_entire_binding() }]),
            group(&layouts[2], &group_entries),
        ];
        if compute {
            groups.push(group(
                &layouts[3],
                &[wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&target_view) }],
            ));
        }
        let layout_refs: Vec<Option<&wgpu::BindGroupLayout>> = layouts.iter().map(Some).collect();
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: None,
            bind_group_layouts: &layout_refs,
            immediate_size: 0,
        });
        Self { layout, groups }
    }
}

/// The sampler an input asks for.
fn sampler(device: &wgpu::Device, filter: &str, wrap: &str, filterable: bool) -> wgpu::Sampler {
    let address = if wrap == "repeat" { wgpu::AddressMode::Repeat } else { wgpu::AddressMode::ClampToEdge };
    let (texels, levels, lod_max_clamp) = match filter {
        _ if !filterable => (wgpu::FilterMode::Nearest, wgpu::MipmapFilterMode::Nearest, 0.0),
        "nearest" => (wgpu::FilterMode::Nearest, wgpu::MipmapFilterMode::Nearest, 0.0),
        "mipmap" => (wgpu::FilterMode::Linear, wgpu::MipmapFilterMode::Linear, 32.0),
        _ => (wgpu::FilterMode::Linear, wgpu::MipmapFilterMode::Nearest, 0.0),
    };
    device.create_sampler(&wgpu::SamplerDescriptor {
        address_mode_u: address,
        address_mode_v: address,
        mag_filter: texels,
        min_filter: texels,
        mipmap_filter: levels,
        lod_max_clamp,
        ..Default::default()
    })
}

fn uniform_entry(binding: u32, visibility: wgpu::ShaderStages) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Uniform,
            has_dynamic_offset: false,
            min_binding_size: None,
        },
        count: None,
    }
}

/// A scene pass's ramp: its values as 8-bit grey, alpha 1.
fn ramp_texture(frame: &Frame<'_>, values: &[f64]) -> wgpu::Texture {
    let texels: Vec<u8> =
        values.iter().flat_map(|&v| [(v * 255.0).round() as u8; 3].into_iter().chain([255])).collect();
    frame.device.create_texture_with_data(
        frame.queue,
        &wgpu::TextureDescriptor {
            label: Some("ramp"),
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
