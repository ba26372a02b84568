//! Building a renderer: the plan compiled, a texture for every needed pass
//! (given ones filled from their data), each pass's work built from its
//! shader, the mesh uploaded where a scene pass runs, and the zero probes.

use std::collections::BTreeSet;
use std::path::Path;

use super::Renderer;
use crate::audio_file::read_audio;
use crate::gpu::{GpuContext, PassTimer};
use crate::graph::AudioInput;
use crate::graph::live_tiles::LiveTilesPipelines;
use crate::graph::mesh_buffers::upload_mesh;
use crate::graph::shared::SharedLayouts;
use crate::graph::slot::PassSlot;
use crate::graph::target::Target;
use crate::graph::work::TilesOf;
use crate::graph::work::{BuiltWork, PassWork};
use crate::graph::zero_probe::ZeroProbePipeline;
use crate::graph::{
    GraphError, Keyboard, Moment, PassStatus, RenderRequest, compile_plan, date_now, load_image_input,
    resample_bilinear, rows_reversed,
};
use crate::image_file::read_stored;
use crate::preset::{PassKind, Preset, SamplerFilter, input_pass};
use crate::scene::load_model;

impl Renderer {
    /// Compiles `built` — a preset whose passes are all ordinary, its effect
    /// nodes expanded (`crate::document::Document::build`) — for `request`
    /// and builds every needed pass. Relative paths in the preset resolve
    /// against `base_dir`.
    pub(crate) fn new(
        gpu: &GpuContext,
        built: &Preset,
        base_dir: &Path,
        request: &RenderRequest,
    ) -> Result<Self, GraphError> {
        Self::assemble(gpu, built.clone(), base_dir, request.clone(), None)
    }

    /// Builds `built` as `new` does, taking from `old` each pass whose
    /// description and inputs are unchanged (its texture, its pipelines, what
    /// it last rendered): only what a change reaches is built and rerun.
    pub(super) fn assemble(
        gpu: &GpuContext,
        built: Preset,
        base_dir: &Path,
        request: RenderRequest,
        mut old: Option<&mut Renderer>,
    ) -> Result<Self, GraphError> {
        if let Some(node) = built.passes.iter().find(|pass| matches!(pass.kind(), Ok(PassKind::Effect(_)))) {
            return Err(GraphError::pass(
                &node.name,
                "it is an effect node, which the engine cannot build: its document expands it into passes first",
            ));
        }
        if let Some(old) = old.as_mut() {
            old.abandon_frame(gpu);
        }
        let preset = &built;
        let injected: BTreeSet<String> = request.injected.keys().cloned().collect();
        let plan = compile_plan(preset, &request.outputs, &injected)?;
        let index_of = |name: &str| preset.passes.iter().position(|pass| pass.name == name);
        let inputs: Vec<Vec<usize>> = preset
            .passes
            .iter()
            .map(|pass| pass.inputs.iter().filter_map(|input| index_of(input_pass(input).0)).collect())
            .collect();
        let runs_scene = plan
            .order
            .iter()
            .any(|&i| plan.statuses[i] == PassStatus::Ran && matches!(preset.passes[i].kind(), Ok(PassKind::Scene(_))));
        let kept_mesh = old.as_mut().filter(|old| old.built.scene.model == preset.scene.model);
        let mesh = match kept_mesh.and_then(|old| old.mesh.take()) {
            Some(mesh) if runs_scene => Some(mesh),
            _ if runs_scene => Some(upload_mesh(gpu, &load_model(&preset.scene.model, base_dir)?)?),
            _ => None,
        };
        let demanded: Vec<usize> = if request.outputs.is_empty() {
            index_of(&preset.output).into_iter().collect()
        } else {
            request.outputs.iter().filter_map(|name| index_of(name)).collect()
        };
        let slots = (0..preset.passes.len()).map(|_| PassSlot { dirty: true, ..Default::default() }).collect();
        let mut renderer = Self {
            shared: SharedLayouts::new(gpu)?,
            mesh,
            slots,
            inputs,
            requested: demanded.clone(),
            demanded,
            timer: None,
            moment: Moment { time: request.time, date: request.date.unwrap_or_else(date_now), ..Moment::default() },
            keys_written: Some(Keyboard::default()),
            probe_pipeline: None,
            tiles_pipelines: old.as_mut().and_then(|old| old.tiles_pipelines.take()),
            in_progress: None,
            deferred: BTreeSet::new(),
            plan,
            built,
            request,
            base_dir: base_dir.to_path_buf(),
        };
        let reused = match old {
            Some(old) => renderer.take_unchanged(old),
            None => vec![false; renderer.slots.len()],
        };
        let given = renderer.build_targets(gpu, &reused)?;
        renderer.build_censuses(gpu)?;
        for index in renderer.plan.order.clone() {
            if renderer.plan.bypassed[index].is_some() || reused[index] {
                continue;
            }
            let built = if given[index] {
                BuiltWork { work: PassWork::Source, files: Vec::new() }
            } else {
                renderer.build_work(gpu, index)?
            };
            renderer.slots[index].work = Some(built.work);
            renderer.slots[index].files = built.files;
        }
        let runnable = renderer
            .slots
            .iter()
            .filter(|slot| matches!(slot.work, Some(PassWork::Scene(_) | PassWork::Filter(_) | PassWork::Compute(_))))
            .count();
        let censuses = renderer.slots.iter().filter(|slot| slot.census.is_some()).count();
        renderer.timer = PassTimer::new(gpu, (runnable + censuses) as u32);
        if renderer.request.skip_zero_chains {
            renderer.build_probes(gpu)?;
        }
        Ok(renderer)
    }

