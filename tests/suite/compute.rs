//! Compute passes, from the binding convention in docs/languages/wgsl.md alone: a user's
//! shader (`tests/compute/invert.wgsl`, one minus its input) runs through a
//! preset and the command line with no engine change and is right within f16
//! rounding; one that does not fit its pass is refused at its line; a
//! workgroup beyond the device is refused with the limit named; and the
//! schedule and hot reload treat it as any pass (cached when nothing
//! changed, culled when not wanted, rebuilt from a changed file).

use std::path::{Path, PathBuf};

use shaderlab::document::Document;
use shaderlab::graph::{PassStatus, RenderRequest};
use shaderlab::image_file::{read_image, write_image};
use shaderlab::preset::parse_preset;
use shaderlab::shader::{PassInterface, ShaderSource, check_shader};

use crate::common;

const SIZE: (u32, u32) = (40, 28);

/// A folder with an input image, the invert shader and a preset running it.
fn invert_preset(dir: &Path) -> PathBuf {
    write_image(&dir.join("input.exr"), &common::test_image(SIZE)).expect("writes");
    std::fs::copy(common::project("tests/compute/invert.wgsl"), dir.join("invert.wgsl")).expect("copies");
    let text = format!(
        r#"Preset(version: 1, name: "invert", size: ({}, {}), passes: [
            (name: "original", image: "input.exr"),
            (name: "invert", compute: "invert.wgsl", inputs: ["original"]),
            (name: "unused", compute: "invert.wgsl", inputs: ["original"]),
        ], output: "invert")"#,
        SIZE.0, SIZE.1
    );
    let path = dir.join("invert.ron");
    std::fs::write(&path, text).expect("writes");
    path
}

#[test]
fn a_compute_pass_written_from_the_convention_runs_through_a_preset() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = invert_preset(dir.path());
    let out = dir.path().join("out.exr");
    let output = common::binary()
        .args(["render", preset.to_str().unwrap(), "-o", out.to_str().unwrap(), "--json"])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let pass = |name: &str| report["passes"].as_array().and_then(|p| p.iter().find(|p| p["name"] == name)).cloned();
    let invert = pass("invert").expect("the compute pass is reported");
    assert_eq!(invert["status"], "ran");
    assert_eq!(invert["workgroup_size"], serde_json::json!([8, 8, 1]));
    assert_eq!(pass("unused").map(|p| p["status"].clone()), Some("culled".into()), "what nothing reads is culled");

    let input = read_image(&dir.path().join("input.exr")).expect("reads");
    let inverted = read_image(&out).expect("reads");
    let mut worst = 0.0f32;
    for (given, got) in input.texels.iter().zip(&inverted.texels) {
        for channel in 0..4 {
            let expected = if channel == 3 { given[3] } else { 1.0 - given[channel] };
            // rgba16float keeps 11 significant bits; lavapipe's storage writes
            // truncate rather than round, so one unit in the last place.
            let bound = expected.abs() * 2f32.powi(-10) + 2f32.powi(-24);
            let error = (got[channel] - expected).abs();
            assert!(error <= bound, "channel {channel}: {} against {expected}", got[channel]);
            worst = worst.max(error);
        }
    }
    println!("compute invert: worst error {worst:e}");
}

#[test]
fn a_compute_pass_reruns_only_when_something_changed() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset_path = invert_preset(dir.path());
    let text = std::fs::read_to_string(&preset_path).expect("reads");
    let preset = parse_preset(&text, &preset_path).expect("parses");
    let gpu = common::gpu();
    let mut document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, dir.path(), &RenderRequest::default()).expect("builds");
    let status =
        |report: &shaderlab::graph::FrameReport| report.passes.iter().find(|p| p.name == "invert").map(|p| p.status);
    assert_eq!(status(&renderer.render(&gpu).expect("renders")), Some(PassStatus::Ran));
    assert_eq!(status(&renderer.render(&gpu).expect("renders")), Some(PassStatus::Cached), "nothing changed");
    renderer.set_time(1.0);
    assert_eq!(status(&renderer.render(&gpu).expect("renders")), Some(PassStatus::Ran), "the Frame changed");

    // Reloaded from a changed file, as a save in the editor or `watch` would: a copy now.
    let shader = dir.path().join("invert.wgsl");
    let text = std::fs::read_to_string(&shader).expect("reads");
    std::fs::write(&shader, text.replace("1.0 - texel.rgb", "texel.rgb")).expect("writes");
    document.reload_pass(&mut renderer, &gpu, "invert").expect("reloads");
    assert_eq!(status(&renderer.render(&gpu).expect("renders")), Some(PassStatus::Ran), "the reloaded pass reruns");
    let (copied, original) =
        (renderer.read(&gpu, "invert").expect("reads"), renderer.read(&gpu, "original").expect("reads"));
    for (got, given) in copied.texels.iter().zip(&original.texels) {
        for channel in 0..4 {
            assert!((got[channel] - given[channel]).abs() <= given[channel].abs() * 2f32.powi(-10) + 2f32.powi(-24));
        }
    }
}

