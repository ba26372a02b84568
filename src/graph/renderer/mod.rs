//! A preset built for the GPU, ready to render frames: one slot per pass
//! (its texture, its work, whether it changed), rebuilt in place as the
//! preset's parameters, scene and shaders change. Building is `build.rs`,
//! changing it `edit.rs`, a frame `frame.rs`: there the schedule
//! (`../schedule.rs`) decides what each pass does, and each pass kind
//! records itself. The renderer is handed a preset whose passes are all
//! ordinary (the document, `crate::document`, expands the effect nodes and
//! owns the values as authored); it keeps a copy of that preset, whose
//! passes the slots, the plan and the schedule index, and is updated by the
//! document as values change.

mod build;
mod capture;
mod edit;
mod frame;
mod pace;
mod shaped;

pub use capture::{CapturedInput, PassCapture};

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};

use super::live_tiles::{LiveTileMap, LiveTilesPipelines, TileCensus};
use super::mesh_buffers::MeshBuffers;
use super::shared::SharedLayouts;
use super::slot::PassSlot;
use super::work::PassWork;
use super::zero_probe::ZeroProbePipeline;
use super::{GraphError, PassStatus, Plan};
use crate::gpu::{GpuContext, PassTimer, TextureData, read_texture};
use crate::graph::{FrameUniform, Keyboard, Moment, SOUND_RATE};
use crate::preset::{LiveTiles, Preset};
use crate::shader::{ParamLayout, ParamValue};

/// What to render.
#[derive(Clone, Debug, Default)]
pub struct RenderRequest {
    /// The passes whose textures are wanted; empty means the preset's output.
    pub outputs: Vec<String>,
    /// Passes whose texture is given (`--input`), replacing what they would compute.
    pub injected: BTreeMap<String, TextureData>,
    /// The time the `Frame` uniform carries, in seconds.
    pub time: f32,
    /// The date it carries (`FrameUniform::date`); `None` for the clock's.
    pub date: Option<[f32; 4]>,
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
    /// A compute pass's `@workgroup_size`; it dispatched ceil(size / it) workgroups.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub workgroup_size: Option<[u32; 3]>,
    /// A pass on live tiles: how many of its tiles it drew, of how many.
    #[serde(skip_serializing_if = "Option::is_none")]
    pub tiles: Option<[u32; 2]>,
    /// GPU time of the census of its tiles, where passes are drawn on the
    /// live tiles of it: their work, not this pass's (`ms`).
    #[serde(skip_serializing_if = "Option::is_none")]
    pub census_ms: Option<f64>,
}

/// What a frame did.
#[derive(Clone, Debug, PartialEq)]
pub struct FrameReport {
    /// One entry per pass of the preset, in preset order.
    pub passes: Vec<PassReport>,
    /// Wall time of the frame from recording to the GPU finishing.
    pub wall_ms: f64,
}

/// A preset built for the GPU. Each pass is rerun only when it, or something
/// upstream of it, changed since the last frame.
pub struct Renderer {
    /// The preset it was built from, every pass ordinary, with the values
    /// the document has set since: what the slots and the plan index.
    built: Preset,
    /// What the renderer was asked for, kept to rebuild when a node's
    /// passes change shape.
    request: RenderRequest,
    base_dir: PathBuf,
    plan: Plan,
    shared: SharedLayouts,
    mesh: Option<MeshBuffers>,
    /// By preset index.
    slots: Vec<PassSlot>,
    /// Each pass's inputs, by index, in binding order.
    inputs: Vec<Vec<usize>>,
    /// The passes asked for when built, by index.
    requested: Vec<usize>,
    /// The passes demanded now (`set_demand`), by index: the requested ones
    /// unless a demand was set.
    demanded: Vec<usize>,
    timer: Option<PassTimer>,
    /// The time, frame counter, pointer and date the `Frame` uniform carries,
    /// and the keys the keyboard passes show.
    moment: Moment,
    /// The keys the keyboard passes' textures hold (`None`: not known, after
    /// a rebuild): written anew when a frame begins with `moment.keys` different.
    keys_written: Option<Keyboard>,
    probe_pipeline: Option<ZeroProbePipeline>,
    /// The live tiles' pipelines, where a pass is drawn on them (kept from
    /// the renderer before: the censuses of the passes it gives are theirs).
    tiles_pipelines: Option<LiveTilesPipelines>,
    /// The frame being recorded over several calls (`render_within`), if any.
    in_progress: Option<frame::FrameInProgress>,
    /// Passes whose values changed while a frame was under way: written to
    /// the GPU once it ends, so that it renders the values it began with.
    deferred: BTreeSet<usize>,
}

impl Renderer {
    fn index_of(&self, name: &str) -> Option<usize> {
        self.built.passes.iter().position(|pass| pass.name == name)
    }

    fn unknown_pass(&self, name: &str) -> GraphError {
        let names: Vec<&str> = self.built.passes.iter().map(|pass| pass.name.as_str()).collect();
        GraphError::UnknownPass(name.to_string(), names.join(", "))
    }

    /// The compiled plan.
    pub fn plan(&self) -> &Plan {
        &self.plan
    }

    /// The preset it renders, every pass ordinary (an effect node's
    /// generated passes where the node stood), with the values set since.
    pub fn built(&self) -> &Preset {
        &self.built
    }

    /// The time the `Frame` uniform carries, in seconds.
    pub fn time(&self) -> f32 {
        self.moment.time
    }

    /// The pointer the `Frame` uniform carries.
    pub fn pointer(&self) -> [f32; 4] {
        self.moment.pointer
    }

