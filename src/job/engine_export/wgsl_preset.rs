//! `DIR/preset-wgsl.ron`: the exported preset's passes as plain WGSL, so a
//! Shadertoy or legacy GLSL shader becomes WGSL that still runs in
//! shaderlab (inspect, debug, bench) and outside it. Each pass becomes the
//! kind its interface is — a Shadertoy pass a filter pass whose file says
//! `// @keeps_discarded_texels`, a Cubemap pass a Cubemap pass of WGSL —
//! with its format written out, no Common or
//! vertex file (both are inside the module), and its values under the names
//! the WGSL writer gave the `Params` members.
//!
//! naga's WGSL writer drops doc comments, and a parameter's annotations live
//! there (`@default`, `@range`, `@ramp_levels`, …): `with_param_docs` puts
//! each `Params` member's comment back above it.

use std::collections::BTreeMap;
use std::path::Path;

use super::{EngineExport, EngineRefusal, JobError};
use crate::preset::{PassDesc, Preset, save_preset};
use crate::shader::{CheckedShader, PassInterface, TargetLanguage};

/// The name of the `Params` struct in written WGSL: the type of the uniform
/// at `@group(1) @binding(0)` (in code: the header's comments name it too).
fn params_type_name(text: &str) -> Option<String> {
    let mut at = 0;
    for line in text.split_inclusive('\n') {
        if line.starts_with("@group(1) @binding(0)") {
            break;
        }
        at += line.len();
    }
    let rest = text.get(at..).filter(|rest| !rest.is_empty())?;
    let declaration = &rest[rest.find("var<uniform>")?..];
    let declaration = &declaration[..declaration.find(';')?];
    Some(declaration.split_once(':')?.1.trim().to_string())
}

/// The byte ranges of the lines of `Params`' members in written WGSL, with
/// each member's name as written.
fn params_members(text: &str) -> Vec<(usize, String)> {
    let Some(type_name) = params_type_name(text) else {
        return Vec::new();
    };
    let opening = format!("struct {type_name} {{");
    let mut members = Vec::new();
    let mut inside = false;
    let mut at = 0;
    for line in text.split_inclusive('\n') {
        let trimmed = line.trim();
        if inside && trimmed == "}" {
            break;
        }
        // A member's line (not a doc comment's, which `with_param_docs` may have put there).
        if inside
            && !trimmed.starts_with("//")
            && let Some((name, _)) = trimmed.split_once(':')
        {
            members.push((at, name.trim().to_string()));
        }
        inside |= trimmed == opening;
        at += line.len();
    }
    members
}

/// The doc-comment lines of each `Params` member in `module`, in order.
fn params_docs(module: &naga::Module) -> Vec<Vec<String>> {
    let Some((_, global)) = module.global_variables.iter().find(|(_, global)| {
        global.space == naga::AddressSpace::Uniform
            && global.binding.is_some_and(|binding| binding.group == 1 && binding.binding == 0)
    }) else {
        return Vec::new();
    };
    let naga::TypeInner::Struct { members, .. } = &module.types[global.ty].inner else {
        return Vec::new();
    };
    (0..members.len())
        .map(|index| {
            module
                .doc_comments
                .as_ref()
                .and_then(|docs| docs.struct_members.get(&(global.ty, index)))
                .cloned()
                .unwrap_or_default()
        })
        .collect()
}

/// Written WGSL `text` of `module` with each `Params` member's doc comment
/// above it again.
pub(super) fn with_param_docs(text: &str, module: &naga::Module) -> String {
    let docs = params_docs(module);
    let mut out = String::with_capacity(text.len());
    let mut copied = 0;
    for ((at, _), lines) in params_members(text).into_iter().zip(&docs) {
        out.push_str(&text[copied..at]);
        copied = at;
        for line in lines {
            out.push_str("    /// ");
            out.push_str(line.trim_start_matches('/').trim());
            out.push('\n');
        }
    }
    out.push_str(&text[copied..]);
    out
}

/// Writes `DIR/preset-wgsl.ron` for `built` (the expanded preset), whose
/// passes with shaders are `written` (each with its checked shader and its
/// file name) and `unprepared` (none written), once every one of them has
/// its WGSL; else says which has not.
pub(super) fn write_wgsl_preset(
    built: &Preset,
    (written, unprepared): (&[(&PassDesc, &CheckedShader, &str)], &[String]),
    export: &mut EngineExport,
    dir: &Path,
) -> Result<(), JobError> {
    let mut preset = built.clone();
    preset.common = None;
    preset.name = format!("{} (as WGSL)", built.name);
    let mut missing = unprepared.to_vec();
    for (pass, checked, file_name) in written {
        let relative = format!("{}/{file_name}.wgsl", TargetLanguage::Wgsl.name());
        let is_written = export.files.iter().any(|file| file.path == relative && file.checked == "naga: valid");
        let text = std::fs::read_to_string(dir.join(&relative)).ok().filter(|_| is_written);
        let (Some(text), Some(desc)) = (text, preset.passes.iter_mut().find(|desc| desc.name == pass.name)) else {
            missing.push(pass.name.clone());
            continue;
        };
        let interface = pass.shader().ok().flatten().map(|shader| shader.interface);
        let written_names: Vec<String> = params_members(&text).into_iter().map(|(_, name)| name).collect();
        *desc = as_wgsl_pass(pass, interface, &relative, renamed(&checked.layout, &pass.params, &written_names));
    }
    if !missing.is_empty() {
        export.refused.push(EngineRefusal {
            pass: missing.join(", "),
            language: TargetLanguage::Wgsl.name(),
            reason: "preset-wgsl.ron is not written: these passes have no valid WGSL".to_string(),
        });
        return Ok(());
    }
    let path = dir.join("preset-wgsl.ron");
    save_preset(&preset, &path).map_err(|error| JobError::Io {
        path,
        action: "cannot write it",
        reason: error.to_string(),
    })
}

/// `values` under the names the writer gave `layout`'s members (the same
/// where it kept them, as it does unless a name is a WGSL keyword).
fn renamed(
    layout: &crate::shader::ParamLayout,
    values: &BTreeMap<String, crate::shader::ParamValue>,
    written_names: &[String],
) -> BTreeMap<String, crate::shader::ParamValue> {
    values
        .iter()
        .filter_map(|(name, value)| {
            let index = layout.params.iter().position(|param| &param.name == name)?;
            Some((written_names.get(index)?.clone(), value.clone()))
        })
        .collect()
}

/// `pass` as a WGSL pass of its interface reading `file`.
fn as_wgsl_pass(
    pass: &PassDesc,
    interface: Option<PassInterface>,
    file: &str,
    params: BTreeMap<String, crate::shader::ParamValue>,
) -> PassDesc {
    let mut desc = PassDesc {
        scene: None,
        vertex: None,
        shadertoy: None,
        sound: None,
        cubemap: None,
        filter: None,
        compute: None,
        channel_dimensions: Vec::new(),
        format: pass.texture_format(),
        params,
        ..pass.clone()
    };
    match interface {
        // A Cubemap pass stays one: its module draws a face's cell of the cross.
        _ if pass.cubemap.is_some() => desc.cubemap = Some(file.to_string()),
        Some(PassInterface::Scene) => desc.scene = Some(file.to_string()),
        Some(PassInterface::Compute { .. }) => desc.compute = Some(file.to_string()),
        _ => desc.filter = Some(file.to_string()),
    }
    desc
}