    /// Moves into this renderer the slots of `old` whose pass is the same
    /// (description, size, inputs, all of them taken too) and ran there
    /// unbypassed; returns which were taken, by index.
    fn take_unchanged(&mut self, old: &mut Renderer) -> Vec<bool> {
        let mut taken = vec![false; self.slots.len()];
        for index in self.plan.order.clone() {
            let pass = &self.built.passes[index];
            let Some(was) = old.index_of(&pass.name) else { continue };
            let same = old.built.passes[was] == *pass
                && old.built.size == self.built.size
                && old.plan.bypassed[was].is_none()
                && self.plan.bypassed[index].is_none()
                && old.plan.history[was] == self.plan.history[index]
                && !self.request.injected.contains_key(&pass.name)
                && self.inputs[index].iter().all(|&input| taken[input])
                && old.sampled_with_levels(was) == self.sampled_with_levels(index);
            let slot = &mut old.slots[was];
            if same && slot.target.is_some() && slot.work.is_some() {
                self.slots[index] = PassSlot { probe: None, ..std::mem::take(slot) };
                taken[index] = true;
            }
        }
        taken
    }

    /// Whether pass `index` is an image, cube image or volume pass that some
    /// pass samples with the mipmap filter: its texture then has its smaller levels.
    pub(super) fn sampled_with_levels(&self, index: usize) -> bool {
        let passes = &self.built.passes;
        let pass = &passes[index];
        let (name, image) = (&pass.name, pass.image.is_some() || pass.cube_image.is_some() || pass.volume.is_some());
        image
            && passes.iter().any(|pass| {
                pass.inputs
                    .iter()
                    .enumerate()
                    .any(|(k, input)| input_pass(input).0 == name && pass.sampler_of(k).filter == SamplerFilter::Mipmap)
            })
    }

