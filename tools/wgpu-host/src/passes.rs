//! Each exported pass drawn as its kind says, from what `params.json` and
//! the pass's header give: a filter pass as one full-screen triangle with
//! the exported `fullscreen.wgsl` as its vertex stage, a scene pass over
//! `mesh.bin` with a depth buffer (its outline first), a compute pass
//! dispatched over its target; its bind groups by the binding convention
//! (`bindings.rs`).

use anyhow::Context as _;

use crate::bindings::Bindings;
use crate::export_dir::{Export, Pass};

/// What drawing a pass needs from the rest of the frame.
pub struct Frame<'a> {
    pub device: &'a wgpu::Device,
    pub queue: &'a wgpu::Queue,
    pub export: &'a Export,
    /// Whether rgba32float textures may be read through a filtering sampler.
    pub float32_filterable: bool,
    /// The mesh's vertex and index buffers and its index count, where a scene pass needs them.
    pub mesh: Option<&'a (wgpu::Buffer, wgpu::Buffer, u32)>,
}

fn module(device: &wgpu::Device, path: &std::path::Path) -> anyhow::Result<wgpu::ShaderModule> {
    let text = std::fs::read_to_string(path).with_context(|| format!("reading {}", path.display()))?;
    Ok(device.create_shader_module(wgpu::ShaderModuleDescriptor {
        label: Some(&path.display().to_string()),
        source: wgpu::ShaderSource::Wgsl(text.into()),
    }))
}

/// Draws `pass` into `target`, reading `inputs` (in binding order).
pub fn draw(frame: &Frame<'_>, pass: &Pass, target: &wgpu::Texture, inputs: &[&wgpu::Texture]) -> anyhow::Result<()> {
    let bindings = Bindings::new(frame, pass, target, inputs);
    let constants: Vec<(&str, f64)> =
        pass.override_constants.iter().map(|(name, value)| (name.as_str(), *value)).collect();
    let shader = module(frame.device, &frame.export.wgsl_of(pass)?)?;
    let (_, drawn_format) = Export::formats_of(pass)?;
    let drawn =
        Drawn { frame, pass, target, drawn_format, bindings: &bindings, shader: &shader, constants: &constants };
    let mut encoder = frame.device.create_command_encoder(&Default::default());
    match pass.kind.as_str() {
        "compute" => drawn.compute(&mut encoder),
        "scene" => drawn.scene(&mut encoder)?,
        _ => drawn.filter(&mut encoder)?,
    }
    frame.queue.submit([encoder.finish()]);
    Ok(())
}

/// One pass about to be recorded.
struct Drawn<'a> {
    frame: &'a Frame<'a>,
    pass: &'a Pass,
    target: &'a wgpu::Texture,
    /// The format `target` is drawn through (a pass stored as the site's canvas: `rgba8unorm`).
    drawn_format: wgpu::TextureFormat,
    bindings: &'a Bindings,
    shader: &'a wgpu::ShaderModule,
    /// The override constants its values switch off.
    constants: &'a [(&'a str, f64)],
}

