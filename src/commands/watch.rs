//! `shaderlab watch`: render, then re-render whenever a shader in use is
//! saved, printing one JSON line per event on stdout. A shader that fails
//! to parse, validate or build keeps its last good pipeline, and the output
//! files keep the last good picture. This lets an author work in their own
//! editor and image viewer, and makes reloading testable from outside.

use std::collections::BTreeMap;
use std::io::Write;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use anyhow::Context;
use serde_json::json;

use super::render::{RenderOptions, prepare, request, write_outputs};
use crate::gpu::GpuContext;
use crate::graph::{GraphError, Renderer};
use crate::reload::{FileChange, ShaderWatcher, canonical};

/// Quiet time that ends a burst of file events: editors touch a file several times per save.
pub const DEBOUNCE: Duration = Duration::from_millis(20);

/// The `error` event for a failed reload of `pass`.
fn error_event(pass: &str, error: &GraphError) -> serde_json::Value {
    match error {
        GraphError::Shader { diagnostic, .. } => json!({
            "event": "error",
            "pass": pass,
            "path": diagnostic.path,
            "line": diagnostic.line,
            "column": diagnostic.column,
            "message": diagnostic.message,
        }),
        other => json!({"event": "error", "pass": pass, "message": other.to_string()}),
    }
}

/// Renders, then watches and re-renders until the process is stopped.
pub fn run(
    gpu: &GpuContext,
    preset_path: &Path,
    output: &Path,
    options: &RenderOptions,
    out: &mut impl Write,
) -> anyhow::Result<()> {
    let prepared = prepare(preset_path, options)?;
    let request = request(&prepared, options)?;
    let mut renderer = Renderer::new(gpu, &prepared.preset, &prepared.base_dir, &request)
        .with_context(|| preset_path.display().to_string())?;
    let emit = |out: &mut dyn Write, value: serde_json::Value| -> anyhow::Result<()> {
        writeln!(out, "{value}")?;
        Ok(out.flush()?)
    };

    // Watch before the first frame: a save made as soon as it is reported must not be missed.
    let passes_of: BTreeMap<PathBuf, Vec<String>> =
        renderer.shader_files().into_iter().map(|(file, passes)| (canonical(&file), passes)).collect();
    let watcher = ShaderWatcher::new(passes_of.keys().cloned(), DEBOUNCE).map_err(anyhow::Error::msg)?;

    let report = renderer.render(gpu)?;
    write_outputs(gpu, &renderer, &request.outputs, output)?;
    emit(out, json!({"event": "rendered", "ms": report.wall_ms, "passes_run": runs(&report)}))?;
    loop {
        let changes = watcher.wait(Duration::from_secs(3600)).map_err(anyhow::Error::msg)?;
        let mut reloaded = false;
        for (path, change) in changes {
            for pass in passes_of.get(&path).cloned().unwrap_or_default() {
                let event = match change {
                    FileChange::Deleted => json!({
                        "event": "error",
                        "pass": pass,
                        "path": path.display().to_string(),
                        "message": "the file was deleted; the last good pipeline is kept until it is back",
                    }),
                    FileChange::Modified => {
                        let started = Instant::now();
                        match renderer.reload_pass(gpu, &pass) {
                            Ok(warnings) => {
                                for warning in warnings {
                                    emit(out, json!({"event": "warning", "pass": pass, "message": warning}))?;
                                }
                                reloaded = true;
                                json!({"event": "reloaded", "pass": pass, "ms": started.elapsed().as_secs_f64() * 1e3})
                            }
                            Err(error) => error_event(&pass, &error),
                        }
                    }
                };
                emit(out, event)?;
            }
        }
        if reloaded {
            let report = renderer.render(gpu)?;
            write_outputs(gpu, &renderer, &request.outputs, output)?;
            emit(out, json!({"event": "rendered", "ms": report.wall_ms, "passes_run": runs(&report)}))?;
        }
    }
}

fn runs(report: &crate::graph::FrameReport) -> usize {
    report.passes.iter().filter(|pass| pass.status == crate::graph::PassStatus::Ran).count()
}
