//! Building one pass's GPU side: its target texture, its shader (validated by
//! naga and checked against the pass's interface before wgpu sees it), its
//! pipelines (one per specialisation of a scene shader, compiled when first
//! needed), uniform buffers and bind groups.

use std::collections::{BTreeMap, HashMap};
use std::path::Path;

use wgpu::util::DeviceExt;

use super::{FRAME_UNIFORM_SIZE, GraphError};
use crate::gpu::{GpuContext, TextureData};
use crate::scene::Vertex;
use crate::shader::{
    InterfaceInfo, ParamLayout, ParamValue, PassInterface, ShaderTraits, check_interface, load_shader, reflect_params,
    shader_traits, validate_wgsl,
};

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
        depth_stencil: None,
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
    pub linear: wgpu::Sampler,
    pub nearest: wgpu::Sampler,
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
                    visibility: wgpu::ShaderStages::VERTEX_FRAGMENT,
                    ty: wgpu::BindingType::Buffer {
                        ty: wgpu::BufferBindingType::Uniform,
                        has_dynamic_offset: false,
                        min_binding_size: None,
                    },
                    count: None,
                }],
            }),
            linear: device.create_sampler(&wgpu::SamplerDescriptor {
                label: Some("linear clamp"),
                mag_filter: wgpu::FilterMode::Linear,
                min_filter: wgpu::FilterMode::Linear,
                ..Default::default()
            }),
            nearest: device
                .create_sampler(&wgpu::SamplerDescriptor { label: Some("nearest clamp"), ..Default::default() }),
            fullscreen: device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("fullscreen.wgsl"),
                source: wgpu::ShaderSource::Wgsl(fullscreen_source.into()),
            }),
            float32_filterable: device.features().contains(wgpu::Features::FLOAT32_FILTERABLE),
        })?)
    }

    /// Whether a texture of `format` is sampled with filtering here.
    pub fn filterable(&self, format: wgpu::TextureFormat) -> bool {
        format != wgpu::TextureFormat::Rgba32Float || self.float32_filterable
    }
}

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
    ) -> Result<Self, GraphError> {
        let texture = gpu.scoped(&format!("creating the texture of pass {name}"), |device| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some(name),
                size: wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT
                    | wgpu::TextureUsages::TEXTURE_BINDING
                    | wgpu::TextureUsages::COPY_SRC
                    | wgpu::TextureUsages::COPY_DST,
                view_formats: &[],
            })
        })?;
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        Ok(Self { texture, view, format, size })
    }

    /// A target holding `data` exactly, as rgba32float.
    pub fn from_data(gpu: &GpuContext, name: &str, data: &TextureData) -> Result<Self, GraphError> {
        let target = Self::new(gpu, name, wgpu::TextureFormat::Rgba32Float, (data.width, data.height))?;
        gpu.queue.write_texture(
            target.texture.as_image_copy(),
            bytemuck::cast_slice(&data.texels),
            wgpu::TexelCopyBufferLayout {
                offset: 0,
                bytes_per_row: Some(data.width * 16),
                rows_per_image: Some(data.height),
            },
            target.texture.size(),
        );
        Ok(target)
    }
}

/// What a pass does each frame.
pub(super) enum PassWork {
    /// Its texture came from a file; nothing to run.
    Source,
    Scene(Box<ScenePass>),
    Filter(Box<FilterPass>),
}

impl PassWork {
    /// The pass's uniforms, where it runs a shader.
    pub fn uniforms(&self) -> Option<&PassUniforms> {
        match self {
            PassWork::Source => None,
            PassWork::Scene(scene) => Some(&scene.uniforms),
            PassWork::Filter(filter) => Some(&filter.uniforms),
        }
    }

    /// Whether all-zero inputs give it an all-zero output (a filter whose
    /// shader says `// @zero_preserving`).
    pub fn zero_preserving(&self) -> bool {
        matches!(self, PassWork::Filter(filter) if filter.traits.zero_preserving)
    }
}

/// A pass's uniforms: the frame at group 0, its parameters at group 1.
pub(super) struct PassUniforms {
    pub frame_buffer: wgpu::Buffer,
    pub frame_group: wgpu::BindGroup,
    pub params_buffer: wgpu::Buffer,
    pub params_group: wgpu::BindGroup,
    pub layout: ParamLayout,
}

