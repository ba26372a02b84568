//! A frame spread over UI frames: recorded a budget at a time (heavy render
//! passes a band of rows at a time) it leaves every texture as one recorded
//! whole does; in the editor the views keep the last finished picture while
//! a frame is under way, the status bar says so, and changes made meanwhile
//! are rendered once, at their latest, not queued one by one.

use crate::common;
use crate::editor::editor;

use egui_kittest::kittest::Queryable;
use shaderlab::document::Document;
use shaderlab::gpu::TextureData;
use shaderlab::graph::RenderRequest;

fn bits(data: &TextureData) -> Vec<[u32; 4]> {
    data.texels.iter().map(|texel| texel.map(f32::to_bits)).collect()
}

#[test]
fn a_frame_recorded_in_bands_over_many_calls_equals_one_recorded_whole() {
    let gpu = common::gpu();
    // A scene pass with an outline, filter passes, and compute passes (recorded whole).
    for (preset, settings) in [("toon-bloom.ron", &[][..]), ("bloom.ron", &["bloom.method=gaussian-compute"][..])] {
        let job = common::preset(preset, (160, 96), settings, None);
        let outputs = job.enabled_passes().expect("expands");
        let request = RenderRequest { outputs: outputs.clone(), ..Default::default() };
        let mut whole = Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &request).expect("builds");
        let report = whole.render(&gpu).expect("renders");
        let mut banded = Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &request).expect("builds");
        let mut calls = 0;
        let banded_report = loop {
            calls += 1;
            assert!(banded.frame_progress().is_some() || calls == 1, "{preset}: the frame stays under way");
            // A hundredth of a millisecond: one band (16 rows at least) or one dispatch a call.
            if let Some(report) = banded.render_within(&gpu, Some(0.01)).expect("renders") {
                break report;
            }
        };
        assert!(banded.frame_progress().is_none() && !banded.needs_frame());
        let ran = report.passes.iter().filter(|pass| pass.ms.is_some()).count();
        assert!(calls > ran, "{preset}: {calls} calls for {ran} passes: the render passes were banded");
        let draws = |report: &shaderlab::graph::FrameReport| report.passes.iter().map(|p| p.draws).collect::<Vec<_>>();
        assert_eq!(draws(&banded_report), draws(&report), "{preset}: each pass's draws, not each band's");
        for name in &outputs {
            let expected = whole.read(&gpu, name).expect("reads");
            let got = banded.read(&gpu, name).expect("reads");
            assert!(bits(&got) == bits(&expected), "{preset}: pass {name} differs when recorded in bands");
        }
    }
}

#[test]
fn changes_while_a_frame_is_under_way_keep_its_picture_and_are_rendered_once_at_their_latest() {
    let dir = tempfile::tempdir().expect("temp dir");
    let text = std::fs::read_to_string(common::project("presets/bloom-gaussian.ron"))
        .expect("reads")
        .replace("size: (1280, 720)", "size: (192, 128)");
    let path = dir.path().join("heavy.ron");
    std::fs::write(&path, text).expect("write");
    let mut harness = editor(&path);
    let before = harness.state_mut().workbench.texture_data("bloom").cloned().expect("a first picture");
    // The least budget: each UI frame records a band or two.
    harness.state_mut().workbench.pacing.floor_ms = Some(0.01);

    let generation = harness.state().workbench.generation;
    let turn = |harness: &mut egui_kittest::Harness<'_, shaderlab::app::EditorApp>, yaw: f32| {
        let mut scene = harness.state().workbench.preset().scene.clone();
        scene.camera.yaw += yaw;
        harness.state_mut().workbench.set_scene(scene);
        harness.run_steps(1);
    };
    turn(&mut harness, 10.0);
    assert!(harness.state().workbench.renderer().expect("built").frame_progress().is_some(), "a frame is under way");
    harness.get_by_label_contains("rendering a frame");
    assert!(
        bits(harness.state_mut().workbench.texture_data("bloom").expect("a picture")) == bits(&before),
        "the last finished picture stays while the frame is under way"
    );
    // Three more changes while it renders.
    for _ in 0..3 {
        turn(&mut harness, 5.0);
    }
    assert_eq!(harness.state().workbench.generation, generation, "still the first frame");
    let mut steps = 0;
    while harness.state().workbench.renderer().expect("built").needs_frame() {
        harness.run_steps(1);
        steps += 1;
        assert!(steps < 10_000, "the frames end");
    }
    assert_eq!(
        harness.state().workbench.generation - generation,
        2,
        "the frame under way, then one with the latest camera: no frame for each change"
    );
    assert!(harness.query_by_label_contains("rendering a frame").is_none());

    let workbench = &mut harness.state_mut().workbench;
    let shown = workbench.texture_data("bloom").cloned().expect("the output");
    let request = RenderRequest { outputs: vec!["bloom".to_string()], ..Default::default() };
    let mut fresh = workbench.document().build(&workbench.gpu, &workbench.base_dir, &request).expect("builds");
    fresh.render(&workbench.gpu).expect("renders");
    let expected = fresh.read(&workbench.gpu, "bloom").expect("reads");
    assert!(bits(&shown) == bits(&expected), "the final picture is a fresh render of the latest camera");
}