/// The check of `text` as the compute pass of the invert preset would run it.
fn check(text: &str) -> Result<(), (Option<u32>, String)> {
    let source = ShaderSource::new("user.wgsl", text);
    let interface = PassInterface::Compute { inputs: 1, output: naga::StorageFormat::Rgba16Float };
    check_shader(&source, interface).map(drop).map_err(|diagnostic| (diagnostic.line, diagnostic.message))
}

#[test]
fn a_compute_shader_that_does_not_fit_its_pass_is_refused_at_its_line() {
    let good = std::fs::read_to_string(common::project("tests/compute/invert.wgsl")).expect("reads");
    assert_eq!(check(&good), Ok(()));
    let line_of = |text: &str, needle: &str| text.lines().position(|line| line.contains(needle)).map(|i| i as u32 + 1);

    let wrong_format = good.replace("rgba16float, write", "rgba32float, write");
    let (line, message) = check(&wrong_format).expect_err("the pass is rgba16float");
    assert_eq!(line, line_of(&wrong_format, "@group(3)"), "{message}");
    assert!(message.contains("rgba16float") && message.contains("rgba32float"), "{message}");

    let three_d = good.replace("@workgroup_size(8, 8, 1)", "@workgroup_size(8, 8, 2)");
    let (line, message) = check(&three_d).expect_err("a compute pass is 2D");
    assert_eq!(line, line_of(&three_d, "fn cs_main"), "{message}");
    assert!(message.contains("2D"), "{message}");

    let no_output = good
        .replace("@group(3) @binding(0) var output: texture_storage_2d<rgba16float, write>;", "")
        .replace("textureStore(output, id.xy, vec4<f32>(1.0 - texel.rgb, texel.a));", "");
    let (line, message) = check(&no_output).expect_err("nothing written");
    assert_eq!(line, line_of(&no_output, "fn cs_main"), "{message}");
    assert!(message.contains("@group(3) @binding(0)"), "{message}");

    let fragment =
        good.replace("@compute @workgroup_size(8, 8, 1)\nfn cs_main", "@compute @workgroup_size(8, 8, 1)\nfn main");
    let (line, message) = check(&fragment).expect_err("no cs_main");
    assert!(line.is_some() && message.contains("cs_main"), "{message}");
}

#[test]
fn a_workgroup_beyond_the_device_is_refused_with_the_limit_named() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset_path = invert_preset(dir.path());
    let shader = dir.path().join("invert.wgsl");
    let text = std::fs::read_to_string(&shader).expect("reads");
    std::fs::write(&shader, text.replace("@workgroup_size(8, 8, 1)", "@workgroup_size(1024, 1024, 1)"))
        .expect("writes");
    let preset = parse_preset(&std::fs::read_to_string(&preset_path).expect("reads"), &preset_path).expect("parses");
    let gpu = common::gpu();
    let error =
        Document::new(preset.clone()).build(&gpu, dir.path(), &RenderRequest::default()).err().expect("refused");
    let message = error.to_string();
    let limit = gpu.device.limits().max_compute_invocations_per_workgroup;
    assert!(message.contains("1024, 1024, 1") && message.contains("this device"), "{message}");
    assert!(message.contains(&limit.to_string()) || message.contains("per workgroup axis"), "{message}");
}

#[test]
fn a_compute_shader_writing_outside_its_texture_is_harmless() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset_path = invert_preset(dir.path());
    let shader = dir.path().join("invert.wgsl");
    let text = std::fs::read_to_string(&shader).expect("reads");
    // No bounds check, and a second store far past the edge.
    let careless = text
        .replace(r#"    if (f32(id.x) >= frame.resolution.x || f32(id.y) >= frame.resolution.y) {
        return;
    }