    /// Whether a pass reads a previous frame (`NAME@prev`): the preset animates.
    pub(crate) fn reads_previous_frames(&self) -> bool {
        self.plan.history.iter().any(|&kept| kept)
    }

    /// Whether a frame leaves anything the next one shows: a pass reads a
    /// previous frame, or keeps the texels its discarded fragments leave (a
    /// Shadertoy pass that can `discard`). Where none does, the frames
    /// before the last of a clip need not be rendered.
    pub(crate) fn frames_carry_over(&self) -> bool {
        self.reads_previous_frames()
            || self
                .slots
                .iter()
                .any(|slot| slot.work.as_ref().is_some_and(super::work::PassWork::keeps_discarded_texels))
    }

    /// The frame counter the `Frame` uniform carries.
    pub fn frame_index(&self) -> u32 {
        self.moment.frame_index
    }

    /// The `Frame` uniform a pass of `size` gets this frame.
    pub fn frame_uniform(&self, size: (u32, u32)) -> FrameUniform {
        FrameUniform::new(&self.built.scene, size, self.built.size, 0.0).at(&self.moment)
    }

    /// What pass `index` hears at `time`: each of its first four inputs'
    /// media time (an audio pass's place in its track, else 0) and the
    /// rate of its first audio input (`SOUND_RATE` for none, and always
    /// for a Sound pass, whose samples are rendered at it).
    pub(super) fn media_of(&self, index: usize, time: f32) -> ([f32; 4], f32) {
        let mut channel_time = [0.0; 4];
        let mut rate = None;
        for (k, &input) in self.inputs[index].iter().enumerate().take(4) {
            if let Some((audio, _)) = &self.slots[input].audio {
                channel_time[k] = audio.position(time);
                rate = rate.or(Some(audio.rate() as f32));
            }
        }
        let sound = self.built.passes[index].sound.is_some();
        (channel_time, if sound { SOUND_RATE } else { rate.unwrap_or(SOUND_RATE) })
    }

    /// The folder the preset's paths resolve against.
    pub fn base_dir(&self) -> &Path {
        &self.base_dir
    }

    /// The reflected parameters of pass `name` and their current values.
    pub fn params(&self, name: &str) -> Option<(&ParamLayout, &BTreeMap<String, ParamValue>)> {
        let index = self.index_of(name)?;
        let uniforms = self.slots[index].work.as_ref()?.uniforms()?;
        Some((&uniforms.layout, &self.built.passes[index].params))
    }

    /// How many specialisations of pass `name`'s pipelines are compiled (0 for
    /// passes that are not scene passes).
    pub fn compiled_variants(&self, name: &str) -> usize {
        match self.index_of(name).and_then(|index| self.slots[index].work.as_ref()) {
            Some(PassWork::Scene(scene)) => scene.variant_count(),
            _ => 0,
        }
    }

    /// The shader files on disk the built passes read (their imports too),
    /// each with its passes.
    pub fn shader_files(&self) -> BTreeMap<PathBuf, BTreeSet<String>> {
        let mut files: BTreeMap<PathBuf, BTreeSet<String>> = BTreeMap::new();
        for (slot, pass) in self.slots.iter().zip(&self.built.passes) {
            for file in &slot.files {
                files.entry(file.clone()).or_default().insert(pass.name.clone());
            }
        }
        files
    }

    /// The file pass `name`'s shader was composed from (not its imports),
    /// where it is a file on disk.
    pub(crate) fn shader_root(&self, name: &str) -> Option<&Path> {
        self.slots[self.index_of(name)?].files.first().map(PathBuf::as_path)
    }

    /// The texture of pass `name`, where the plan gave it one.
    pub fn texture(&self, name: &str) -> Option<&wgpu::Texture> {
        self.slots[self.index_of(name)?].target.as_ref().map(|target| &target.texture)
    }

    /// The format pass `name` is drawn through, where the plan gave it a
    /// texture: its texture's own, or `rgba8unorm` for a pass stored as the
    /// site's canvas (an `rgba8unorm-srgb` texture whose codes the shader writes).
    pub fn drawn_format(&self, name: &str) -> Option<wgpu::TextureFormat> {
        self.slots[self.index_of(name)?].target.as_ref().map(|target| target.drawn_format)
    }

    /// Which tiles of pass `name` are live, where it is drawn on live tiles:
    /// what its mask drew in the last frame (or would have, drawn whole).
    pub fn live_tiles(&self, gpu: &GpuContext, name: &str) -> Result<Option<LiveTileMap>, GraphError> {
        let index = self.index_of(name).ok_or_else(|| self.unknown_pass(name))?;
        let Some(PassWork::Filter(filter)) = &self.slots[index].work else { return Ok(None) };
        let Some(mask) = &filter.tiles else { return Ok(None) };
        let census = self.built.passes[index].live_tiles.as_ref().and_then(|tiles| self.census_of(tiles));
        census.map(|census| mask.map(gpu, census)).transpose()
    }

    /// The census of the pass `tiles` are of, where it has one.
    pub(super) fn census_of(&self, tiles: &LiveTiles) -> Option<&TileCensus> {
        self.slots[self.index_of(&tiles.of)?].census.as_ref()
    }

    /// Reads the texture of pass `name` back to the CPU.
    pub fn read(&self, gpu: &GpuContext, name: &str) -> Result<TextureData, GraphError> {
        let texture = self
            .texture(name)
            .ok_or_else(|| GraphError::pass(name, "it has no texture in this plan (culled, disabled or unknown)"))?;
        Ok(read_texture(gpu, texture)?)
    }
}
