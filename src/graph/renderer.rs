//! Executing a compiled plan: the textures and pipelines of every needed
//! pass are built once, then each frame records one render pass per pass in
//! plan order, with timestamp queries around each, in one submission.

use std::collections::{BTreeMap, BTreeSet};
use std::path::Path;
use std::time::Instant;

use wgpu::util::DeviceExt;

use super::pass_gpu::{PassWork, SharedLayouts, Target, build_filter_pass, build_scene_pass};
use super::{FrameUniform, GraphError, PassStatus, Plan, compile_plan, load_image_input};
use crate::gpu::{GpuContext, PassTimer, TextureData, read_texture};
use crate::preset::{PassKind, Preset};
use crate::scene::{Mesh, load_model};
use crate::shader::ParamValue;

/// What to render.
#[derive(Clone, Debug, Default)]
pub struct RenderRequest {
    /// The passes whose textures are wanted; empty means the preset's output.
    pub outputs: Vec<String>,
    /// Passes whose texture is given (`--input`), replacing what they would compute.
    pub injected: BTreeMap<String, TextureData>,
    /// The time the `Frame` uniform carries, in seconds.
    pub time: f32,
}

/// What one pass did in a frame.
#[derive(Clone, Debug, PartialEq, serde::Serialize)]
pub struct PassReport {
    pub name: String,
    pub status: PassStatus,
    /// GPU time from timestamp queries, where the pass ran and the adapter has them.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub ms: Option<f64>,
    /// Draw calls the pass recorded.
    pub draws: u32,
}

/// What a frame did.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameReport {
    /// One entry per pass of the preset, in preset order.
    pub passes: Vec<PassReport>,
    /// Wall time of the frame from recording to the GPU finishing.
    pub wall_ms: f64,
}

/// The vertex and index buffers of a mesh.
pub struct MeshBuffers {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
}

/// Uploads `mesh` for drawing.
pub fn upload_mesh(gpu: &GpuContext, mesh: &Mesh) -> Result<MeshBuffers, GraphError> {
    Ok(gpu.scoped("uploading the mesh", |device| MeshBuffers {
        vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("vertices"),
            contents: bytemuck::cast_slice(&mesh.vertices()),
            usage: wgpu::BufferUsages::VERTEX,
        }),
        indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("indices"),
            contents: bytemuck::cast_slice(&mesh.indices),
            usage: wgpu::BufferUsages::INDEX,
        }),
        index_count: mesh.indices.len() as u32,
    })?)
}

struct RuntimePass {
    target: Target,
    work: PassWork,
}

/// A preset built for the GPU, ready to render frames.
pub struct Renderer {
    preset: Preset,
    plan: Plan,
    mesh: Option<MeshBuffers>,
    /// By preset index; `None` for passes the plan does not need.
    passes: Vec<Option<RuntimePass>>,
    timer: Option<PassTimer>,
    time: f32,
}

