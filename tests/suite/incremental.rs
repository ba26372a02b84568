//! Only the work a change needs: with nothing changed nothing runs, a
//! parameter reruns its pass and what lies downstream, the camera reruns
//! everything that depends on the scene — and the picture is the same as a
//! full render of the changed preset.

use crate::common;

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

/// Intensity 0: combine reads no blur level, so the bright and blur passes
/// are skipped and combine is a copy of the original; they rerun, with what
/// changed meanwhile, once the intensity is back.
#[test]
fn intensity_zero_skips_the_bright_and_blur_passes() {
    let gpu = common::gpu();
    let prepared = common::preset("bloom-gaussian.ron", (48, 32), &[], None);
    let mut renderer =
        Renderer::new(&gpu, &prepared.preset, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    renderer.set_param(&gpu, "combine", "intensity", ParamValue::Number(0.0)).expect("sets");
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(ran(&report), ["combine"]);
    let skipped = report.passes.iter().filter(|p| p.status == PassStatus::Skipped).count();
    assert_eq!(skipped, 7, "bright and the six blur passes");
    assert_eq!(
        renderer.read(&gpu, "combine").expect("reads"),
        renderer.read(&gpu, "original").expect("reads"),
        "a copy"
    );

    let mut scene = renderer.preset().scene.clone();
    scene.camera.yaw += 20.0;
    renderer.set_scene(&gpu, scene).expect("sets");
    assert_eq!(
        ran(&renderer.render(&gpu).expect("renders")),
        ["original", "combine"],
        "the skipped passes stay skipped"
    );
    assert!(!renderer.needs_frame(), "a skipped pass asks for no frame");

    renderer.set_param(&gpu, "combine", "intensity", ParamValue::Number(1.0)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), 8, "everything but the unchanged original");
    let full = common::preset("bloom-gaussian.ron", (48, 32), &["camera.yaw=50"], None);
    let mut fresh = Renderer::new(&gpu, &full.preset, &full.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(renderer.read(&gpu, "combine").expect("reads"), fresh.read(&gpu, "combine").expect("reads"));
}

/// Nothing to bloom: once the probe of the bright pass finds no texel above
/// the threshold, the following frames skip the dual filter's chain (its
/// textures cleared to zero instead) and combine's output is what the whole
/// chain gives. When a highlight appears, the probe sees it in that frame and
/// the frame after catches up, ending where a fresh render is.
#[test]
fn a_bloom_with_nothing_to_bloom_skips_its_chain() {
    let gpu = common::gpu();
    let dim = common::preset("bloom.ron", (64, 48), &["original.ks=0", "original.kd=0.5"], None);
    let request = RenderRequest { skip_zero_chains: true, ..Default::default() };
    let mut renderer = Renderer::new(&gpu, &dim.preset, &dim.base_dir, &request).expect("builds");
    let chain = dim.preset.passes.iter().filter(|p| p.name.starts_with("down") || p.name.starts_with("up")).count();
    assert!(chain >= 4, "{chain}");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), chain + 3, "the first frame runs everything");
    let full_chain = renderer.read(&gpu, "combine").expect("reads");

    renderer.set_time(1.0);
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(ran(&report), ["original", "bright", "combine"], "the chain is skipped");
    let skipped = report.passes.iter().filter(|p| p.status == PassStatus::Skipped).count();
    assert_eq!(skipped, chain);
    assert_eq!(renderer.read(&gpu, "combine").expect("reads"), full_chain, "the output is unchanged");
    assert!(!renderer.needs_frame());

    renderer.set_param(&gpu, "original", "ks", ParamValue::Number(0.6)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["original", "bright", "combine"], "a frame late");
    assert!(renderer.needs_frame(), "the probe saw the highlight: the chain has to catch up");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), chain + 1, "the chain and combine");
    let lit = common::preset("bloom.ron", (64, 48), &["original.kd=0.5"], None);
    let mut fresh = Renderer::new(&gpu, &lit.preset, &lit.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(renderer.read(&gpu, "combine").expect("reads"), fresh.read(&gpu, "combine").expect("reads"));
}

/// The toon ramp is generated from `levels`: changing it on a running
/// renderer gives the picture a fresh render at that count gives.
#[test]
fn changing_the_toon_levels_regenerates_the_ramp() {
    let gpu = common::gpu();
    let prepared = common::preset("toon.ron", (64, 48), &[], None);
    let mut renderer =
        Renderer::new(&gpu, &prepared.preset, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    renderer.set_param(&gpu, "original", "levels", ParamValue::Number(3.0)).expect("sets");
    renderer.render(&gpu).expect("renders");
    let three = common::preset("toon.ron", (64, 48), &["original.levels=3"], None);
    let mut fresh = Renderer::new(&gpu, &three.preset, &three.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    let output = &prepared.preset.output;
    assert_eq!(renderer.read(&gpu, output).expect("reads"), fresh.read(&gpu, output).expect("reads"));
}

/// Demand: with only the bright pass demanded (what the editor's panels
/// show), a camera move reruns the original and the bright pass alone; the
/// rest keeps its change and catches up once combine is demanded again.
#[test]
fn only_what_is_demanded_runs() {
    let gpu = common::gpu();
    let prepared = common::preset("bloom.ron", (48, 32), &[], None);
    let all: Vec<String> = prepared.preset.passes.iter().map(|pass| pass.name.clone()).collect();
    let request = RenderRequest { outputs: all, ..Default::default() };
    let mut renderer = Renderer::new(&gpu, &prepared.preset, &prepared.base_dir, &request).expect("builds");
    renderer.render(&gpu).expect("renders");
    renderer.set_demand(["bright"]);
    let mut scene = renderer.preset().scene.clone();
    scene.camera.yaw += 20.0;
    renderer.set_scene(&gpu, scene).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["original", "bright"]);
    assert!(!renderer.needs_frame(), "nothing demanded is out of date");
    renderer.set_demand(["combine"]);
    assert!(renderer.needs_frame());
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(ran(&report).len(), prepared.preset.passes.len() - 2, "all but original and bright");
    let moved = common::preset("bloom.ron", (48, 32), &["camera.yaw=50"], None);
    let mut fresh = Renderer::new(&gpu, &moved.preset, &moved.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(renderer.read(&gpu, "combine").expect("reads"), fresh.read(&gpu, "combine").expect("reads"));
}
