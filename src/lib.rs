//! shaderlab: a shader workbench. The passes of a render pipeline are data
//! (a preset), each pass a WGSL file; every intermediate texture can be read
//! back, compared with an f64 reference on the CPU, and written to a file.
//!
//! The rooms follow `DESIGN.md`: `gpu` owns the device, `scene` the meshes,
//! camera, light and material, `shader` finding, validating and reflecting
//! WGSL, `graph` the passes and their execution, `preset` the file format,
//! `reference` the f64 versions of every built-in pass, and `commands` what
//! the command line runs.

pub mod app;
pub mod bench;
pub mod commands;
pub mod gpu;
pub mod graph;
pub mod image_file;
pub mod preset;
pub mod reference;
pub mod reload;
pub mod scene;
pub mod shader;
pub mod stress;
