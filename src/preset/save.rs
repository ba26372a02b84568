//! Saving without loss: the new content goes to a temporary file in the same
//! folder, is flushed and synced, and only then renamed over the target. A
//! crash, a full disk or an error half way leaves the old file as it was.

use std::io::Write;
use std::path::Path;

use super::Preset;

/// Writes `preset` to `path` atomically, as stable text: saving the same
/// preset twice gives byte-identical files.
pub fn save_preset(preset: &Preset, path: &Path) -> std::io::Result<()> {
    let text = to_text(preset).map_err(std::io::Error::other)?;
    write_atomically(path, |file| file.write_all(text.as_bytes()))
}

/// The preset as the text a file holds.
pub fn to_text(preset: &Preset) -> Result<String, ron::Error> {
    let config = ron::ser::PrettyConfig::new().struct_names(true).indentor("    ").separate_tuple_members(false);
    let mut text = super::load::ron_options().to_string_pretty(preset, config)?;
    text.push('\n');
    Ok(text)
}

/// Runs `write` on a temporary file beside `path`, then renames it over
/// `path`. If `write` fails, the temporary file is removed and `path` is untouched.
pub fn write_atomically(
    path: &Path,
    write: impl FnOnce(&mut std::fs::File) -> std::io::Result<()>,
) -> std::io::Result<()> {
    let folder = match path.parent() {
        Some(parent) if !parent.as_os_str().is_empty() => parent,
        _ => Path::new("."),
    };
    let file_name = path.file_name().map(|name| name.to_string_lossy().into_owned()).unwrap_or_default();
    let temporary = folder.join(format!(".{file_name}.{}.tmp", std::process::id()));
    let result = (|| {
        let mut file = std::fs::File::create(&temporary)?;
        write(&mut file)?;
        file.flush()?;
        file.sync_all()?;
        drop(file);
        std::fs::rename(&temporary, path)?;
        // The rename itself lives in the folder: sync it too where the platform allows.
        if let Ok(folder) = std::fs::File::open(folder) {
            let _ = folder.sync_all();
        }
        Ok(())
    })();
    if result.is_err() {
        let _ = std::fs::remove_file(&temporary);
    }
    result
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_write_that_fails_half_way_leaves_the_old_file_intact() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("preset.ron");
        std::fs::write(&path, "the old content").expect("write");
        let result = write_atomically(&path, |file| {
            file.write_all(b"half of the new")?;
            Err(std::io::Error::new(std::io::ErrorKind::StorageFull, "disk full"))
        });
        assert!(result.is_err());
        assert_eq!(std::fs::read_to_string(&path).expect("read"), "the old content");
        let leftovers: Vec<_> = std::fs::read_dir(dir.path()).expect("list").collect();
        assert_eq!(leftovers.len(), 1, "the temporary file is removed");
    }
}
