//! Feedback: an input `NAME@prev` reads NAME as the previous frame left it.
//! The bundled `accumulate.ron` (`accum` reads `["original", "accum@prev"]`,
//! 0.5 × this frame + 0.5 × the last) gives (1 − 0.5^N) × original after
//! `render --frames N`; with nothing changed and no new frame nothing reruns;
//! a new frame reruns it; a reset starts from zero again.

use shaderlab::document::Document;
use shaderlab::graph::{PassStatus, RenderRequest, Renderer};
use shaderlab::image_file::read_image;

use crate::common;

/// One unit in the last place of an rgba16float value, a rounding per frame.
fn half_ulps(value: f32, ulps: f32) -> f32 {
    value.abs() * 2f32.powi(-11) * ulps + 2f32.powi(-24)
}

#[test]
fn accumulation_over_n_frames_gives_one_minus_a_half_to_the_n() {
    let dir = tempfile::tempdir().expect("temp dir");
    for frames in [1u32, 5] {
        let out = dir.path().join(format!("frames{frames}"));
        let output = common::binary()
            .args(["render", "presets/accumulate.ron", "--size", "48x32", "--pass", "all", "--frames"])
            .arg(frames.to_string())
            .args(["-o", out.to_str().unwrap(), "--json"])
            .output()
            .expect("runs");
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let original = read_image(&out.join("original.exr")).expect("reads");
        let accum = read_image(&out.join("accum.exr")).expect("reads");
        let scale = 1.0 - 0.5f32.powi(frames as i32);
        for (given, got) in original.texels.iter().zip(&accum.texels) {
            for channel in 0..4 {
                let expected = scale * given[channel];
                // Each frame rounds once to f16 (half a unit), and the blend halves what came before.
                assert!(
                    (got[channel] - expected).abs() <= half_ulps(expected, 2.0),
                    "{frames} frames: {} against {expected}",
                    got[channel]
                );
            }
        }
    }
}

#[test]
fn a_feedback_pass_reruns_with_each_new_frame_and_only_then() {
    let job = common::preset("accumulate.ron", (32, 24), &[], None);
    let gpu = common::gpu();
    let mut renderer =
        Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &RenderRequest::default()).expect("builds");
    let accum = |renderer: &mut Renderer| {
        let report = renderer.render(&gpu).expect("renders");
        report.passes.iter().find(|pass| pass.name == "accum").map(|pass| pass.status)
    };
    assert_eq!(accum(&mut renderer), Some(PassStatus::Ran));
    let first = renderer.read(&gpu, "accum").expect("reads");
    assert_eq!(accum(&mut renderer), Some(PassStatus::Cached), "paused, nothing changed: nothing reruns");
    renderer.advance_frame(1.0 / 60.0);
    assert_eq!(renderer.frame_index(), 1);
    assert_eq!(accum(&mut renderer), Some(PassStatus::Ran), "a new frame reruns it");
    let second = renderer.read(&gpu, "accum").expect("reads");
    assert_ne!(first, second, "it read what the first frame left");

    renderer.reset_frames(&gpu).expect("resets");
    assert_eq!(renderer.frame_index(), 0);
    assert_eq!(accum(&mut renderer), Some(PassStatus::Ran));
    assert_eq!(renderer.read(&gpu, "accum").expect("reads"), first, "a reset starts from zero again");
}

