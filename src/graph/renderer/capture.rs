//! What one filter, compute or scene pass read when it last ran, for a debugger or a reference to
//! replay it on the CPU: its `Frame` and `Params` as written, its input
//! textures read back, and which sampler each was bound with.

use super::Renderer;
use crate::gpu::{GpuContext, TextureData, read_texture};
use crate::graph::work::PassWork;
use crate::graph::{FrameUniform, GraphError, ramp_values};
use crate::preset::{InputSampler, SamplerFilter, input_pass};
use crate::shader::{ChannelDimension, Language, PassInterface};

/// A filter or compute pass's inputs as the GPU saw them.
#[derive(Clone, Debug)]
pub struct PassCapture {
    /// Its shader, as the preset names it, and the language its kind says.
    pub shader: String,
    pub language: Language,
    /// Its GLSL vertex shader, where the preset names one.
    pub vertex: Option<String>,
    /// The Common code it is composed with (a Shadertoy pass's).
    pub common: Option<String>,
    /// A compute pass.
    pub compute: bool,
    /// A scene pass (it draws the preset's model; neither is a filter).
    pub scene: bool,
    /// A scene pass that draws its outline (`vs_outline`/`fs_outline`) too.
    pub outline: bool,
    /// For a scene pass drawing an outline, which draw shows at each texel,
    /// row-major: 1 the outline, 2 the surface, 0 the background.
    pub shown: Option<Vec<u8>>,
    /// The colour a scene pass clears its texture to.
    pub background: [f32; 4],
    pub frame: FrameUniform,
    /// Its `Params` as packed into its uniform buffer.
    pub params: Vec<u8>,
    /// Each input as the pass sampled it.
    pub inputs: Vec<CapturedInput>,
    /// The pass's own size.
    pub size: (u32, u32),
    /// Its texture is the site's canvas (`Target::canvas`): it stores the
    /// colour written as 8-bit sRGB codes, read back decoded.
    pub canvas: bool,
}

/// One input of a captured pass.
#[derive(Clone, Debug)]
pub struct CapturedInput {
    /// Its texels at level 0: a 2D texture's, a cube's cross of its faces,
    /// a volume's slices one below another.
    pub data: TextureData,
    /// How it was sampled (linear only where its format filters here).
    pub sampler: InputSampler,
    /// Its mip levels.
    pub levels: u32,
    /// How it was sampled: 2D, a cube, a volume.
    pub shape: ChannelDimension,
    /// A volume's depth (1 for a 2D texture or a cube).
    pub depth: u32,
}

impl Renderer {
    /// The inputs of filter or compute pass `name` as its last run read them.
    pub fn capture(&self, gpu: &GpuContext, name: &str) -> Result<PassCapture, GraphError> {
        let index = self.index_of(name).ok_or_else(|| self.unknown_pass(name))?;
        let pass = &self.built.passes[index];
        let Some(shader) = pass.shader()? else { return Err(GraphError::pass(name, "it runs no shader")) };
        let compute = matches!(shader.interface, PassInterface::Compute { .. });
        let scene = shader.interface == PassInterface::Scene;
        let target = self.slots[index]
            .target
            .as_ref()
            .ok_or_else(|| GraphError::pass(name, "it has no texture in this plan (culled, disabled or bypassed)"))?;
        let uniforms = self.slots[index]
            .work
            .as_ref()
            .and_then(|work| work.uniforms())
            .ok_or_else(|| GraphError::pass(name, "it was not built"))?;
        let params =
            uniforms.layout.pack(&pass.params).map_err(|error| GraphError::Param { pass: name.to_string(), error })?;
        let mut inputs = Vec::new();
        for (k, (input, &source)) in pass.inputs.iter().zip(&self.inputs[index]).enumerate() {
            if input_pass(input).1 {
                return Err(GraphError::pass(name, format!("the debugger does not replay a previous frame ({input})")));
            }
            let bound = self.slots[source]
                .target
                .as_ref()
                .ok_or_else(|| GraphError::UnknownInput { pass: name.to_string(), input: input.clone() })?;
            let mut sampler = pass.sampler_of(k);
            if !self.shared.filterable(bound.format) {
                sampler.filter = SamplerFilter::Nearest;
            }
            // A cube's picture is the cross of its faces; a volume's texels are its file's. The levels are theirs.
            let levels = bound.sampled.as_ref().map_or(&bound.texture, |sampled| &sampled.texture).mip_level_count();
            let shape = bound.dimension();
            let (data, depth) = match (&self.slots[source].volume, shape) {
                (Some(volume), ChannelDimension::D3) => {
                    let [width, height, depth] = volume.size;
                    (TextureData { width, height: height * depth, texels: volume.texels.clone() }, depth)
                }
                _ => (read_texture(gpu, &bound.texture)?, 1),
            };
            inputs.push(CapturedInput { data, sampler, levels, shape, depth });
        }
        // A scene pass's own resource: the ramp it generates, sampled nearest.
        if let Some(PassWork::Scene(work)) = &self.slots[index].work
            && work.reads_ramp()
            && let Some(levels) = uniforms.layout.ramp_levels(&pass.params)
        {
            let values = ramp_values(levels);
            let texels = values.iter().map(|&v| [v as f32, v as f32, v as f32, 1.0]).collect();
            let nearest = InputSampler { filter: SamplerFilter::Nearest, ..InputSampler::default() };
            let data = TextureData { width: values.len() as u32, height: 1, texels };
            inputs.push(CapturedInput { data, sampler: nearest, levels: 1, shape: ChannelDimension::D2, depth: 1 });
        }
        let frame = self.frame_uniform(target.size).with_media(self.media_of(index, self.moment.time));
        let outline = matches!(&self.slots[index].work, Some(PassWork::Scene(work)) if work.has_outline())
            && !uniforms.layout.outline_skipped(&pass.params);
        let shown = match (&self.slots[index].work, &self.mesh) {
            (Some(PassWork::Scene(work)), Some(mesh)) if outline => {
                let off = uniforms.layout.switched_off(&pass.params);
                Some(work.visibility(gpu, target, mesh, outline, &off)?)
            }
            _ => None,
        };
        let background = self.built.scene.background;
        let size = target.size;
        Ok(PassCapture {
            shader: shader.file.to_string(),
            language: shader.language,
            vertex: pass.vertex.clone(),
            common: self.built.common_of(pass).map(str::to_string),
            compute,
            scene,
            outline,
            shown,
            background,
            frame,
            params,
            inputs,
            size,
            canvas: target.drawn_format != target.format,
        })
    }
}
