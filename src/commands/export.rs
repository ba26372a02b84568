//! `shaderlab export`: a preset to a folder that renders on its own.

use std::path::Path;

use crate::gpu::GpuContext;
use crate::job::{Job, JobOptions, export};

/// Exports `preset` (at `options`' size) to `dir`.
pub fn run(gpu: &GpuContext, preset: &Path, dir: &Path, options: &JobOptions) -> anyhow::Result<()> {
    export(gpu, &Job::prepare(preset, options)?, dir)?;
    Ok(())
}
