//! A scene pass: the mesh drawn with a scene shader (`vs_main`/`fs_main`),
//! optionally its inverted-hull outline first (`vs_outline`/`fs_outline`)
//! and a generated ramp at group 2. One set of pipelines per specialisation
//! (`@specialise`), each compiled when a frame first needs it.

use std::collections::{BTreeMap, HashMap};

use super::GraphError;
use super::mesh_buffers::MeshBuffers;
use super::ramp::ramp_group;
use super::rows::TargetBand;
use super::schedule::Decision;
use super::shared::{
    DEPTH_FORMAT, SharedLayouts, begin_band_pass, begin_colour_pass, capture_targets, colour_target, depth_test,
    sampler_entry, texture_entry,
};
use super::target::Target;
use super::uniforms::PassUniforms;
use super::work::{CompiledShader, PassBuild};
use crate::gpu::GpuContext;
use crate::scene::Vertex;
use crate::shader::ParamValue;

/// The pipelines of one specialisation of a scene shader.
struct ScenePipelines {
    main: wgpu::RenderPipeline,
    /// The inverted hull's, where the shader has `vs_outline`/`fs_outline`.
    outline: Option<wgpu::RenderPipeline>,
}

pub(super) struct ScenePass {
    /// By the override constants switched off (`ParamLayout::switched_off`):
    /// each combination is compiled once, when first needed.
    variants: HashMap<Vec<String>, ScenePipelines>,
    ramp_group: Option<wgpu::BindGroup>,
    depth_view: wgpu::TextureView,
    pub uniforms: PassUniforms,
    module: wgpu::ShaderModule,
    layout: wgpu::PipelineLayout,
    ramp_layout: wgpu::BindGroupLayout,
    format: wgpu::TextureFormat,
    has_outline: bool,
    label: String,
}

impl ScenePass {
    /// Whether the shader draws an inverted-hull outline before the surface.
    pub(crate) fn has_outline(&self) -> bool {
        self.has_outline
    }

    /// Builds the pass from its compiled shader: its pipelines for `values`,
    /// its ramp (where the shader reads one) and its uniforms.
    pub fn new(build: &PassBuild, shader: CompiledShader) -> Result<Self, GraphError> {
        let PassBuild { gpu, shared, name: pass, values, target, .. } = *build;
        let CompiledShader { module, checked, .. } = shader;
        let uniforms = build.uniforms(checked.layout)?;
        let ramp_levels = uniforms.layout.ramp_levels(values);
        let has_outline = checked.info.has_outline;
        let mut scene = gpu.scoped(&format!("creating the pipelines of pass {pass}"), |device| {
            let ramp_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("ramp"),
                entries: &[texture_entry(0, false, wgpu::TextureViewDimension::D2), sampler_entry(1, false)],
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
            let ramp_group = ramp_levels
                .filter(|_| checked.info.has_ramp)
                .map(|levels| ramp_group(gpu, shared, &ramp_layout, levels));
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
                variants: HashMap::new(),
                ramp_group,
                depth_view: depth.create_view(&Default::default()),
                uniforms,
                module,
                layout,
                ramp_layout,
                format: target.drawn_format,
                has_outline,
                label: pass.to_string(),
            }
        })?;
        let off = scene.uniforms.layout.switched_off(values);
        scene.ensure_variant(gpu, &off)?;
        Ok(scene)
    }

    /// How many specialisations are compiled.
    pub(crate) fn variant_count(&self) -> usize {
        self.variants.len()
    }

    /// Compiles the variant with `off` switched off, unless it exists.
    pub(crate) fn ensure_variant(&mut self, gpu: &GpuContext, off: &[String]) -> Result<(), GraphError> {
        if self.variants.contains_key(off) {
            return Ok(());
        }
        let constants: Vec<(&str, f64)> = off.iter().map(|name| (name.as_str(), 0.0)).collect();
        let action = if off.is_empty() {
            format!("creating the pipelines of pass {}", self.label)
        } else {
            format!("specialising pass {} ({} off)", self.label, off.join(", "))
        };
        let pipelines = gpu.scoped(&action, |device| {
            scene_pipelines(device, &self.label, &self.layout, &self.module, self.format, self.has_outline, &constants)
        })?;
        self.variants.insert(off.to_vec(), pipelines);
        Ok(())
    }

    /// Whether the pass binds a generated ramp at group 2.
    pub(crate) fn reads_ramp(&self) -> bool {
        self.ramp_group.is_some()
    }

    /// Regenerates the ramp for the levels `values` ask for, where the shader reads one.
    pub(crate) fn update_ramp(
        &mut self,
        gpu: &GpuContext,
        shared: &SharedLayouts,
        values: &BTreeMap<String, ParamValue>,
    ) {
        if let (Some(_), Some(levels)) = (&self.ramp_group, self.uniforms.layout.ramp_levels(values)) {
            self.ramp_group = Some(ramp_group(gpu, shared, &self.ramp_layout, levels));
        }
    }

    /// Records the pass over the band's rows of its target as `decision`
    /// says; returns the draws recorded.
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        band: TargetBand<'_>,
        mesh: &MeshBuffers,
        background: [f32; 4],
        decision: &Decision,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> u32 {
        let [r, g, b, a] = background.map(f64::from);
        let clear = wgpu::Color { r, g, b, a };
        let depth = Some(&self.depth_view);
        let load = wgpu::LoadOp::Clear(clear);
        let mut render_pass = begin_band_pass(encoder, &self.label, band, load, depth, timestamp_writes);
        let Some(pipelines) = self.variants.get(&decision.variant) else { return 0 };
        self.uniforms.bind(&mut render_pass);
        render_pass.set_vertex_buffer(0, mesh.vertices.slice(..));
        render_pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
        if let Some(group) = &self.ramp_group {
            render_pass.set_bind_group(2, group, &[]);
        }
        let mut draws = 0;
        if let (Some(outline), true) = (&pipelines.outline, decision.outline) {
            render_pass.set_pipeline(outline);
            render_pass.draw_indexed(0..mesh.index_count, 0, 0..1);
            draws += 1;
        }
        render_pass.set_pipeline(&pipelines.main);
        render_pass.draw_indexed(0..mesh.index_count, 0, 0..1);
        draws + 1
    }
}