"#, "")
        .replace(
            "textureStore(output, id.xy, vec4<f32>(1.0 - texel.rgb, texel.a));",
            "textureStore(output, id.xy, vec4<f32>(1.0 - texel.rgb, texel.a));\n    textureStore(output, id.xy + vec2<u32>(1000u, 70000u), vec4<f32>(9.0));",
        );
    assert_ne!(careless, text);
    std::fs::write(&shader, careless).expect("writes");
    let preset = parse_preset(&std::fs::read_to_string(&preset_path).expect("reads"), &preset_path).expect("parses");
    let gpu = common::gpu();
    let document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, dir.path(), &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    let inverted = renderer.read(&gpu, "invert").expect("reads");
    assert!(
        inverted.texels.iter().all(|texel| texel.iter().all(|v| v.is_finite() && *v != 9.0)),
        "nothing landed from outside"
    );
    assert!(gpu.lost().is_none());
}

#[test]
fn the_bundled_compute_vignette_matches_its_f64_reference() {
    use shaderlab::reference::{Image64, vignette};

    let job = common::preset("vignette.ron", (48, 36), &[], None);
    let gpu = common::gpu();
    let request = RenderRequest { outputs: vec!["original".into(), "vignette".into()], ..Default::default() };
    let document = Document::new(job.preset.clone());
    let mut renderer = document.build(&gpu, &job.base_dir, &request).expect("builds");
    renderer.render(&gpu).expect("renders");
    let original = Image64::from(&renderer.read(&gpu, "original").expect("reads"));
    let expected = vignette(&original, 0.5);
    let got = renderer.read(&gpu, "vignette").expect("reads");
    for (got, expected) in got.texels.iter().zip(&expected.texels) {
        for channel in 0..4 {
            let bound = expected[channel].abs() * 2f64.powi(-10) + 2f64.powi(-24);
            assert!(
                (f64::from(got[channel]) - expected[channel]).abs() <= bound,
                "{} against {}",
                got[channel],
                expected[channel]
            );
        }
    }
}

/// The compute Gaussian takes the fragment one's taps in the same order, so
/// its colour is the same, bit for bit, and so is the node's output; a
/// workgroup whose line holds no colour within its reach takes no tap and
/// stores transparent black, where the fragment Gaussian drawing every
/// texel blurs the alpha (which no pass reads) and gives the same +0 colour.
#[test]
fn the_compute_gaussian_gives_the_fragment_gaussians_picture_bit_for_bit() {
    let gpu = common::gpu();
    let render = |name: &str| {
        // Every texel drawn: the fragment Gaussian's alpha is then blurred everywhere.
        let job = common::preset(name, (320, 180), &["bloom.live_tiles=0"], None);
        let mut outputs: Vec<String> = (1..=3).map(|level| common::part(&format!("blur{level}"))).collect();
        outputs.push("bloom".to_string());
        let request = RenderRequest { outputs: outputs.clone(), ..Default::default() };
        let document = Document::new(job.preset.clone());
        let mut renderer = document.build(&gpu, &job.base_dir, &request).expect("builds");
        renderer.render(&gpu).expect("renders");
        outputs.iter().map(|pass| renderer.read(&gpu, pass).expect("reads")).collect::<Vec<_>>()
    };
    let (fragment, compute) = (render("bloom-gaussian.ron"), render("bloom-compute.ron"));
    let colour = |texel: &[f32; 4]| [texel[0], texel[1], texel[2]].map(f32::to_bits);
    let node = fragment.len() - 1;
    for level in 0..node {
        let (fragment, compute) = (&fragment[level].texels, &compute[level].texels);
        let differing = fragment.iter().zip(compute).filter(|(f, c)| colour(f) != colour(c)).count();
        assert_eq!(differing, 0, "level {}: the same taps in the same order give the same colour", level + 1);
        let skipped = compute.iter().zip(fragment).filter(|(c, f)| c[3] == 0.0 && f[3] != 0.0).count();
        assert!(skipped > 0, "level {}: the lines without colour were skipped", level + 1);
        let coloured = compute.iter().filter(|c| c[3] == 0.0 && colour(c) != [0; 3]).count();
        assert_eq!(coloured, 0, "level {}: a skipped texel has no colour", level + 1);
    }
    assert!(fragment[node] == compute[node], "the node's output, alpha too, texel for texel");
}