impl Renderer {
    /// Compiles `preset` for `request` and builds every needed pass.
    /// Relative paths in the preset resolve against `base_dir`.
    pub fn new(
        gpu: &GpuContext,
        preset: &Preset,
        base_dir: &Path,
        request: &RenderRequest,
    ) -> Result<Self, GraphError> {
        let injected: BTreeSet<String> = request.injected.keys().cloned().collect();
        let plan = compile_plan(preset, &request.outputs, &injected)?;
        let shared = SharedLayouts::new(gpu)?;
        let limit = gpu.device.limits().max_texture_dimension_2d;

        let mut passes: Vec<Option<RuntimePass>> = (0..preset.passes.len()).map(|_| None).collect();
        let needs_mesh = plan
            .order
            .iter()
            .any(|&i| plan.statuses[i] == PassStatus::Ran && matches!(preset.passes[i].kind(), Ok(PassKind::Scene(_))));
        let mesh = if needs_mesh {
            let mesh = load_model(&preset.scene.model, base_dir)?;
            Some(upload_mesh(gpu, &mesh)?)
        } else {
            None
        };

        for &index in &plan.order {
            let pass = &preset.passes[index];
            let name = pass.name.as_str();
            let size = scaled_size(preset.size, pass.scale);
            if size.0 > limit || size.1 > limit {
                return Err(GraphError::pass(
                    name,
                    format!(
                        "its texture would be {}×{}, beyond this device's limit of {limit} pixels a side",
                        size.0, size.1
                    ),
                ));
            }
            let kind = pass.kind().map_err(|reason| GraphError::pass(name, reason))?;
            let runtime = if let Some(data) = request.injected.get(name) {
                let data =
                    if (data.width, data.height) == size { data.clone() } else { super::resample_bilinear(data, size) };
                RuntimePass { target: Target::from_data(gpu, name, &data)?, work: PassWork::Source }
            } else {
                match kind {
                    PassKind::Image(path) => {
                        let data = load_image_input(&base_dir.join(path), size)
                            .map_err(|reason| GraphError::pass(name, reason))?;
                        RuntimePass { target: Target::from_data(gpu, name, &data)?, work: PassWork::Source }
                    }
                    PassKind::Scene(shader) => {
                        let target = Target::new(gpu, name, pass.format.texture_format(), size)?;
                        let work = build_scene_pass(gpu, &shared, name, shader, base_dir, &pass.params, &target)?;
                        RuntimePass { target, work: PassWork::Scene(Box::new(work)) }
                    }
                    PassKind::Filter(shader) => {
                        let target = Target::new(gpu, name, pass.format.texture_format(), size)?;
                        let inputs: Vec<&Target> = pass
                            .inputs
                            .iter()
                            .map(|input| {
                                let index = preset.passes.iter().position(|p| &p.name == input);
                                index.and_then(|i| passes[i].as_ref()).map(|runtime| &runtime.target).ok_or_else(|| {
                                    GraphError::UnknownInput { pass: name.to_string(), input: input.clone() }
                                })
                            })
                            .collect::<Result<_, _>>()?;
                        let work =
                            build_filter_pass(gpu, &shared, name, shader, base_dir, &pass.params, &target, &inputs)?;
                        RuntimePass { target, work: PassWork::Filter(Box::new(work)) }
                    }
                }
            };
            passes[index] = Some(runtime);
        }
        let runnable = passes.iter().flatten().filter(|pass| !matches!(pass.work, PassWork::Source)).count();
        let timer = PassTimer::new(gpu, runnable as u32);
        Ok(Self { preset: preset.clone(), plan, mesh, passes, timer, time: request.time })
    }

    /// The compiled plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The preset as built.
    pub fn preset(&self) -> &Preset {
        &self.preset
    }

    /// Changes parameter `name` of pass `pass` for the next frame. The value
    /// is checked against the shader's reflected `Params` first.
    pub fn set_param(&mut self, gpu: &GpuContext, pass: &str, name: &str, value: ParamValue) -> Result<(), GraphError> {
        let index = self.preset.passes.iter().position(|p| p.name == pass).ok_or_else(|| {
            GraphError::UnknownPass(
                pass.to_string(),
                self.preset.passes.iter().map(|p| p.name.clone()).collect::<Vec<_>>().join(", "),
            )
        })?;
        let uniforms = match self.passes[index].as_ref().map(|runtime| &runtime.work) {
            Some(PassWork::Scene(scene)) => &scene.uniforms,
            Some(PassWork::Filter(filter)) => &filter.uniforms,
            _ => return Err(GraphError::pass(pass, "it has no parameters in this plan")),
        };
        let mut values = self.preset.passes[index].params.clone();
        values.insert(name.to_string(), value);
        let bytes = uniforms.layout.pack(pass, &values).map_err(|reason| GraphError::pass(pass, reason))?;
        gpu.queue.write_buffer(&uniforms.params_buffer, 0, &bytes);
        self.preset.passes[index].params = values;
        Ok(())
    }

