//! What every pass's GPU side shares: the uniform bind group layout, the
//! samplers, the engine's full-screen vertex stage, the depth test, and the
//! small descriptors each pass kind builds its layouts and passes from.

use super::GraphError;
use super::rows::TargetBand;
use super::target::Target;
use crate::gpu::GpuContext;
use crate::preset::{InputSampler, SamplerFilter, SamplerWrap};
use crate::shader::ChannelDimension;

/// The depth format of scene passes.
pub const DEPTH_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Depth32Float;

/// The depth test of every scene draw: nearer wins, and is written.
pub fn depth_test() -> wgpu::DepthStencilState {
    wgpu::DepthStencilState {
        format: DEPTH_FORMAT,
        depth_write_enabled: Some(true),
        depth_compare: Some(wgpu::CompareFunction::Less),
        stencil: Default::default(),
        bias: Default::default(),
    }
}

/// A full-screen pipeline: the engine's triangle (`fullscreen.wgsl`'s
/// `vs_main`) then `fragment`'s `fs_main`, writing one `format` target.
pub fn fullscreen_pipeline(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::PipelineLayout,
    fullscreen: &wgpu::ShaderModule,
    fragment: &wgpu::ShaderModule,
    format: wgpu::TextureFormat,
) -> wgpu::RenderPipeline {
    masked_fullscreen_pipeline(device, label, layout, (fullscreen, fragment), format, None)
}

/// `fullscreen_pipeline` with the depth test `depth` (a live tiles' mask).
pub(super) fn masked_fullscreen_pipeline(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::PipelineLayout,
    (fullscreen, fragment): (&wgpu::ShaderModule, &wgpu::ShaderModule),
    format: wgpu::TextureFormat,
    depth: Option<wgpu::DepthStencilState>,
) -> wgpu::RenderPipeline {
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some(label),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module: fullscreen,
            entry_point: Some("vs_main"),
            compilation_options: Default::default(),
            buffers: &[],
        },
        primitive: Default::default(),
        depth_stencil: depth,
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: fragment,
            entry_point: Some("fs_main"),
            compilation_options: Default::default(),
            targets: &colour_target(format),
        }),
        multiview_mask: None,
        cache: None,
    })
}

/// Layouts and samplers every pass shares.
pub(super) struct SharedLayouts {
    pub uniform: wgpu::BindGroupLayout,
    samplers: Samplers,
    pub fullscreen: wgpu::ShaderModule,
    /// Whether rgba32float textures may be sampled linearly on this device.
    pub float32_filterable: bool,
}

impl SharedLayouts {
    pub fn new(gpu: &GpuContext) -> Result<Self, GraphError> {
        let fullscreen_source = crate::shader::embedded_shader("fullscreen.wgsl").unwrap_or_default();
        Ok(gpu.scoped("creating the shared layouts", |device| Self {
            uniform: device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("uniform"),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT | wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                }],
            }),
            samplers: Samplers::new(device),
            fullscreen: device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("fullscreen.wgsl"),
                source: wgpu::ShaderSource::Wgsl(fullscreen_source.into()),
            }),
            float32_filterable: device.features().contains(wgpu::Features::FLOAT32_FILTERABLE),
        })?)
    }

    /// Whether a texture of `format` is sampled with filtering here.
    pub(crate) fn filterable(&self, format: wgpu::TextureFormat) -> bool {
        format != wgpu::TextureFormat::Rgba32Float || self.float32_filterable
    }

    /// The sampler an input of `format` is read with as `sampler` asks:
    /// nearest where asked or where the format does not filter.
    pub fn sampler(&self, format: wgpu::TextureFormat, sampler: InputSampler) -> &wgpu::Sampler {
        let filter = if self.filterable(format) { sampler.filter } else { SamplerFilter::Nearest };
        let wrap = usize::from(sampler.wrap == SamplerWrap::Repeat);
        &self.samplers.by_filter[filter as usize][wrap]
    }

    /// The nearest-texel sampler that clamps at the edges.
    pub fn nearest(&self) -> &wgpu::Sampler {
        &self.samplers.by_filter[SamplerFilter::Nearest as usize][0]
    }
}

/// One sampler for each filter (in `SamplerFilter`'s order) and wrap (clamp, repeat).
struct Samplers {
    by_filter: [[wgpu::Sampler; 2]; 3],
}