impl Drawn<'_> {
    fn options(&self) -> wgpu::PipelineCompilationOptions<'_> {
        wgpu::PipelineCompilationOptions { constants: self.constants, ..Default::default() }
    }

    /// The pass's one colour target, written whole and unblended.
    fn colour_targets(&self) -> [Option<wgpu::ColorTargetState>; 1] {
        [Some(wgpu::ColorTargetState { format: self.drawn_format, blend: None, write_mask: wgpu::ColorWrites::ALL })]
    }

    /// The view of the target a draw writes.
    fn drawn_view(&self) -> wgpu::TextureView {
        self.target.create_view(&wgpu::TextureViewDescriptor { format: Some(self.drawn_format), ..Default::default() })
    }

    fn set_groups(&self, pass: &mut impl BindGroups) {
        for (index, group) in self.bindings.groups.iter().enumerate() {
            pass.set(index as u32, group);
        }
    }

    fn compute(&self, encoder: &mut wgpu::CommandEncoder) {
        let pipeline = self.frame.device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
            label: Some(&self.pass.pass),
            layout: Some(&self.bindings.layout),
            module: self.shader,
            entry_point: Some("cs_main"),
            compilation_options: self.options(),
            cache: None,
        });
        let [x, y, _] = self.pass.workgroup_size.unwrap_or([8, 8, 1]);
        let mut compute_pass = encoder.begin_compute_pass(&Default::default());
        compute_pass.set_pipeline(&pipeline);
        self.set_groups(&mut compute_pass);
        compute_pass.dispatch_workgroups(self.pass.size[0].div_ceil(x.max(1)), self.pass.size[1].div_ceil(y.max(1)), 1);
    }

    fn scene(&self, encoder: &mut wgpu::CommandEncoder) -> anyhow::Result<()> {
        let (vertices, indices, count) = self.frame.mesh.context("a scene pass, and no mesh.bin")?;
        let depth = self.frame.device.create_texture(&wgpu::TextureDescriptor {
            label: Some("depth"),
            size: self.target.size(),
            mip_level_count: 1,
            sample_count: 1,
            dimension: wgpu::TextureDimension::D2,
            format: wgpu::TextureFormat::Depth32Float,
            usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
            view_formats: &[],
        });
        let depth_view = depth.create_view(&Default::default());
        let attributes = wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Float32x2];
        let buffers = [Some(wgpu::VertexBufferLayout {
            array_stride: 32,
            step_mode: wgpu::VertexStepMode::Vertex,
            attributes: &attributes,
        })];
        let targets = self.colour_targets();
        let pipeline = |vertex: &str, fragment: &str, cull: wgpu::Face| {
            self.frame.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
                label: Some(&self.pass.pass),
                layout: Some(&self.bindings.layout),
                vertex: wgpu::VertexState {
                    module: self.shader,
                    entry_point: Some(vertex),
                    compilation_options: self.options(),
                    buffers: &buffers,
                },
                primitive: wgpu::PrimitiveState { cull_mode: Some(cull), ..Default::default() },
                depth_stencil: Some(wgpu::DepthStencilState {
                    format: wgpu::TextureFormat::Depth32Float,
                    depth_write_enabled: Some(true),
                    depth_compare: Some(wgpu::CompareFunction::Less),
                    stencil: Default::default(),
                    bias: Default::default(),
                }),
                multisample: Default::default(),
                fragment: Some(wgpu::FragmentState {
                    module: self.shader,
                    entry_point: Some(fragment),
                    compilation_options: self.options(),
                    targets: &targets,
                }),
                multiview_mask: None,
                cache: None,
            })
        };
        let mut drawn = Vec::new();
        if self.pass.outline == Some(true) {
            drawn.push(pipeline("vs_outline", "fs_outline", wgpu::Face::Front));
        }
        drawn.push(pipeline("vs_main", "fs_main", wgpu::Face::Back));
        let [r, g, b, a] = self.frame.export.background;
        let mut render_pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some(&self.pass.pass),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.drawn_view(),
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations {
                    load: wgpu::LoadOp::Clear(wgpu::Color { r, g, b, a }),
                    store: wgpu::StoreOp::Store,
                },
            })],
            depth_stencil_attachment: Some(wgpu::RenderPassDepthStencilAttachment {
                view: &depth_view,
                depth_ops: Some(wgpu::Operations { load: wgpu::LoadOp::Clear(1.0), store: wgpu::StoreOp::Store }),
                stencil_ops: None,
            }),
            ..Default::default()
        });
        for pipeline in &drawn {
            render_pass.set_pipeline(pipeline);
            self.set_groups(&mut render_pass);
            render_pass.set_vertex_buffer(0, vertices.slice(..));
            render_pass.set_index_buffer(indices.slice(..), wgpu::IndexFormat::Uint32);
            render_pass.draw_indexed(0..*count, 0, 0..1);
        }
        Ok(())
    }

    fn filter(&self, encoder: &mut wgpu::CommandEncoder) -> anyhow::Result<()> {
        let fullscreen = module(self.frame.device, &self.frame.export.dir.join("wgsl/fullscreen.wgsl"))?;
        let targets = self.colour_targets();
        let pipeline = self.frame.device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some(&self.pass.pass),
            layout: Some(&self.bindings.layout),
            vertex: wgpu::VertexState {
                module: &fullscreen,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[],
            },
            primitive: Default::default(),
            depth_stencil: None,
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: self.shader,
                entry_point: Some("fs_main"),
                compilation_options: self.options(),
                targets: &targets,
            }),
            multiview_mask: None,
            cache: None,
        });
        // A pass that keeps what a discarded fragment leaves starts from the last frame's texels.
        let load = if self.pass.keeps_discarded_texels {
            wgpu::LoadOp::Load
        } else {
            wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT)
        };
        let mut render_pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some(&self.pass.pass),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &self.drawn_view(),
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load, store: wgpu::StoreOp::Store },
            })],
            ..Default::default()
        });
        render_pass.set_pipeline(&pipeline);
        self.set_groups(&mut render_pass);
        render_pass.draw(0..3, 0..1);
        Ok(())
    }
}

/// A render or compute pass being recorded, to set a bind group on.
trait BindGroups {
    fn set(&mut self, index: u32, group: &wgpu::BindGroup);
}

impl BindGroups for wgpu::RenderPass<'_> {
    fn set(&mut self, index: u32, group: &wgpu::BindGroup) {
        self.set_bind_group(index, group, &[]);
    }
}

impl BindGroups for wgpu::ComputePass<'_> {
    fn set(&mut self, index: u32, group: &wgpu::BindGroup) {
        self.set_bind_group(index, group, &[]);
    }
}
