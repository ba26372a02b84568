//! The header every exported shader file opens with (a file beside a
//! SPIR-V binary): which pass and source it came from, its entry points,
//! how the pass runs, and each binding — its slot in that language
//! (`shader::slot`), and what the engine fills it with — so that a host
//! can run it without shaderlab.

use super::pass_facts::{PassFacts, Run};
use crate::graph::ramp_values;
use crate::preset::{InputSampler, SamplerFilter, SamplerWrap};
use crate::shader::{
    CheckedShader, Resource, ResourceRole, TargetLanguage, WrittenFile, engine_frame, resources_of, slot,
};

/// The header's lines, without comment marks.
pub(super) fn header_lines(
    facts: &PassFacts,
    checked: &CheckedShader,
    (language, fullscreen): (TargetLanguage, Option<&str>),
    file: &WrittenFile,
) -> Vec<String> {
    let mut lines = vec![
        match facts.run {
            Run::Fullscreen => format!(
                "The full-screen vertex stage of the filter passes of preset \"{}\", in {}.",
                facts.preset,
                language.title()
            ),
            _ => format!("Pass `{}` of preset \"{}\", in {}.", facts.pass, facts.preset, language.title()),
        },
        format!(
            "Exported by shaderlab {} from {}, through naga's {} writer.",
            env!("CARGO_PKG_VERSION"),
            facts.source,
            language.title()
        ),
    ];
    let entries: Vec<String> =
        file.entry_points.iter().map(|(stage, name)| format!("{name} ({})", stage_name(*stage))).collect();
    lines.push(format!("Entry points: {}.", entries.join(", ")));
    if language == TargetLanguage::Glsl {
        lines.push("(GLSL names every entry point `main`: the one this file holds is named above.)".to_string());
    }
    lines.push(String::new());
    lines.extend(run_lines(facts, (language, fullscreen)));
    lines.push(String::new());
    let resources = resources_of(&checked.module);
    if resources.is_empty() {
        lines.push("Bindings: none.".to_string());
    } else {
        lines.push(format!("Bindings ({}):", slot_words(language)));
        for resource in &resources {
            lines.push(format!(
                "  {:<28} {:<20} {}",
                slot_text(language, resource),
                resource.name,
                what_fills(facts, checked, resource)
            ));
        }
    }
    if !file.notes.is_empty() {
        lines.push(String::new());
        lines.extend(file.notes.iter().cloned());
    }
    if language == TargetLanguage::Wgsl && (facts.keeps_discarded_texels || facts.zero_preserving) {
        lines.push(String::new());
        lines.push("What shaderlab reads of this file (docs/languages/wgsl.md):".to_string());
        if facts.keeps_discarded_texels {
            lines.push(
                "@keeps_discarded_texels: a discarded fragment leaves the texel the last frame left.".to_string(),
            );
        }
        if facts.zero_preserving {
            lines.push("@zero_preserving: all-zero inputs give an all-zero output.".to_string());
        }
    }
    lines
}

fn stage_name(stage: naga::ShaderStage) -> &'static str {
    match stage {
        naga::ShaderStage::Vertex => "vertex",
        naga::ShaderStage::Compute => "compute",
        _ => "fragment",
    }
}

fn size_text(texture: &Option<((u32, u32), String)>) -> String {
    match texture {
        Some(((width, height), format)) => format!("{width}×{height} {format}"),
        None => "a texture".to_string(),
    }
}

/// How the pass runs, `fullscreen` the file the full-screen vertex stage was
/// written to in this language.
fn run_lines(facts: &PassFacts, (language, fullscreen): (TargetLanguage, Option<&str>)) -> Vec<String> {
    let target = size_text(&facts.target);
    let fullscreen = fullscreen.unwrap_or("the engine's full-screen stage (not written in this language)");
    let mut lines = match facts.run {
        Run::Scene { outline } => {
            let mut lines = vec![
                format!("How it runs: draws the preset's model into its target ({target}) and a depth32float depth"),
                "buffer, both cleared first (colour to the scene's background, depth to 1); triangles".to_string(),
                "counter-clockwise in front, back faces culled, depth test less with writes. Vertex buffer:"
                    .to_string(),
                "position vec3<f32> at location 0, normal vec3<f32> at 1, uv vec2<f32> at 2, interleaved (32 bytes)."
                    .to_string(),
            ];
            if outline {
                lines.push(
                    "The outline first: vs_outline/fs_outline over the same mesh with front faces culled.".to_string(),
                );
            }
            lines
        }
        Run::Filter => {
            let mut lines = vec![
                format!("How it runs: one triangle covering its target ({target}), 3 vertices and no vertex buffer,"),
                format!("with vs_main of {fullscreen} as the vertex stage (uv at location 0), unblended."),
            ];
            if facts.keeps_discarded_texels {
                lines.push(
                    "Its target is not cleared between frames: a discarded fragment keeps the last frame's texel."
                        .to_string(),
                );
            }
            lines
        }
        Run::Compute { workgroup: [x, y, _] } => {
            let (width, height) = facts.target.as_ref().map_or((0, 0), |(size, _)| *size);
            vec![format!(
                "How it runs: cs_main dispatched in workgroups of {x}×{y} over its target ({target}): {}×{} workgroups.",
                width.div_ceil(x.max(1)),
                height.div_ceil(y.max(1))
            )]
        }
        Run::Fullscreen => vec![
            "How it runs: draw 3 vertices with no vertex buffer; it writes the clip position and, at location 0,"
                .to_string(),
            "uv: (0, 0) at the top-left texel's corner, (1, 1) at the bottom-right's, as textureSample reads it."
                .to_string(),
        ],
    };
    if let (Some(drawn), Some((_, stored))) = (&facts.drawn_through, &facts.target) {
        lines.push(format!(
            "Its {stored} texture is drawn through an {drawn} view: the colour written is kept as its 8-bit code, as"
        ));
        lines.push("the site's canvas keeps it, and every reader samples it decoded.".to_string());
    }
    let draws = matches!(facts.run, Run::Scene { .. } | Run::Fullscreen);
    if language == TargetLanguage::SpirV && draws {
        // wgpu-hal's Vulkan backend: naga writes wgpu's clip space (y up) unchanged.
        lines.push(
            "Its clip space is wgpu's, y up: draw with a negative-height viewport (as wgpu does on Vulkan), or the"
                .to_string(),
        );
        lines.push("picture comes out upside down.".to_string());
    }
    lines
}

