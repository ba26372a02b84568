//! Turning a pass's float texture into something a screen can show, on the
//! GPU (shaders/display.wgsl): exposure, a black/white range, channel
//! isolation and NaN/∞/negative overlays, into an 8-bit sRGB texture that
//! egui draws directly — the pass texture itself never leaves the GPU.

use crate::gpu::GpuContext;

/// Which part of a texel a view shows.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum Channel {
    #[default]
    Rgb,
    Red,
    Green,
    Blue,
    Alpha,
    Luminance,
}

impl Channel {
    /// Every channel, in the order the picker lists them.
    pub const ALL: [Channel; 6] =
        [Channel::Rgb, Channel::Red, Channel::Green, Channel::Blue, Channel::Alpha, Channel::Luminance];

    /// The name the picker shows.
    pub fn label(self) -> &'static str {
        match self {
            Channel::Rgb => "RGB",
            Channel::Red => "R",
            Channel::Green => "G",
            Channel::Blue => "B",
            Channel::Alpha => "A",
            Channel::Luminance => "Luminance",
        }
    }
}

/// How one view maps texel values to the screen.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize, serde::Deserialize)]
pub struct DisplaySettings {
    /// Stops: values are multiplied by 2^exposure.
    pub exposure: f32,
    /// The value shown as black, after exposure.
    pub black: f32,
    /// The value shown as white, after exposure.
    pub white: f32,
    pub channel: Channel,
    /// Flag NaN texels in magenta.
    pub flag_nan: bool,
    /// Flag infinite texels in cyan.
    pub flag_infinite: bool,
    /// Flag negative texels in yellow.
    pub flag_negative: bool,
}

impl Default for DisplaySettings {
    fn default() -> Self {
        Self {
            exposure: 0.0,
            black: 0.0,
            white: 1.0,
            channel: Channel::Rgb,
            flag_nan: true,
            flag_infinite: true,
            flag_negative: false,
        }
    }
}

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct DisplayUniform {
    exposure: f32,
    black: f32,
    white: f32,
    channel: u32,
    overlays: u32,
    padding: [u32; 3],
}

impl From<&DisplaySettings> for DisplayUniform {
    fn from(settings: &DisplaySettings) -> Self {
        let overlays = u32::from(settings.flag_nan)
            | (u32::from(settings.flag_infinite) << 1)
            | (u32::from(settings.flag_negative) << 2);
        Self {
            exposure: settings.exposure,
            black: settings.black,
            white: settings.white,
            channel: settings.channel as u32,
            overlays,
            padding: [0; 3],
        }
    }
}

/// The display pass's pipeline, shared by every view.
pub(crate) struct DisplayPipeline {
    pipeline: wgpu::RenderPipeline,
    layout: wgpu::BindGroupLayout,
}

/// The format views are drawn in: 8-bit values that already hold sRGB.
pub(crate) const DISPLAY_FORMAT: wgpu::TextureFormat = wgpu::TextureFormat::Rgba8Unorm;

impl DisplayPipeline {
    pub fn new(gpu: &GpuContext) -> Result<Self, crate::gpu::GpuError> {
        let display = crate::shader::composed_builtin("display.wgsl").unwrap_or_default();
        let fullscreen = crate::shader::embedded_shader("fullscreen.wgsl").unwrap_or_default();
        gpu.scoped("creating the display pipeline", |device| {
            let module = |label: &str, source: &str| {
                device.create_shader_module(wgpu::ShaderModuleDescriptor {
                    label: Some(label),
                    source: wgpu::ShaderSource::Wgsl(source.to_string().into()),
                })
            };
            let (display, fullscreen) = (module("display.wgsl", &display), module("fullscreen.wgsl", fullscreen));
            let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("display"),
                entries: &[
                    wgpu::BindGroupLayoutEntry {
                        binding: 0,
                        visibility: wgpu::ShaderStages::FRAGMENT,
                        ty: wgpu::BindingType::Texture {
                            sample_type: wgpu::TextureSampleType::Float { filterable: false },
                            view_dimension: wgpu::TextureViewDimension::D2,
                            multisampled: false,
                        },
                        count: None,
                    },
                    wgpu::BindGroupLayoutEntry {
                        binding: 1,
                        visibility: wgpu::ShaderStages::FRAGMENT,
                        ty: wgpu::BindingType::Buffer {
                            ty: wgpu::BufferBindingType::Uniform,
                            has_dynamic_offset: false,
                            min_binding_size: None,
                        },
                        count: None,
                    },
                ],
            });
            let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("display"),
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            });
            let pipeline = crate::graph::fullscreen_pipeline(
                device,
                "display",
                &pipeline_layout,
                &fullscreen,
                &display,
                DISPLAY_FORMAT,
            );
            Self { pipeline, layout }
        })
    }

    /// Draws `source` into `target` (of the same size) with `settings`.
    pub fn draw(
        &self,
        gpu: &GpuContext,
        source: &wgpu::Texture,
        target: &wgpu::TextureView,
        settings: &DisplaySettings,
    ) -> Result<(), crate::gpu::GpuError> {
        gpu.scoped("drawing a view", |device| {
            use wgpu::util::DeviceExt;
            let uniform = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
                label: Some("display"),
                contents: bytemuck::bytes_of(&DisplayUniform::from(settings)),
                usage: wgpu::BufferUsages::UNIFORM,
            });
            let source_view = source.create_view(&Default::default());
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("display"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&source_view) },
                    wgpu::BindGroupEntry { binding: 1, resource: uniform.as_entire_binding() },
                ],
            });
            let mut encoder = device.create_command_encoder(&Default::default());
            {
                let mut pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some("display"),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: target,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations {
                            load: wgpu::LoadOp::Clear(wgpu::Color::BLACK),
                            store: wgpu::StoreOp::Store,
                        },
                    })],
                    depth_stencil_attachment: None,
                    timestamp_writes: None,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                pass.set_pipeline(&self.pipeline);
                pass.set_bind_group(0, &group, &[]);
                pass.draw(0..3, 0..1);
            }
            gpu.queue.submit([encoder.finish()]);
        })
    }
}
