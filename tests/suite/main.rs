//! The integration suite, one binary: the command line, the editor, the references
//! and the stress cases against the real software adapter. One binary links the
//! engine once instead of once per file, which is most of a fresh build's time.
#![allow(clippy::unwrap_used, clippy::expect_used)] // A test fails by panicking.

mod bench_variants;
mod bloom_reference;
mod cli;
mod common;
mod compiled;
mod compute;
mod cross_check;
mod debugger;
mod device_loss;
mod diff;
mod docs;
mod editor;
mod editor_commands;
mod editor_dialogs;
mod editor_panels;
mod feedback;
mod full_disk;
mod glsl;
mod glsl_mutants;
mod glsl_scene;
mod hostile_editor;
mod hostile_fuzz;
mod hostile_text;
mod imports;
mod incremental;
mod invalid_shaders;
mod legacy_glsl;
mod limits_measured;
mod monkey;
mod naga_inputs;
mod pacing;
mod presets;
mod record;
mod reload;
mod shadertoy;
mod shadertoy_channels;
mod shadertoy_corpus;
mod shadertoy_degraded;
mod shadertoy_editor;
mod shadertoy_mutants;
mod shadertoy_rewrites;
mod shading_reference;
mod specialisation;
mod stress;
mod wgsl_corpus;
mod zero_preserving;
