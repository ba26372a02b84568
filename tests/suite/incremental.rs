//! Only the work a change needs: with nothing changed nothing runs, a
//! parameter reruns its pass and what lies downstream, the camera reruns
//! everything that depends on the scene — and the picture is the same as a
//! full render of the changed preset.

use crate::common;

use shaderlab::document::Document;
use shaderlab::graph::{FrameReport, PassStatus, RenderRequest};
use shaderlab::shader::ParamValue;

fn ran(report: &FrameReport) -> Vec<&str> {
    report.passes.iter().filter(|p| p.status == PassStatus::Ran).map(|p| p.name.as_str()).collect()
}

#[test]
fn frames_rerun_only_what_changed() {
    let gpu = common::gpu();
    let prepared = common::preset("bloom-seed.ron", (48, 32), &[], None);
    let mut document = Document::new(prepared.preset.clone());
    let mut renderer = document.build(&gpu, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), 9);

    let idle = renderer.render(&gpu).expect("renders");
    assert!(ran(&idle).is_empty(), "nothing changed, nothing runs: {:?}", ran(&idle));
    assert!(idle.passes.iter().all(|p| p.status == PassStatus::Cached && p.draws == 0));

    document.set_param(&mut renderer, &gpu, "combine", "intensity", ParamValue::Number(0.5)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["combine"]);
    let incremental = renderer.read(&gpu, "combine").expect("reads");
    let full = common::preset("bloom-seed.ron", (48, 32), &["combine.intensity=0.5"], None);
    let mut fresh =
        Document::new(full.preset.clone()).build(&gpu, &full.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(incremental, fresh.read(&gpu, "combine").expect("reads"), "the cached passes are still right");

    document.set_param(&mut renderer, &gpu, "blur2", "sample_distance", ParamValue::Number(0.03)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["blur2", "blur3_h", "blur3", "combine"]);

    let mut scene = document.authored().scene.clone();
    scene.camera.yaw += 10.0;
    document.set_scene(&mut renderer, &gpu, scene).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), 9, "everything depends on original");

    let error =
        document.set_param(&mut renderer, &gpu, "combine", "intensty", ParamValue::Number(1.0)).expect_err("unknown");
    assert!(error.to_string().contains("intensty"));
}

/// Intensity 0: combine reads no blur level, so the bright and blur passes
/// are skipped and combine is a copy of the original; they rerun, with what
/// changed meanwhile, once the intensity is back.
#[test]
fn intensity_zero_skips_the_bright_and_blur_passes() {
    let gpu = common::gpu();
    let prepared = common::preset("bloom-gaussian.ron", (48, 32), &[], None);
    let mut document = Document::new(prepared.preset.clone());
    let mut renderer = document.build(&gpu, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    document.set_param(&mut renderer, &gpu, "bloom", "intensity", ParamValue::Number(0.0)).expect("sets");
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(ran(&report), ["bloom"]);
    let skipped = report.passes.iter().filter(|p| p.status == PassStatus::Skipped).count();
    assert_eq!(skipped, 7, "bright and the six blur passes");
    assert_eq!(renderer.read(&gpu, "bloom").expect("reads"), renderer.read(&gpu, "original").expect("reads"), "a copy");

    let mut scene = document.authored().scene.clone();
    scene.camera.yaw += 20.0;
    document.set_scene(&mut renderer, &gpu, scene).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["original", "bloom"], "the skipped passes stay skipped");
    assert!(!renderer.needs_frame(), "a skipped pass asks for no frame");

    document.set_param(&mut renderer, &gpu, "bloom", "intensity", ParamValue::Number(1.0)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), 8, "everything but the unchanged original");
    let full = common::preset("bloom-gaussian.ron", (48, 32), &["camera.yaw=50"], None);
    let mut fresh =
        Document::new(full.preset.clone()).build(&gpu, &full.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(renderer.read(&gpu, "bloom").expect("reads"), fresh.read(&gpu, "bloom").expect("reads"));
}

