//! The command line as tests outside the project use it (the contract `docs/cli/` documents): real
//! binary, real files, real adapter. Errors must be one readable line naming
//! the file or the passes, a non-zero exit, and never a panic.

use crate::common;

use std::path::Path;
use std::process::Output;

fn run(args: &[&str]) -> Output {
    common::binary().args(args).output().expect("the binary runs")
}

fn stderr(output: &Output) -> String {
    String::from_utf8_lossy(&output.stderr).into_owned()
}

/// Asserts a failure with a readable `error:` message containing each of `needles`.
fn assert_fails_with(output: &Output, needles: &[&str]) {
    let message = stderr(output);
    assert!(!output.status.success(), "expected a failure, got success: {message}");
    assert!(!message.contains("panicked"), "a panic: {message}");
    assert!(message.contains("error: "), "no error line: {message}");
    for needle in needles {
        assert!(message.contains(needle), "{needle:?} missing from: {message}");
    }
}

fn json(output: &Output) -> serde_json::Value {
    assert!(output.status.success(), "{}", stderr(output));
    serde_json::from_slice(&output.stdout).expect("one JSON object on stdout")
}

#[test]
fn phong_renders_a_lit_model_to_png() {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("out.png");
    let output = run(&["render", "presets/phong.ron", "-o", out.to_str().expect("utf-8"), "--size", "96x64"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let image = shaderlab::image_file::read_image(&out).expect("a PNG");
    assert_eq!((image.width, image.height), (96, 64));
    let background = image.texel(0, 0);
    let lit = image.texels.iter().filter(|t| t[..3] != background[..3]).count();
    assert!(lit > 96 * 64 / 5, "only {lit} pixels show the model");
    let brightest = image.texels.iter().map(|t| t[0] + t[1] + t[2]).fold(0.0, f32::max);
    assert!(brightest > 2.5, "no specular highlight (brightest {brightest})");
}

#[test]
fn bloom_seed_writes_every_pass_and_culls_what_bright_does_not_need() {
    let dir = tempfile::tempdir().expect("temp dir");
    let folder = dir.path().join("passes");
    let folder = folder.to_str().expect("utf-8");
    let output = run(&["render", "presets/bloom-seed.ron", "-o", folder, "--pass", "all", "--size", "64x48"]);
    assert!(output.status.success(), "{}", stderr(&output));
    for pass in ["original", "bright", "blur1_h", "blur1", "blur2_h", "blur2", "blur3_h", "blur3", "combine"] {
        for extension in ["png", "exr"] {
            assert!(Path::new(folder).join(format!("{pass}.{extension}")).is_file(), "{pass}.{extension}");
        }
    }
    let report = json(&run(&[
        "render",
        "presets/bloom-seed.ron",
        "-o",
        folder,
        "--pass",
        "bright",
        "--size",
        "64x48",
        "--json",
    ]));
    let passes = report["passes"].as_array().expect("passes");
    let count = |status: &str| passes.iter().filter(|p| p["status"] == status).count();
    assert_eq!((count("ran"), count("culled")), (2, 7), "{report}");
    assert!(report["adapter"].is_string() && report["backend"].is_string());
    assert_eq!(report["size"], serde_json::json!([64, 48]));
    assert_eq!(report["outputs"].as_array().map(Vec::len), Some(2));
    let ran = passes.iter().find(|p| p["name"] == "bright").expect("bright");
    assert!(ran["ms"].as_f64().is_some(), "lavapipe has timestamp queries: {ran}");
}

#[test]
fn an_input_image_replaces_a_pass_and_culls_what_fed_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let input = dir.path().join("in.exr");
    let data = shaderlab::gpu::TextureData::filled(32, 16, [2.0, 0.5, 0.0, 1.0]);
    shaderlab::image_file::write_image(&input, &data).expect("writes");
    let out = dir.path().join("bright.exr");
    let report = json(&run(&[
        "render",
        "presets/bloom-seed.ron",
        "-o",
        out.to_str().expect("utf-8"),
        "--pass",
        "bright",
        "--size",
        "32x16",
        "--input",
        &format!("original={}", input.display()),
        "--json",
    ]));
    assert_eq!(report["passes"][0]["status"], "input", "{report}");
    let bright = shaderlab::image_file::read_image(&out).expect("reads");
    assert_eq!(bright.texel(3, 3), [1.0, 0.0, 0.0, 1.0], "smoothstep(0.8, 1, c) per channel");
}

#[test]
fn settings_change_parameters_camera_and_model() {
    let dir = tempfile::tempdir().expect("temp dir");
    let render = |extra: &[&str]| {
        let out = dir.path().join("o.exr");
        let mut args = vec!["render", "presets/phong.ron", "-o", out.to_str().expect("utf-8"), "--size", "48x48"];
        args.extend_from_slice(extra);
        let output = run(&args);
        assert!(output.status.success(), "{}", stderr(&output));
        shaderlab::image_file::read_image(&out).expect("reads")
    };
    let base = render(&[]);
    assert_ne!(base, render(&["--set", "original.ks=0"]));
    assert_ne!(base, render(&["--set", "camera.yaw=120"]));
    assert_ne!(base, render(&["--set", "light.direction=0,0,1"]));
    assert_ne!(base, render(&["--model", "cube"]));
    let output = run(&["render", "presets/phong.ron", "-o", "x.png", "--set", "original.shine=2"]);
    assert_fails_with(&output, &["original", "shine"]);
    let output = run(&["render", "presets/phong.ron", "-o", "x.png", "--set", "camera.zoom=2"]);
    assert_fails_with(&output, &["zoom"]);
}

/// Renders `model` through phong.ron at 64×64 and asserts that it covers
/// more than a few texels.
fn assert_model_renders(model: &Path) {
    let dir = tempfile::tempdir().expect("temp dir");
    let out = dir.path().join("model.png");
    let output = run(&[
        "render",
        "presets/phong.ron",
        "-o",
        out.to_str().expect("utf-8"),
        "--size",
        "64x64",
        "--model",
        model.to_str().expect("utf-8"),
    ]);
    assert!(output.status.success(), "{}: {}", model.display(), stderr(&output));
    let image = shaderlab::image_file::read_image(&out).expect("reads");
    let background = image.texel(0, 0);
    assert!(
        image.texels.iter().filter(|t| t[..3] != background[..3]).count() > 200,
        "{} shows little",
        model.display()
    );
}

#[test]
fn every_shared_model_renders() {
    let Ok(models) = std::fs::read_dir(common::shared_models()) else {
        return common::skipped("every_shared_model_renders", "../shared/models");
    };
    let mut count = 0;
    for entry in models {
        let path = entry.expect("entry").path();
        if path.extension().is_some_and(|e| e == "obj") {
            assert_model_renders(&path);
            count += 1;
        }
    }
    assert!(count >= 7, "found {count} models");
}

/// What the shared models exercise, in a file of the test's own: polygons
/// (quads and a hexagon), no normals, texture coordinates on one object,
/// negative indices on another, three objects in one file.
const EDGE_CASE_MODEL: &str = "o box\n\
    v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n\
    f 1 4 3 2\nf 5 6 7 8\nf 1 2 6 5\nf 4 8 7 3\nf 1 5 8 4\nf 2 3 7 6\n\
    o hexagon\n\
    v 2 0 0\nv 2.5 0.8 0\nv 3.5 0.8 0\nv 4 0 0\nv 3.5 -0.8 0\nv 2.5 -0.8 0\n\
    f -6 -5 -4 -3 -2 -1\n\
    o textured\n\
    v -3 -1 0\nv -2 -1 0\nv -2 1 0\nvt 0 0\nvt 1 0\nvt 1 1\n\
    f 15/1 16/2 17/3\n";

#[test]
fn a_model_with_every_edge_case_the_shared_ones_have_renders() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("edge-cases.obj");
    std::fs::write(&path, EDGE_CASE_MODEL).expect("writes");
    assert_model_renders(&path);
}

