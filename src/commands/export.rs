//! `shaderlab export`: a preset to a folder that renders on its own, with a
//! progress line on a terminal (and nothing extra when stderr is piped).

use std::io::IsTerminal;
use std::path::Path;

use crate::gpu::GpuContext;
use crate::job::{ExportProgress, Job, JobOptions, export_telling};
use crate::shader::TargetLanguage;

/// Exports `preset` (at `options`' size) to `dir`, every pass also in `languages`.
pub fn run(
    gpu: &GpuContext,
    preset: &Path,
    (dir, languages): (&Path, &[TargetLanguage]),
    options: &JobOptions,
) -> anyhow::Result<()> {
    let terminal = std::io::stderr().is_terminal();
    let job = Job::prepare(preset, options)?;
    let exported = export_telling(gpu, &job, (dir, languages), |progress| {
        if !terminal {
            return;
        }
        match progress {
            ExportProgress::Rendering => eprint!("\r\x1b[2K  rendering every pass…"),
            ExportProgress::Writing { pass, done, total } => {
                eprint!("\r\x1b[2K  writing {pass} ({} of {total})…", done + 1);
            }
            ExportProgress::Languages => eprint!("\r\x1b[2K  writing the passes for other engines…"),
            ExportProgress::Finishing => eprint!("\r\x1b[2K  writing the manifest…"),
        }
    });
    if terminal {
        eprint!("\r\x1b[2K");
    }
    for refusal in exported?.engines.iter().flat_map(|engines| &engines.refused) {
        eprintln!("warning: pass {}: not exported as {}: {}", refusal.pass, refusal.language, refusal.reason);
    }
    Ok(())
}