impl Samplers {
    fn new(device: &wgpu::Device) -> Self {
        let sampler = |filter: SamplerFilter, wrap: SamplerWrap| {
            let address = match wrap {
                SamplerWrap::Clamp => wgpu::AddressMode::ClampToEdge,
                SamplerWrap::Repeat => wgpu::AddressMode::Repeat,
            };
            // Linear and nearest read level 0 alone, whatever levels an image has for another reader.
            let (texels, levels, lod_max_clamp) = match filter {
                SamplerFilter::Linear => (wgpu::FilterMode::Linear, wgpu::MipmapFilterMode::Nearest, 0.0),
                SamplerFilter::Nearest => (wgpu::FilterMode::Nearest, wgpu::MipmapFilterMode::Nearest, 0.0),
                SamplerFilter::Mipmap => (wgpu::FilterMode::Linear, wgpu::MipmapFilterMode::Linear, 32.0),
            };
            device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some(&format!("{filter:?} {wrap:?}")),
                address_mode_u: address,
                address_mode_v: address,
                // A volume's depth; a cube's faces meet seamlessly, whatever the mode.
                address_mode_w: address,
                mag_filter: texels,
                min_filter: texels,
                mipmap_filter: levels,
                lod_max_clamp,
                ..Default::default()
            })
        };
        let wraps = |filter| [sampler(filter, SamplerWrap::Clamp), sampler(filter, SamplerWrap::Repeat)];
        Self { by_filter: [SamplerFilter::Linear, SamplerFilter::Nearest, SamplerFilter::Mipmap].map(wraps) }
    }
}

/// The group-2 layout and bind group of a pass reading `inputs`: input k's
/// texture at binding 2k, its sampler (`samplers[k]`, linear only where the
/// format filters) at 2k + 1.
pub(super) fn inputs_group(
    device: &wgpu::Device,
    shared: &SharedLayouts,
    inputs: &[&Target],
    samplers: &[InputSampler],
) -> (wgpu::BindGroupLayout, wgpu::BindGroup) {
    let entries: Vec<wgpu::BindGroupLayoutEntry> = inputs
        .iter()
        .enumerate()
        .flat_map(|(k, input)| {
            let filterable = shared.filterable(input.format);
            [
                texture_entry(2 * k as u32, filterable, view_dimension(input.dimension())),
                sampler_entry(2 * k as u32 + 1, filterable),
            ]
        })
        .collect();
    let layout =
        device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some("inputs"), entries: &entries });
    let group_entries: Vec<wgpu::BindGroupEntry> = inputs
        .iter()
        .enumerate()
        .flat_map(|(k, input)| {
            let sampler = shared.sampler(input.format, samplers.get(k).copied().unwrap_or_default());
            [
                wgpu::BindGroupEntry {
                    binding: 2 * k as u32,
                    resource: wgpu::BindingResource::TextureView(input.reader_view()),
                },
                wgpu::BindGroupEntry { binding: 2 * k as u32 + 1, resource: wgpu::BindingResource::Sampler(sampler) },
            ]
        })
        .collect();
    let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("inputs"),
        layout: &layout,
        entries: &group_entries,
    });
    (layout, group)
}

/// The view dimension a texture sampled as `dimension` is bound with.
fn view_dimension(dimension: ChannelDimension) -> wgpu::TextureViewDimension {
    match dimension {
        ChannelDimension::D2 => wgpu::TextureViewDimension::D2,
        ChannelDimension::Cube => wgpu::TextureViewDimension::Cube,
        ChannelDimension::D3 => wgpu::TextureViewDimension::D3,
    }
}

pub(super) fn texture_entry(
    binding: u32,
    filterable: bool,
    view_dimension: wgpu::TextureViewDimension,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT | wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable },
            view_dimension,
            multisampled: false,
        },
        count: None,
    }
}

pub(super) fn sampler_entry(binding: u32, filterable: bool) -> wgpu::BindGroupLayoutEntry {
    let kind = if filterable { wgpu::SamplerBindingType::Filtering } else { wgpu::SamplerBindingType::NonFiltering };
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT | wgpu::ShaderStages::COMPUTE,
        ty: wgpu::BindingType::Sampler(kind),
        count: None,
    }
}

pub(super) fn colour_target(format: wgpu::TextureFormat) -> [Option<wgpu::ColorTargetState>; 1] {
    [Some(wgpu::ColorTargetState { format, blend: None, write_mask: wgpu::ColorWrites::ALL })]
}

