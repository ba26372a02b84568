//! `DIR/params.json`: what a host needs to run the exported passes without
//! shaderlab — what it puts in the uniform blocks, read back from the very
//! bytes the engine uploads (the `Params` values as packed, the `Frame` as
//! the export's frame had it, member by member at its offset), and each
//! pass as data (`PassFacts`): its kind, target, inputs with their samplers,
//! and its files in each language. Where a scene pass draws the model, it
//! goes beside as `DIR/mesh.bin`: the vertices as the engine's vertex buffer
//! holds them (position, normal, uv: eight f32, 32 bytes each), then the
//! triangles' u32 indices, all little-endian.

use std::path::Path;

use serde_json::{Value, json};

use super::pass_facts::{PassFacts, Run};
use super::{EngineExport, JobError};
use crate::atomic_file::write_atomically;
use crate::graph::{Renderer, ramp_values};
use crate::preset::{PassDesc, SamplerFilter, SamplerWrap};
use crate::scene::load_model;
use crate::shader::{CheckedShader, ScalarKind, engine_frame};

fn io_error(path: &Path, error: impl std::fmt::Display) -> JobError {
    JobError::Io { path: path.to_path_buf(), action: "cannot write it", reason: error.to_string() }
}

/// Writes `DIR/params.json` (and `DIR/mesh.bin`) for the passes `renderer`
/// runs, each with what the export knows of it and the files `export` wrote.
pub(super) fn write_params_file(
    renderer: &Renderer,
    (passes, facts): (&[(&PassDesc, CheckedShader)], &[PassFacts]),
    export: &EngineExport,
    dir: &Path,
) -> Result<(), JobError> {
    let path = dir.join("params.json");
    let output = renderer.built().size;
    let frame = renderer.frame_uniform(output);
    let frame_bytes = bytemuck::bytes_of(&frame);
    let frame_members: Vec<Value> = engine_frame()
        .members
        .iter()
        .map(|member| {
            let (kind, count) = wgsl_type(&member.ty);
            json!({
                "name": member.name,
                "type": member.ty,
                "offset": member.offset,
                "value": read_values(frame_bytes, member.offset, kind, count),
            })
        })
        .collect();
    let mut pass_entries = Vec::new();
    for ((pass, checked), facts) in passes.iter().zip(facts) {
        let bytes = checked
            .layout
            .pack(&pass.params)
            .map_err(|error| io_error(&path, format!("pass {}: {error}", pass.name)))?;
        let params: Vec<Value> = checked
            .layout
            .params
            .iter()
            .map(|param| {
                json!({
                    "name": param.name,
                    "type": param.ty.to_string(),
                    "offset": param.offset,
                    "value": read_values(&bytes, param.offset, param.ty.kind, param.ty.components),
                })
            })
            .collect();
        let mut entry = pass_entry(facts, export);
        entry["params_size"] = json!(checked.layout.size);
        // The override constants its values switch off, which the pipeline sets to false.
        let switched_off = checked.layout.switched_off(&pass.params);
        entry["override_constants"] = json!(
            switched_off.iter().map(|name| (name.clone(), json!(0.0))).collect::<serde_json::Map<String, Value>>()
        );
        entry["params"] = json!(params);
        pass_entries.push(entry);
    }
    let built = renderer.built();
    let mut document = json!({
        "preset": built.name,
        "output": built.output,
        "output_size": [output.0, output.1],
        "background": built.scene.background,
        "frame": {
            "size": engine_frame().size,
            "note": "the values of the export's frame at the output's size; a pass's own `resolution` is its size",
            "members": frame_members,
        },
        "passes": pass_entries,
    });
    if facts.iter().any(|facts| matches!(facts.run, Run::Scene { .. })) {
        document["mesh"] = write_mesh(renderer, dir)?;
    }
    let text = serde_json::to_string_pretty(&document).unwrap_or_default() + "\n";
    write_atomically(&path, |file| std::io::Write::write_all(file, text.as_bytes()))
        .map_err(|error| io_error(&path, error))
}

