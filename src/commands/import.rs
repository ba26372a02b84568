//! `shaderlab import`: a Shadertoy shader (`.glsl`) or the site's JSON as a
//! preset folder; prints what it wrote, and each input it could not fill or
//! setting it could not keep as a `warning:` line.

use std::path::Path;

use crate::job::import;

/// Imports `file` into `dir`.
pub fn run(file: &Path, dir: &Path) -> anyhow::Result<()> {
    let imported = import(file, dir)?;
    for warning in &imported.warnings {
        eprintln!("warning: {warning}");
    }
    println!("imported {} as {} ({})", file.display(), imported.preset.display(), imported.passes.join(" → "));
    Ok(())
}
