//! The site's inputs besides buffers and textures, and its sound out, each
//! a pass of the engine like any other: the keyboard, music from a file, a
//! Sound pass.

pub mod audio;
pub mod cubemap;
pub mod keyboard;
pub mod sound;
pub mod volume;

use crate::common;

use std::path::{Path, PathBuf};

/// The site's `json` written as `dir/site.json` and imported into
/// `dir/imported`, required to succeed: what it warned, the folder, and the
/// preset it wrote.
pub fn imported(dir: &Path, json: &serde_json::Value) -> (String, PathBuf, shaderlab::preset::Preset) {
    let file = dir.join("site.json");
    std::fs::write(&file, json.to_string()).expect("writes");
    let imported = dir.join("imported");
    let output = common::import(&file, &imported);
    let stderr = String::from_utf8_lossy(&output.stderr).into_owned();
    assert!(output.status.success(), "{stderr}");
    let preset = shaderlab::preset::load_preset(&imported.join("preset.ron")).expect("loads");
    (stderr, imported, preset)
}
