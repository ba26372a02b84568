//! shaderlab: a shader workbench. The passes of a render pipeline are data
//! (a preset), each pass a WGSL file; every intermediate texture can be read
//! back, compared with an f64 reference on the CPU, and written to a file.
//!
//! The rooms (ARCHITECTURE.md maps them): `gpu` owns the device, `scene` the
//! meshes, camera, light and material, `shader` finding, composing,
//! validating and reflecting WGSL, `graph` the passes, their scheduling and
//! execution, `effect` the nodes described by how they look (the bloom) turned
//! into passes for the size they run at, `document` a preset as authored and
//! as expanded, the one owner of its values, above the engine it drives,
//! `preset` the file format, `job` a preset prepared, rendered and
//! written or exported, `reload` hot reload, `reference` the f64 versions of
//! every built-in pass, `bench` and `stress` what those commands measure,
//! `app` the editor, and `commands` the command line's argument handling and
//! printing, above everything else.

pub mod app;
pub mod atomic_file;
pub mod audio_file;
pub mod bench;
pub mod commands;
pub mod compare;
pub mod debug;
pub mod document;
pub mod effect;
pub mod gpu;
pub mod graph;
pub mod image_file;
pub mod job;
pub mod preset;
pub mod reference;
pub mod reload;
pub mod scene;
pub mod shader;
pub mod srgb;
pub mod stress;
pub mod volume_file;