/// σ wide enough at a test's size (2.4, 7.2 and 22 px at 48 high) for the
/// dual filter to make its two wider levels with its chain.
const CHAIN_SIGMA: &str = "bloom.sigma=0.05,0.15,0.45";

/// Nothing to bloom: once the probe of the bright pass finds no texel above
/// the threshold, the following frames skip the bloom node's levels (the
/// dual filter's chain, and the narrow level blurred exactly; their textures
/// cleared to zero instead) and the node's output is what the whole chain
/// gives. When a highlight appears, the probe sees it in that frame and the
/// frame after catches up, ending where a fresh render is.
#[test]
fn a_bloom_with_nothing_to_bloom_skips_its_chain() {
    let gpu = common::gpu();
    let dim = common::preset("bloom-dual.ron", (64, 48), &["original.ks=0", "original.kd=0.5", CHAIN_SIGMA], None);
    let request = RenderRequest { skip_zero_chains: true, ..Default::default() };
    let mut document = Document::new(dim.preset.clone());
    let mut renderer = document.build(&gpu, &dim.base_dir, &request).expect("builds");
    let parts = document.expansion().passes_of("bloom").count();
    let chain = document.expansion().passes_of("bloom").filter(|p| p.name.contains("-down")).count();
    assert!(chain >= 2, "{chain}");
    let levels = parts - 2;
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), parts + 1, "the first frame runs everything");
    let full_chain = renderer.read(&gpu, "bloom").expect("reads");

    renderer.set_time(1.0);
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(ran(&report), ["original", "bloom-bright", "bloom"], "the levels are skipped");
    let skipped = report.passes.iter().filter(|p| p.status == PassStatus::Skipped).count();
    assert_eq!(skipped, levels);
    assert_eq!(renderer.read(&gpu, "bloom").expect("reads"), full_chain, "the output is unchanged");
    assert!(!renderer.needs_frame());

    document.set_param(&mut renderer, &gpu, "original", "ks", ParamValue::Number(0.6)).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["original", "bloom-bright", "bloom"], "a frame late");
    assert!(renderer.needs_frame(), "the probe saw the highlight: the levels have to catch up");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")).len(), levels + 1, "the levels and the output");
    let lit = common::preset("bloom-dual.ron", (64, 48), &["original.kd=0.5", CHAIN_SIGMA], None);
    let mut fresh =
        Document::new(lit.preset.clone()).build(&gpu, &lit.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(renderer.read(&gpu, "bloom").expect("reads"), fresh.read(&gpu, "bloom").expect("reads"));
}

