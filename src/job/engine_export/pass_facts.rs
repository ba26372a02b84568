//! What the export knows of a pass, gathered once from the renderer that
//! rendered it and its checked shader: how it runs, its target, its inputs
//! and their samplers. The header of each file (`header.rs`) says it in
//! words, `params.json` (`params_file.rs`) as data for a host.

use crate::graph::Renderer;
use crate::preset::{InputSampler, PassDesc, Preset, input_pass};
use crate::shader::{CheckedShader, Language};

/// What the export knows of one pass (or of the engine's full-screen stage).
pub(super) struct PassFacts {
    /// The pass's name; empty for the engine's full-screen stage.
    pub pass: String,
    pub preset: String,
    /// The file and its language, as the preset names them.
    pub source: String,
    pub run: Run,
    /// Its texture's size and format.
    pub target: Option<((u32, u32), String)>,
    /// The format it is drawn through, where that is not its texture's:
    /// `rgba8unorm` for a pass stored as the site's canvas.
    pub drawn_through: Option<String>,
    pub inputs: Vec<InputFacts>,
    /// Where the pass reads a ramp, its width.
    pub ramp_levels: Option<f64>,
    pub keeps_discarded_texels: bool,
    pub zero_preserving: bool,
}

/// How a pass runs.
pub(super) enum Run {
    /// `outline`: the outline is drawn (the shader has one and its parameter does not skip it).
    Scene {
        outline: bool,
    },
    Filter,
    Compute {
        workgroup: [u32; 3],
    },
    /// The engine's full-screen vertex stage.
    Fullscreen,
}

/// One input of a pass, in binding order.
pub(super) struct InputFacts {
    /// The pass whose texture it is.
    pub name: String,
    /// `NAME@prev`: that texture as the previous frame left it.
    pub previous_frame: bool,
    pub sampler: InputSampler,
    pub texture: Option<((u32, u32), String)>,
}

fn format_name(format: wgpu::TextureFormat) -> String {
    format!("{format:?}").to_lowercase()
}

fn texture_facts(renderer: &Renderer, name: &str) -> Option<((u32, u32), String)> {
    let texture = renderer.texture(name)?;
    Some(((texture.width(), texture.height()), format_name(texture.format())))
}

fn drawn_through(renderer: &Renderer, name: &str) -> Option<String> {
    let (stored, drawn) = (renderer.texture(name)?.format(), renderer.drawn_format(name)?);
    (drawn != stored).then(|| format_name(drawn))
}

impl PassFacts {
    pub fn of(renderer: &Renderer, pass: &PassDesc, checked: &CheckedShader) -> Self {
        let shader = pass.shader().ok().flatten();
        let shadertoy = matches!(shader.as_ref().map(|shader| shader.language), Some(Language::Shadertoy(_)));
        let run = match shader.as_ref().map(|shader| shader.interface) {
            Some(crate::shader::PassInterface::Scene) => {
                Run::Scene { outline: checked.info.has_outline && !checked.layout.outline_skipped(&pass.params) }
            }
            Some(crate::shader::PassInterface::Compute { .. }) => {
                Run::Compute { workgroup: checked.info.workgroup_size.unwrap_or([1, 1, 1]) }
            }
            _ => Run::Filter,
        };
        let inputs = pass
            .inputs
            .iter()
            .enumerate()
            .map(|(k, input)| {
                let (name, previous_frame) = input_pass(input);
                let texture = texture_facts(renderer, name);
                let sampler = pass.samplers.get(k).copied().unwrap_or_default();
                InputFacts { name: name.to_string(), previous_frame, sampler, texture }
            })
            .collect();
        let mut vertex =
            pass.vertex.as_deref().map(|vertex| format!(" with its vertex stage {vertex}")).unwrap_or_default();
        if let Some(common) = renderer.built().common_of(pass) {
            vertex = format!(" with the Common code {common}");
        }
        Self {
            pass: pass.name.clone(),
            preset: renderer.built().name.clone(),
            source: match &shader {
                Some(shader) => format!("{} ({}){vertex}", shader.file, language_name(shader.language)),
                None => checked.name.clone(),
            },
            run,
            target: texture_facts(renderer, &pass.name),
            drawn_through: drawn_through(renderer, &pass.name),
            inputs,
            ramp_levels: checked.layout.ramp_levels(&pass.params),
            keeps_discarded_texels: shadertoy || checked.traits.keeps_discarded_texels,
            zero_preserving: checked.traits.zero_preserving,
        }
    }

    /// The engine's full-screen vertex stage, shared by every filter pass of `preset`.
    pub fn fullscreen(preset: &Preset) -> Self {
        Self {
            // No pass has an empty name (the preset loader refuses one): the
            // stage's files are never taken for a pass's, whatever the passes are called.
            pass: String::new(),
            preset: preset.name.clone(),
            source: "shaderlab's fullscreen.wgsl (WGSL)".to_string(),
            run: Run::Fullscreen,
            target: None,
            drawn_through: None,
            inputs: Vec::new(),
            ramp_levels: None,
            keeps_discarded_texels: false,
            zero_preserving: false,
        }
    }
}

fn language_name(language: Language) -> &'static str {
    match language {
        Language::Wgsl => "WGSL",
        Language::Glsl => "GLSL 4.50",
        Language::LegacyGlsl => "GLSL 1.10/1.20, translated by shaderlab",
        Language::Shadertoy(_) => "Shadertoy GLSL, wrapped by shaderlab as the site runs it",
    }
}
