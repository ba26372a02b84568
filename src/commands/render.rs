//! `shaderlab render`: a preset to files, headless; `--json` prints what
//! each pass did.

use std::path::Path;

use crate::gpu::GpuContext;
use crate::job::{JobOptions, render_to_files};

/// Renders `preset` with `options` to `output`, printing the summary as JSON when asked.
pub fn run(gpu: &GpuContext, preset: &Path, output: &Path, options: &JobOptions, json: bool) -> anyhow::Result<()> {
    let summary = render_to_files(gpu, preset, output, options)?;
    if json {
        println!("{}", serde_json::to_string(&summary)?);
    }
    Ok(())
}
