//! The pass graph: a preset's passes compiled into a plan (checked, ordered,
//! culled to what the requested outputs need), then built into GPU
//! resources and executed, each pass writing the texture named after it,
//! skipping what a frame does not need.

mod error;
mod frame;
mod image_input;
mod pass_gpu;
mod plan;
mod renderer;
mod zero_probe;

pub use error::GraphError;
pub use frame::{FRAME_UNIFORM_SIZE, FrameUniform};
pub use image_input::{load_image_input, resample_bilinear};
pub use pass_gpu::{DEPTH_FORMAT, depth_test, fullscreen_pipeline, ramp_values};
pub use plan::{PassStatus, Plan, compile_plan};
pub use renderer::{FrameReport, MeshBuffers, PassReport, RenderRequest, Renderer, scaled_size, upload_mesh};