#[test]
fn bad_models_name_the_file_and_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    let cases: [(&str, &[u8], Option<&str>); 5] = [
        ("index.obj", b"v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 9\n", Some("index.obj:4")),
        ("nan.obj", b"v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n", Some("nan.obj:2")),
        ("empty.obj", b"# nothing here\nv 0 0 0\n", Some("no faces")),
        ("binary.obj", b"\x89PNG\r\n\x1a\n\x00\x00\xff\xfe", Some("not a text OBJ")),
        ("inf.obj", b"v 0 0 0\nv 1 0 0\nv 0 1e40 0\nf 1 2 3\n", Some("inf.obj:3")),
    ];
    for (name, content, needle) in cases {
        let path = dir.path().join(name);
        std::fs::write(&path, content).expect("write");
        let output = run(&[
            "render",
            "presets/phong.ron",
            "-o",
            "x.png",
            "--size",
            "8x8",
            "--model",
            path.to_str().expect("utf-8"),
        ]);
        assert_fails_with(&output, &[name]);
        if let Some(needle) = needle {
            assert!(stderr(&output).contains(needle), "{name}: {}", stderr(&output));
        }
    }
    let output = run(&["render", "presets/phong.ron", "-o", "x.png", "--model", "missing/nowhere.obj"]);
    assert_fails_with(&output, &["nowhere.obj", "does not exist"]);
}

