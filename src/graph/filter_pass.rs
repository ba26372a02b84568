//! A filter pass: the engine's full-screen triangle and a filter shader's
//! `fs_main` over the pass's inputs, each bound at group 2 as a texture
//! (binding 2k) and a sampler (2k + 1). A Cubemap pass is one too, drawn
//! over each face's cell of its cross alone, and its cells then copied into
//! the cube its readers sample. A pass on live tiles draws its tiles' mask
//! first and its triangle through it (`live_tiles.rs`).

use super::GraphError;
use super::live_tiles::{TileMask, mask_test};
use super::rows::TargetBand;
use super::shared::{begin_band_pass, inputs_group, masked_fullscreen_pipeline};
use super::target::Target;
use super::uniforms::PassUniforms;
use super::work::{CompiledShader, PassBuild};
use crate::shader::ShaderTraits;
use crate::shader::cube_faces::FACE_CELLS;

pub(super) struct FilterPass {
    /// Its pipeline: through its tiles' mask, where it has one.
    pipeline: wgpu::RenderPipeline,
    /// Where it has a mask, the pipeline that draws it whole (`TileMask::masks_this_frame`).
    unmasked: Option<wgpu::RenderPipeline>,
    inputs_group: wgpu::BindGroup,
    pub uniforms: PassUniforms,
    /// What the shader declares about itself (`// @zero_preserving`).
    pub traits: ShaderTraits,
    /// Whether a texel whose fragment is discarded keeps what the last frame
    /// left there (a Shadertoy pass: the site never clears a buffer, and
    /// shaders that `discard` all but their state texels count on it) rather
    /// than transparent black.
    pub keeps_discarded_texels: bool,
    /// Whether the shader writes every texel of its band: it cannot
    /// `discard`, and the full-screen triangle, unblended, covers the band.
    /// Its target is then not cleared first: a clear would be overwritten
    /// texel for texel, and on a software rasterizer it is not free (an
    /// rgba32float clear at 1280×720 cost about as much as the draw, 10 ms of
    /// 21, on llvmpipe: `render --json`, #42).
    writes_every_texel: bool,
    /// A Cubemap pass: it draws the six faces' cells of its cross.
    draws_faces: bool,
    /// The mask of its live tiles, where it is drawn on them alone.
    pub tiles: Option<TileMask>,
    /// The table its `fs_main` marks its coloured tiles in, where other
    /// passes are drawn on the live tiles of it and it marks them itself.
    marks: Option<wgpu::BindGroup>,
    label: String,
}

impl FilterPass {
    /// Whether its `fs_main` marks its coloured tiles as it draws.
    pub fn marks_tiles(&self) -> bool {
        self.marks.is_some()
    }

    /// Builds the pass over `inputs` (in binding order).
    pub fn new(build: &PassBuild, shader: CompiledShader, inputs: &[&Target]) -> Result<Self, GraphError> {
        let PassBuild { gpu, shared, name: pass, target, keeps_discarded_texels, draws_faces, tiles, census, .. } =
            *build;
        let CompiledShader { module, checked, discards, marks_tiles } = shader;
        let marks = census.filter(|_| marks_tiles);
        let uniforms = build.uniforms(checked.layout)?;
        let traits = checked.traits;
        let tiles = match tiles {
            Some(of) => Some(of.pipelines.mask(gpu, pass, target, of.census, of.reach)?),
            None => None,
        };
        let depth = tiles.as_ref().map(|_| mask_test());
        Ok(gpu.scoped(&format!("creating the pipeline of pass {pass}"), |device| {
            let (inputs_layout, inputs_group) = inputs_group(device, shared, inputs, build.samplers);
            let marks_layout = marks.map(|(pipelines, _)| &pipelines.marks_layout);
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(pass),
                bind_group_layouts: &[Some(&shared.uniform), Some(&shared.uniform), Some(&inputs_layout), marks_layout],
                immediate_size: 0,
            });
            let shaders = (&shared.fullscreen, &module);
            let pipeline = masked_fullscreen_pipeline(device, pass, &layout, shaders, target.drawn_format, depth);
            let unmasked = tiles
                .as_ref()
                .map(|_| masked_fullscreen_pipeline(device, pass, &layout, shaders, target.drawn_format, None));
            FilterPass {
                pipeline,
                unmasked,
                inputs_group,
                uniforms,
                traits,
                keeps_discarded_texels,
                // A cross's cells without a face are never drawn: they stay as cleared.
                writes_every_texel: !discards && !draws_faces,
                draws_faces,
                tiles,
                marks: marks.map(|(_, census)| census.marks_group.clone()),
                label: pass.to_string(),
            }
        })?)
    }

    /// Records the pass over the band's rows of its target; returns the draws recorded.
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        band: TargetBand<'_>,
        timestamp_writes: Option<wgpu::RenderPassTimestampWrites<'_>>,
    ) -> u32 {
        // A texel a shader discards is transparent black, unless the pass
        // keeps what the last frame left (Shadertoy's); one that cannot
        // discard overwrites every texel, so what was there does not matter
        // — except on live tiles, where the texels off them are the clear's.
        let mask = self.tiles.as_ref().filter(|tiles| tiles.masks_this_frame());
        let keeps = self.keeps_discarded_texels || (self.writes_every_texel && mask.is_none());
        let load = if keeps { wgpu::LoadOp::Load } else { wgpu::LoadOp::Clear(wgpu::Color::TRANSPARENT) };
        let mut render_pass =
            begin_band_pass(encoder, &self.label, band, load, mask.map(|mask| &mask.depth), timestamp_writes);
        if let Some(mask) = mask {
            mask.draw(&mut render_pass);
        }
        let pipeline = match (mask, &self.unmasked) {
            (None, Some(unmasked)) => unmasked,
            _ => &self.pipeline,
        };
        self.uniforms.bind(&mut render_pass);
        render_pass.set_bind_group(2, &self.inputs_group, &[]);
        if let Some(marks) = &self.marks {
            render_pass.set_bind_group(crate::shader::TILE_MARKS_GROUP, marks, &[]);
        }
        render_pass.set_pipeline(pipeline);
        if !self.draws_faces {
            render_pass.draw(0..3, 0..1);
            return 1 + u32::from(mask.is_some());
        }
        let face = band.target.size.0 / crate::shader::cube_faces::CROSS_CELLS.0;
        let mut draws = 0;
        for &(column, row) in &FACE_CELLS {
            let (top, bottom) = (band.rows.0.start.max(row * face), band.rows.0.end.min((row + 1) * face));
            if top < bottom {
                render_pass.set_scissor_rect(column * face, top, face, bottom - top);
                render_pass.draw(0..3, 0..1);
                draws += 1;
            }
        }
        drop(render_pass);
        band.target.record_cross_to_cube(encoder, &band.rows.0);
        draws
    }
}