    /// A texture for every pass the plan needs and `reused` does not give,
    /// in plan order (a bypassed pass shares its input's); returns which
    /// passes' textures are given.
    fn build_targets(&mut self, gpu: &GpuContext, reused: &[bool]) -> Result<Vec<bool>, GraphError> {
        let limit = gpu.device.limits().max_texture_dimension_2d;
        let mut given = vec![false; self.built.passes.len()];
        for index in self.plan.order.clone() {
            if reused[index] {
                continue;
            }
            if self.plan.bypassed[index].is_none()
                && let Some((target, from_file)) = self.shaped_target(gpu, index)?
            {
                given[index] = from_file;
                self.keep_target(gpu, index, target)?;
                continue;
            }
            let pass = &self.built.passes[index];
            let name = pass.name.as_str();
            let kind = pass.kind()?;
            // An image as stored keeps its own size; anything else has the preset's, scaled.
            // So does a keyboard's: 256×3.
            let stored = match kind {
                PassKind::Image(path) if pass.as_stored && !self.request.injected.contains_key(name) => Some(
                    read_stored(&self.base_dir.join(path))
                        .map_err(|error| GraphError::Image { pass: name.to_string(), error })?
                        .0,
                ),
                PassKind::Keyboard => Some(Keyboard::default().texels()),
                PassKind::Audio(path) if !self.request.injected.contains_key(name) => {
                    let track = read_audio(&self.base_dir.join(path))
                        .map_err(|error| GraphError::pass(name, error.to_string()))?;
                    let input = AudioInput::new(track);
                    let texels = input.texels_at(self.moment.time);
                    self.slots[index].audio = Some((input, self.moment.time));
                    Some(texels)
                }
                _ => None,
            };
            let size = stored.as_ref().map_or_else(
                || crate::graph::scaled_size(self.built.size, pass.scale),
                |data| (data.width, data.height),
            );
            if size.0 > limit || size.1 > limit {
                return Err(GraphError::pass(
                    name,
                    format!(
                        "its texture would be {}×{}, beyond this device's limit of {limit} pixels a side",
                        size.0, size.1
                    ),
                ));
            }
            if let Some(input) = self.plan.bypassed[index] {
                // A bypassed pass shows its input's texture; its readers bind that.
                self.slots[index].target = self.slots[input].target.clone();
                continue;
            }
            let levels = self.sampled_with_levels(index);
            let given_data = if let Some(data) = self.request.injected.get(name) {
                Some(if (data.width, data.height) == size { data.clone() } else { resample_bilinear(data, size) })
            } else if let Some(data) = stored {
                Some(data)
            } else if let PassKind::Image(path) = kind {
                Some(
                    load_image_input(&self.base_dir.join(path), size)
                        .map_err(|error| GraphError::Image { pass: name.to_string(), error })?,
                )
            } else {
                None
            };
            let target = if let Some(data) = given_data {
                given[index] = true;
                let data = if pass.upside_down { rows_reversed(&data) } else { data };
                Target::from_data(gpu, name, &data, levels)?
            } else if pass.srgb_colour {
                Target::canvas(gpu, name, size)?
            } else {
                Target::new(
                    gpu,
                    name,
                    pass.texture_format().texture_format(),
                    size,
                    matches!(kind, PassKind::Compute(_)),
                )?
            };
            self.keep_target(gpu, index, target)?;
        }
        Ok(given)
    }

    /// Gives pass `index` its `target`, and a texture like it for what it
    /// left last frame where a pass reads that.
    fn keep_target(&mut self, gpu: &GpuContext, index: usize, target: Target) -> Result<(), GraphError> {
        if self.plan.history[index] {
            // What the pass left last frame: zero (wgpu clears new textures) until it has run once.
            let name = &self.built.passes[index].name;
            self.slots[index].history = Some(target.like(gpu, &format!("{name}@prev"))?);
        }
        self.slots[index].target = Some(target);
        Ok(())
    }