/// The pipelines of one specialisation of a scene shader.
pub(super) struct ScenePipelines {
    pub main: wgpu::RenderPipeline,
    /// The inverted hull's, where the shader has `vs_outline`/`fs_outline`.
    pub outline: Option<wgpu::RenderPipeline>,
}

pub(super) struct ScenePass {
    /// By the override constants switched off (`ParamLayout::switched_off`):
    /// each combination is compiled once, when first needed.
    pub variants: HashMap<Vec<String>, ScenePipelines>,
    pub ramp_group: Option<wgpu::BindGroup>,
    pub depth_view: wgpu::TextureView,
    pub uniforms: PassUniforms,
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    ramp_layout: wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
    has_outline: bool,
    label: String,
}

impl ScenePass {
    /// Compiles the variant with `off` switched off, unless it exists.
    pub fn ensure_variant(&mut self, gpu: &GpuContext, off: &[String]) -> Result<(), GraphError> {
        if self.variants.contains_key(off) {
            return Ok(());
        }
        let constants: Vec<(&str, f64)> = off.iter().map(|name| (name.as_str(), 0.0)).collect();
        let action = format!("specialising pass {} ({} off)", self.label, off.join(", "));
        let pipelines = gpu.scoped(&action, |device| {
            scene_pipelines(device, &self.label, &self.layout, &self.module, self.format, self.has_outline, &constants)
        })?;
        self.variants.insert(off.to_vec(), pipelines);
        Ok(())
    }

    /// Regenerates the toon ramp for `levels`, where the shader reads one.
    pub fn set_ramp_levels(&mut self, gpu: &GpuContext, shared: &SharedLayouts, levels: f64) {
        if self.ramp_group.is_some() {
            self.ramp_group = Some(ramp_group(&gpu.device, &gpu.queue, shared, &self.ramp_layout, levels));
        }
    }
}

fn ramp_group(
    device: &wgpu::Device,
    queue: &wgpu::Queue,
    shared: &SharedLayouts,
    layout: &wgpu::BindGroupLayout,
    levels: f64,
) -> wgpu::BindGroup {
    let ramp = ramp_texture(device, queue, levels);
    let view = ramp.create_view(&Default::default());
    device.create_bind_group(&wgpu::BindGroupDescriptor {
        label: Some("ramp"),
        layout,
        entries: &[
            wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&view) },
            wgpu::BindGroupEntry { binding: 1, resource: wgpu::BindingResource::Sampler(&shared.nearest) },
        ],
    })
}

/// A scene shader's pipelines with the override `constants` given.
fn scene_pipelines(
    device: &wgpu::Device,
    label: &str,
    layout: &wgpu::PipelineLayout,
    module: &wgpu::ShaderModule,
    format: wgpu::TextureFormat,
    has_outline: bool,
    constants: &[(&str, f64)],
) -> ScenePipelines {
    let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2];
    let buffers = [Some(wgpu::VertexBufferLayout {
        array_stride: std::mem::size_of::<Vertex>() as u64,
        step_mode: wgpu::VertexStepMode::Vertex,
        attributes: &attributes,
    })];
    let targets = colour_target(format);
    let compilation_options = || wgpu::PipelineCompilationOptions { constants, ..Default::default() };
    let pipeline = |vertex: &str, fragment: &str, cull: wgpu::Face| {
        device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(label),
            layout: Some(layout),
            vertex: wgpu::VertexState {
                module,
                entry_point: Some(vertex),
                compilation_options: compilation_options(),
                buffers: &buffers,
            },
            primitive: wgpu::PrimitiveState { cull_mode: Some(cull), ..Default::default() },
            depth_stencil: Some(depth_test()),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module,
                entry_point: Some(fragment),
                compilation_options: compilation_options(),
                targets: &targets,
            }),
            multiview_mask: None,
            cache: None,
        })
    };
    // The inverted hull: only its back faces show, around the silhouette.
    ScenePipelines {
        main: pipeline("vs_main", "fs_main", wgpu::Face::Back),
        outline: has_outline.then(|| pipeline("vs_outline", "fs_outline", wgpu::Face::Front)),
    }
}

pub(super) struct FilterPass {
    pub pipeline: wgpu::RenderPipeline,
    pub inputs_group: wgpu::BindGroup,
    pub uniforms: PassUniforms,
    /// What the shader declares about itself (`// @zero_preserving`).
    pub traits: ShaderTraits,
}