/// One pass as data: how it runs, its target, its inputs, its files.
fn pass_entry(facts: &PassFacts, export: &EngineExport) -> Value {
    let (kind, workgroup_size, outline) = match facts.run {
        Run::Scene { outline } => ("scene", None, Some(outline)),
        Run::Compute { workgroup } => ("compute", Some(workgroup), None),
        Run::Filter | Run::Fullscreen => ("filter", None, None),
    };
    let inputs: Vec<Value> = facts
        .inputs
        .iter()
        .map(|input| {
            json!({
                "pass": input.name,
                "previous_frame": input.previous_frame,
                "filter": match input.sampler.filter {
                    SamplerFilter::Linear => "linear",
                    SamplerFilter::Nearest => "nearest",
                    SamplerFilter::Mipmap => "mipmap",
                },
                "wrap": match input.sampler.wrap {
                    SamplerWrap::Clamp => "clamp",
                    SamplerWrap::Repeat => "repeat",
                },
            })
        })
        .collect();
    let mut files = serde_json::Map::new();
    for file in export.files.iter().filter(|file| file.pass == facts.pass) {
        let listed = files.entry(file.language).or_insert_with(|| json!([]));
        if let Some(list) = listed.as_array_mut() {
            list.push(json!(file.path));
        }
    }
    json!({
        "pass": facts.pass,
        "kind": kind,
        "size": facts.target.as_ref().map(|(size, _)| [size.0, size.1]),
        "format": facts.target.as_ref().map(|(_, format)| format.clone()),
        "drawn_format": facts.drawn_through.clone().or_else(|| facts.target.as_ref().map(|(_, format)| format.clone())),
        "inputs": inputs,
        "workgroup_size": workgroup_size,
        "outline": outline,
        "ramp": facts.ramp_levels.map(ramp_values),
        "keeps_discarded_texels": facts.keeps_discarded_texels,
        "files": files,
    })
}

/// Writes `DIR/mesh.bin`, the model the scene passes draw, and says what it holds.
fn write_mesh(renderer: &Renderer, dir: &Path) -> Result<Value, JobError> {
    let model = &renderer.built().scene.model;
    let path = dir.join("mesh.bin");
    let mesh = load_model(model, renderer.base_dir()).map_err(|error| io_error(&path, error))?;
    let vertices = mesh.vertices();
    let mut bytes: Vec<u8> = bytemuck::cast_slice(&vertices).to_vec();
    bytes.extend(mesh.indices.iter().flat_map(|index| index.to_le_bytes()));
    write_atomically(&path, |file| std::io::Write::write_all(file, &bytes)).map_err(|error| io_error(&path, error))?;
    Ok(json!({
        "file": "mesh.bin",
        "model": model,
        "vertices": vertices.len(),
        "vertex_bytes": std::mem::size_of_val(&vertices[..]) / vertices.len().max(1),
        "indices": mesh.indices.len(),
        "indices_at": std::mem::size_of_val(&vertices[..]),
    }))
}

/// The scalar kind and the number of scalars of a `Frame` member's WGSL type.
fn wgsl_type(ty: &str) -> (ScalarKind, u32) {
    let kind = if ty.contains("u32") {
        ScalarKind::U32
    } else if ty.contains("i32") {
        ScalarKind::I32
    } else {
        ScalarKind::F32
    };
    let count = if ty.starts_with("mat4x4") {
        16
    } else if let Some(rest) = ty.strip_prefix("vec") {
        rest.chars().next().and_then(|c| c.to_digit(10)).unwrap_or(1)
    } else {
        1
    };
    (kind, count)
}

/// `count` scalars of `kind` at `offset` in `bytes`: a number, or a list of them.
fn read_values(bytes: &[u8], offset: u32, kind: ScalarKind, count: u32) -> Value {
    let values: Vec<Value> = (0..count)
        .map(|index| {
            let at = (offset + 4 * index) as usize;
            let word: [u8; 4] = bytes.get(at..at + 4).and_then(|slice| slice.try_into().ok()).unwrap_or_default();
            match kind {
                ScalarKind::F32 => json!(f32::from_le_bytes(word)),
                ScalarKind::I32 => json!(i32::from_le_bytes(word)),
                ScalarKind::U32 => json!(u32::from_le_bytes(word)),
            }
        })
        .collect();
    if count == 1 { values.into_iter().next().unwrap_or(Value::Null) } else { Value::Array(values) }
}