#[test]
fn in_the_editor_play_reruns_the_feedback_pass_every_frame_and_pause_stops_it() {
    use egui::Key;
    use egui_kittest::kittest::Queryable;

    let dir = tempfile::tempdir().expect("temp dir");
    let text = std::fs::read_to_string(common::project("presets/accumulate.ron")).expect("reads");
    let path = dir.path().join("accumulate.ron");
    std::fs::write(&path, text.replace("size: (512, 512)", "size: (48, 32)")).expect("writes");
    let mut harness = crate::editor::editor(&path);
    let ran = |harness: &egui_kittest::Harness<'_, shaderlab::app::EditorApp>| {
        harness.state().workbench.last_report.as_ref().and_then(|report| {
            report.passes.iter().find(|pass| pass.name == "accum").map(|pass| pass.status == PassStatus::Ran)
        })
    };
    let frames = |harness: &egui_kittest::Harness<'_, shaderlab::app::EditorApp>| {
        harness.state().workbench.renderer().map(Renderer::frame_index)
    };

    harness.key_press(Key::Space);
    harness.run_steps(1);
    assert!(harness.state().playing);
    let (start, generation) = (frames(&harness), harness.state().workbench.generation);
    harness.run_steps(5);
    assert_eq!(ran(&harness), Some(true));
    assert_eq!(frames(&harness), start.map(|f| f + 5), "one frame per UI frame while playing");
    assert_eq!(harness.state().workbench.generation, generation + 5, "accum reran in each");

    harness.key_press(Key::Space);
    harness.run_steps(2);
    let (paused_at, generation) = (frames(&harness), harness.state().workbench.generation);
    harness.run_steps(5);
    assert_eq!(
        (frames(&harness), harness.state().workbench.generation),
        (paused_at, generation),
        "paused: nothing reruns"
    );

    harness.get_by_label("Step").click();
    harness.run_steps(2);
    assert_eq!(frames(&harness), paused_at.map(|f| f + 1), "Step renders one frame");
    assert_eq!(harness.state().workbench.generation, generation + 1);
    harness.get_by_label("Reset time").click();
    harness.run_steps(2);
    assert_eq!(frames(&harness), Some(0));
}

#[test]
fn the_accumulation_matches_its_f64_reference_frame_by_frame() {
    use shaderlab::reference::{Image64, accumulate};

    let job = common::preset("accumulate.ron", (32, 24), &[], None);
    let gpu = common::gpu();
    let request = RenderRequest { outputs: vec!["original".into(), "accum".into()], ..Default::default() };
    let mut renderer = Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &request).expect("builds");
    renderer.render(&gpu).expect("renders");
    let original = Image64::from(&renderer.read(&gpu, "original").expect("reads"));
    let mut previous = Image64::new(original.width, original.height);
    for frame in 1..=4 {
        let got = renderer.read(&gpu, "accum").expect("reads");
        // The reference runs from what the GPU kept (its f16 texture), so each frame's own error is measured.
        let expected = accumulate(&original, &previous, 0.5);
        for (got, expected) in got.texels.iter().zip(&expected.texels) {
            for channel in 0..4 {
                let error = (f64::from(got[channel]) - expected[channel]).abs();
                // One unit in the last place: lavapipe truncates to f16 rather than rounding.
                assert!(error <= expected[channel].abs() * 2f64.powi(-10) + 2f64.powi(-24), "frame {frame}: {error}");
            }
        }
        previous = Image64::from(&got);
        renderer.advance_frame(frame as f32 / 60.0);
        renderer.render(&gpu).expect("renders");
    }
}

#[test]
fn a_nan_that_enters_the_loop_is_gone_once_its_source_is() {
    let dir = tempfile::tempdir().expect("temp dir");
    // A source that is NaN on the first frame only, then 1.
    std::fs::write(
        dir.path().join("flash.wgsl"),
        "#import shaderlab::frame\n\n@fragment\nfn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {\n    \
         let zero = frame.time * 0.0;\n    return select(vec4<f32>(1.0), vec4<f32>(zero / zero), frame.frame_index == 0u);\n}\n",
    )
    .expect("writes");
    let text = r#"Preset(version: 1, name: "nan loop", size: (8, 8), passes: [
        (name: "flash", filter: "flash.wgsl"),
        (name: "accum", filter: "accumulate.wgsl", inputs: ["flash", "accum@prev"], params: {"history": 0.5}),
    ], output: "accum")"#;
    let preset = shaderlab::preset::parse_preset(text, &dir.path().join("nan.ron")).expect("parses");
    let gpu = common::gpu();
    let mut renderer =
        Document::new(preset.clone()).build(&gpu, dir.path(), &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    let first = renderer.read(&gpu, "accum").expect("reads");
    assert!(first.texels.iter().all(|texel| texel[0].is_nan()), "the NaN entered the loop");
    let mut expected = 0.0;
    for frame in 1..=3 {
        renderer.advance_frame(frame as f32 / 60.0);
        renderer.render(&gpu).expect("renders");
        // The NaN was read back as 0: 0.5, 0.75, 0.875.
        expected = 0.5 + 0.5 * expected;
        let texels = renderer.read(&gpu, "accum").expect("reads").texels;
        assert!(texels.iter().all(|texel| (texel[0] - expected).abs() < 1e-3), "frame {frame}: {:?}", texels[0]);
    }
}