#[test]
fn graph_errors_name_the_passes() {
    let dir = tempfile::tempdir().expect("temp dir");
    let shaders = common::project("shaders");
    let shaders = shaders.to_str().expect("utf-8");
    let preset =
        |passes: &str| format!(r#"Preset(version: 1, name: "t", size: (8, 8), passes: [{passes}], output: "b")"#);
    let cases = [
        (
            preset(&format!(
                r#"(name: "b", scene: "{shaders}/phong.wgsl"), (name: "b", scene: "{shaders}/phong.wgsl")"#
            )),
            vec!["\"b\"", "unique"],
        ),
        (
            preset(&format!(r#"(name: "b", filter: "{shaders}/brightpass.wgsl", inputs: ["ghost"])"#)),
            vec!["b reads \"ghost\""],
        ),
        (
            preset(&format!(
                r#"(name: "a", filter: "{shaders}/brightpass.wgsl", inputs: ["b"]), (name: "b", filter: "{shaders}/brightpass.wgsl", inputs: ["a"])"#
            )),
            vec!["cycle", "a", "b"],
        ),
        (
            preset(&format!(
                r#"(name: "a", scene: "{shaders}/phong.wgsl", enabled: false), (name: "b", filter: "{shaders}/brightpass.wgsl", inputs: ["a"])"#
            )),
            vec!["a is disabled", "b needs"],
        ),
        (
            preset(&format!(
                r#"(name: "a", scene: "{shaders}/phong.wgsl"), (name: "b", filter: "{shaders}/combine.wgsl", inputs: ["a"])"#
            )),
            vec!["pass b", "combine.wgsl", "1 input"],
        ),
    ];
    for (text, needles) in cases {
        let path = dir.path().join("graph.ron");
        std::fs::write(&path, &text).expect("write");
        let output = run(&["render", path.to_str().expect("utf-8"), "-o", "x.png"]);
        assert_fails_with(&output, &needles);
    }
}

#[test]
fn a_bad_preset_names_its_line_and_column() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("broken.ron");
    std::fs::write(&path, "Preset(\n    version: 1,\n    name: 7,\n)").expect("write");
    let output = run(&["render", path.to_str().expect("utf-8"), "-o", "x.png"]);
    assert_fails_with(&output, &["broken.ron:3:"]);
}

#[test]
fn no_adapter_says_what_to_install_and_exits_2() {
    // No Metal on Linux: asking for it alone leaves no adapter.
    let output = common::binary()
        .env("WGPU_BACKEND", "metal")
        .args(["render", "presets/phong.ron", "-o", "x.png"])
        .output()
        .expect("runs");
    assert_eq!(output.status.code(), Some(2), "{}", stderr(&output));
    assert_fails_with(&output, &["mesa-vulkan-drivers"]);
}

#[test]
fn check_reports_shader_errors_at_their_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("broken.wgsl");
    std::fs::write(&path, "@fragment\nfn fs_main() -> @location(0) vec4<f32> {\n    return vec4<f32>(1.0) * ;\n}\n")
        .expect("write");
    let output = run(&["check", path.to_str().expect("utf-8")]);
    assert_fails_with(&output, &["broken.wgsl:3:"]);
    for preset in ["phong.ron", "gouraud.ron", "toon.ron", "bloom-seed.ron", "bloom.ron"] {
        let output = run(&["check", &format!("presets/{preset}")]);
        assert!(output.status.success(), "{preset}: {}", stderr(&output));
    }
}

#[test]
fn check_says_what_it_checked_and_messages_show_tidy_paths() {
    let output = run(&["check", "presets/bloom.ron", "shaders/copy.wgsl"]);
    assert!(output.status.success(), "{}", stderr(&output));
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert_eq!(stdout.trim(), "checked 1 preset and 13 shaders: no problems");

    // A preset beside a shaders/ folder: the broken shader is named as shaders/…, not presets/../shaders/….
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir_all(dir.path().join("presets")).expect("folder");
    std::fs::create_dir_all(dir.path().join("shaders")).expect("folder");
    std::fs::write(dir.path().join("shaders/brightpass.wgsl"), "this is not WGSL").expect("write");
    std::fs::write(
        dir.path().join("presets/p.ron"),
        r#"Preset(version: 1, name: "p", passes: [(name: "original", scene: "phong.wgsl"),
            (name: "bright", filter: "brightpass.wgsl", inputs: ["original"])], output: "bright")"#,
    )
    .expect("write");
    let output = common::binary().args(["check", "presets/p.ron"]).current_dir(dir.path()).output().expect("runs");
    let message = stderr(&output);
    assert!(!output.status.success());
    assert!(message.contains("shaders/brightpass.wgsl:1:") && !message.contains(".."), "{message}");
}

