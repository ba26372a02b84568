//! One frame: the schedule decides what each pass does when the frame
//! begins, then each pass records itself in plan order (a timestamp pair
//! around it), and the timings and zero probes are read back.
//!
//! A frame is recorded in chunks. `render` records every pass at once, as
//! the command line wants; `render_within` records only what fits a budget
//! of GPU time (a pass too heavy for it a band of rows at a time, see
//! `pace.rs`), so the editor's UI never waits on more than that while a
//! heavy chain renders over several UI frames. The frame renders the values
//! it began with: a parameter changed meanwhile is written to the GPU when
//! it ends and reruns its pass in the next frame, so only the latest state
//! is rendered, never each intermediate one.

use std::time::Instant;

use super::pace::{Band, next_band};
use super::{FrameReport, PassReport, Renderer};
use crate::gpu::GpuContext;
use crate::graph::GraphError;
use crate::graph::live_tiles::{LiveTilesPipelines, TileCensus};
use crate::graph::mesh_buffers::MeshBuffers;
use crate::graph::rows::{Rows, TargetBand};
use crate::graph::schedule::{Action, Decision, PassFacts, Schedule, WorkKind, schedule};
use crate::graph::work::PassWork;
use crate::graph::{FrameUniform, Moment};
use crate::preset::{SceneSettings, input_pass};

/// A frame begun and not finished: what it decided, the values its `Frame`
/// uniform carries, and how far its recording has got.
pub(super) struct FrameInProgress {
    schedule: Schedule,
    reports: Vec<PassReport>,
    scene: SceneSettings,
    moment: Moment,
    /// The place in the plan's order of the next pass to record, and the first row it has left.
    next: usize,
    row: u32,
    started: Instant,
}

impl Renderer {
    /// What the scheduler needs to know of each pass now.
    fn facts(&self) -> Vec<PassFacts<'_>> {
        self.slots
            .iter()
            .zip(&self.built.passes)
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

    /// True when a frame is under way, or a pass that is wanted changed
    /// since the last one, so `render` has work to do.
    pub fn needs_frame(&self) -> bool {
        self.in_progress.is_some() || self.schedule().has_work()
    }

    /// How far the frame under way has got: passes recorded whole, of
    /// those it runs or clears. `None` between frames.
    pub fn frame_progress(&self) -> Option<(usize, usize)> {
        let progress = self.in_progress.as_ref()?;
        let changes = |action: &Action| matches!(action, Action::Run | Action::Clear);
        let total =
            self.plan.order.iter().filter(|&&index| changes(&progress.schedule.decisions[index].action)).count();
        let done = self.plan.order[..progress.next]
            .iter()
            .filter(|&&index| changes(&progress.schedule.decisions[index].action))
            .count();
        Some((done, total))
    }

    /// True when the frame under way will still write pass `name`'s texture:
    /// until it has, the texture may hold half of the new picture.
    pub(crate) fn is_pending(&self, name: &str) -> bool {
        let (Some(progress), Some(index)) = (&self.in_progress, self.index_of(name)) else { return false };
        let changes = matches!(progress.schedule.decisions[index].action, Action::Run | Action::Clear);
        changes && self.plan.order[progress.next..].contains(&index)
    }