#[test]
fn watch_runs_a_feedback_preset_frame_after_frame() {
    use std::io::{BufRead, BufReader};

    let dir = tempfile::tempdir().expect("temp dir");
    let mut child = common::binary()
        .args(["watch", "presets/accumulate.ron", "--size", "16x16", "-o"])
        .arg(dir.path().join("out.exr"))
        .stdout(std::process::Stdio::piped())
        .spawn()
        .expect("watch starts");
    let stdout = child.stdout.take().expect("stdout");
    let frames: Vec<u64> = BufReader::new(stdout)
        .lines()
        .map_while(Result::ok)
        .filter_map(|line| serde_json::from_str::<serde_json::Value>(&line).ok())
        .filter(|event| event["event"] == "rendered")
        .filter_map(|event| event["frame"].as_u64())
        .take(4)
        .collect();
    let _ = child.kill();
    let _ = child.wait();
    assert_eq!(frames, [0, 1, 2, 3], "a new frame each time, without a save");
}

/// A filter of ours that may `discard` starts each frame from transparent
/// black (a texel it discards is zero, not what the last frame left), while
/// one that writes every texel is not cleared first (#42: the clear cost as
/// much as the draw on llvmpipe) and shows this frame's values everywhere.
#[test]
fn a_filter_that_discards_starts_each_frame_from_black_and_one_that_cannot_is_not_cleared() {
    let dir = tempfile::tempdir().expect("temp dir");
    let sometimes = r#"#import shaderlab::frame

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    if frame.frame_index % 2u == 1u && uv.x < 0.5 {
        discard;
    }
    return vec4<f32>(1.0, f32(frame.frame_index), 0.0, 1.0);
}
"#;
    let always = r#"#import shaderlab::frame

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(uv.x, f32(frame.frame_index), 0.0, 1.0);
}
"#;
    std::fs::write(dir.path().join("sometimes.wgsl"), sometimes).expect("writes");
    std::fs::write(dir.path().join("always.wgsl"), always).expect("writes");
    let text = r#"Preset(version: 1, name: "discards", size: (8, 4), passes: [
        (name: "sometimes", filter: "sometimes.wgsl", format: Rgba32Float),
        (name: "always", filter: "always.wgsl", format: Rgba32Float),
    ], output: "always")"#;
    let preset = shaderlab::preset::parse_preset(text, &dir.path().join("p.ron")).expect("parses");
    let gpu = common::gpu();
    let request = RenderRequest { outputs: vec!["sometimes".into(), "always".into()], ..Default::default() };
    let mut renderer = Document::new(preset).build(&gpu, dir.path(), &request).expect("builds");
    for frame in 0..4u32 {
        if frame > 0 {
            renderer.advance_frame(frame as f32 / 60.0);
        }
        renderer.render(&gpu).expect("renders");
        let sometimes = renderer.read(&gpu, "sometimes").expect("reads");
        let always = renderer.read(&gpu, "always").expect("reads");
        for y in 0..4 {
            for x in 0..8 {
                let drawn = [1.0, frame as f32, 0.0, 1.0];
                let expected = if frame % 2 == 1 && x < 4 { [0.0; 4] } else { drawn };
                assert_eq!(sometimes.texel(x, y), expected, "frame {frame}, texel ({x}, {y}) of the discarding pass");
                assert_eq!(always.texel(x, y)[1], frame as f32, "frame {frame}: every texel is this frame's");
            }
        }
    }
}

/// `render --warm N` renders the first frame N times before the frames
/// proper and starts them again from zero: a preset whose buffer reads its
/// own last frame renders the same texels with it as without.
#[test]
fn warm_up_rounds_leave_the_picture_of_a_feedback_preset_as_it_was() {
    let preset = std::path::Path::new("presets/shadertoy.ron");
    let dir = tempfile::tempdir().expect("temp dir");
    let picture = |warm: &str| {
        let out = dir.path().join(format!("warm{warm}.exr"));
        let args = ["--size", "48x27", "--frames", "4", "--warm", warm, "-o"];
        let output = common::binary().arg("render").arg(preset).args(args).arg(&out).output().expect("runs");
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        read_image(&out).expect("reads")
    };
    assert_eq!(picture("0").texels, picture("2").texels);
}
