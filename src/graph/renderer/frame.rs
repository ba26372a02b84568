//! One frame: the schedule decides what each pass does, the variants a run
//! needs are compiled, then each pass records itself in plan order (with a
//! timestamp pair around it) into one submission; the timings and the zero
//! probes are read back after it.

use std::time::Instant;

use super::{FrameReport, PassReport, Renderer};
use crate::gpu::GpuContext;
use crate::graph::schedule::{Action, PassFacts, Schedule, WorkKind, schedule};
use crate::graph::work::PassWork;
use crate::graph::{FrameUniform, GraphError};
use crate::preset::input_pass;

impl Renderer {
    /// What the scheduler needs to know of each pass now.
    fn facts(&self) -> Vec<PassFacts<'_>> {
        self.slots
            .iter()
            .zip(&self.built.preset.passes)
            .enumerate()
            .map(|(index, (slot, pass))| {
                let work = slot.work.as_ref();
                PassFacts {
                    inputs: &self.inputs[index],
                    status: self.plan.statuses[index],
                    bypassed: self.plan.bypassed[index],
                    kind: work.map_or(WorkKind::Source, PassWork::kind),
                    layout: work.and_then(PassWork::uniforms).map(|uniforms| &uniforms.layout),
                    values: &pass.params,
                    // A pass reading a previous frame is never taken as zero from its inputs.
                    zero_preserving: work.is_some_and(PassWork::zero_preserving)
                        && !pass.inputs.iter().any(|input| input_pass(input).1),
                    dirty: slot.dirty,
                    probed_zero: slot.probed_zero,
                    cleared: slot.cleared,
                }
            })
            .collect()
    }

    /// This frame's decisions.
    fn schedule(&self) -> Schedule {
        schedule(&self.plan.order, &self.facts(), &self.demanded)
    }

    /// True when a pass that is wanted changed since the last frame, so
    /// `render` has work to do.
    pub fn needs_frame(&self) -> bool {
        self.schedule().has_work()
    }

    /// Each pass's report as the schedule decided it, before it runs.
    fn reports(&self, schedule: &Schedule) -> Vec<PassReport> {
        self.built
            .preset
            .passes
            .iter()
            .zip(&schedule.decisions)
            .zip(&self.slots)
            .map(|((pass, decision), slot)| PassReport {
                name: pass.name.clone(),
                status: decision.action.status(),
                ms: None,
                draws: 0,
                specialised: decision.variant.clone(),
                workgroup_size: slot.work.as_ref().and_then(PassWork::workgroup_size),
            })
            .collect()
    }

    /// What this frame left, for the passes reading it next frame
    /// (`NAME@prev`): recorded after every reader of this frame has read the last one.
    fn record_history(&self, encoder: &mut wgpu::CommandEncoder, schedule: &Schedule) {
        for &index in &self.plan.order {
            let slot = &self.slots[index];
            let changed = matches!(schedule.decisions[index].action, Action::Run | Action::Clear);
            if let (true, Some(target), Some(history)) = (changed, &slot.target, &slot.history) {
                encoder.copy_texture_to_texture(
                    target.texture.as_image_copy(),
                    history.texture.as_image_copy(),
                    target.texture.size(),
                );
            }
        }
    }

    /// Runs the passes that changed since the last frame, and those downstream.
    pub fn render(&mut self, gpu: &GpuContext) -> Result<FrameReport, GraphError> {
        let start = Instant::now();
        let schedule = self.schedule();
        let mut reports = self.reports(&schedule);
        // The specialisation each scene pass that runs needs, compiled before recording.
        for (slot, decision) in self.slots.iter_mut().zip(&schedule.decisions) {
            if let (Action::Run, Some(PassWork::Scene(scene))) = (decision.action, &mut slot.work) {
                scene.ensure_variant(gpu, &decision.variant)?;
            }
        }

        let mut timed = Vec::new();
        let mut probed = Vec::new();
        let command_buffer = gpu.scoped("recording the frame", |device| {
            let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
            for &index in &self.plan.order {
                let decision = &schedule.decisions[index];
                let slot = &mut self.slots[index];
                let (Some(target), Some(work)) = (&slot.target, &slot.work) else { continue };
                match decision.action {
                    Action::Clear => {
                        // Zero in, zero out: a clear instead of the pass, once.
                        target.record_clear(&mut encoder, &self.built.preset.passes[index].name);
                        slot.cleared = true;
                        continue;
                    }
                    Action::Run => {}
                    _ => continue,
                }
                slot.cleared = false;
                let Some(uniforms) = work.uniforms() else { continue };
                uniforms.write_frame(
                    gpu,
                    &FrameUniform {
                        frame_index: self.frame_index,
                        pointer: self.pointer,
                        ..FrameUniform::new(&self.built.preset.scene, target.size, self.built.preset.size, self.time)
                    },
                );
                let timer = self.timer.as_ref().filter(|timer| (timed.len() as u32) < timer.capacity());
                let slot_index = timed.len() as u32;
                let timestamp_writes = timer.map(|timer| timer.writes(slot_index));
                if timer.is_some() {
                    timed.push(index);
                }
                reports[index].draws = match work {
                    PassWork::Scene(scene) => match &self.mesh {
                        Some(mesh) => scene.record(
                            &mut encoder,
                            target,
                            mesh,
                            self.built.preset.scene.background,
                            decision,
                            timestamp_writes,
                        ),
                        None => 0,
                    },
                    PassWork::Filter(filter) => filter.record(&mut encoder, target, timestamp_writes),
                    PassWork::Compute(compute) => {
                        compute.record(&mut encoder, target, timer.map(|timer| timer.compute_writes(slot_index)))
                    }
                    PassWork::Source => 0,
                };
                if let (Some(probe), Some(pipeline)) = (&slot.probe, &self.probe_pipeline) {
                    pipeline.record(&mut encoder, probe);
                    probed.push(index);
                }
            }
            self.record_history(&mut encoder, &schedule);
            if let Some(timer) = &self.timer {
                timer.resolve(&mut encoder, timed.len() as u32);
            }
            encoder.finish()
        })?;
        gpu.scoped("running the frame", |_| gpu.queue.submit([command_buffer]))?;
        if let Some(timer) = &self.timer {
            let times = timer.read_ms(gpu, timed.len() as u32)?;
            for (index, ms) in timed.iter().zip(times) {
                reports[*index].ms = Some(ms);
            }
        } else {
            gpu.wait_idle()?;
        }
        // Read a frame late: the next frame's skips follow what this one found.
        // A probe that cannot be read counts as having found colour: never a skip.
        for index in probed {
            let slot = &mut self.slots[index];
            slot.probed_zero = slot.probe.as_ref().is_some_and(|probe| probe.read_all_zero(gpu).unwrap_or(false));
        }
        for (slot, still_dirty) in self.slots.iter_mut().zip(schedule.still_dirty) {
            slot.dirty = still_dirty;
        }
        Ok(FrameReport { passes: reports, wall_ms: start.elapsed().as_secs_f64() * 1e3 })
    }
}
