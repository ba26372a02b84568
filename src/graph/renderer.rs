//! Executing a compiled plan: the textures and pipelines of every needed
//! pass are built once, then each frame records one render pass per pass in
//! plan order, with timestamp queries around each, in one submission.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::time::Instant;

use wgpu::util::DeviceExt;

use super::pass_gpu::{PassSource, PassWork, SharedLayouts, Target, build_filter_pass, build_scene_pass};
use super::zero_probe::{ZeroProbe, ZeroProbePipeline};
use super::{FrameUniform, GraphError, PassStatus, Plan, compile_plan, load_image_input};
use crate::gpu::{GpuContext, PassTimer, TextureData, read_texture};
use crate::preset::{PassKind, Preset};
use crate::scene::{Mesh, load_model};
use crate::shader::{ParamValue, resolve_shader_path};

fn component_count(value: &ParamValue) -> u32 {
    match value {
        ParamValue::Vector(values) => values.len() as u32,
        _ => 1,
    }
}

/// What to render.
#[derive(Clone, Debug, Default)]
pub struct RenderRequest {
    /// The passes whose textures are wanted; empty means the preset's output.
    pub outputs: Vec<String>,
    /// Passes whose texture is given (`--input`), replacing what they would compute.
    pub injected: BTreeMap<String, TextureData>,
    /// The time the `Frame` uniform carries, in seconds.
    pub time: f32,
    /// Probe the passes that feed zero-preserving ones (the bright pass) and,
    /// from the frame after one found nothing, skip those passes while it
    /// stays so: worth it where frames repeat (the editor), not for one frame.
    pub skip_zero_chains: bool,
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
    /// The override constants its pipeline was compiled with switched off
    /// (`@specialise`): the work they guard was not in it.
    #[serde(skip_serializing_if = "Vec::is_empty")]
    pub specialised: Vec<String>,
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

/// A preset built for the GPU, ready to render frames. Each pass is rerun
/// only when it, or something upstream of it, changed since the last frame.
pub struct Renderer {
    preset: Preset,
    base_dir: PathBuf,
    plan: Plan,
    shared: SharedLayouts,
    mesh: Option<MeshBuffers>,
    /// By preset index; `None` for passes the plan does not need.
    targets: Vec<Option<Target>>,
    works: Vec<Option<PassWork>>,
    /// The file each pass's shader was read from (`None`: embedded or no shader).
    shader_paths: Vec<Option<PathBuf>>,
    /// Passes changed since the last frame.
    dirty: Vec<bool>,
    /// The passes asked for when built, by index.
    requested: Vec<usize>,
    /// The passes demanded now (`set_demand`), by index: the requested ones
    /// unless a demand was set.
    outputs: Vec<usize>,
    timer: Option<PassTimer>,
    time: f32,
    /// The probe of each pass that feeds zero-preserving ones, where asked for.
    probes: Vec<Option<ZeroProbe>>,
    probe_pipeline: Option<ZeroProbePipeline>,
    /// What each probe found the last time its pass ran: `Some(true)` all zero.
    all_zero: Vec<Option<bool>>,
    /// Passes whose texture was cleared to zero since they last ran.
    cleared: Vec<bool>,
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
        let count = preset.passes.len();

        let needs_mesh = plan
            .order
            .iter()
            .any(|&i| plan.statuses[i] == PassStatus::Ran && matches!(preset.passes[i].kind(), Ok(PassKind::Scene(_))));
        let mesh = if needs_mesh { Some(upload_mesh(gpu, &load_model(&preset.scene.model, base_dir)?)?) } else { None };

        let mut targets: Vec<Option<Target>> = (0..count).map(|_| None).collect();
        let mut sources = vec![false; count];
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
            if let Some(input) = plan.bypassed[index] {
                // A bypassed pass shows its input's texture; its readers bind that.
                sources[index] = true;
                targets[index] = targets[input].clone();
                continue;
            }
            targets[index] = Some(if let Some(data) = request.injected.get(name) {
                sources[index] = true;
                let data =
                    if (data.width, data.height) == size { data.clone() } else { super::resample_bilinear(data, size) };
                Target::from_data(gpu, name, &data)?
            } else if let PassKind::Image(path) = kind {
                sources[index] = true;
                let data =
                    load_image_input(&base_dir.join(path), size).map_err(|reason| GraphError::pass(name, reason))?;
                Target::from_data(gpu, name, &data)?
            } else {
                Target::new(gpu, name, pass.format.texture_format(), size)?
            });
        }