/// A validated, interface-checked shader with its reflected parameters.
struct CheckedShader {
    module: wgpu::ShaderModule,
    layout: ParamLayout,
    info: InterfaceInfo,
    traits: ShaderTraits,
}

fn checked_shader(
    gpu: &GpuContext,
    pass: &str,
    shader: &str,
    base_dir: &Path,
    interface: PassInterface,
) -> Result<CheckedShader, GraphError> {
    let source = load_shader(shader, base_dir).map_err(|reason| GraphError::pass(pass, reason))?;
    let shader_error = |diagnostic| GraphError::Shader { pass: pass.to_string(), diagnostic };
    let (module, _) = validate_wgsl(&source.display_name, &source.text).map_err(shader_error)?;
    let info = check_interface(&module, &source.text, &source.display_name, interface, FRAME_UNIFORM_SIZE)
        .map_err(shader_error)?;
    let layout = reflect_params(&module, &source.text, &source.display_name).map_err(shader_error)?;
    // naga has checked it already; the scope catches whatever wgpu still refuses.
    let module = gpu.scoped(&format!("compiling {} for pass {pass}", source.display_name), |device| {
        device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&source.display_name),
            source: wgpu::ShaderSource::Naga(std::borrow::Cow::Owned(module)),
        })
    })?;
    Ok(CheckedShader { module, layout, info, traits: shader_traits(&source.text) })
}

fn uniforms(
    gpu: &GpuContext,
    shared: &SharedLayouts,
    pass: &str,
    layout: ParamLayout,
    values: &BTreeMap<String, ParamValue>,
) -> Result<PassUniforms, GraphError> {
    let bytes = layout
        .pack(pass, values)
        .map_err(|reason| GraphError::Pass { pass: pass.to_string(), reason: strip_pass(pass, reason) })?;
    let device = &gpu.device;
    let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
        label: Some("frame"),
        size: u64::from(FRAME_UNIFORM_SIZE),
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        mapped_at_creation: false,
    });
    let params_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
        label: Some("params"),
        contents: &bytes,
        usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
    });
    let group = |buffer: &wgpu::Buffer| {
        device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &shared.uniform,
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: buffer.as_entire_binding() }],
        })
    };
    let (frame_group, params_group) = (group(&frame_buffer), group(&params_buffer));
    Ok(PassUniforms { frame_buffer, frame_group, params_buffer, params_group, layout })
}

/// `pack` names the pass itself; the graph error adds it again otherwise.
fn strip_pass(pass: &str, reason: String) -> String {
    reason.strip_prefix(&format!("pass {pass}: ")).map(str::to_string).unwrap_or(reason)
}

pub(super) fn texture_entry(binding: u32, filterable: bool) -> wgpu::BindGroupLayoutEntry {
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Texture {
            sample_type: wgpu::TextureSampleType::Float { filterable },
            view_dimension: wgpu::TextureViewDimension::D2,
            multisampled: false,
        },
        count: None,
    }
}

fn sampler_entry(binding: u32, filterable: bool) -> wgpu::BindGroupLayoutEntry {
    let kind = if filterable { wgpu::SamplerBindingType::Filtering } else { wgpu::SamplerBindingType::NonFiltering };
    wgpu::BindGroupLayoutEntry {
        binding,
        visibility: wgpu::ShaderStages::FRAGMENT,
        ty: wgpu::BindingType::Sampler(kind),
        count: None,
    }
}

fn colour_target(format: wgpu::TextureFormat) -> [Option<wgpu::ColorTargetState>; 1] {
    [Some(wgpu::ColorTargetState { format, blend: None, write_mask: wgpu::ColorWrites::ALL })]
}

/// What a pass is built from: its name, shader, parameter values and target.
pub(super) struct PassSource<'a> {
    pub name: &'a str,
    pub shader: &'a str,
    /// The folder the shader path resolves against.
    pub base_dir: &'a Path,
    pub values: &'a BTreeMap<String, ParamValue>,
    pub target: &'a Target,
}

