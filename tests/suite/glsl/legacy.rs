//! GLSL 1.10 as the seed report wrote it runs unmodified: the report's six
//! shaders (read from `../shared/seed/shader-labs.txt` where it is beside
//! the checkout) and the project's own examples in that dialect
//! (`shaders/legacy/`) render as the WGSL presets do, within f16 rounding;
//! their loose uniforms are the passes' parameters; what the dialect has and
//! shaderlab does not is refused at its line; the debugger's trace is on the
//! author's lines.

use crate::common;

use std::path::Path;

use shaderlab::gpu::TextureData;
use shaderlab::graph::RenderRequest;
use shaderlab::shader::ParamValue;

/// The output of the preset at `path` at 256×256 with `settings`.
fn render(path: &Path, settings: &[&str]) -> TextureData {
    let gpu = common::gpu();
    let options = shaderlab::job::JobOptions {
        size: Some((256, 256)),
        sets: settings.iter().map(|s| s.to_string()).collect(),
        ..Default::default()
    };
    let job = shaderlab::job::Job::prepare(path, &options).expect("the preset loads");
    let mut renderer = job.build(&gpu, &RenderRequest::default(), path).expect("builds");
    renderer.render(&gpu).expect("renders");
    let output = renderer.built().output.clone();
    renderer.read(&gpu, &output).expect("reads")
}

/// One step of f16 rounding at `value`: 2⁻¹⁰ of its power of two, 2⁻²⁴ below 2⁻¹⁴.
fn f16_step(value: f32) -> f32 {
    let value = value.abs();
    if value < 2f32.powi(-14) { 2f32.powi(-24) } else { 2f32.powi(value.log2().floor() as i32 - 10) }
}

/// Where `a` and `b` differ by more than one f16 rounding step in red, green or blue.
fn beyond_f16_rounding(a: &TextureData, b: &TextureData) -> Vec<String> {
    assert_eq!((a.width, a.height), (b.width, b.height));
    let mut far = Vec::new();
    for (index, (x, y)) in a.texels.iter().zip(&b.texels).enumerate() {
        for channel in 0..3 {
            if (x[channel] - y[channel]).abs() > f16_step(x[channel].max(y[channel])) {
                far.push(format!("texel {index} channel {channel}: {} vs {}", x[channel], y[channel]));
            }
        }
    }
    far
}

const PAIRS: [(&str, &str, &[&str]); 3] = [
    ("legacy-phong.ron", "phong.ron", &[]),
    ("legacy-toon.ron", "toon.ron", &["original.outline_width=0"]),
    ("legacy-bloom.ron", "bloom-seed.ron", &[]),
];

#[test]
fn the_legacy_presets_render_as_the_wgsl_presets_within_f16_rounding() {
    for (legacy, wgsl, settings) in PAIRS {
        let a = render(&common::project(&format!("presets/{legacy}")), &[]);
        let b = render(&common::project(&format!("presets/{wgsl}")), settings);
        assert!(a.texels.iter().any(|t| t[0] > 0.1), "{legacy} draws something");
        let far = beyond_f16_rounding(&a, &b);
        assert!(far.is_empty(), "{legacy} against {wgsl}: {} texels apart, first {:?}", far.len(), far.first());
        assert!(a.texels.iter().zip(&b.texels).all(|(x, y)| x[3] == y[3]), "{legacy}: alpha as {wgsl}'s");
    }
}

/// The report's shaders as files: its code blocks, the blur's two blocks
/// joined where they overlap (the second opens with the line the first
/// closes its loop with, a page break's repetition), then cut at each
/// `/*! NAME` header — the text itself is not changed.
fn seed_shaders(report: &str) -> Vec<(String, String)> {
    let blocks: Vec<&str> =
        report.split("```").skip(1).step_by(2).map(|block| block.trim_start_matches('\n')).collect();
    let mut joined = String::new();
    for block in blocks {
        let first = block.lines().next().unwrap_or_default();
        let continues = first.starts_with(char::is_whitespace) && !first.trim().is_empty();
        let lines: Vec<&str> = joined.lines().collect();
        match lines.iter().rposition(|line| *line == first).filter(|_| continues) {
            Some(at) => {
                joined = lines[..=at].join("\n") + "\n" + block.split_once('\n').map_or("", |(_, rest)| rest);
            }
            None => joined.push_str(block),
        }
        joined.push('\n');
    }
    let mut files = Vec::new();
    for piece in joined.split("/*!").skip(1) {
        let name = piece.lines().nth(1).unwrap_or_default().trim().trim_start_matches('*').trim().to_string();
        files.push((name, format!("/*!{piece}")));
    }
    files
}

