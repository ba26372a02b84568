//! What a pass does each frame, by kind, and building it from its
//! description: a given texture (nothing to run), a scene, filter or compute
//! pass. A new pass kind is a new variant here, its own file beside
//! `scene_pass.rs`, `filter_pass.rs` and `compute_pass.rs`, and its arm where
//! the renderer records.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use super::GraphError;
use super::compute_pass::ComputePass;
use super::filter_pass::FilterPass;
use super::live_tiles::{LiveTilesPipelines, TileCensus};
use super::scene_pass::ScenePass;
use super::schedule::WorkKind;
use super::shared::SharedLayouts;
use super::target::Target;
use super::uniforms::PassUniforms;
use crate::gpu::GpuContext;
use crate::preset::{PassDesc, PassKind, PassShader};
use crate::shader::{
    ChannelDimension, CheckedShader, Diagnostic, DriverLanguage, InterfaceInfo, Language, ParamLayout, ParamValue,
    PassInterface, can_discard, check_driver_writer, check_shader, load_pass_shader,
};

/// What a pass does each frame.
pub(super) enum PassWork {
    /// Its texture came from a file; nothing to run.
    Source,
    Scene(Box<ScenePass>),
    Filter(Box<FilterPass>),
    Compute(Box<ComputePass>),
}

/// A checked shader and its wgpu module.
pub(super) struct CompiledShader {
    pub module: wgpu::ShaderModule,
    /// What the checks found; its naga module has gone to wgpu.
    pub checked: CheckedShader,
    /// Whether it can discard a fragment.
    pub discards: bool,
    /// Its `fs_main` marks the tiles it gives colour (`mark_tiles`): the
    /// census of its tiles is taken as it draws.
    pub marks_tiles: bool,
}

/// What building one pass's work takes besides its shader.
pub(super) struct PassBuild<'a> {
    pub gpu: &'a GpuContext,
    pub shared: &'a SharedLayouts,
    pub name: &'a str,
    pub values: &'a BTreeMap<String, ParamValue>,
    pub target: &'a Target,
    /// How each input is sampled.
    pub samplers: &'a [crate::preset::InputSampler],
    /// Whether a discarded fragment leaves the texel as the last frame did
    /// (a Shadertoy pass, as on the site, or a shader that says
    /// `// @keeps_discarded_texels`).
    pub keeps_discarded_texels: bool,
    /// A Cubemap pass: it draws its cube's faces into their cells of its cross.
    pub draws_faces: bool,
    /// Where it is drawn on live tiles (`live_tiles`): the census of the
    /// pass they are of, and how far on it the pass reads.
    pub tiles: Option<TilesOf<'a>>,
    /// Where other passes are drawn on the live tiles of this one: its census.
    pub census: Option<(&'a LiveTilesPipelines, &'a TileCensus)>,
}

/// What a pass drawn on live tiles is built with.
#[derive(Clone, Copy)]
pub(super) struct TilesOf<'a> {
    pub pipelines: &'a LiveTilesPipelines,
    pub census: &'a TileCensus,
    pub reach: [f32; 2],
}

impl PassBuild<'_> {
    /// The pass's uniforms for the reflected `layout`, holding its values.
    pub fn uniforms(&self, layout: ParamLayout) -> Result<PassUniforms, GraphError> {
        PassUniforms::new(self.gpu, self.shared, self.name, layout, self.values)
    }
}

/// A pass's work, built, and the shader files it was built from.
pub(super) struct BuiltWork {
    pub work: PassWork,
    pub files: Vec<PathBuf>,
}