/// A texture of `format` to draw a capture of a scene into and read back,
/// with a depth texture of the same size, and their views: what the
/// references' G-buffer and the debugger's visibility capture draw to.
pub fn capture_targets(
    device: &wgpu::Device,
    label: &str,
    size: wgpu::Extent3d,
    format: wgpu::TextureFormat,
) -> (wgpu::Texture, wgpu::TextureView, wgpu::TextureView) {
    let texture = |format, usage| {
        device.create_texture(&wgpu::TextureDescriptor {
            label: Some(label),
            size,
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format,
            usage,
            view_formats: &[],
        })
    };
    let target = texture(format, wgpu::TextureUsages::RENDER_ATTACHMENT | wgpu::TextureUsages::COPY_SRC);
    let depth = texture(DEPTH_FORMAT, wgpu::TextureUsages::RENDER_ATTACHMENT);
    let (view, depth_view) = (target.create_view(&Default::default()), depth.create_view(&Default::default()));
    (target, view, depth_view)
}

/// Begins a render pass writing `view`, cleared to `clear`, with a depth
/// attachment where one is given.
pub fn begin_colour_pass<'encoder>(
    encoder: &'encoder mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
    clear: wgpu::Color,
    depth: Option<&wgpu::TextureView>,
    timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'encoder> {
    begin_render_pass(encoder, label, view, wgpu::LoadOp::Clear(clear), depth, timestamp_writes)
}

/// Begins a render pass drawing `rows` of `target`: the first band loads
/// it as `first` says (cleared, or kept as the last frame left it), a later
/// one keeps what the earlier bands drew; the depth attachment, where one
/// is given, is cleared for every band (a band needs only its own).
pub(super) fn begin_band_pass<'encoder>(
    encoder: &'encoder mut wgpu::CommandEncoder,
    label: &str,
    TargetBand { target, rows }: TargetBand<'_>,
    first: wgpu::LoadOp<wgpu::Color>,
    depth: Option<&wgpu::TextureView>,
    timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'encoder> {
    let load = if rows.is_first() { first } else { wgpu::LoadOp::Load };
    let mut pass = begin_render_pass(encoder, label, &target.drawn, load, depth, timestamp_writes);
    if let Some([x, y, width, height]) = rows.scissor(target.size) {
        pass.set_scissor_rect(x, y, width, height);
    }
    pass
}

fn begin_render_pass<'encoder>(
    encoder: &'encoder mut wgpu::CommandEncoder,
    label: &str,
    view: &wgpu::TextureView,
    load: wgpu::LoadOp<wgpu::Color>,
    depth: Option<&wgpu::TextureView>,
    timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
) -> wgpu::RenderPass<'encoder> {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations { load, store: wgpu::StoreOp::Store },
        })],
        depth_stencil_attachment: depth.map(|view| wgpu::RenderPassDepthStencilAttachment {
            view,
            depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Discard }),
            stencil_ops: None,
        }),
        timestamp_writes,
        occlusion_query_set: None,
        multiview_mask: None,
    })
}

/// A buffer of one 32-bit word that `usage` asks for, and copies into it
/// (a flag or a count the CPU reads back).
pub(super) fn word_buffer(device: &wgpu::Device, label: &str, usage: wgpu::BufferUsages) -> wgpu::Buffer {
    device.create_buffer(&wgpu::BufferDescriptor {
        label: Some(label),
        size: 4,
        usage: usage | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    })
}

/// The word a `word_buffer` holds, once the frame that copied it there has finished.
pub(super) fn read_word(gpu: &GpuContext, buffer: &wgpu::Buffer) -> Result<u32, GraphError> {
    Ok(crate::gpu::read_mapped(gpu, buffer, 4, |bytes| u32::from_le_bytes(bytes[..4].try_into().unwrap_or_default()))?)
}

/// A storage buffer of 32-bit words at `binding`, seen by `visibility`.
pub(super) fn storage_entry(
    binding: u32,
    read_only: bool,
    visibility: wgpu::ShaderStages,
) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility,
        ty: wgpu::BindingType::Buffer {
            ty: wgpu::BufferBindingType::Storage { read_only },
            has_dynamic_offset: false,
            min_binding_size: wgpu::BufferSize::new(4),
        },
        count: None,
    }
}
