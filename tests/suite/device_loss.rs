//! A lost GPU (a driver reset, a timeout, an unplugged device), injected
//! with `Device::destroy` on the real adapter: the next frame, readback or
//! build reports `GpuError::DeviceLost` instead of hanging or panicking, the
//! command line maps it to exit status 3, and the editor reopens on a new
//! device with everything as it was.

use crate::common;
use crate::editor::{editor, editor_harness, small_bloom};

use shaderlab::app::EditorApp;
use shaderlab::document::Document;
use shaderlab::gpu::GpuError;
use shaderlab::graph::RenderRequest;
use shaderlab::shader::ParamValue;

#[test]
fn a_lost_device_is_reported_as_lost_by_every_later_call() {
    let gpu = common::gpu();
    let job = common::preset("bloom.ron", (32, 32), &[], None);
    let mut renderer =
        Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    assert!(gpu.lost().is_none());

    gpu.device.destroy();
    renderer.set_time(1.0);
    let error = renderer.render(&gpu).expect_err("the device is gone");
    assert!(matches!(error.gpu(), Some(GpuError::DeviceLost(_))), "{error}");
    assert!(gpu.lost().is_some_and(|reason| reason.contains("Destroyed")), "{:?}", gpu.lost());
    let read = renderer.read(&gpu, "bloom").expect_err("nothing to read back");
    assert!(matches!(read.gpu(), Some(GpuError::DeviceLost(_))), "{read}");
    let build = Document::new(job.preset.clone())
        .build(&gpu, &job.base_dir, &RenderRequest::default())
        .err()
        .expect("no build");
    assert!(matches!(build.gpu(), Some(GpuError::DeviceLost(_))), "{build}");
    assert!(build.to_string().contains("the GPU was lost"), "{build}");
}

#[test]
fn the_editor_reopens_on_a_new_device_with_the_preset_parameters_and_selection_kept() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.state_mut().workbench.set_param("bright", "threshold", ParamValue::Number(0.6));
    harness.state_mut().workbench.history.close();
    harness.state_mut().workbench.selected = Some("blur2".to_string());
    harness.run_steps(3);
    let before = harness.state().workbench.preset().clone();
    let picture = harness.state_mut().workbench.texture_data("combine").cloned().expect("combine rendered");

    harness.state().workbench.gpu.device.destroy();
    harness.run_steps(2);
    let recovery = harness.state().recovery.lock().expect("not poisoned").take().expect("the state was handed over");
    assert_eq!(recovery.preset(), &before, "the preset as edited is kept");
    assert_eq!(recovery.losses, 1);
    drop(harness);

    let mut harness =
        editor_harness().build_eframe(move |cc| EditorApp::recovered(cc, *recovery, None).expect("the editor reopens"));
    harness.run_steps(4);
    let workbench = &mut harness.state_mut().workbench;
    assert!(workbench.gpu.lost().is_none(), "a new device");
    assert_eq!(workbench.preset(), &before);
    assert_eq!(workbench.selected.as_deref(), Some("blur2"));
    assert!(workbench.is_modified(), "the unsaved change is still unsaved");
    assert_eq!(workbench.texture_data("combine"), Some(&picture), "the same picture");
    let log: Vec<&str> = workbench.log.iter().map(|entry| entry.text.as_str()).collect();
    assert!(log.iter().any(|line| line.contains("the GPU was lost")), "{log:?}");
    assert!(log.iter().any(|line| line.contains("a new device was created")), "{log:?}");

    workbench.undo();
    let threshold = workbench.preset().pass("bright").and_then(|pass| pass.params.get("threshold")).cloned();
    assert_eq!(threshold, Some(ParamValue::Number(0.8)), "the undo history came along");
}
