//! Only the work a change needs: with nothing changed nothing runs, a
//! parameter reruns its pass and what lies downstream, the camera reruns
//! everything that depends on the scene — and the picture is the same as a
//! full render of the changed preset.

mod common;

use shaderlab::graph::{FrameReport, PassStatus, RenderRequest, Renderer};
use shaderlab::shader::ParamValue;

fn ran(report: &FrameReport) -> Vec<&str> {
    report.passes.iter().filter(|p| p.status == PassStatus::Ran).map(|p| p.name.as_str()).collect()
}

#[test]
fn frames_rerun_only_what_changed() {
    let gpu = common::gpu();
    let prepared = common::preset("bloom-seed.ron", (48, 32), &[], None);
    let mut renderer =
        Renderer::new(&gpu, &prepared.preset, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), 9);

    let idle = renderer.render(&gpu).expect("renders");
    assert!(ran(&idle).is_empty(), "nothing changed, nothing runs: {:?}", ran(&idle));
    assert!(idle.passes.iter().all(|p| p.status == PassStatus::Cached && p.draws == 0));

    renderer.set_param(&gpu, "combine", "intensity", ParamValue::Number(0.5)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["combine"]);
    let incremental = renderer.read(&gpu, "combine").expect("reads");
    let full = common::preset("bloom-seed.ron", (48, 32), &["combine.intensity=0.5"], None);
    let mut fresh = Renderer::new(&gpu, &full.preset, &full.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(incremental, fresh.read(&gpu, "combine").expect("reads"), "the cached passes are still right");

    renderer.set_param(&gpu, "blur2", "sample_distance", ParamValue::Number(0.03)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["blur2", "blur3_h", "blur3", "combine"]);

    let mut scene = renderer.preset().scene.clone();
    scene.camera.yaw += 10.0;
    renderer.set_scene(&gpu, scene).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), 9, "everything depends on original");

    let error = renderer.set_param(&gpu, "combine", "intensty", ParamValue::Number(1.0)).expect_err("unknown");
    assert!(error.to_string().contains("intensty"));
}
