//! The integration suite, one binary: the command line, the editor, the references
//! and the stress cases against the real software adapter. One binary links the
//! engine once instead of once per file, which is most of a fresh build's time.
#![allow(clippy::unwrap_used, clippy::expect_used)] // A test fails by panicking.

mod bench_variants;
mod cli;
mod common;
mod compiled;
mod compute;
mod debugger;
mod device_loss;
mod diff;
mod docs;
mod driver_spirv;
mod editor;
mod engine_export;
mod feedback;
mod full_disk;
mod glsl;
mod hostile;
mod imports;
mod incremental;
mod invalid_shaders;
mod limits_measured;
mod live_tiles;
mod naga_inputs;
mod pacing;
mod presets;
mod record;
mod reference;
mod reload;
mod shadertoy;
mod site_inputs;
mod specialisation;
mod stress;
mod wgsl_corpus;
mod zero_preserving;
