//! `shaderlab watch`: render, then re-render whenever a shader in use is
//! saved (and, for a preset with feedback, every new frame, 60 a second at
//! most), printing one JSON line per event on stdout. A shader that fails
//! to parse, validate or build keeps its last good pipeline, and the output
//! files keep the last good picture. This lets an author work in their own
//! editor and image viewer, and makes reloading testable from outside.

use std::io::Write;
use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use serde_json::json;

use crate::gpu::GpuContext;
use crate::graph::{FrameReport, GraphError, PassStatus};
use crate::job::{Job, JobOptions, write_outputs};
use crate::reload::{ReloadEvent, Reloader};

/// The JSON line of one reload event.
fn event_line(event: &ReloadEvent) -> Vec<serde_json::Value> {
    match event {
        ReloadEvent::Reloaded { pass, warnings, ms, .. } => warnings
            .iter()
            .map(|warning| json!({"event": "warning", "pass": pass, "message": warning}))
            .chain([json!({"event": "reloaded", "pass": pass, "ms": ms})])
            .collect(),
        ReloadEvent::Deleted { pass, path } => vec![json!({
            "event": "error",
            "pass": pass,
            "path": path.display().to_string(),
            "message": "the file was deleted; the last good pipeline is kept until it is back",
        })],
        ReloadEvent::Failed { pass, error: GraphError::Shader { diagnostic, .. }, .. } => vec![json!({
            "event": "error",
            "pass": pass,
            "path": diagnostic.path,
            "line": diagnostic.line,
            "column": diagnostic.column,
            "message": diagnostic.message,
        })],
        ReloadEvent::Failed { pass, error, .. } => {
            vec![json!({"event": "error", "pass": pass, "message": error.to_string()})]
        }
    }
}

fn rendered_line(report: &FrameReport, frame: u32) -> serde_json::Value {
    let runs = report.passes.iter().filter(|pass| pass.status == PassStatus::Ran).count();
    json!({"event": "rendered", "ms": report.wall_ms, "passes_run": runs, "frame": frame})
}

/// How long to wait for a save between frames: a feedback preset animates
/// (a new frame every 1/60 s at most); any other waits for a save.
fn frame_wait(animating: bool) -> Duration {
    if animating { Duration::from_secs_f64(1.0 / 60.0) } else { Duration::from_secs(3600) }
}

/// Renders, then watches and re-renders until the process is stopped.
pub fn run(
    gpu: &GpuContext,
    preset: &Path,
    output: &Path,
    options: &JobOptions,
    out: &mut impl Write,
) -> anyhow::Result<()> {
    let job = Job::prepare(preset, options)?;
    let request = job.request(options)?;
    let mut document = job.document();
    let mut renderer = job.build(gpu, &request, preset)?;
    let mut emit = |value: serde_json::Value| -> anyhow::Result<()> {
        writeln!(out, "{value}")?;
        Ok(out.flush()?)
    };
    // Watch before the first frame: a save made as soon as it is reported must not be missed.
    let mut reloader = Reloader::new(&renderer, Arc::new(|| {}))?;
    let mut keys = options.keys.player();
    let first = renderer.time();
    keys.play_first(&mut renderer, first, 1.0 / 60.0);
    let report = renderer.render(gpu)?;
    write_outputs(gpu, &renderer, &request.outputs, output)?;
    emit(rendered_line(&report, renderer.frame_index()))?;
    // A key script plays as time goes on, so it too keeps the frames coming.
    let animating = renderer.reads_previous_frames() || !options.keys.events().is_empty();
    loop {
        let events = reloader.poll(gpu, (&mut document, &mut renderer), frame_wait(animating))?;
        for event in &events {
            for line in event_line(event) {
                emit(line)?;
            }
        }
        let reloaded = events.iter().any(|event| matches!(event, ReloadEvent::Reloaded { .. }));
        if animating {
            renderer.next_frame();
            let time = renderer.time();
            keys.play_until(&mut renderer, time);
        }
        if animating || reloaded {
            let report = renderer.render(gpu)?;
            write_outputs(gpu, &renderer, &request.outputs, output)?;
            emit(rendered_line(&report, renderer.frame_index()))?;
        }
    }
}