    /// Builds pass `index`'s work from its shader as it is now on disk.
    pub(super) fn build_work(&self, gpu: &GpuContext, index: usize) -> Result<BuiltWork, GraphError> {
        let pass = &self.built.passes[index];
        let name = pass.name.as_str();
        let target = self.slots[index]
            .target
            .as_ref()
            .ok_or_else(|| GraphError::pass(name, "it has no texture in this plan"))?;
        let inputs = pass
            .inputs
            .iter()
            .zip(&self.inputs[index])
            .map(|(input, &i)| {
                // `NAME@prev` binds the copy NAME's texture leaves at the end of each frame.
                let slot = &self.slots[i];
                let bound = if input_pass(input).1 { slot.history.as_ref() } else { slot.target.as_ref() };
                bound.ok_or_else(|| GraphError::UnknownInput { pass: name.to_string(), input: input.clone() })
            })
            .collect::<Result<Vec<_>, _>>()?;
        let common = self.built.common_of(pass);
        let tiles = match (&pass.live_tiles, &self.tiles_pipelines) {
            (Some(tiles), Some(pipelines)) => {
                let Some(census) = self.census_of(tiles) else {
                    return Err(GraphError::pass(name, format!("live_tiles of {}: it has no census", tiles.of)));
                };
                Some(TilesOf { pipelines, census, reach: tiles.reach })
            }
            // Where the adapter has no live tiles' pipelines (`LiveTilesPipelines::new`): drawn whole.
            _ => None,
        };
        let census = self.slots[index].census.as_ref().zip(self.tiles_pipelines.as_ref()).map(|(c, p)| (p, c));
        PassWork::build(gpu, &self.shared, (pass, common), &self.base_dir, (target, &inputs), (tiles, census))
    }

    /// A census of the tiles of each pass that another is drawn on the live
    /// tiles of, where it has none (one kept with its pass's slot is still
    /// that texture's). The pass they are of must be one the other reads,
    /// directly or through others: its census is then recorded before it.
    fn build_censuses(&mut self, gpu: &GpuContext) -> Result<(), GraphError> {
        for index in self.plan.order.clone() {
            let Some(tiles) = self.built.passes[index].live_tiles.clone() else { continue };
            let name = &self.built.passes[index].name;
            let of = self.index_of(&tiles.of).filter(|&of| self.reads_through(index, of)).ok_or_else(|| {
                GraphError::pass(
                    name,
                    format!("live_tiles of {}: it is not a pass this one reads, directly or through others", tiles.of),
                )
            })?;
            if self.slots[of].census.is_some() {
                continue;
            }
            if self.tiles_pipelines.is_none() {
                self.tiles_pipelines = LiveTilesPipelines::new(gpu)?;
            }
            let (Some(pipelines), Some(target)) = (&self.tiles_pipelines, &self.slots[of].target) else { continue };
            self.slots[of].census = Some(pipelines.census(gpu, &tiles.of, target)?);
            // A pass kept from the renderer before has not been censused: it runs again, and is.
            self.slots[of].dirty = true;
        }
        Ok(())
    }

    /// Whether pass `index` reads pass `of`, directly or through others.
    fn reads_through(&self, index: usize, of: usize) -> bool {
        let mut waiting = vec![index];
        let mut seen = vec![false; self.inputs.len()];
        while let Some(pass) = waiting.pop() {
            for &input in &self.inputs[pass] {
                if input == of {
                    return true;
                }
                if !std::mem::replace(&mut seen[input], true) {
                    waiting.push(input);
                }
            }
        }
        false
    }

    /// A probe for each pass that runs a shader and is read by a
    /// zero-preserving pass without being one itself: the bright pass.
    fn build_probes(&mut self, gpu: &GpuContext) -> Result<(), GraphError> {
        let preserving = |index: usize| self.slots[index].work.as_ref().is_some_and(PassWork::zero_preserving);
        let probed: Vec<usize> = self
            .plan
            .order
            .iter()
            .copied()
            .filter(|&index| {
                let runs = matches!(
                    self.slots[index].work,
                    Some(PassWork::Scene(_) | PassWork::Filter(_) | PassWork::Compute(_))
                );
                let read_by_preserving =
                    self.plan.order.iter().any(|&reader| self.inputs[reader].contains(&index) && preserving(reader));
                // A census of its tiles answers what a probe would.
                let census = self.slots[index].census.is_some();
                runs && !preserving(index) && read_by_preserving && !census
            })
            .collect();
        if probed.is_empty() {
            return Ok(());
        }
        let pipeline = ZeroProbePipeline::new(gpu)?;
        for index in probed {
            let name = &self.built.passes[index].name;
            if let Some(target) = &self.slots[index].target {
                self.slots[index].probe = Some(pipeline.probe(gpu, name, target)?);
            }
        }
        self.probe_pipeline = Some(pipeline);
        Ok(())
    }
}