#[test]
fn output_into_a_pipe_closed_early_ends_quietly() {
    let mut child = common::binary()
        .args(["render", "presets/phong.ron", "--size", "16x16", "-o"])
        .arg(std::env::temp_dir().join(format!("shaderlab-pipe-{}.png", std::process::id())))
        .arg("--json")
        .stdout(std::process::Stdio::piped())
        .stderr(std::process::Stdio::piped())
        .spawn()
        .expect("runs");
    drop(child.stdout.take());
    let output = child.wait_with_output().expect("ends");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!stderr.contains("panicked"), "{stderr}");
}

/// The bloom node on the command line: its method by name, its passes
/// written by `--pass all` under their generated names, a generated pass
/// readable alone, and a bad setting refused with what the node takes.
#[test]
fn the_bloom_node_takes_its_settings_and_writes_its_passes() {
    let dir = tempfile::tempdir().expect("temp dir");
    let folder = dir.path().join("passes");
    let folder = folder.to_str().expect("utf-8");
    let report = json(&run(&[
        "render",
        "presets/bloom.ron",
        "-o",
        folder,
        "--pass",
        "all",
        "--size",
        "64x48",
        "--set",
        "bloom.method=gaussian",
        "--set",
        "bloom.sigma=0.02,0.06,0.2",
        "--json",
    ]));
    let names: Vec<&str> =
        report["passes"].as_array().expect("passes").iter().filter_map(|p| p["name"].as_str()).collect();
    assert_eq!(
        names,
        [
            "original",
            "bloom-bright",
            "bloom-blur1_h",
            "bloom-blur1",
            "bloom-blur2_h",
            "bloom-blur2",
            "bloom-blur3_h",
            "bloom-blur3",
            "bloom"
        ]
    );
    for pass in &names {
        assert!(Path::new(folder).join(format!("{pass}.exr")).is_file(), "{pass}.exr");
    }
    let out = dir.path().join("level.exr");
    let output = run(&[
        "render",
        "presets/bloom-dual.ron",
        "-o",
        out.to_str().expect("utf-8"),
        "--pass",
        "bloom-up1",
        "--size",
        "256x144",
    ]);
    assert!(output.status.success(), "{}", stderr(&output));
    assert!(out.is_file());

    let output = run(&["render", "presets/bloom.ron", "-o", folder, "--set", "bloom.method=box"]);
    assert_fails_with(&output, &["pass bloom", "\"box\"", "gaussian-mip", "dual"]);
    let output = run(&["render", "presets/bloom.ron", "-o", folder, "--set", "bloom.radius=3"]);
    assert_fails_with(&output, &["no parameter \"radius\"", "method, sigma, weights, threshold, intensity"]);
    let output = run(&["render", "presets/bloom.ron", "-o", folder, "--set", "bloom-bright.threshold=0.5"]);
    assert_fails_with(&output, &["bloom-bright is generated by the effect node bloom"]);
}
