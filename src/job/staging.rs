//! A folder written whole or not at all: everything goes into a staging
//! folder beside it, which takes its place only once complete (an earlier
//! one there is replaced then, and only then); on any failure the staging
//! folder is removed and the folder is as it was. A folder that holds
//! anything but an earlier one of the same kind is refused rather than
//! replaced. `export` and `import` write their folders so.

use std::path::{Path, PathBuf};

use super::JobError;
use crate::image_file::ImageError;

fn io_error(path: &Path, action: &'static str) -> impl FnOnce(std::io::Error) -> JobError + use<> {
    let path = path.to_path_buf();
    move |error| JobError::Io { path, action, reason: error.to_string() }
}

/// Writes `dir` through `write`, which fills the staging folder it is
/// given; `(kind, earlier)`: what the folder is, in words, and whether a
/// folder holds an earlier one (which may be replaced).
pub(crate) fn staged<T>(
    dir: &Path,
    (kind, earlier): (&str, impl Fn(&Path) -> bool),
    write: impl FnOnce(&Path) -> Result<T, JobError>,
) -> Result<T, JobError> {
    check_replaceable(dir, kind, earlier)?;
    let name = dir.file_name().map(|name| name.to_string_lossy().into_owned()).unwrap_or_else(|| kind.into());
    let parent = match dir.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent.to_path_buf(),
        _ => PathBuf::from("."),
    };
    std::fs::create_dir_all(&parent).map_err(io_error(&parent, "cannot create the folder"))?;
    let staging = parent.join(format!(".{name}.{kind}-{}", std::process::id()));
    // A staging folder left by a process of the same id that died is stale.
    let _ = std::fs::remove_dir_all(&staging);
    let written = write(&staging).and_then(|value| {
        replace(&staging, dir, &parent.join(format!(".{name}.replaced-{}", std::process::id())))?;
        Ok(value)
    });
    written.map_err(|error| {
        let _ = std::fs::remove_dir_all(&staging);
        named_for(error, &staging, dir)
    })
}

/// `error` with paths inside `staging` given as the paths they would have had in `dir`.
fn named_for(error: JobError, staging: &Path, dir: &Path) -> JobError {
    let moved = |path: PathBuf| path.strip_prefix(staging).map_or(path.clone(), |rest| dir.join(rest));
    match error {
        JobError::Io { path, action, reason } => JobError::Io { path: moved(path), action, reason },
        JobError::Image(ImageError { path, reason }) => JobError::Image(ImageError { path: moved(path), reason }),
        JobError::Build { preset, error } => JobError::Build { preset: moved(preset), error },
        other => other,
    }
}

/// Refuses a `dir` that exists and holds anything but an earlier `kind`.
fn check_replaceable(dir: &Path, kind: &str, earlier: impl Fn(&Path) -> bool) -> Result<(), JobError> {
    let Ok(mut entries) = std::fs::read_dir(dir) else { return Ok(()) };
    if entries.next().is_none() || earlier(dir) {
        return Ok(());
    }
    Err(JobError::Io {
        path: dir.to_path_buf(),
        action: if kind == "export" { "cannot export into it" } else { "cannot import into it" },
        reason: format!("it holds files that are not an {kind}; give a new or empty folder"),
    })
}

/// Moves the complete `staging` folder to `dir`, putting an earlier export
/// aside at `aside` until the move has succeeded.
fn replace(staging: &Path, dir: &Path, aside: &Path) -> Result<(), JobError> {
    let earlier = dir.exists();
    if earlier {
        let _ = std::fs::remove_dir_all(aside);
        std::fs::rename(dir, aside).map_err(io_error(dir, "cannot replace the earlier export"))?;
    }
    if let Err(error) = std::fs::rename(staging, dir) {
        if earlier {
            let _ = std::fs::rename(aside, dir);
        }
        return Err(io_error(dir, "cannot move the export into place")(error));
    }
    if earlier {
        let _ = std::fs::remove_dir_all(aside);
    }
    Ok(())
}
