//! Helpers the end-to-end tests share: the GPU, the project's folders, and
//! building a preset from the project as the command line would.
#![allow(dead_code)]

use std::path::{Path, PathBuf};

use shaderlab::commands::render::{PreparedPreset, RenderOptions, prepare};
use shaderlab::gpu::GpuContext;

/// The real adapter: lavapipe on a machine without a GPU.
pub fn gpu() -> GpuContext {
    GpuContext::new_headless().expect("a GPU adapter (install mesa-vulkan-drivers on a machine without a GPU)")
}

/// A file of the project, by its path from the project's root.
pub fn project(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// The shared test models beside the checkout (`../shared/models`).
pub fn shared_models() -> PathBuf {
    project("../shared/models")
}

/// A bundled preset at `size`, with `settings` applied (`KEY=VALUE`).
pub fn preset(name: &str, size: (u32, u32), settings: &[&str], model: Option<&str>) -> PreparedPreset {
    let options = RenderOptions {
        size: Some(size),
        sets: settings.iter().map(|s| s.to_string()).collect(),
        model: model.map(str::to_string),
        ..Default::default()
    };
    prepare(&project(&format!("presets/{name}")), &options).expect("the bundled preset loads")
}

/// The shaderlab binary.
pub fn binary() -> std::process::Command {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_shaderlab"));
    command.current_dir(env!("CARGO_MANIFEST_DIR"));
    command
}