    /// Each pass's report as the schedule decided it, before it runs.
    fn reports(&self, schedule: &Schedule) -> Vec<PassReport> {
        self.built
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
                tiles: None,
                census_ms: None,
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
                target.record_copy_to(encoder, history);
            }
        }
    }

    /// Runs the passes that changed since the last frame, and those
    /// downstream, all at once (finishing a frame `render_within` began).
    pub fn render(&mut self, gpu: &GpuContext) -> Result<FrameReport, GraphError> {
        loop {
            if let Some(report) = self.render_within(gpu, None)? {
                return Ok(report);
            }
        }
    }

    /// Records the next chunk of the frame, beginning one where none is
    /// under way: with `budget_ms`, only the work estimated to fit in that
    /// many milliseconds of GPU time (at least one band), else all of it.
    /// Waits for the chunk, and returns the frame's report once it is done.
    pub fn render_within(
        &mut self,
        gpu: &GpuContext,
        budget_ms: Option<f64>,
    ) -> Result<Option<FrameReport>, GraphError> {
        if self.in_progress.is_none() {
            self.begin_frame(gpu)?;
        }
        match self.record_chunk(gpu, budget_ms) {
            Ok(true) => Ok(Some(self.finish_frame(gpu))),
            Ok(false) => Ok(None),
            Err(error) => {
                self.abandon_frame(gpu);
                Err(error)
            }
        }
    }

    /// Decides the frame, takes the values it renders with and compiles the
    /// specialisations its scene passes need. The passes it will run count
    /// as clean from here: a change made while it is under way marks its
    /// pass again, for the next frame.
    fn begin_frame(&mut self, gpu: &GpuContext) -> Result<(), GraphError> {
        self.write_keys(gpu);
        self.write_audio(gpu);
        let schedule = self.schedule();
        for (slot, decision) in self.slots.iter_mut().zip(&schedule.decisions) {
            if let (Action::Run, Some(PassWork::Scene(scene))) = (decision.action, &mut slot.work) {
                scene.ensure_variant(gpu, &decision.variant)?;
            }
        }
        for (slot, still_dirty) in self.slots.iter_mut().zip(&schedule.still_dirty) {
            slot.dirty = *still_dirty;
        }
        self.in_progress = Some(FrameInProgress {
            reports: self.reports(&schedule),
            schedule,
            scene: self.built.scene.clone(),
            moment: self.moment,
            next: 0,
            row: 0,
            started: Instant::now(),
        });
        Ok(())
    }

    /// The keys as they are now, into every keyboard pass's texture (one
    /// given by `--input` aside), where they changed since last written
    /// (or a rebuild left that unknown). The frame that shows a press is the
    /// one frame it is "pressed" in: the next written has it cleared.
    fn write_keys(&mut self, gpu: &GpuContext) {
        if self.keys_written == Some(self.moment.keys) {
            return;
        }
        let texels = self.moment.keys.texels();
        for (slot, pass) in self.slots.iter().zip(&self.built.passes) {
            if let (true, false, Some(target)) =
                (pass.keyboard, self.request.injected.contains_key(&pass.name), &slot.target)
            {
                target.write(gpu, &texels);
            }
        }
        self.keys_written = Some(self.moment.keys);
        self.moment.keys.next_frame();
    }

    /// Every audio pass's texture at the frame's time, where it shows another.
    fn write_audio(&mut self, gpu: &GpuContext) {
        let time = self.moment.time;
        for slot in &mut self.slots {
            if let (Some((input, shown)), Some(target)) = (&mut slot.audio, &slot.target)
                && *shown != time
            {
                target.write(gpu, &input.texels_at(time));
                *shown = time;
            }
        }
    }

    /// Records, submits and waits for the next chunk; true when it ended the frame.
    fn record_chunk(&mut self, gpu: &GpuContext, budget_ms: Option<f64>) -> Result<bool, GraphError> {
        let Some(mut progress) = self.in_progress.take() else { return Ok(true) };
        let ran = self.run_chunk(gpu, &mut progress, budget_ms);
        self.in_progress = Some(progress);
        ran
    }

    /// `record_chunk` on the frame taken out of the renderer: its reports
    /// take the chunk's times, each timed pass's cost per row is kept for
    /// the next frames' bands, and the zero probes of passes it finished are read.
    fn run_chunk(
        &mut self,
        gpu: &GpuContext,
        progress: &mut FrameInProgress,
        budget_ms: Option<f64>,
    ) -> Result<bool, GraphError> {
        let (command_buffer, bands, finished) = self.record_bands(gpu, progress, budget_ms)?;
        gpu.scoped("running the frame", |_| gpu.queue.submit([command_buffer]))?;
        let times = match &self.timer {
            Some(timer) => timer.read_ms(gpu, bands.iter().filter(|band| band.timed).count() as u32)?,
            None => {
                gpu.wait_idle()?;
                Vec::new()
            }
        };
        let mut times = times.into_iter();
        for band in &bands {
            let slot = &mut self.slots[band.index];
            let report = &mut progress.reports[band.index];
            match band.timed.then(|| times.next()).flatten() {
                Some(ms) if band.census => report.census_ms = Some(report.census_ms.unwrap_or(0.0) + ms),
                Some(ms) => {
                    report.ms = Some(report.ms.unwrap_or(0.0) + ms);
                    slot.ms_per_row = Some(ms / f64::from(band.rows.len().max(1)));
                }
                None => {}
            }
            // Read a frame late: the next frame's skips follow what this one found.
            // A probe that cannot be read counts as having found colour: never a skip.
            if band.probed && band.census {
                slot.probed_zero =
                    slot.census.as_ref().is_some_and(|census| census.read_all_zero(gpu).unwrap_or(false));
            } else if band.probed {
                slot.probed_zero = slot.probe.as_ref().is_some_and(|probe| probe.read_all_zero(gpu).unwrap_or(false));
            }
            if let Some(PassWork::Filter(filter)) = &slot.work
                && let Some(mask) = &filter.tiles
            {
                if band.counted {
                    report.tiles = mask.read_live(gpu).ok();
                } else if report.tiles.is_none() {
                    report.tiles = mask.drawn_whole();
                }
            }
        }
        Ok(finished)
    }

    /// Records the bands of the chunk: as many as the budget allows, each
    /// pass that finishes followed by its zero probe, and the frame's history
    /// copies after its last pass. Returns the commands, the bands and whether the frame is recorded whole.
    fn record_bands(
        &mut self,
        gpu: &GpuContext,
        progress: &mut FrameInProgress,
        budget_ms: Option<f64>,
    ) -> Result<(wgpu::CommandBuffer, Vec<Band>, bool), GraphError> {
        gpu.scoped("recording the frame", |device| {
            let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("frame") });
            let mut bands: Vec<Band> = Vec::new();
            let mut spent_ms = 0.0;
            while progress.next < self.plan.order.len() {
                let index = self.plan.order[progress.next];
                let decision = &progress.schedule.decisions[index];
                let media = self.media_of(index, progress.moment.time);
                let slot = &mut self.slots[index];
                let (Some(target), Some(work)) = (&slot.target, &slot.work) else {
                    progress.next += 1;
                    continue;
                };
                match decision.action {
                    Action::Clear => {
                        // Zero in, zero out: a clear instead of the pass, once.
                        target.record_clear(&mut encoder, &self.built.passes[index].name);
                        if let (Some(census), Some(pipelines)) = (&slot.census, &self.tiles_pipelines) {
                            pipelines.record_census(&mut encoder, census, false, None);
                        }
                        slot.cleared = true;
                        progress.next += 1;
                        continue;
                    }
                    Action::Run if work.uniforms().is_some() => {}
                    Action::Run => {
                        // A pass that runs no shader (an image's): its texels, as they now are, censused.
                        if let (Some(census), Some(pipelines)) = (&slot.census, &self.tiles_pipelines) {
                            let probed = self.request.skip_zero_chains;
                            let timer = self.timer.as_ref();
                            record_census_after(
                                &mut encoder,
                                (pipelines, census, false),
                                (timer, &mut bands),
                                (index, probed),
                            );
                        }
                        progress.next += 1;
                        continue;
                    }
                    _ => {
                        progress.next += 1;
                        continue;
                    }
                }
                let timed_so_far = bands.iter().filter(|band| band.timed).count() as u32;
                let timer = self.timer.as_ref().filter(|timer| timed_so_far < timer.capacity());
                let bandable = !matches!(work, PassWork::Compute(_));
                let Some((rows, cost_ms)) = next_band(
                    target.size,
                    progress.row,
                    bandable,
                    slot.ms_per_row,
                    budget_ms.map(|budget| (budget - spent_ms, bands.is_empty())),
                ) else {
                    break;
                };
                if progress.row == 0 {
                    slot.cleared = false;
                    if let Some(uniforms) = work.uniforms() {
                        let frame = FrameUniform::new(&progress.scene, target.size, self.built.size, 0.0)
                            .at(&progress.moment)
                            .with_media(media);
                        uniforms.write_frame(gpu, &frame);
                    }
                }
                let slot_index = timed_so_far;
                let tiles = self.tiles_pipelines.as_ref().map(|pipelines| (pipelines, slot.census.as_ref()));
                let (marks, counted) = record_tiles_before(&mut encoder, work, tiles, progress.row == 0);
                let band = TargetBand { target, rows: &rows };
                let scene = self.mesh.as_ref().map(|mesh| (mesh, progress.scene.background, decision));
                let draws = record_work(&mut encoder, work, band, scene, timer.map(|timer| (timer, slot_index)));
                progress.reports[index].draws = draws;
                spent_ms += cost_ms;
                progress.row = rows.0.end;
                let finished_pass = progress.row >= target.size.1;
                let probed = finished_pass && slot.probe.is_some() && self.probe_pipeline.is_some();
                if let (true, Some(probe), Some(pipeline)) = (probed, &slot.probe, &self.probe_pipeline) {
                    pipeline.record(&mut encoder, probe);
                }
                bands.push(Band { index, rows, timed: timer.is_some(), probed, counted, census: false });
                if let (true, Some(census), Some(pipelines)) = (finished_pass, &slot.census, &self.tiles_pipelines) {
                    // In place of a zero probe, where the renderer probes (`build_probes`).
                    let probed = self.request.skip_zero_chains;
                    let timer = self.timer.as_ref();
                    record_census_after(&mut encoder, (pipelines, census, marks), (timer, &mut bands), (index, probed));
                }
                if finished_pass {
                    progress.next += 1;
                    progress.row = 0;
                }
            }
            let finished = progress.next >= self.plan.order.len();
            if finished {
                self.record_history(&mut encoder, &progress.schedule);
            }
            if let Some(timer) = &self.timer {
                timer.resolve(&mut encoder, bands.iter().filter(|band| band.timed).count() as u32);
            }
            (encoder.finish(), bands, finished)
        })
        .map_err(GraphError::from)
    }

    /// Ends the frame: its report, and the values changed while it was under way written for the next.
    fn finish_frame(&mut self, gpu: &GpuContext) -> FrameReport {
        self.write_deferred(gpu);
        match self.in_progress.take() {
            Some(progress) => {
                FrameReport { passes: progress.reports, wall_ms: progress.started.elapsed().as_secs_f64() * 1e3 }
            }
            None => FrameReport { passes: Vec::new(), wall_ms: 0.0 },
        }
    }

    /// Drops the frame under way (before a change it cannot render through:
    /// a rebuilt pass, a new mesh, a failed chunk): every pass it had still
    /// to write is marked changed, so the next frame renders it.
    pub(super) fn abandon_frame(&mut self, gpu: &GpuContext) {
        let Some(progress) = self.in_progress.take() else { return };
        for &index in &self.plan.order[progress.next..] {
            if matches!(progress.schedule.decisions[index].action, Action::Run | Action::Clear) {
                self.slots[index].dirty = true;
            }
        }
        self.write_deferred(gpu);
    }

    /// True while a frame is under way (its values must not change on the GPU).
    pub(super) fn frame_under_way(&self) -> bool {
        self.in_progress.is_some()
    }
}