/// Builds a scene pass: its pipelines (the outline's too, where the shader
/// has one), its ramp (where the shader reads one) and its uniforms.
pub(super) fn build_scene_pass(
    gpu: &GpuContext,
    shared: &SharedLayouts,
    source: &PassSource,
) -> Result<ScenePass, GraphError> {
    let PassSource { name: pass, shader, base_dir, values, target } = *source;
    let checked = checked_shader(gpu, pass, shader, base_dir, PassInterface::Scene)?;
    let uniforms = uniforms(gpu, shared, pass, checked.layout, values)?;
    let ramp_levels = uniforms.layout.value_of("levels", values).and_then(ParamValue::as_number).unwrap_or(7.0);
    gpu.scoped(&format!("creating the pipelines of pass {pass}"), |device| {
        let ramp_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
            label: Some("ramp"),
            entries: &[texture_entry(0, false), sampler_entry(1, false)],
        });
        let mut layouts = vec![Some(&shared.uniform), Some(&shared.uniform)];
        if checked.info.has_ramp {
            layouts.push(Some(&ramp_layout));
        }
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(pass),
            bind_group_layouts: &layouts,
            immediate_size: 0,
        });
        let off = uniforms.layout.switched_off(values);
        let constants: Vec<(&str, f64)> = off.iter().map(|name| (name.as_str(), 0.0)).collect();
        let pipelines = scene_pipelines(
            device,
            pass,
            &layout,
            &checked.module,
            target.format,
            checked.info.has_outline,
            &constants,
        );
        let ramp_group =
            checked.info.has_ramp.then(|| ramp_group(device, &gpu.queue, shared, &ramp_layout, ramp_levels));
        let depth = device.create_texture(&wgpu::TextureDescriptor {
            label: Some("depth"),
            size: target.texture.size(),
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: DEPTH_FORMAT,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        ScenePass {
            variants: HashMap::from([(off, pipelines)]),
            ramp_group,
            depth_view: depth.create_view(&Default::default()),
            uniforms,
            module: checked.module,
            layout,
            ramp_layout,
            format: target.format,
            has_outline: checked.info.has_outline,
            label: pass.to_string(),
        }
    })
    .map_err(GraphError::from)
}

/// The toon ramp: `levels` texels in a row, level i holding (i + 1) / levels,
/// as 8-bit values (what a ramp loaded from a PNG would hold).
pub fn ramp_values(levels: f64) -> Vec<f64> {
    let levels = levels.round().clamp(1.0, 256.0) as usize;
    (0..levels).map(|i| ((i + 1) as f64 / levels as f64 * 255.0).round() / 255.0).collect()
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

/// Builds a filter pass over `inputs` (in binding order).
pub(super) fn build_filter_pass(
    gpu: &GpuContext,
    shared: &SharedLayouts,
    source: &PassSource,
    inputs: &[&Target],
) -> Result<FilterPass, GraphError> {
    let PassSource { name: pass, shader, base_dir, values, target } = *source;
    let checked = checked_shader(gpu, pass, shader, base_dir, PassInterface::Filter { inputs: inputs.len() })?;
    let uniforms = uniforms(gpu, shared, pass, checked.layout, values)?;
    gpu.scoped(&format!("creating the pipeline of pass {pass}"), |device| {
        let entries: Vec<wgpu::BindGroupLayoutEntry> = inputs
            .iter()
            .enumerate()
            .flat_map(|(k, input)| {
                let filterable = shared.filterable(input.format);
                [texture_entry(2 * k as u32, filterable), sampler_entry(2 * k as u32 + 1, filterable)]
            })
            .collect();
        let inputs_layout = device
            .create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor { label: Some("inputs"), entries: &entries });
        let group_entries: Vec<wgpu::BindGroupEntry> = inputs
            .iter()
            .enumerate()
            .flat_map(|(k, input)| {
                let sampler = if shared.filterable(input.format) { &shared.linear } else { &shared.nearest };
                [
                    wgpu::BindGroupEntry {
                        binding: 2 * k as u32,
                        resource: wgpu::BindingResource::TextureView(&input.view),
                    },
                    wgpu::BindGroupEntry {
                        binding: 2 * k as u32 + 1,
                        resource: wgpu::BindingResource::Sampler(sampler),
                    },
                ]
            })
            .collect();
        let inputs_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: Some("inputs"),
            layout: &inputs_layout,
            entries: &group_entries,
        });
        let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
            label: Some(pass),
            bind_group_layouts: &[Some(&shared.uniform), Some(&shared.uniform), Some(&inputs_layout)],
            immediate_size: 0,
        });
        let pipeline = fullscreen_pipeline(device, pass, &layout, &shared.fullscreen, &checked.module, target.format);
        FilterPass { pipeline, inputs_group, uniforms, traits: checked.traits }
    })
    .map_err(GraphError::from)
}