impl PassWork {
    /// Builds `pass`'s work from its shader as it is now (with the preset's
    /// Common code `common`, for a Shadertoy pass), writing `target` and
    /// reading `inputs` (in binding order). Paths resolve against `base_dir`.
    pub fn build(
        gpu: &GpuContext,
        shared: &SharedLayouts,
        (pass, common): (&PassDesc, Option<&str>),
        base_dir: &Path,
        (target, inputs): (&Target, &[&Target]),
        (tiles, census): (Option<TilesOf<'_>>, Option<(&LiveTilesPipelines, &TileCensus)>),
    ) -> Result<BuiltWork, GraphError> {
        let name = pass.name.as_str();
        let Some(shader) = pass.shader()? else {
            return Ok(BuiltWork { work: PassWork::Source, files: Vec::new() });
        };
        let interface = shader.interface;
        // A filter whose tiles are censused marks them itself where it can.
        let marks =
            census.filter(|_| matches!(interface, PassInterface::Filter { .. })).map(|(_, census)| census.width());
        let compiled = compile(gpu, pass, (shader, common), base_dir, marks)?;
        let files = compiled.checked.files.clone();
        check_input_shapes(pass, &compiled.checked.info, inputs)?;
        let shadertoy = matches!(shader.language, Language::Shadertoy(_));
        let draws_faces = matches!(pass.kind(), Ok(PassKind::Cubemap(_)));
        let keeps_discarded_texels = (shadertoy || compiled.checked.traits.keeps_discarded_texels) && compiled.discards;
        let build = PassBuild {
            gpu,
            shared,
            name,
            values: &pass.params,
            target,
            samplers: &pass.samplers,
            keeps_discarded_texels,
            draws_faces,
            tiles,
            census,
        };
        let tiled_filter = matches!(interface, PassInterface::Filter { .. })
            && !draws_faces
            && compiled.checked.traits.zero_preserving;
        if tiles.is_some() && !tiled_filter {
            return Err(GraphError::pass(
                name,
                "live_tiles is for a zero-preserving filter (its shader says // @zero_preserving): \
                 only there is a texel far from any colour known to be zero",
            ));
        }
        let work = match interface {
            PassInterface::Scene => PassWork::Scene(Box::new(ScenePass::new(&build, compiled)?)),
            PassInterface::Filter { .. } => PassWork::Filter(Box::new(FilterPass::new(&build, compiled, inputs)?)),
            PassInterface::Compute { .. } => PassWork::Compute(Box::new(ComputePass::new(&build, compiled, inputs)?)),
        };
        Ok(BuiltWork { work, files })
    }

    /// The pass's uniforms, where it runs a shader.
    pub fn uniforms(&self) -> Option<&PassUniforms> {
        match self {
            PassWork::Source => None,
            PassWork::Scene(scene) => Some(&scene.uniforms),
            PassWork::Filter(filter) => Some(&filter.uniforms),
            PassWork::Compute(compute) => Some(&compute.uniforms),
        }
    }

    /// Whether what it leaves in a texel it discards is the last frame's
    /// (its target then starts each frame as the last one left it).
    pub(crate) fn keeps_discarded_texels(&self) -> bool {
        matches!(self, PassWork::Filter(filter) if filter.keeps_discarded_texels)
    }

    /// A compute pass's workgroup size.
    pub fn workgroup_size(&self) -> Option<[u32; 3]> {
        match self {
            PassWork::Compute(compute) => Some(compute.workgroup_size),
            _ => None,
        }
    }

    /// Whether all-zero inputs give it an all-zero output (a filter or compute
    /// pass whose shader says `// @zero_preserving`).
    pub fn zero_preserving(&self) -> bool {
        match self {
            PassWork::Filter(filter) => filter.traits.zero_preserving,
            PassWork::Compute(compute) => compute.traits.zero_preserving,
            PassWork::Source | PassWork::Scene(_) => false,
        }
    }

    /// Its kind, as scheduling sees it.
    pub fn kind(&self) -> WorkKind {
        match self {
            PassWork::Source => WorkKind::Source,
            PassWork::Scene(_) => WorkKind::Scene,
            // A compute pass is scheduled as a filter is: it runs when its inputs or values change.
            PassWork::Filter(_) | PassWork::Compute(_) => WorkKind::Filter,
        }
    }
}

/// Each input of `pass` where its shader samples it as its texture is
/// shaped (2D, a cube, a volume), else what differs and how to mend it.
fn check_input_shapes(pass: &PassDesc, info: &InterfaceInfo, inputs: &[&Target]) -> Result<(), GraphError> {
    let shape = |dimension: ChannelDimension| match dimension {
        ChannelDimension::D2 => "a 2D texture",
        ChannelDimension::Cube => "a cube",
        ChannelDimension::D3 => "a volume",
    };
    for (k, (input, target)) in pass.inputs.iter().zip(inputs).enumerate() {
        let held = target.dimension();
        let Some(sampled) = info.input_dimension(k).filter(|&sampled| sampled != held) else { continue };
        let mend = match pass.shader() {
            Ok(Some(PassShader { language: Language::Shadertoy(_), .. })) => {
                format!("give the pass channel_dimensions with {held:?} for channel {k}")
            }
            _ => "declare its binding as the texture it is (texture_2d, texture_cube, texture_3d)".to_string(),
        };
        return Err(GraphError::pass(
            &pass.name,
            format!("it samples input {k} ({input}) as {}, and {input} is {}: {mend}", shape(sampled), shape(held)),
        ));
    }
    Ok(())
}

/// The language the adapter's backend hands its driver.
fn driver_language(gpu: &GpuContext) -> DriverLanguage {
    match gpu.adapter.get_info().backend {
        wgpu::Backend::Vulkan => DriverLanguage::SpirV,
        wgpu::Backend::Gl => DriverLanguage::Glsl,
        _ => DriverLanguage::NotChecked,
    }
}

/// Loads, checks and compiles `shader` for pass `pass` (with its GLSL
/// vertex shader, the preset's Common code `common` and its colour encoding).
fn compile(
    gpu: &GpuContext,
    pass: &PassDesc,
    (shader, common): (PassShader<'_>, Option<&str>),
    base_dir: &Path,
    marks: Option<u32>,
) -> Result<CompiledShader, GraphError> {
    let source = load_pass_shader((shader.file, shader.language), pass.vertex.as_deref(), common, base_dir)
        .map_err(|error| GraphError::Source { pass: pass.name.clone(), error })?;
    let pass = pass.name.as_str();
    let mut checked = check_shader(&source, shader.interface)
        .map_err(|diagnostic| GraphError::Shader { pass: pass.to_string(), diagnostic: Box::new(diagnostic) })?;
    // The writer wgpu's backend will run, first here where its panic is an error.
    check_driver_writer(&checked.module, &checked.module_info, driver_language(gpu)).map_err(|message| {
        let diagnostic = Box::new(Diagnostic::at(&checked.name, "", None, message));
        GraphError::Shader { pass: pass.to_string(), diagnostic }
    })?;
    let discards = can_discard(&checked.module);
    let mut module = std::mem::take(&mut checked.module);
    // What the imports brought and the pass does not use is not compiled:
    // llvmpipe's cold compile grows with the module, and reloads pay it.
    naga::compact::compact(&mut module, naga::compact::KeepUnused::No);
    let marks_tiles = marks.is_some_and(|width| crate::shader::mark_tiles(&mut module, "fs_main", width));
    // Its short loops marked for the driver to unroll, where the device takes SPIR-V as written.
    let written = if gpu.takes_written_spirv() {
        crate::shader::driver_spirv(&module).map_err(|message| {
            let diagnostic = Box::new(Diagnostic::at(&checked.name, "", None, message));
            GraphError::Shader { pass: pass.to_string(), diagnostic }
        })?
    } else {
        None
    };
    // naga has checked it already; the scope catches whatever wgpu still refuses.
    let module = gpu.scoped(&format!("compiling {} for pass {pass}", checked.name), |device| match written {
        Some(words) => {
            let entry_points = module
                .entry_points
                .iter()
                .map(|entry| {
                    let [x, y, z] = entry.workgroup_size;
                    wgpu::PassthroughShaderEntryPoint { name: entry.name.clone().into(), workgroup_size: (x, y, z) }
                })
                .collect();
            let descriptor = wgpu::ShaderModuleDescriptorPassthrough {
                label: Some(&checked.name),
                entry_points,
                spirv: Some(std::borrow::Cow::Owned(words)),
                ..Default::default()
            };
            // SAFETY: the words are naga's SPIR-V writer's, from a module naga validated, with the
            // options wgpu's Vulkan backend gives it (bounds clamped, loops bounded); the one change,
            // a loop-control hint, does not change what the module computes.
            unsafe { device.create_shader_module_passthrough(descriptor) }
        }
        None => device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some(&checked.name),
            source: wgpu::ShaderSource::Naga(std::borrow::Cow::Owned(module)),
        }),
    })?;
    Ok(CompiledShader { module, checked, discards, marks_tiles })
}