/// What a pass's first band (`first_band`) records before it, where live
/// tiles are built (`tiles`: their pipelines and the pass's own census): its
/// census's table emptied where it marks its own tiles; where it is drawn
/// on live tiles, whether the frame draws through its mask decided and its
/// tiles counted when the frame counts them. Returns whether it marks its
/// tiles and whether it counted.
fn record_tiles_before(
    encoder: &mut wgpu::CommandEncoder,
    work: &PassWork,
    tiles: Option<(&LiveTilesPipelines, Option<&TileCensus>)>,
    first_band: bool,
) -> (bool, bool) {
    let PassWork::Filter(filter) = work else { return (false, false) };
    let Some((pipelines, census)) = tiles else { return (false, false) };
    let marks = filter.marks_tiles();
    if let (true, true, Some(census)) = (first_band, marks, census) {
        census.clear(encoder);
    }
    // The frame's choice of drawing (`FilterPass::record` follows it), then whether it counts.
    let counted = first_band
        && filter.tiles.as_ref().is_some_and(|mask| {
            mask.decide_drawing();
            mask.counts_this_frame()
        });
    if let (true, Some(mask)) = (counted, &filter.tiles) {
        pipelines.record_count(encoder, mask);
    }
    (marks, counted)
}

/// Records the census of pass `index`'s tiles after its last band (the
/// sums alone where it `marked` them as it drew), timed in the next free
/// slot of `timer` where one is left, as a band of its own in `bands`;
/// `probed`: its answer stands for the pass's zero probe.
fn record_census_after(
    encoder: &mut wgpu::CommandEncoder,
    (pipelines, census, marked): (&LiveTilesPipelines, &TileCensus, bool),
    (timer, bands): (Option<&crate::gpu::PassTimer>, &mut Vec<Band>),
    (index, probed): (usize, bool),
) {
    let timed_so_far = bands.iter().filter(|band| band.timed).count() as u32;
    let timer = timer.filter(|timer| timed_so_far < timer.capacity());
    pipelines.record_census(encoder, census, marked, timer.map(|timer| (timer, timed_so_far)));
    let rows = Rows(0..0);
    bands.push(Band { index, rows, timed: timer.is_some(), probed, counted: false, census: true });
}

/// Records `work` over `band`, timed in `timer`'s slot where given; a scene
/// pass draws `scene`'s mesh over its background as `decision` says.
/// Returns the draws recorded.
fn record_work(
    encoder: &mut wgpu::CommandEncoder,
    work: &PassWork,
    band: TargetBand<'_>,
    scene: Option<(&MeshBuffers, [f32; 4], &Decision)>,
    timer: Option<(&crate::gpu::PassTimer, u32)>,
) -> u32 {
    match work {
        PassWork::Scene(pass) => match scene {
            Some((mesh, background, decision)) => {
                pass.record(encoder, band, mesh, background, decision, timer.map(|(timer, slot)| timer.writes(slot)))
            }
            None => 0,
        },
        PassWork::Filter(filter) => filter.record(encoder, band, timer.map(|(timer, slot)| timer.writes(slot))),
        PassWork::Compute(compute) => {
            compute.record(encoder, band.target, timer.map(|(timer, slot)| timer.compute_writes(slot)))
        }
        PassWork::Source => 0,
    }
}
