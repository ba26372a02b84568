//! Changing a built renderer between frames: parameter values, the scene,
//! the demand, the time, and a pass rebuilt from its saved shader. Each
//! change marks what it touches; the next frame reruns that and what lies
//! downstream.

use std::collections::BTreeMap;

use super::Renderer;
use crate::gpu::{GpuContext, TextureData};
use crate::graph::mesh_buffers::upload_mesh;
use crate::graph::target::Target;
use crate::graph::work::PassWork;
use crate::graph::{GraphError, Keyboard};
use crate::preset::{PassDesc, PassKind, Preset, SceneSettings};
use crate::scene::load_model;
use crate::shader::{ParamLayout, ParamValue, check_shader, load_pass_shader};

impl Renderer {
    /// Demands `passes` (those built; others are ignored) instead of the
    /// outputs the renderer was built for, which no demand at all restores:
    /// the next frames run only what they depend on, and a pass left out
    /// keeps its change until it is demanded again.
    pub fn set_demand<'a>(&mut self, passes: impl IntoIterator<Item = &'a str>) {
        let mut demanded: Vec<usize> = passes
            .into_iter()
            .filter_map(|name| self.index_of(name))
            .filter(|&index| self.slots[index].target.is_some())
            .collect();
        demanded.sort_unstable();
        demanded.dedup();
        self.demanded = if demanded.is_empty() { self.requested.clone() } else { demanded };
    }

    /// Sets the time the `Frame` uniform carries; every pass reruns.
    pub fn set_time(&mut self, time: f32) {
        self.moment.time = time;
        self.mark_every_pass_dirty();
    }

    /// Every pass the plan runs reruns next frame (what the `Frame` they all read changed).
    fn mark_every_pass_dirty(&mut self) {
        for &index in &self.plan.order {
            self.slots[index].dirty = true;
        }
    }

    /// The next frame of an animation: time `time`, the frame counter one
    /// more (feedback passes read what this one leaves); every pass reruns.
    pub fn advance_frame(&mut self, time: f32) {
        let since = time - self.moment.time;
        self.advance_frame_by(time, since);
    }

    /// The next frame of a clip at a fixed pace, `step` seconds after the
    /// last: iTimeDelta is the step itself, not the difference of two rounded
    /// times, which wanders by an ulp from frame to frame — a shader that sums
    /// iTimeDelta (a game's clock) would drift from one summing 1/60, as the
    /// site's frames at 60 Hz do.
    pub(crate) fn advance_frame_by(&mut self, time: f32, step: f32) {
        self.moment.frame_index = self.moment.frame_index.wrapping_add(1);
        self.moment.time_delta = step;
        // A click is flagged for the one frame it happened in (a key's press is
        // cleared by the frame that shows it, `write_keys`).
        self.moment.click[2] = 0.0;
        self.set_time(time);
    }

    /// The next frame at the command line's pace: frame counter n + 1 at n + 1
    /// sixtieths of a second (`render --frames`, `watch`).
    pub(crate) fn next_frame(&mut self) {
        let next = self.moment.frame_index.wrapping_add(1);
        self.advance_frame_by(next as f32 / 60.0, 1.0 / 60.0);
    }

    /// Back to the first frame: time 0, the counter 0, and every texture
    /// read as a previous frame (`NAME@prev`) zero again, as is the target
    /// of a pass that keeps what it discards (which starts a frame as the
    /// last one left it).
    pub fn reset_frames(&mut self, gpu: &GpuContext) -> Result<(), GraphError> {
        self.abandon_frame(gpu);
        self.moment.frame_index = 0;
        self.moment.time_delta = 0.0;
        self.set_time(0.0);
        let remembered: Vec<(&str, &Target)> = self
            .slots
            .iter()
            .zip(&self.built.passes)
            .flat_map(|(slot, pass)| {
                let keeps = slot.work.as_ref().is_some_and(PassWork::keeps_discarded_texels);
                let target = slot.target.as_ref().filter(|_| keeps);
                [slot.history.as_ref(), target].into_iter().flatten().map(|texture| (pass.name.as_str(), texture))
            })
            .collect();
        if remembered.is_empty() {
            return Ok(());
        }
        let commands = gpu.scoped("clearing the previous frames", |device| {
            let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("reset") });
            for (name, texture) in &remembered {
                texture.record_clear(&mut encoder, name);
            }
            encoder.finish()
        })?;
        gpu.scoped("clearing the previous frames", |_| gpu.queue.submit([commands]))?;
        Ok(())
    }

    /// The pointer over the viewport (output pixels, y down; z = 1 while
    /// its button is down); every pass reruns when it moved.
    pub(crate) fn set_pointer(&mut self, pointer: [f32; 4]) {
        if pointer != self.moment.pointer {
            self.moment.point(pointer);
            self.mark_every_pass_dirty();
        }
    }

    /// Key `code` (a JavaScript keyCode) went down (`down`) or up: the
    /// keyboard passes show it from the next frame, whose readers rerun.
    pub fn set_key(&mut self, code: u8, down: bool) {
        if self.moment.keys.set(code, down) {
            for (slot, pass) in self.slots.iter_mut().zip(&self.built.passes) {
                slot.dirty |= pass.keyboard;
            }
        }
    }

    /// The keys pressed so far went down in an earlier frame than the next
    /// one, one that was not drawn (the frames a render starts after, or
    /// skips): no longer "pressed".
    pub(crate) fn keys_pressed_before(&mut self) {
        self.moment.keys.next_frame();
    }

    /// The keys the keyboard passes show.
    pub fn keys(&self) -> &Keyboard {
        &self.moment.keys
    }

    /// Gives pass `name` — one whose texture was given (`--input`) at build
    /// — new texels of the same size: what lies downstream reruns next frame,
    /// with nothing rebuilt (the bench blooms each of its pictures so).
    pub(crate) fn replace_given(&mut self, gpu: &GpuContext, name: &str, data: &TextureData) -> Result<(), GraphError> {
        let index = self.index_of(name).ok_or_else(|| self.unknown_pass(name))?;
        let target = self.slots[index].target.as_ref().filter(|target| {
            self.request.injected.contains_key(name)
                && target.format == wgpu::TextureFormat::Rgba32Float
                && target.size == (data.width, data.height)
        });
        let Some(target) = target else {
            return Err(GraphError::pass(name, "only a pass given at build can be given new texels, of its size"));
        };
        target.write(gpu, data);
        self.mark_every_pass_dirty();
        Ok(())
    }

    /// Changes the scene (camera, light, material, model, background) for the
    /// next frame: the scene passes, and what lies downstream, rerun.
    pub(crate) fn set_scene(&mut self, gpu: &GpuContext, scene: SceneSettings) -> Result<(), GraphError> {
        if scene == self.built.scene {
            return Ok(());
        }
        if scene.model != self.built.scene.model && self.mesh.is_some() {
            // The frame under way draws the old mesh: it cannot go on with the new one.
            self.abandon_frame(gpu);
            self.mesh = Some(upload_mesh(gpu, &load_model(&scene.model, &self.base_dir)?)?);
        }
        self.built.scene = scene;
        for (slot, pass) in self.slots.iter_mut().zip(&self.built.passes) {
            if matches!(pass.kind(), Ok(PassKind::Scene(_))) {
                slot.dirty = true;
            }
        }
        Ok(())
    }

    /// Replaces every parameter value of built pass `pass` (missing ones take
    /// their defaults) for the next frame, checked against the shader's
    /// `Params` first; on error nothing changes.
    pub(crate) fn set_params(
        &mut self,
        gpu: &GpuContext,
        pass: &str,
        values: BTreeMap<String, ParamValue>,
    ) -> Result<(), GraphError> {
        let index = self.index_of(pass).ok_or_else(|| self.unknown_pass(pass))?;
        self.set_built_params(gpu, index, values)
    }

    /// Writes the values of built pass `index`, checked against its shader.
    fn set_built_params(
        &mut self,
        gpu: &GpuContext,
        index: usize,
        values: BTreeMap<String, ParamValue>,
    ) -> Result<(), GraphError> {
        let pass = &self.built.passes[index].name;
        let slot = &mut self.slots[index];
        let uniforms = slot
            .work
            .as_ref()
            .and_then(PassWork::uniforms)
            .ok_or_else(|| GraphError::pass(pass, "it has no parameters in this plan"))?;
        uniforms.layout.pack(&values).map_err(|error| GraphError::Param { pass: pass.clone(), error })?;
        self.built.passes[index].params = values;
        slot.dirty = true;
        if self.frame_under_way() {
            self.deferred.insert(index);
            Ok(())
        } else {
            self.write_values(gpu, index)
        }
    }

    /// Writes built pass `index`'s values to its uniform buffer (and a toon
    /// ramp to its texture).
    fn write_values(&mut self, gpu: &GpuContext, index: usize) -> Result<(), GraphError> {
        let pass = &self.built.passes[index];
        let Some(work) = &mut self.slots[index].work else { return Ok(()) };
        if let Some(uniforms) = work.uniforms() {
            uniforms.write_params(gpu, &pass.name, &pass.params)?;
        }
        if let PassWork::Scene(scene) = work {
            scene.update_ramp(gpu, &self.shared, &pass.params);
        }
        Ok(())
    }

    /// Writes the values that changed while a frame was under way, now that it is over.
    pub(super) fn write_deferred(&mut self, gpu: &GpuContext) {
        for index in std::mem::take(&mut self.deferred) {
            if let Err(error) = self.write_values(gpu, index) {
                // Checked when set: a failure here is the device's, and the next frame reports it.
                log::error!("{error}");
            }
        }
    }

    /// Takes `expanded`, the document's preset expanded anew after an effect
    /// node's parameters changed: where only values changed they are written;
    /// otherwise the renderer is rebuilt, keeping every pass that stayed the
    /// same (the scene above all) with its texture and pipelines. On error
    /// nothing changes.
    pub(crate) fn take_expansion(&mut self, gpu: &GpuContext, expanded: &Preset) -> Result<(), GraphError> {
        let same_shape = expanded.passes.len() == self.built.passes.len()
            && expanded.passes.iter().zip(&self.built.passes).all(|(new, old)| {
                PassDesc { params: BTreeMap::new(), ..new.clone() }
                    == PassDesc { params: BTreeMap::new(), ..old.clone() }
            });
        if same_shape && self.plan.order.iter().all(|&index| self.slots[index].work.is_some()) {
            let layouts_take = expanded.passes.iter().enumerate().all(|(index, pass)| {
                let layout = self.slots[index].work.as_ref().and_then(PassWork::uniforms).map(|u| &u.layout);
                layout.is_none_or(|layout| layout.pack(&pass.params).is_ok())
            });
            if layouts_take {
                for (index, pass) in expanded.passes.iter().enumerate() {
                    let changed = pass.params != self.built.passes[index].params;
                    if changed && self.slots[index].work.as_ref().and_then(PassWork::uniforms).is_some() {
                        self.set_built_params(gpu, index, pass.params.clone())?;
                    } else if changed {
                        self.built.passes[index].params = pass.params.clone();
                    }
                }
                return Ok(());
            }
        }
        let mut request = self.request.clone();
        request.outputs.retain(|name| expanded.pass(name).is_some());
        request.time = self.moment.time;
        let demanded: Vec<String> = self.demanded.iter().map(|&index| self.built.passes[index].name.clone()).collect();
        let mut rebuilt = Renderer::assemble(gpu, expanded.clone(), &self.base_dir.clone(), request, Some(self))?;
        rebuilt.moment = self.moment;
        // Its keyboard textures are new (no keys) or this one's: write them all at its first frame.
        rebuilt.keys_written = None;
        if self.demanded != self.requested {
            rebuilt.set_demand(demanded.iter().map(String::as_str));
        }
        *self = rebuilt;
        Ok(())
    }

    /// Rebuilds pass `name` from its shader file as it is now. On any error
    /// the last good pipeline stays and the error is returned. Parameter
    /// values are kept by name: a member the shader dropped is dropped, one it
    /// retyped is reset to its default; each such change is returned as a
    /// warning, and the values it keeps are the pass's in `built()` (the
    /// document takes them from there).
    pub(crate) fn reload_pass(&mut self, gpu: &GpuContext, name: &str) -> Result<Vec<String>, GraphError> {
        let index = self.index_of(name).ok_or_else(|| self.unknown_pass(name))?;
        // The bands of the frame under way came from the old pipeline.
        self.abandon_frame(gpu);
        let pass = &self.built.passes[index];
        let Ok(Some(shader)) = pass.shader() else { return Ok(Vec::new()) };
        // Build against the values that still fit the new shader, so a removed member is no error.
        let common = self.built.common_of(pass);
        let layout = load_pass_shader((shader.file, shader.language), pass.vertex.as_deref(), common, &self.base_dir)
            .ok()
            .and_then(|source| check_shader(&source, shader.interface).ok())
            .map(|checked| checked.layout)
            .unwrap_or_default();
        let kept = pass.params.clone();
        let (values, warnings) = values_for(name, &layout, &kept);
        self.built.passes[index].params = values;
        match self.build_work(gpu, index) {
            Ok(built) => {
                let slot = &mut self.slots[index];
                slot.work = Some(built.work);
                if !built.files.is_empty() {
                    slot.files = built.files;
                }
                slot.dirty = true;
                Ok(warnings)
            }
            Err(error) => {
                self.built.passes[index].params = kept;
                Err(error)
            }
        }
    }
}

/// The values of `kept` that fit `layout`, and a warning for each dropped or reset one.
fn values_for(
    pass: &str,
    layout: &ParamLayout,
    kept: &BTreeMap<String, ParamValue>,
) -> (BTreeMap<String, ParamValue>, Vec<String>) {
    let mut warnings = Vec::new();
    let mut values = BTreeMap::new();
    for (param, value) in kept {
        let components = match value {
            ParamValue::Vector(values) => values.len() as u32,
            _ => 1,
        };
        match layout.get(param) {
            None => warnings
                .push(format!("pass {pass}: parameter {param} is gone from the shader; its value {value} is dropped")),
            Some(info) if info.ty.components != components => warnings.push(format!(
                "pass {pass}: parameter {param} is now {}; its value {value} is reset to the default {}",
                info.ty, info.default
            )),
            Some(_) => {
                values.insert(param.clone(), value.clone());
            }
        }
    }
    (values, warnings)
}