        let mut renderer = Self {
            preset: preset.clone(),
            base_dir: base_dir.to_path_buf(),
            plan,
            shared,
            mesh,
            targets,
            works: (0..count).map(|_| None).collect(),
            shader_paths: vec![None; count],
            dirty: vec![true; count],
            requested: Vec::new(),
            outputs: if request.outputs.is_empty() {
                preset.passes.iter().position(|pass| pass.name == preset.output).into_iter().collect()
            } else {
                request
                    .outputs
                    .iter()
                    .filter_map(|name| preset.passes.iter().position(|pass| &pass.name == name))
                    .collect()
            },
            timer: None,
            time: request.time,
            probes: (0..count).map(|_| None).collect(),
            probe_pipeline: None,
            all_zero: vec![None; count],
            cleared: vec![false; count],
        };
        for index in renderer.plan.order.clone() {
            let (work, path) =
                if sources[index] { (PassWork::Source, None) } else { renderer.build_work(gpu, index)? };
            renderer.works[index] = Some(work);
            renderer.shader_paths[index] = path;
        }
        let runnable = renderer.works.iter().flatten().filter(|work| !matches!(work, PassWork::Source)).count();
        renderer.timer = PassTimer::new(gpu, runnable as u32);
        renderer.requested = renderer.outputs.clone();
        if request.skip_zero_chains {
            renderer.build_probes(gpu)?;
        }
        Ok(renderer)
    }

    /// A probe for each pass that runs a shader and is read by a
    /// zero-preserving pass without being one itself: the bright pass.
    fn build_probes(&mut self, gpu: &GpuContext) -> Result<(), GraphError> {
        let mut probed = Vec::new();
        for &index in &self.plan.order {
            let Some(work) = &self.works[index] else { continue };
            if matches!(work, PassWork::Source) || work.zero_preserving() {
                continue;
            }
            let name = &self.preset.passes[index].name;
            let read_by_zero_preserving = self.plan.order.iter().any(|&reader| {
                self.preset.passes[reader].inputs.contains(name)
                    && self.works[reader].as_ref().is_some_and(PassWork::zero_preserving)
            });
            if read_by_zero_preserving {
                probed.push(index);
            }
        }
        if probed.is_empty() {
            return Ok(());
        }
        let pipeline = ZeroProbePipeline::new(gpu)?;
        for index in probed {
            let name = self.preset.passes[index].name.clone();
            if let Some(target) = &self.targets[index] {
                self.probes[index] = Some(pipeline.probe(gpu, &name, target)?);
            }
        }
        self.probe_pipeline = Some(pipeline);
        Ok(())
    }

    /// The zero-preserving passes whose inputs are all known to be zero, so
    /// their output is: a probed input found nothing the last time it ran, or
    /// is itself such a pass. They need not run; their texture is cleared.
    fn zero_skipped(&self) -> Vec<bool> {
        let mut known_zero = vec![false; self.preset.passes.len()];
        let mut skipped = vec![false; self.preset.passes.len()];
        for &index in &self.plan.order {
            let pass = &self.preset.passes[index];
            if self.all_zero[index] == Some(true) {
                known_zero[index] = true;
                continue;
            }
            let preserving = self.works[index].as_ref().is_some_and(PassWork::zero_preserving);
            let inputs_zero = !pass.inputs.is_empty()
                && pass.inputs.iter().all(|input| self.index_of(input).is_some_and(|i| known_zero[i]));
            if preserving && inputs_zero {
                known_zero[index] = true;
                skipped[index] = true;
            }
        }
        skipped
    }

    /// Builds pass `index`'s pipeline from its shader as it is now on disk.
    fn build_work(&self, gpu: &GpuContext, index: usize) -> Result<(PassWork, Option<PathBuf>), GraphError> {
        let pass = &self.preset.passes[index];
        let name = pass.name.as_str();
        let target =
            self.targets[index].as_ref().ok_or_else(|| GraphError::pass(name, "it has no texture in this plan"))?;
        let kind = pass.kind().map_err(|reason| GraphError::pass(name, reason))?;
        let path = match kind {
            PassKind::Scene(shader) | PassKind::Filter(shader) => resolve_shader_path(shader, &self.base_dir),
            PassKind::Image(_) => None,
        };
        let work = match kind {
            PassKind::Image(_) => PassWork::Source,
            PassKind::Scene(shader) | PassKind::Filter(shader) => {
                let source = PassSource { name, shader, base_dir: &self.base_dir, values: &pass.params, target };
                if matches!(kind, PassKind::Scene(_)) {
                    PassWork::Scene(Box::new(build_scene_pass(gpu, &self.shared, &source)?))
                } else {
                    let inputs: Vec<&Target> = pass
                        .inputs
                        .iter()
                        .map(|input| {
                            self.index_of(input).and_then(|i| self.targets[i].as_ref()).ok_or_else(|| {
                                GraphError::UnknownInput { pass: name.to_string(), input: input.clone() }
                            })
                        })
                        .collect::<Result<_, _>>()?;
                    PassWork::Filter(Box::new(build_filter_pass(gpu, &self.shared, &source, &inputs)?))
                }
            }
        };
        Ok((work, path))
    }

    fn index_of(&self, name: &str) -> Option<usize> {
        self.preset.passes.iter().position(|pass| pass.name == name)
    }

    fn unknown_pass(&self, name: &str) -> GraphError {
        let names: Vec<&str> = self.preset.passes.iter().map(|pass| pass.name.as_str()).collect();
        GraphError::UnknownPass(name.to_string(), names.join(", "))
    }

    /// The compiled plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The preset as built, with the parameter values set since.
    pub fn preset(&self) -> &Preset {
        &self.preset
    }

    /// The reflected parameters of pass `name` and their current values.
    pub fn params(&self, name: &str) -> Option<(&crate::shader::ParamLayout, &BTreeMap<String, ParamValue>)> {
        let index = self.index_of(name)?;
        let uniforms = self.works[index].as_ref()?.uniforms()?;
        Some((&uniforms.layout, &self.preset.passes[index].params))
    }

    /// How many specialisations of pass `name`'s pipelines are compiled (0 for
    /// passes that are not scene passes).
    pub fn compiled_variants(&self, name: &str) -> usize {
        match self.index_of(name).and_then(|index| self.works[index].as_ref()) {
            Some(PassWork::Scene(scene)) => scene.variants.len(),
            _ => 0,
        }
    }

    /// The shader files on disk the built passes read, each with its passes.
    pub fn shader_files(&self) -> BTreeMap<PathBuf, Vec<String>> {
        let mut files: BTreeMap<PathBuf, Vec<String>> = BTreeMap::new();
        for (index, path) in self.shader_paths.iter().enumerate() {
            if let Some(path) = path {
                files.entry(path.clone()).or_default().push(self.preset.passes[index].name.clone());
            }
        }
        files
    }

    /// True when a pass that is wanted changed since the last frame, so
    /// `render` has work to do.
    pub fn needs_frame(&self) -> bool {
        let (wanted, zero) = (self.wanted(), self.zero_skipped());
        self.plan.order.iter().any(|&index| self.dirty[index] && wanted[index] && !zero[index])
    }

    /// The passes this frame needs, given the parameter values: the plan's,
    /// less those that only feed inputs a zero parameter switches off
    /// (`@zero_skips_inputs`: combine at intensity 0 reads no blur level).
    fn wanted(&self) -> Vec<bool> {
        let mut wanted = vec![false; self.preset.passes.len()];
        for &output in &self.outputs {
            wanted[output] = true;
        }
        for &index in self.plan.order.iter().rev() {
            if !wanted[index] {
                continue;
            }
            if let Some(input) = self.plan.bypassed[index] {
                wanted[input] = true;
                continue;
            }
            if matches!(self.works[index], Some(PassWork::Source)) {
                continue;
            }
            let pass = &self.preset.passes[index];
            let skipped: Vec<usize> = self.works[index]
                .as_ref()
                .and_then(PassWork::uniforms)
                .map(|uniforms| {
                    uniforms
                        .layout
                        .params
                        .iter()
                        .filter(|param| {
                            uniforms.layout.value_of(&param.name, &pass.params).and_then(ParamValue::as_number)
                                == Some(0.0)
                        })
                        .flat_map(|param| param.zero_skips.iter().copied())
                        .collect()
                })
                .unwrap_or_default();
            for (slot, input) in pass.inputs.iter().enumerate() {
                if !skipped.contains(&slot)
                    && let Some(input) = self.index_of(input)
                {
                    wanted[input] = true;
                }
            }
        }
        wanted
    }

    /// Demands `passes` (those built; others are ignored) instead of the
    /// outputs the renderer was built for, which no demand at all restores:
    /// the next frames run only what they depend on, and a pass left out
    /// keeps its change until it is demanded again.
    pub fn set_demand<'a>(&mut self, passes: impl IntoIterator<Item = &'a str>) {
        let mut demanded: Vec<usize> = passes
            .into_iter()
            .filter_map(|name| self.index_of(name))
            .filter(|&index| self.targets[index].is_some())
            .collect();
        demanded.sort_unstable();
        demanded.dedup();
        self.outputs = if demanded.is_empty() { self.requested.clone() } else { demanded };
    }

    /// Sets the time the `Frame` uniform carries; every pass reruns.
    pub fn set_time(&mut self, time: f32) {
        self.time = time;
        for &index in &self.plan.order {
            self.dirty[index] = true;
        }
    }

    /// Marks pass `name` changed: it and everything downstream rerun next frame.
    pub fn mark_dirty(&mut self, name: &str) -> Result<(), GraphError> {
        let index = self.index_of(name).ok_or_else(|| self.unknown_pass(name))?;
        self.dirty[index] = true;
        Ok(())
    }

    /// Changes the scene (camera, light, material, model, background) for the
    /// next frame: the scene passes, and what lies downstream, rerun.
    pub fn set_scene(&mut self, gpu: &GpuContext, scene: crate::preset::SceneSettings) -> Result<(), GraphError> {
        if scene == self.preset.scene {
            return Ok(());
        }
        if scene.model != self.preset.scene.model && self.mesh.is_some() {
            self.mesh = Some(upload_mesh(gpu, &load_model(&scene.model, &self.base_dir)?)?);
        }
        self.preset.scene = scene;
        for (index, pass) in self.preset.passes.iter().enumerate() {
            if matches!(pass.kind(), Ok(PassKind::Scene(_))) {
                self.dirty[index] = true;
            }
        }
        Ok(())
    }

    /// Changes parameter `name` of pass `pass` for the next frame. The value
    /// is checked against the shader's reflected `Params` first.
    pub fn set_param(&mut self, gpu: &GpuContext, pass: &str, name: &str, value: ParamValue) -> Result<(), GraphError> {
        let index = self.index_of(pass).ok_or_else(|| self.unknown_pass(pass))?;
        let uniforms = self.works[index]
            .as_ref()
            .and_then(PassWork::uniforms)
            .ok_or_else(|| GraphError::pass(pass, "it has no parameters in this plan"))?;
        let mut values = self.preset.passes[index].params.clone();
        values.insert(name.to_string(), value);
        let bytes = uniforms.layout.pack(pass, &values).map_err(|reason| GraphError::pass(pass, reason))?;
        gpu.queue.write_buffer(&uniforms.params_buffer, 0, &bytes);
        if let (Some(PassWork::Scene(scene)), "levels") = (&mut self.works[index], name) {
            // The toon ramp is generated from `levels`: a new count, a new ramp.
            let levels = scene.uniforms.layout.value_of("levels", &values).and_then(ParamValue::as_number);
            scene.set_ramp_levels(gpu, &self.shared, levels.unwrap_or(7.0));
        }
        self.preset.passes[index].params = values;
        self.dirty[index] = true;
        Ok(())
    }

    /// Rebuilds pass `name` from its shader file as it is now. On any error
    /// the last good pipeline stays and the error is returned. Parameter
    /// values are kept by name: a member the shader dropped is dropped, one it
    /// retyped is reset to its default; each such change is returned as a warning.
    pub fn reload_pass(&mut self, gpu: &GpuContext, name: &str) -> Result<Vec<String>, GraphError> {
        let index = self.index_of(name).ok_or_else(|| self.unknown_pass(name))?;
        let kept = self.preset.passes[index].params.clone();
        // Build against the values that still fit the new shader, so a removed member is no error.
        let source = self.preset.passes[index].kind().ok().and_then(|kind| match kind {
            PassKind::Scene(shader) | PassKind::Filter(shader) => Some(shader.to_string()),
            PassKind::Image(_) => None,
        });
        let Some(shader) = source else { return Ok(Vec::new()) };
        let layout = crate::shader::load_shader(&shader, &self.base_dir)
            .ok()
            .and_then(|source| {
                let (module, _) = crate::shader::validate_wgsl(&source.display_name, &source.text).ok()?;
                crate::shader::reflect_params(&module, &source.text, &source.display_name).ok()
            })
            .unwrap_or_default();
        let mut warnings = Vec::new();
        let mut values = BTreeMap::new();
        for (param, value) in &kept {
            match layout.get(param) {
                None => warnings.push(format!(
                    "pass {name}: parameter {param} is gone from the shader; its value {value} is dropped"
                )),
                Some(info) if info.ty.components != component_count(value) => warnings.push(format!(
                    "pass {name}: parameter {param} is now {}; its value {value} is reset to the default {}",
                    info.ty, info.default
                )),
                Some(_) => {
                    values.insert(param.clone(), value.clone());
                }
            }
        }
        self.preset.passes[index].params = values;
        match self.build_work(gpu, index) {
            Ok((work, path)) => {
                self.works[index] = Some(work);
                self.shader_paths[index] = path.or(self.shader_paths[index].take());
                self.dirty[index] = true;
                Ok(warnings)
            }
            Err(error) => {
                self.preset.passes[index].params = kept;
                Err(error)
            }
        }
    }

    /// Runs the passes that changed since the last frame, and those downstream.
    pub fn render(&mut self, gpu: &GpuContext) -> Result<FrameReport, GraphError> {
        let start = Instant::now();
        let output_size = self.preset.size;
        let wanted = self.wanted();
        let zero = self.zero_skipped();
        let mut changed = vec![false; self.preset.passes.len()];
        for &index in &self.plan.order {
            let upstream =
                self.preset.passes[index].inputs.iter().any(|input| self.index_of(input).is_some_and(|i| changed[i]));
            changed[index] = self.dirty[index] || upstream;
        }
        // A skipped pass keeps its change for the frame that wants it again.
        let carried: Vec<bool> =
            (0..changed.len()).map(|index| changed[index] && (!wanted[index] || zero[index])).collect();
        let mut reports: Vec<PassReport> = self
            .preset
            .passes
            .iter()
            .zip(&self.plan.statuses)
            .enumerate()
            .map(|(index, (pass, &status))| {
                let status = match status {
                    PassStatus::Ran if !wanted[index] || zero[index] => PassStatus::Skipped,
                    PassStatus::Ran if !changed[index] => PassStatus::Cached,
                    other => other,
                };
                PassReport { name: pass.name.clone(), status, ms: None, draws: 0, specialised: Vec::new() }
            })
            .collect();
        let mut timed_slots = Vec::new();
        let mut probed = Vec::new();
        // The specialisation each scene pass that runs needs, compiled before recording.
        let mut variants: Vec<Vec<String>> = vec![Vec::new(); self.preset.passes.len()];
        for &index in &self.plan.order {
            if !changed[index] || !wanted[index] || zero[index] {
                continue;
            }
            if let Some(PassWork::Scene(scene)) = &mut self.works[index] {
                let off = scene.uniforms.layout.switched_off(&self.preset.passes[index].params);
                scene.ensure_variant(gpu, &off)?;
                reports[index].specialised = off.clone();
                variants[index] = off;
            }
        }

        let command_buffer = gpu.scoped("recording the frame", |device| {
            let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
            for &index in &self.plan.order {
                if !changed[index] || !wanted[index] {
                    continue;
                }
                if zero[index] {
                    // Zero in, zero out: a clear instead of the pass, once.
                    if let (false, Some(target)) = (self.cleared[index], &self.targets[index]) {
                        clear_texture(&mut encoder, &self.preset.passes[index].name, &target.view);
                        self.cleared[index] = true;
                    }
                    continue;
                }
                self.cleared[index] = false;
                let (Some(target), Some(work)) = (&self.targets[index], &self.works[index]) else { continue };
                let Some(uniforms) = work.uniforms() else { continue };
                let pass = &self.preset.passes[index];
                let frame = FrameUniform::new(&self.preset.scene, target.size, output_size, self.time);
                gpu.queue.write_buffer(&uniforms.frame_buffer, 0, bytemuck::bytes_of(&frame));
                let slot = timed_slots.len() as u32;
                let timestamp_writes =
                    self.timer.as_ref().filter(|timer| slot < timer.capacity()).map(|timer| timer.writes(slot));
                if timestamp_writes.is_some() {
                    timed_slots.push(index);
                }
                let (clear, depth_view) = match work {
                    PassWork::Scene(scene) => {
                        let [r, g, b, a] = self.preset.scene.background.map(f64::from);
                        (wgpu::Color { r, g, b, a }, Some(&scene.depth_view))
                    }
                    _ => (wgpu::Color::TRANSPARENT, None),
                };
                let mut render_pass = encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
                    label: Some(&pass.name),
                    color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                        view: &target.view,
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
                match work {
                    PassWork::Scene(scene) => {
                        let (Some(mesh), Some(pipelines)) = (&self.mesh, scene.variants.get(&variants[index])) else {
                            continue;
                        };
                        render_pass.set_vertex_buffer(0, mesh.vertices.slice(..));
                        render_pass.set_index_buffer(mesh.indices.slice(..), wgpu::IndexFormat::Uint32);
                        if let Some(group) = &scene.ramp_group {
                            render_pass.set_bind_group(2, group, &[]);
                        }
                        let outline_width =
                            uniforms.layout.value_of("outline_width", &pass.params).and_then(ParamValue::as_number);
                        if let (Some(outline), Some(width)) = (&pipelines.outline, outline_width) {
                            // Width 0 draws nothing: skip the draw rather than run it for nothing.
                            if width > 0.0 {
                                render_pass.set_pipeline(outline);
                                render_pass.draw_indexed(0..mesh.index_count, 0, 0..1);
                                *draws += 1;
                            }
                        }
                        render_pass.set_pipeline(&pipelines.main);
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
                drop(render_pass);
                if let (Some(probe), Some(pipeline)) = (&self.probes[index], &self.probe_pipeline) {
                    pipeline.record(&mut encoder, probe);
                    probed.push(index);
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
        // Read a frame late: the next frame's skips follow what this one found.
        for index in probed {
            if let Some(probe) = &self.probes[index] {
                self.all_zero[index] = Some(probe.read_all_zero(gpu)?);
            }
        }
        self.dirty = carried;
        Ok(FrameReport { passes: reports, wall_ms: start.elapsed().as_secs_f64() * 1e3 })
    }

    /// The texture of pass `name`, where the plan gave it one.
    pub fn texture(&self, name: &str) -> Option<&wgpu::Texture> {
        self.targets[self.index_of(name)?].as_ref().map(|target| &target.texture)
    }

    /// Reads the texture of pass `name` back to the CPU.
    pub fn read(&self, gpu: &GpuContext, name: &str) -> Result<TextureData, GraphError> {
        let texture = self
            .texture(name)
            .ok_or_else(|| GraphError::pass(name, "it has no texture in this plan (culled, disabled or unknown)"))?;
        Ok(read_texture(gpu, texture)?)
    }
}

/// Records a render pass that only clears `view` to transparent black.
fn clear_texture(encoder: &mut wgpu::CommandEncoder, label: &str, view: &wgpu::TextureView) {
    encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
        label: Some(label),
        color_attachments: &[Some(wgpu::RenderPassColorAttachment {
            view,
            depth_slice: None,
            resolve_target: None,
            ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT), store: wgpu::StoreOp::Store },
        })],
        depth_stencil_attachment: None,
        timestamp_writes: None,
        occlusion_query_set: None,
        multiview_mask: None,
    });
}

/// A pass's size: the preset's size times its scale, at least one pixel.
pub fn scaled_size((width, height): (u32, u32), scale: f32) -> (u32, u32) {
    let scaled = |n: u32| ((n as f64 * f64::from(scale)).round() as u32).max(1);
    (scaled(width), scaled(height))
}
