//! The GPU: one instance, adapter, device and queue, made without a window
//! for the command line and the tests; texture readback; pass timing.

mod context;
mod readback;
mod timing;

pub use context::{GpuContext, GpuError, device_descriptor};
pub use readback::{TextureData, TextureStats, read_mapped, read_texture};
pub use timing::PassTimer;
