//! The soak: thousands of frames of the default bloom at a small size,
//! every pass rerun each frame, a parameter changed now and then and the bloom
//! node's passes rebuilt for another method and back, while
//! counting what is alive — wgpu's own counts of buffers, texture views,
//! bind groups, pipelines and command encoders, the bytes of buffers and
//! textures, and the process's resident memory — so that a leak per frame
//! shows as growth between the warm-up and the end. (wgpu-hal 30's Vulkan
//! backend counts texture memory but neither created textures nor memory
//! allocations: texture views and GPU bytes stand for them.)

use std::path::Path;

use super::BenchError;
use crate::effect::is_node;
use crate::gpu::GpuContext;
use crate::graph::RenderRequest;
use crate::job::{Job, JobOptions};
use crate::shader::ParamValue;

/// What is alive at one moment.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
pub struct LiveCounts {
    pub buffers: isize,
    pub texture_views: isize,
    pub bind_groups: isize,
    pub render_pipelines: isize,
    pub command_encoders: isize,
    /// Bytes of GPU memory held by buffers and textures.
    pub gpu_bytes: isize,
    /// The process's resident set, bytes (0 where /proc is missing).
    pub resident_bytes: u64,
}

impl LiveCounts {
    /// Now, on `gpu`.
    pub fn now(gpu: &GpuContext) -> Self {
        let hal = gpu.device.get_internal_counters().hal;
        Self {
            buffers: hal.buffers.read(),
            texture_views: hal.texture_views.read(),
            bind_groups: hal.bind_groups.read(),
            render_pipelines: hal.render_pipelines.read(),
            command_encoders: hal.command_encoders.read(),
            gpu_bytes: hal.buffer_memory.read() + hal.texture_memory.read(),
            resident_bytes: resident_bytes(),
        }
    }

    /// The GPU objects, by name, for a report.
    pub fn objects(&self) -> [(&'static str, isize); 6] {
        [
            ("buffers", self.buffers),
            ("texture views", self.texture_views),
            ("bind groups", self.bind_groups),
            ("render pipelines", self.render_pipelines),
            ("command encoders", self.command_encoders),
            ("GPU bytes", self.gpu_bytes),
        ]
    }
}

/// The resident set from /proc/self/statm (pages × 4096), or 0.
fn resident_bytes() -> u64 {
    std::fs::read_to_string("/proc/self/statm")
        .ok()
        .and_then(|text| text.split_whitespace().nth(1).and_then(|pages| pages.parse::<u64>().ok()))
        .map_or(0, |pages| pages * 4096)
}

/// The soak's result.
#[derive(Clone, Debug, serde::Serialize)]
pub struct SoakReport {
    pub frames: usize,
    pub size: (u32, u32),
    /// After the warm-up frames.
    pub start: LiveCounts,
    pub end: LiveCounts,
    pub mean_frame_ms: f64,
}

/// Host memory growth tolerated over the soak: allocator noise, far below
/// what a leak of one small allocation per pass and frame would add.
pub const RESIDENT_SLACK_BYTES: u64 = 16 << 20;

impl SoakReport {
    /// What grew, one line each; empty when nothing did.
    pub(crate) fn growth(&self) -> Vec<String> {
        let mut grew: Vec<String> = self
            .start
            .objects()
            .iter()
            .zip(self.end.objects())
            .filter(|((_, start), (_, end))| end > start)
            .map(|((name, start), (_, end))| format!("{name}: {start} → {end}"))
            .collect();
        if self.end.resident_bytes > self.start.resident_bytes + RESIDENT_SLACK_BYTES {
            grew.push(format!(
                "resident memory: {:.1} MiB → {:.1} MiB",
                self.start.resident_bytes as f64 / 1048576.0,
                self.end.resident_bytes as f64 / 1048576.0
            ));
        }
        grew
    }
}

/// Warm-up frames before the first count: pipelines, caches and pools settle.
const WARM_UP: usize = 100;

/// Renders `preset` `frames` times at `size`, each a new frame (so every pass
/// reruns, and feedback textures are refreshed) and, on a bloom node, a new
/// intensity every 100 frames (the parameter path) and a round trip to
/// another method every 1000 (the node's passes rebuilt and dropped),
/// counting live objects after the warm-up and at the end.
pub fn soak(gpu: &GpuContext, preset: &Path, size: (u32, u32), frames: usize) -> Result<SoakReport, BenchError> {
    let prepared = Job::prepare(preset, &JobOptions { size: Some(size), ..Default::default() })
        .map_err(|error| BenchError::Preset { path: preset.to_path_buf(), error: Box::new(error) })?;
    let mut document = prepared.document();
    let mut renderer = document.build(gpu, &prepared.base_dir, &RenderRequest::default())?;
    let mut start = None;
    let mut elapsed = 0.0;
    for frame in 0..WARM_UP + frames {
        if frame == WARM_UP {
            gpu.wait_idle()?;
            start = Some(LiveCounts::now(gpu));
        }
        renderer.advance_frame_by(frame as f32 / 60.0, 1.0 / 60.0);
        let node = document.authored().passes.iter().find(|pass| is_node(pass)).map(|pass| pass.name.clone());
        if let Some(node) = node {
            if frame % 100 == 50 {
                let intensity = 1.0 + (frame / 100 % 2) as f64 * 0.5;
                document.set_param(&mut renderer, gpu, &node, "intensity", ParamValue::Number(intensity))?;
            }
            // A new method rebuilds the node's passes, and the old ones must go.
            let method = match frame % 1000 {
                400 => Some("gaussian"),
                600 => Some("dual"),
                _ => None,
            };
            if let Some(method) = method {
                document.set_param(&mut renderer, gpu, &node, "method", ParamValue::Name(method.to_string()))?;
            }
        }
        let report = renderer.render(gpu)?;
        if frame >= WARM_UP {
            elapsed += report.wall_ms;
        }
    }
    gpu.wait_idle()?;
    let start = start.ok_or(BenchError::NoFrames)?;
    Ok(SoakReport { frames, size, start, end: LiveCounts::now(gpu), mean_frame_ms: elapsed / frames.max(1) as f64 })
}