    /// Runs every needed pass once.
    pub fn render(&mut self, gpu: &GpuContext) -> Result<FrameReport, GraphError> {
        let start = Instant::now();
        let output_size = self.preset.size;
        let mut reports: Vec<PassReport> = self
            .preset
            .passes
            .iter()
            .zip(&self.plan.statuses)
            .map(|(pass, &status)| PassReport { name: pass.name.clone(), status, ms: None, draws: 0 })
            .collect();
        let mut timed_slots = Vec::new();

        let command_buffer = gpu.scoped("recording the frame", |device| {
            let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
            for &index in &self.plan.order {
                let Some(runtime) = &self.passes[index] else { continue };
                let pass = &self.preset.passes[index];
                let uniforms = match &runtime.work {
                    PassWork::Source => continue,
                    PassWork::Scene(scene) => &scene.uniforms,
                    PassWork::Filter(filter) => &filter.uniforms,
                };
                let frame = FrameUniform::new(&self.preset.scene, runtime.target.size, output_size, self.time);
                gpu.queue.write_buffer(&uniforms.frame_buffer, 0, bytemuck::bytes_of(&frame));
                let slot = timed_slots.len() as u32;
                let timestamp_writes = self.timer.as_ref().map(|timer| timer.writes(slot));
                timed_slots.push(index);
                let (clear, depth_view) = match &runtime.work {
                    PassWork::Scene(scene) => {
                        let [r, g, b, a] = self.preset.scene.background.map(f64::from);
                        (wgpu::Color { r, g, b, a }, Some(&scene.depth_view))
                    }
                    _ => (wgpu::Color::TRANSPARENT, None),
                };
                let mut render_pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some(&pass.name),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &runtime.target.view,
                        depth_slice: None,
                        resolve_target: None,
                        ops: wgpu::Operations { load: wgpu::LoadOp::Clear(clear), store: wgpu::StoreOp::Store },
                    })],
                    depth_stencil_attachment: depth_view.map(|view| wgpu::RenderPassDepthStencilAttachment {
                        view,
                        depth_ops: Some(wgpu::Operations {
                            load: wgpu::LoadOp::Clear(1.0),
                            store: wgpu::StoreOp::Discard,
                        }),
                        stencil_ops: None,
                    }),
                    timestamp_writes,
                    occlusion_query_set: None,
                    multiview_mask: None,
                });
                render_pass.set_bind_group(0, &uniforms.frame_group, &[]);
                render_pass.set_bind_group(1, &uniforms.params_group, &[]);
                let draws = &mut reports[index].draws;
                match &runtime.work {
                    PassWork::Scene(scene) => {
                        let Some(mesh) = &self.mesh else { continue };
                        render_pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                        render_pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                        if let Some(group) = &scene.ramp_group {
                            render_pass.set_bind_group(2, group, &[]);
                        }
                        let outline_width =
                            uniforms.layout.value_of("outline_width", &pass.params).and_then(ParamValue::as_number);
                        if let (Some(outline), Some(width)) = (&scene.outline, outline_width) {
                            // Width 0 draws nothing: skip the draw rather than run it for nothing.
                            if width > 0.0 {
                                render_pass.set_pipeline(outline);
                                render_pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                                *draws += 1;
                            }
                        }
                        render_pass.set_pipeline(&scene.pipeline);
                        render_pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                        *draws += 1;
                    }
                    PassWork::Filter(filter) => {
                        render_pass.set_bind_group(2, &filter.inputs_group, &[]);
                        render_pass.set_pipeline(&filter.pipeline);
                        render_pass.draw(0..3, 0..1);
                        *draws += 1;
                    }
                    PassWork::Source => {}
                }
            }
            if let Some(timer) = &self.timer {
                timer.resolve(&mut encoder, timed_slots.len() as u32);
            }
            encoder.finish()
        })?;
        gpu.scoped("running the frame", |_| gpu.queue.submit([command_buffer]))?;
        if let Some(timer) = &self.timer {
            let times = timer.read_ms(gpu, timed_slots.len() as u32)?;
            for (index, ms) in timed_slots.iter().zip(times) {
                reports[*index].ms = Some(ms);
            }
        } else {
            gpu.wait_idle()?;
        }
        Ok(FrameReport { passes: reports, wall_ms: start.elapsed().as_secs_f64() * 1e3 })
    }

    /// The texture of pass `name`, where the plan gave it one.
    pub fn texture(&self, name: &str) -> Option<&wgpu::Texture> {
        let index = self.preset.passes.iter().position(|pass| pass.name == name)?;
        self.passes[index].as_ref().map(|runtime| &runtime.target.texture)
    }

    /// Reads the texture of pass `name` back to the CPU.
    pub fn read(&self, gpu: &GpuContext, name: &str) -> Result<TextureData, GraphError> {
        let texture = self
            .texture(name)
            .ok_or_else(|| GraphError::pass(name, "it has no texture in this plan (culled, disabled or unknown)"))?;
        Ok(read_texture(gpu, texture)?)
    }
}

/// A pass's size: the preset's size times its scale, at least one pixel.
pub fn scaled_size((width, height): (u32, u32), scale: f32) -> (u32, u32) {
    let scaled = |n: u32| ((n as f64 * f64::from(scale)).round() as u32).max(1);
    (scaled(width), scaled(height))
}
