//! `shaderlab record`: a clip of a preset's output (numbered PNGs in a
//! folder, a GIF, or an MP4 through ffmpeg), with a progress line on a
//! terminal.

use std::io::IsTerminal;
use std::path::Path;

use crate::gpu::GpuContext;
use crate::job::{Job, JobOptions, record};

/// Records `frames` frames of `preset` at `fps` into `output`, and its
/// sound into `audio` where given.
pub fn run(
    gpu: &GpuContext,
    preset: &Path,
    (output, frames, fps): (&Path, u32, f32),
    audio: Option<&Path>,
    options: &JobOptions,
) -> anyhow::Result<()> {
    let terminal = std::io::stderr().is_terminal();
    let job = Job::prepare(preset, options)?;
    let recorded = record(gpu, &job, options, (output, frames, fps), audio, |done, total| {
        if terminal {
            eprint!("\r\x1b[2K  frame {done} of {total}…");
        }
    });
    if terminal {
        eprint!("\r\x1b[2K");
    }
    recorded?;
    println!("recorded {frames} frames at {fps} fps to {}", output.display());
    if let Some(audio) = audio {
        println!("and {:.3} s of its sound to {}", frames.max(1) as f32 / fps, audio.display());
    }
    Ok(())
}
