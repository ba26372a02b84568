//! Writing passes' textures to files, as `render -o` and `watch -o` do: one
//! pass to a `.png`/`.exr` file, or each pass to `NAME.png` and `NAME.exr` in
//! a folder. Each file is written atomically.

use std::path::{Path, PathBuf};

use super::JobError;
use crate::gpu::GpuContext;
use crate::graph::Renderer;
use crate::image_file::{ImageKind, write_image};

/// Writes `passes` of `renderer` to `output`; returns the files written.
pub fn write_outputs(
    gpu: &GpuContext,
    renderer: &Renderer,
    passes: &[String],
    output: &Path,
) -> Result<Vec<PathBuf>, JobError> {
    write_outputs_telling(gpu, renderer, passes, output, |_| {})
}

/// As `write_outputs`, calling `writing` with each pass before its files are written.
pub fn write_outputs_telling(
    gpu: &GpuContext,
    renderer: &Renderer,
    passes: &[String],
    output: &Path,
    mut writing: impl FnMut(&str),
) -> Result<Vec<PathBuf>, JobError> {
    if ImageKind::of(output).is_some() {
        let [pass] = passes else {
            return Err(JobError::OneFileManyPasses { path: output.to_path_buf(), count: passes.len() });
        };
        write_image(output, &renderer.read(gpu, pass)?)?;
        return Ok(vec![output.to_path_buf()]);
    }
    let mut written = Vec::new();
    for pass in passes {
        writing(pass);
        let data = renderer.read(gpu, pass)?;
        for extension in ["png", "exr"] {
            let path = output.join(format!("{pass}.{extension}"));
            write_image(&path, &data)?;
            written.push(path);
        }
    }
    Ok(written)
}