/// Red, green and blue are compared: the report's Phong carries its lighting
/// sum into alpha too (Ka + Kd·N·L + Ks·lobe, the material's and light's
/// alphas being 1) and its combine sums four alphas, where the ports write
/// the scene's 1 — as OpenGL would have written them, and not shown.
#[test]
fn the_seed_reports_own_glsl_runs_as_written_and_equals_the_wgsl_presets() {
    let report = common::project("../shared/seed/shader-labs.txt");
    let Ok(text) = std::fs::read_to_string(&report) else {
        return common::skipped("the_seed_reports_own_glsl_runs_as_written", "../shared/seed/shader-labs.txt");
    };
    let dir = tempfile::tempdir().expect("temp dir");
    let files = seed_shaders(&text);
    let names: Vec<&str> = files.iter().map(|(name, _)| name.as_str()).collect();
    for wanted in [
        "phong.vert",
        "phong.frag",
        "toontexture.vert",
        "toontexture.frag",
        "brightpass.frag",
        "blureffect.frag",
        "combine.frag",
    ] {
        assert!(names.contains(&wanted), "the report has {wanted}: {names:?}");
    }
    for (name, code) in &files {
        std::fs::write(dir.path().join(name), code).expect("writes");
    }
    let camera = "camera: (yaw: 30.0, pitch: 25.0, distance: 3.0, fov_y: 45.0)";
    let phong =
        r#"(name: "original", scene: "phong.frag", vertex: "phong.vert", params: {"Ka": 0.2, "Kd": 0.8, "Ks": 0.6})"#;
    let blur = |name: &str, input: &str, distance: f32, horizontal: u32| {
        format!(
            r#"(name: "{name}", filter: "blureffect.frag", inputs: ["{input}"], params: {{"sampleDistance": {distance}, "horizontalBlur": {horizontal}}})"#
        )
    };
    let presets = [
        (
            "phong",
            format!("scene: (model: \"torus\", {camera}), passes: [{phong}], output: \"original\""),
            "phong.ron",
            vec![],
        ),
        (
            "toon",
            format!(
                r#"scene: (model: "torus", {camera}, background: (0.8, 0.8, 0.8, 1.0)), passes: [(name: "original", scene: "toontexture.frag", vertex: "toontexture.vert", params: {{"red": 1.0, "green": 0.55, "blue": 0.2, "lightMap_levels": 7}})], output: "original""#
            ),
            "toon.ron",
            vec!["original.outline_width=0"],
        ),
        (
            "bloom",
            format!(
                r#"scene: (model: "torus", {camera}), passes: [{phong}, (name: "bright", filter: "brightpass.frag", inputs: ["original"], params: {{"thresholdBrightness": 0.8}}), {}, {}, {}, {}, {}, {}, (name: "combine", filter: "combine.frag", inputs: ["original", "blur1", "blur2", "blur3"])], output: "combine""#,
                blur("blur1_h", "bright", 0.01, 1),
                blur("blur1", "blur1_h", 0.01, 0),
                blur("blur2_h", "blur1", 0.02, 1),
                blur("blur2", "blur2_h", 0.02, 0),
                blur("blur3_h", "blur2", 0.04, 1),
                blur("blur3", "blur3_h", 0.04, 0),
            ),
            "bloom-seed.ron",
            vec![],
        ),
    ];
    for (effect, body, wgsl, settings) in presets {
        let path = dir.path().join(format!("{effect}.ron"));
        std::fs::write(&path, format!("Preset(version: 1, name: \"seed {effect}\", {body})")).expect("writes");
        let seed = render(&path, &[]);
        let port = render(&common::project(&format!("presets/{wgsl}")), &settings);
        let far = beyond_f16_rounding(&seed, &port);
        assert!(
            far.is_empty(),
            "the seed's {effect} against {wgsl}: {} texels apart, first {:?}",
            far.len(),
            far.first()
        );
    }
}

#[test]
fn a_legacy_files_loose_uniforms_are_its_parameters_with_their_comments() {
    let gpu = common::gpu();
    let job = common::preset("legacy-bloom.ron", (32, 32), &[], None);
    let renderer =
        job.build(&gpu, &RenderRequest::default(), &common::project("presets/legacy-bloom.ron")).expect("builds");
    let (layout, _) = renderer.params("original").expect("the Phong pass has parameters");
    let ka = layout.get("Ka").expect("Ka");
    assert_eq!(ka.range, Some((0.0, 1.0)), "the (0-1) of its comment");
    assert_eq!(ka.default, ParamValue::Number(0.2));
    assert!(ka.doc.contains("ambient weight"), "{}", ka.doc);
    let (blur, values) = renderer.params("blur1").expect("blur1 has parameters");
    assert!(blur.get("spacing").is_some() && blur.get("horizontal").is_some(), "{blur:?}");
    assert_eq!(values.get("horizontal"), Some(&ParamValue::Number(0.0)));
    let toon = common::preset("legacy-toon.ron", (32, 32), &[], None);
    let renderer =
        toon.build(&gpu, &RenderRequest::default(), &common::project("presets/legacy-toon.ron")).expect("builds");
    let (layout, _) = renderer.params("original").expect("toon has parameters");
    assert!(layout.get("ramp_levels").is_some_and(|levels| levels.ramp_levels), "{layout:?}");
    assert!(layout.get("tint").is_some_and(|tint| tint.color), "{layout:?}");
}