fn slot_words(language: TargetLanguage) -> &'static str {
    match language {
        TargetLanguage::Wgsl => "group and binding",
        TargetLanguage::SpirV => "DescriptorSet and Binding decorations",
        TargetLanguage::Glsl => "OpenGL binding points: uniform blocks, texture units and image units counted apart",
        TargetLanguage::Msl => "Metal argument slots: buffers, textures and samplers counted apart",
        TargetLanguage::Hlsl => "registers and spaces; the space is the group",
    }
}

fn slot_text(language: TargetLanguage, resource: &Resource) -> String {
    let at = slot(language, resource);
    match language {
        TargetLanguage::Wgsl => format!("@group({}) @binding({})", at.space.unwrap_or(0), at.index),
        TargetLanguage::SpirV => format!("set {}, binding {}", at.space.unwrap_or(0), at.index),
        TargetLanguage::Glsl => format!("{} {}", at.kind, at.index),
        TargetLanguage::Msl => format!("[[{}({})]]", at.kind, at.index),
        TargetLanguage::Hlsl => match resource.role {
            ResourceRole::Sampler(_) => format!("sampler index {} of group {}", at.index, at.space.unwrap_or(0)),
            _ => format!("register({}{}, space{})", at.kind, at.index, at.space.unwrap_or(0)),
        },
    }
}

fn sampler_text(sampler: &InputSampler) -> String {
    let filter = match sampler.filter {
        SamplerFilter::Linear => "bilinear (nearest where the format does not filter)",
        SamplerFilter::Nearest => "nearest",
        SamplerFilter::Mipmap => "trilinear over the image's mip levels",
    };
    let wrap = match sampler.wrap {
        SamplerWrap::Clamp => "clamped to the edge",
        SamplerWrap::Repeat => "repeating",
    };
    format!("{filter}, {wrap}")
}

fn what_fills(facts: &PassFacts, checked: &CheckedShader, resource: &Resource) -> String {
    match resource.role {
        ResourceRole::Frame => format!(
            "the engine's Frame block ({} bytes): camera, light, material, resolution (this pass's size), \
             time, frame counter, pointer, date; each member's offset and value in params.json \"frame\"",
            engine_frame().size
        ),
        ResourceRole::Params => {
            let members: Vec<String> = checked
                .layout
                .params
                .iter()
                .map(|param| format!("{} {} at {}", param.name, param.ty, param.offset))
                .collect();
            format!(
                "the pass's Params block ({} bytes: {}); values in params.json under this pass",
                checked.layout.size,
                members.join(", ")
            )
        }
        ResourceRole::Texture(k) if matches!(facts.run, Run::Scene { .. }) => match facts.ramp_levels {
            Some(levels) => format!(
                "the ramp: an rgba8unorm texture {} texels wide and 1 high, texel i holding (i + 1) / {} \
                 in r, g and b as 8 bits hold it, 1 in a; its values in params.json \"ramp\"",
                ramp_values(levels).len(),
                ramp_values(levels).len()
            ),
            None => format!("texture {k}"),
        },
        ResourceRole::Texture(k) => match facts.inputs.get(k as usize) {
            Some(input) if input.previous_frame => format!(
                "pass `{}`'s texture as the previous frame left it ({}; zero on the first frame)",
                input.name,
                size_text(&input.texture)
            ),
            Some(input) => format!("pass `{}`'s texture ({})", input.name, size_text(&input.texture)),
            None => format!("input {k} (the pass has fewer: bind any texture)"),
        },
        ResourceRole::Sampler(_) if matches!(facts.run, Run::Scene { .. }) => {
            "the ramp's sampler: nearest, clamped to the edge".to_string()
        }
        ResourceRole::Sampler(k) => match facts.inputs.get(k as usize) {
            Some(input) => format!("the sampler of `{}`: {}", input.name, sampler_text(&input.sampler)),
            None => format!("sampler {k}"),
        },
        ResourceRole::Output => {
            format!("this pass's texture, written as a storage texture ({})", size_text(&facts.target))
        }
    }
}
