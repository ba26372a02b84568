//! A preset as the text its file holds, saved without loss
//! (`crate::atomic_file`): saving the same preset twice gives the same bytes.

use std::io::Write;
use std::path::Path;

use super::Preset;
use crate::atomic_file::write_atomically;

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