/// Position, normal and uv, as `Vertex` lays them out.
const VERTEX_ATTRIBUTES: [wgpu::VertexAttribute; 3] =
    wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2];

/// The mesh's vertex buffer as every scene pipeline reads it.
const VERTEX_LAYOUT: wgpu::VertexBufferLayout<'static> = wgpu::VertexBufferLayout {
    array_stride: std::mem::size_of::<Vertex>() as u64,
    step_mode: wgpu::VertexStepMode::Vertex,
    attributes: &VERTEX_ATTRIBUTES,
};

impl ScenePass {
    /// Which draw shows at each texel of `target`, row-major: 1 the
    /// outline, 2 the surface, 0 neither (the background). The pass's own
    /// vertex stages, culling and depth test draw `mesh` with the fragments
    /// of `visibility.wgsl`, over the uniforms as the pass last ran.
    pub(crate) fn visibility(
        &self,
        gpu: &GpuContext,
        target: &Target,
        mesh: &MeshBuffers,
        outline: bool,
        off: &[String],
    ) -> Result<Vec<u8>, GraphError> {
        let source = crate::shader::embedded_shader("visibility.wgsl").unwrap_or_default();
        let constants: Vec<(&str, f64)> = off.iter().map(|name| (name.as_str(), 0.0)).collect();
        let format = wgpu::TextureFormat::Rgba16Float;
        let texture = gpu.scoped(&format!("capturing what pass {} shows", self.label), |device| {
            let markers = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("visibility.wgsl"),
                source: wgpu::ShaderSource::Wgsl(source.into()),
            });
            let pipeline = |vertex: &str, fragment: &str, cull: wgpu::Face| {
                marker_pipeline(device, (&self.layout, &self.module, vertex), (&markers, fragment), cull, &constants)
            };
            let surface = pipeline("vs_main", "surface_shown", wgpu::Face::Back);
            let hull =
                (outline && self.has_outline).then(|| pipeline("vs_outline", "outline_shown", wgpu::Face::Front));
            let (shown, view, depth_view) = capture_targets(device, "visibility", target.texture.size(), format);
            let mut encoder = device.create_command_encoder(&Default::default());
            {
                let mut pass = begin_colour_pass(
                    &mut encoder,
                    "visibility",
                    &view,
                    wgpu::Color::TRANSPARENT,
                    Some(&depth_view),
                    None,
                );
                self.uniforms.bind(&mut pass);
                if let Some(group) = &self.ramp_group {
                    pass.set_bind_group(2, group, &[]);
                }
                pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                for pipeline in hull.iter().chain([&surface]) {
                    pass.set_pipeline(pipeline);
                    pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                }
            }
            gpu.queue.submit([encoder.finish()]);
            shown
        })?;
        let data = crate::gpu::read_texture(gpu, &texture)?;
        Ok(data.texels.iter().map(|[r, g, ..]| if *r > 0.5 { 1 } else { u8::from(*g > 0.5) * 2 }).collect())
    }
}

/// A pipeline drawing with a scene shader's vertex stage and one of the
/// marker fragments of `visibility.wgsl`, into an rgba16float target.
fn marker_pipeline(
    device: &wgpu::Device,
    (layout, module, vertex): (&wgpu::PipelineLayout, &wgpu::ShaderModule, &str),
    (markers, fragment): (&wgpu::ShaderModule, &str),
    cull: wgpu::Face,
    constants: &[(&str, f64)],
) -> wgpu::RenderPipeline {
    let buffers = [Some(VERTEX_LAYOUT)];
    let targets = colour_target(wgpu::TextureFormat::Rgba16Float);
    device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
        label: Some("visibility"),
        layout: Some(layout),
        vertex: wgpu::VertexState {
            module,
            entry_point: Some(vertex),
            compilation_options: wgpu::PipelineCompilationOptions { constants, ..Default::default() },
            buffers: &buffers,
        },
        primitive: wgpu::PrimitiveState { cull_mode: Some(cull), ..Default::default() },
        depth_stencil: Some(depth_test()),
        multisample: Default::default(),
        fragment: Some(wgpu::FragmentState {
            module: markers,
            entry_point: Some(fragment),
            compilation_options: Default::default(),
            targets: &targets,
        }),
        multiview_mask: None,
        cache: None,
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
    let buffers = [Some(VERTEX_LAYOUT)];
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
