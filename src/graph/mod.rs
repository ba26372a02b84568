//! The pass graph: a preset's passes compiled into a plan (checked, ordered,
//! culled to what the requested outputs need), then built into GPU
//! resources and executed, each pass writing the texture named after it,
//! skipping what a frame does not need.

mod audio_input;
mod compute_pass;
mod cube_input;
mod error;
mod filter_pass;
mod frame;
mod gbuffer_capture;
mod image_input;
mod keyboard;
mod live_tiles;
mod mesh_buffers;
mod plan;
mod ramp;
mod renderer;
mod rows;
mod scene_pass;
mod schedule;
mod shared;
mod slot;
mod target;
mod uniforms;
mod volume_input;
mod work;
mod zero_probe;

pub use crate::preset::scaled_size;
pub use audio_input::{AUDIO_TEXTURE_WIDTH, AudioInput, FFT_SIZE, SMOOTHED_FRAMES};
pub use cube_input::{CubeFaces, cube_files};
pub use error::GraphError;
pub use frame::{FRAME_UNIFORM_SIZE, FrameUniform, Moment, SOUND_RATE, date_now, shadertoy_date};
pub use gbuffer_capture::capture_gbuffer;
pub use image_input::{load_image_input, resample_bilinear, rows_reversed};
pub use keyboard::{KEY_CODES, KEYBOARD_ROWS, Keyboard};
pub use live_tiles::LiveTileMap;
pub use mesh_buffers::{MeshBuffers, upload_mesh};
pub use plan::{PassStatus, Plan, compile_plan};
pub use ramp::ramp_values;
pub use renderer::{CapturedInput, FrameReport, PassCapture, PassReport, RenderRequest, Renderer};
pub use rows::Rows;
pub use schedule::{Action, Decision, PassFacts, Schedule, SkipReason, WorkKind, schedule};
pub use shared::{DEPTH_FORMAT, begin_colour_pass, capture_targets, depth_test, fullscreen_pipeline};