/// Legacy GLSL shaderlab refuses, the line it names, and words of the message.
const REFUSED: [(&str, &str, u32, &str); 9] = [
    ("fragdata.frag", "void main()\n{\n    gl_FragData[0] = vec4(1.0);\n}\n", 3, "gl_FragData"),
    ("second_light.frag", "void main()\n{\n    gl_FragColor = gl_LightSource[1].diffuse;\n}\n", 3, "index 0"),
    ("colour.frag", "void main()\n{\n    gl_FragColor = gl_Color;\n}\n", 3, "gl_Color"),
    ("cube.frag", "uniform samplerCube sky;\nvoid main()\n{\n    gl_FragColor = vec4(1.0);\n}\n", 1, "samplerCube"),
    (
        "matrix.frag",
        "// A matrix.\nuniform mat4 warp;\nvoid main()\n{\n    gl_FragColor = warp[0];\n}\n",
        2,
        "cannot be a parameter",
    ),
    (
        "varying.frag",
        "varying vec3 normal;\nvoid main()\n{\n    gl_FragColor = vec4(normal, 1.0);\n}\n",
        1,
        "scene pass",
    ),
    (
        "type.frag",
        "uniform float gain;\nvoid main()\n{\n    vec3 c = gain;\n    gl_FragColor = vec4(c, 1.0);\n}\n",
        4,
        "",
    ),
    ("unknown.frag", "void main()\n{\n    gl_FragColor = vec4(brighten(0.5));\n}\n", 3, ""),
    ("v330.frag", "#version 330\nout vec4 c;\nvoid main() { c = vec4(1.0); }\n", 1, "not supported"),
];

#[test]
fn what_the_legacy_dialect_has_and_shaderlab_does_not_is_refused_at_its_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (name, text, line, words) in REFUSED {
        std::fs::write(dir.path().join(name), text).expect("writes");
        let preset = format!(r#"Preset(version: 1, name: "p", passes: [(name: "f", filter: "{name}")], output: "f")"#);
        std::fs::write(dir.path().join("p.ron"), preset).expect("writes");
        let output = common::binary().arg("check").arg(dir.path().join("p.ron")).output().expect("runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success() && !stderr.contains("panicked"), "{name}: {stderr}");
        assert!(
            stderr.contains(&format!("{name}:{line}:")) && stderr.contains(words),
            "{name} at line {line}: {stderr}"
        );
    }
    // A scene pair: a varying the vertex file does not write, and two dialects in one pass.
    std::fs::write(
        dir.path().join("a.vert"),
        "varying vec3 n;\nvoid main()\n{\n    n = gl_Normal;\n    gl_Position = ftransform();\n}\n",
    )
    .expect("writes");
    std::fs::write(
        dir.path().join("a.frag"),
        "varying vec3 n;\nvarying vec3 m;\nvoid main()\n{\n    gl_FragColor = vec4(n + m, 1.0);\n}\n",
    )
    .expect("writes");
    std::fs::write(
        dir.path().join("b.vert"),
        "#version 450\nlayout(location = 0) in vec3 p;\nvoid main() { gl_Position = vec4(p, 1.0); }\n",
    )
    .expect("writes");
    for (vertex, place, words) in
        [("a.vert", "a.frag:2:", "not written by the vertex shader"), ("b.vert", "b.vert:1:", "one GLSL")]
    {
        let preset = format!(
            r#"Preset(version: 1, name: "p", passes: [(name: "o", scene: "a.frag", vertex: "{vertex}")], output: "o")"#
        );
        std::fs::write(dir.path().join("p.ron"), preset).expect("writes");
        let output = common::binary().arg("check").arg(dir.path().join("p.ron")).output().expect("runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(stderr.contains(place) && stderr.contains(words), "{vertex}: {stderr}");
    }
}

#[test]
fn a_legacy_pass_is_debugged_at_the_authors_lines() {
    let text = std::fs::read_to_string(common::project("shaders/legacy/phong.frag")).expect("reads");
    let report = common::debug_report(
        &["presets/legacy-phong.ron", "--pass", "original", "--pixel", "32,32", "--size", "64x64"],
        2e-3,
    );
    let trace = report["trace"].as_array().expect("a trace");
    let line_of = |needle: &str| text.lines().position(|l| l.contains(needle)).expect("there") as u64 + 1;
    for (name, line) in [("lambert", line_of("float lambert")), ("gl_FragColor", line_of("gl_FragColor ="))] {
        assert!(
            trace.iter().any(|step| step["name"] == name
                && step["line"].as_u64() == Some(line)
                && step["file"].as_str().is_some_and(|f| f.ends_with("legacy/phong.frag"))),
            "{name} is traced at phong.frag:{line}: {report}"
        );
    }
}
