//! A lost GPU (a driver reset, a timeout, an unplugged device), injected
//! with `Device::destroy` on the real adapter: the next frame, readback or
//! build reports `GpuError::DeviceLost` instead of hanging or panicking, and
//! the command line maps it to exit status 3.

use crate::common;

use shaderlab::gpu::GpuError;
use shaderlab::graph::{RenderRequest, Renderer};

#[test]
fn a_lost_device_is_reported_as_lost_by_every_later_call() {
    let gpu = common::gpu();
    let job = common::preset("bloom.ron", (32, 32), &[], None);
    let mut renderer = Renderer::new(&gpu, &job.preset, &job.base_dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    assert!(gpu.lost().is_none());

    gpu.device.destroy();
    renderer.set_time(1.0);
    let error = renderer.render(&gpu).expect_err("the device is gone");
    assert!(matches!(error.gpu(), Some(GpuError::DeviceLost(_))), "{error}");
    assert!(gpu.lost().is_some_and(|reason| reason.contains("Destroyed")), "{:?}", gpu.lost());
    let read = renderer.read(&gpu, "combine").expect_err("nothing to read back");
    assert!(matches!(read.gpu(), Some(GpuError::DeviceLost(_))), "{read}");
    let build = Renderer::new(&gpu, &job.preset, &job.base_dir, &RenderRequest::default()).err().expect("no build");
    assert!(matches!(build.gpu(), Some(GpuError::DeviceLost(_))), "{build}");
    assert!(build.to_string().contains("the GPU was lost"), "{build}");
}