/// The toon ramp is generated from `levels`: changing it on a running
/// renderer gives the picture a fresh render at that count gives.
#[test]
fn changing_the_toon_levels_regenerates_the_ramp() {
    let gpu = common::gpu();
    let prepared = common::preset("toon.ron", (64, 48), &[], None);
    let mut document = Document::new(prepared.preset.clone());
    let mut renderer = document.build(&gpu, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    document.set_param(&mut renderer, &gpu, "original", "levels", ParamValue::Number(3.0)).expect("sets");
    renderer.render(&gpu).expect("renders");
    let three = common::preset("toon.ron", (64, 48), &["original.levels=3"], None);
    let mut fresh =
        Document::new(three.preset.clone()).build(&gpu, &three.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    let output = &prepared.preset.output;
    assert_eq!(renderer.read(&gpu, output).expect("reads"), fresh.read(&gpu, output).expect("reads"));
}

/// Demand: with only the bright pass demanded (what the editor's panels
/// show), a camera move reruns the original and the bright pass alone; the
/// rest keeps its change and catches up once the output is demanded again.
#[test]
fn only_what_is_demanded_runs() {
    let gpu = common::gpu();
    let prepared = common::preset("bloom.ron", (48, 32), &[CHAIN_SIGMA], None);
    let all = prepared.enabled_passes().expect("expands");
    let request = RenderRequest { outputs: all.clone(), ..Default::default() };
    let mut document = Document::new(prepared.preset.clone());
    let mut renderer = document.build(&gpu, &prepared.base_dir, &request).expect("builds");
    renderer.render(&gpu).expect("renders");
    renderer.set_demand(["bloom-bright"]);
    let mut scene = document.authored().scene.clone();
    scene.camera.yaw += 20.0;
    document.set_scene(&mut renderer, &gpu, scene).expect("sets");
    assert_eq!(ran(&renderer.render(&gpu).expect("renders")), ["original", "bloom-bright"]);
    assert!(!renderer.needs_frame(), "nothing demanded is out of date");
    renderer.set_demand(["bloom"]);
    assert!(renderer.needs_frame());
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(ran(&report).len(), all.len() - 2, "all but original and bright");
    let moved = common::preset("bloom.ron", (48, 32), &["camera.yaw=50", CHAIN_SIGMA], None);
    let mut fresh =
        Document::new(moved.preset.clone()).build(&gpu, &moved.base_dir, &RenderRequest::default()).expect("builds");
    fresh.render(&gpu).expect("renders");
    assert_eq!(renderer.read(&gpu, "bloom").expect("reads"), fresh.read(&gpu, "bloom").expect("reads"));
}

/// A bloom node's parameters change its passes in place: a new σ rewrites
/// the fitted weights of the same chain, a new method rebuilds the node's
/// passes from other shaders — and neither reruns the scene. Each ends on
/// the picture a fresh render with the changed preset gives.
#[test]
fn a_node_follows_its_parameters_without_rerunning_the_scene() {
    let gpu = common::gpu();
    let prepared = common::preset("bloom-dual.ron", (64, 48), &[CHAIN_SIGMA], None);
    let mut document = Document::new(prepared.preset.clone());
    let mut renderer = document.build(&gpu, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    let same_shape = ParamValue::Vector(vec![0.05, 0.16, 0.46]);
    document.set_param(&mut renderer, &gpu, "bloom", "sigma", same_shape).expect("sets");
    let report = renderer.render(&gpu).expect("renders");
    assert!(!ran(&report).contains(&"original"), "{:?}", ran(&report));
    assert!(ran(&report).contains(&"bloom"), "{:?}", ran(&report));
    let fresh_of = |settings: &[&str]| {
        let job = common::preset("bloom-dual.ron", (64, 48), settings, None);
        let mut fresh =
            Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &RenderRequest::default()).expect("builds");
        fresh.render(&gpu).expect("renders");
        fresh.read(&gpu, "bloom").expect("reads")
    };
    assert_eq!(renderer.read(&gpu, "bloom").expect("reads"), fresh_of(&["bloom.sigma=0.05,0.16,0.46"]));

    document.set_param(&mut renderer, &gpu, "bloom", "method", ParamValue::Name("gaussian".into())).expect("sets");
    assert!(document.expansion().preset.pass("bloom-blur3").is_some(), "the Gaussian's levels");
    assert!(document.expansion().preset.pass("bloom-down1").is_none(), "no chain");
    let report = renderer.render(&gpu).expect("renders");
    assert!(!ran(&report).contains(&"original"), "the scene is kept: {:?}", ran(&report));
    assert_eq!(
        renderer.read(&gpu, "bloom").expect("reads"),
        fresh_of(&["bloom.sigma=0.05,0.16,0.46", "bloom.method=gaussian"])
    );
    assert_eq!(
        document.authored().pass("bloom").and_then(|p| p.params.get("method")),
        Some(&ParamValue::Name("gaussian".into()))
    );

    let error = document
        .set_param(&mut renderer, &gpu, "bloom-bright", "threshold", ParamValue::Number(0.5))
        .expect_err("generated");
    assert!(error.to_string().contains("generated by the effect node bloom"), "{error}");
    let error = document
        .set_param(&mut renderer, &gpu, "bloom", "method", ParamValue::Name("box".into()))
        .expect_err("no such method");
    assert!(error.to_string().contains("dual"), "{error}");
    assert!(document.expansion().preset.pass("bloom-blur3").is_some(), "a refused change changes nothing");
}
