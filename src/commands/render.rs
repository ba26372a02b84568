//! `shaderlab render`: a preset to files, headless; `--json` prints what
//! each pass did, after `--warm` untimed rounds where asked.

use std::path::Path;

use crate::gpu::GpuContext;
use crate::job::{JobOptions, render_to_files};

/// Renders `preset` with `options` to `output`, after `warm` untimed
/// rounds, printing the summary as JSON when asked.
pub fn run(
    gpu: &GpuContext,
    preset: &Path,
    output: &Path,
    (options, warm): (&JobOptions, u32),
    json: bool,
) -> anyhow::Result<()> {
    let summary = render_to_files(gpu, preset, output, options, warm)?;
    if json {
        println!("{}", serde_json::to_string(&summary)?);
    }
    Ok(())
}
