//! `shaderlab render-sound`: a preset's Sound pass rendered to a WAV.

use std::path::Path;

use crate::gpu::GpuContext;
use crate::job::{Job, JobOptions, SAMPLE_RATE, render_sound, write_wav};

/// Writes `seconds` of `preset`'s sound to `output`.
pub fn run(gpu: &GpuContext, preset: &Path, output: &Path, seconds: f32, options: &JobOptions) -> anyhow::Result<()> {
    let job = Job::prepare(preset, options)?;
    let samples = render_sound(gpu, &job, options, seconds, preset)?;
    write_wav(output, &samples)?;
    println!(
        "wrote {} samples ({seconds} s at {SAMPLE_RATE} Hz, 16-bit stereo) to {}",
        samples.len(),
        output.display()
    );
    Ok(())
}
