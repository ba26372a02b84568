//! GLSL passes: a GLSL 4.50 filter (`brightpass.frag`) and compute pass
//! (`vignette.comp`) go through naga's GLSL frontend into the same IR as
//! WGSL, and from there everything is shared — they render as their WGSL
//! twins, show their parameters from the comments of their `Params` block,
//! are checked with errors at the GLSL file's line, reload, and are
//! debugged and referenced at GLSL lines.

pub mod legacy;
pub mod mutants;
pub mod scene;

use crate::common;

use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use shaderlab::document::Document;
use shaderlab::graph::{GraphError, RenderRequest};
use shaderlab::reload::{ReloadEvent, Reloader};
use shaderlab::shader::ParamValue;

fn render(preset: &str, dir: &Path, passes: &[&str]) -> Vec<shaderlab::gpu::TextureData> {
    let gpu = common::gpu();
    let preset = shaderlab::preset::parse_preset(preset, &dir.join("p.ron")).expect("parses");
    let request = RenderRequest { outputs: passes.iter().map(|p| p.to_string()).collect(), ..Default::default() };
    let document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, dir, &request).expect("builds");
    renderer.render(&gpu).expect("renders");
    passes.iter().map(|pass| renderer.read(&gpu, pass).expect("reads")).collect()
}

const PASSES: &str = r#"Preset(version: 1, name: "p", size: (64, 48), scene: (model: "torus"),
    passes: [
        (name: "original", scene: "phong.wgsl"),
        (name: "bright", filter: "BRIGHT", inputs: ["original"], params: {"threshold": 0.5}),
        (name: "vignette", compute: "VIGNETTE", inputs: ["bright"], params: {"strength": 0.7}),
    ], output: "vignette")"#;

#[test]
fn glsl_passes_render_as_their_wgsl_twins() {
    let dir = common::project("shaders");
    let glsl = PASSES.replace("BRIGHT", "brightpass.frag").replace("VIGNETTE", "vignette.comp");
    let wgsl = PASSES.replace("BRIGHT", "brightpass.wgsl").replace("VIGNETTE", "vignette.wgsl");
    let (glsl, wgsl) = (render(&glsl, &dir, &["bright", "vignette"]), render(&wgsl, &dir, &["bright", "vignette"]));
    for (pass, (a, b)) in ["bright", "vignette"].iter().zip(glsl.iter().zip(&wgsl)) {
        assert!(a.texels.iter().any(|t| t[0] > 0.0), "{pass} shows something");
        assert_eq!(a.texels, b.texels, "{pass}: the GLSL pass differs from its WGSL twin");
    }
}

#[test]
fn a_glsl_pass_takes_its_parameters_from_its_block_and_their_comments() {
    let gpu = common::gpu();
    let job = common::preset("glsl.ron", (32, 32), &[], None);
    let request = RenderRequest::default();
    let renderer = job.build(&gpu, &request, &common::project("presets/glsl.ron")).expect("builds");
    let (layout, values) = renderer.params("bright").expect("bright has parameters");
    let threshold = layout.get("threshold").expect("threshold");
    assert_eq!(threshold.range, Some((0.0, 1.0)));
    assert_eq!(threshold.default, ParamValue::Number(0.7));
    assert!(threshold.doc.contains("ramp to full brightness"), "{}", threshold.doc);
    assert_eq!(values.get("threshold"), Some(&ParamValue::Number(0.5)), "the preset's value");
    assert!(renderer.params("vignette").expect("vignette").0.get("strength").is_some());
}

/// Broken GLSL, each with the line its error must name.
const BROKEN: [(&str, &str, u32); 5] = [
    (
        "syntax.frag",
        "#version 450\nlayout(location = 0) out vec4 colour;\nvoid main() {\n    colour = vec4(1.0,;\n}\n",
        4,
    ),
    (
        "types.frag",
        r#"#version 450
layout(location = 0) out vec4 colour;
void main() {
    vec2 a = vec2(1.0);
    colour = a + vec3(1.0);
}
"#,
        5,
    ),
    (
        "unknown.frag",
        r#"#version 450
layout(location = 0) out vec4 colour;
void main() {
    colour = vec4(no_such_function(1.0));
}
"#,
        4,
    ),
    ("old.frag", "#version 330\nout vec4 colour;\nvoid main() { colour = vec4(1.0); }\n", 1),
    (
        "params_matrix.frag",
        r#"#version 450
layout(set = 1, binding = 0) uniform Params {
    mat4 not_a_parameter;
} params;
layout(location = 0) out vec4 colour;
void main() { colour = params.not_a_parameter[0]; }
"#,
        3,
    ),
];

#[test]
fn broken_glsl_is_refused_at_the_glsl_files_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (name, text, line) in BROKEN {
        std::fs::write(dir.path().join(name), text).expect("writes");
        let preset = format!(
            r#"Preset(version: 1, name: "p", size: (16, 16), passes: [(name: "f", filter: "{name}")], output: "f")"#
        );
        std::fs::write(dir.path().join("p.ron"), preset).expect("writes");
        let output = common::binary().arg("check").arg(dir.path().join("p.ron")).output().expect("runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{name} was accepted");
        assert!(!stderr.contains("panicked"), "{name}: {stderr}");
        assert!(stderr.contains(&format!("{name}:{line}:")), "{name} should fail at line {line}:\n{stderr}");
    }
    // A GLSL file for a pass kind it cannot be is refused by name.
    std::fs::write(dir.path().join("scene.frag"), BROKEN[0].1).expect("writes");
    std::fs::write(
        dir.path().join("p.ron"),
        r#"Preset(version: 1, name: "p", size: (16, 16), passes: [(name: "original", scene: "scene.frag")], output: "original")"#,
    )
    .expect("writes");
    let output = common::binary().arg("check").arg(dir.path().join("p.ron")).output().expect("runs");
    assert!(String::from_utf8_lossy(&output.stderr).contains("vertex: \"x.vert\""), "{output:?}");
}

/// naga's GLSL frontend notes some errors and goes on (an operation on
/// matrices of different shapes is one): `check` names each at its line,
/// not only the first.
#[test]
fn check_names_every_error_the_glsl_frontend_reports() {
    let dir = tempfile::tempdir().expect("temp dir");
    let shader = r#"#version 450
layout(location = 0) out vec4 colour;
void main() {
    mat2 a = mat2(1.0) + mat3(1.0);
    float b = 1.0;
    mat3 c = mat3(1.0) - mat4(1.0);
    colour = vec4(a[0], c[0].xy * b);
}
"#;
    std::fs::write(dir.path().join("shapes.frag"), shader).expect("writes");
    let preset =
        r#"Preset(version: 1, name: "p", size: (16, 16), passes: [(name: "f", filter: "shapes.frag")], output: "f")"#;
    std::fs::write(dir.path().join("p.ron"), preset).expect("writes");
    let output = common::binary().arg("check").arg(dir.path().join("p.ron")).output().expect("runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success());
    assert!(stderr.contains("shapes.frag:4:") && stderr.contains("shapes.frag:6:"), "both errors:\n{stderr}");
    let lines = stderr.lines().filter(|line| line.contains("shapes.frag:")).count();
    assert_eq!(lines, 2, "each error once:\n{stderr}");
}

#[test]
fn a_saved_glsl_pass_reloads_and_a_broken_save_keeps_the_last_good_one() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("temp dir");
    let shader = dir.path().join("bright.frag");
    let original = std::fs::read_to_string(common::project("shaders/brightpass.frag")).expect("reads");
    std::fs::write(&shader, &original).expect("writes");
    let preset = shaderlab::preset::parse_preset(
        &PASSES.replace("BRIGHT", "bright.frag").replace("VIGNETTE", "vignette.comp"),
        &dir.path().join("p.ron"),
    )
    .expect("parses");
    let mut document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, dir.path(), &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    let mut reloader = Reloader::new(&renderer, Arc::new(|| {})).expect("watches");

    let broken = original.replace("float t = params.threshold;", "float t = params.threshold");
    std::fs::write(&shader, &broken).expect("saves");
    let events = reloader.poll(&gpu, (&mut document, &mut renderer), Duration::from_secs(10)).expect("polls");
    match &events[..] {
        [ReloadEvent::Failed { pass, error: GraphError::Shader { diagnostic, .. }, .. }] => {
            assert_eq!(pass, "bright");
            assert!(diagnostic.path.ends_with("bright.frag"), "{diagnostic}");
            let line = broken.lines().position(|l| l.contains("float t = params.threshold")).expect("there") as u32;
            // The missing semicolon is found at that line or the next token's.
            assert!(diagnostic.line.is_some_and(|at| at == line + 1 || at == line + 2), "{diagnostic}");
        }
        other => panic!("expected one failed reload of bright, got {other:?}"),
    }
    renderer.render(&gpu).expect("the last good pipeline still renders");

    std::fs::write(&shader, original.replace("float t = params.threshold;", "float t = 2.0;")).expect("saves");
    let events = reloader.poll(&gpu, (&mut document, &mut renderer), Duration::from_secs(10)).expect("polls");
    assert!(matches!(&events[..], [ReloadEvent::Reloaded { pass, .. }] if pass == "bright"), "{events:?}");
    renderer.render(&gpu).expect("renders");
    let bright = renderer.read(&gpu, "bright").expect("reads");
    assert!(bright.texels.iter().all(|t| t[..3] == [0.0, 0.0, 0.0]), "a threshold of 2 leaves nothing bright");
}

#[test]
fn a_glsl_pass_is_debugged_at_glsl_lines_and_referenced() {
    let text = std::fs::read_to_string(common::project("shaders/brightpass.frag")).expect("reads");
    let report =
        common::debug_report(&["presets/glsl.ron", "--pass", "bright", "--pixel", "20,20", "--size", "48x48"], 1e-3);
    let trace = report["trace"].as_array().expect("a trace");
    assert!(!trace.is_empty(), "{report}");
    // Every step is on a line of code of the GLSL file (an argument is bound
    // at the line of its call), and the threshold is read at its own line.
    for step in trace {
        let line = step["line"].as_u64().expect("a line") as usize;
        let source = text.lines().nth(line - 1).unwrap_or_default().trim();
        assert!(!source.is_empty() && !source.starts_with("//") && !source.starts_with('#'), "{step} at: {source}");
    }
    let threshold_line = text.lines().position(|l| l.contains("float t = params.threshold;")).expect("there") + 1;
    assert!(
        trace.iter().any(|step| step["name"] == "t" && step["line"].as_u64() == Some(threshold_line as u64)),
        "t is traced at line {threshold_line}: {report}"
    );

    let figures = common::reference_report(Path::new("presets/glsl.ron"), "vignette", &["--size", "48x48"]);
    assert!(figures["rel_rms"].as_f64().is_some_and(|e| e < 1e-3), "{figures}");
}

/// GLSL that panics naga's GLSL frontend (found by mutating brightpass.frag:
/// an index where a comma belongs in a layout qualifier).
const PANICS_NAGA: &str = r#"#version 450
layout(set = 1[0] binding = 0) uniform Params { float threshold; } params;
layout(location = 0) out vec4 colour;
void main() { colour = vec4(params.threshold); }
"#;

#[test]
fn glsl_that_panics_nagas_frontend_is_an_error_in_check_render_and_the_editor() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("panics.frag"), PANICS_NAGA).expect("writes");
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "p", size: (16, 16), passes: [(name: "f", filter: "panics.frag")], output: "f")"#,
    )
    .expect("writes");
    let out = dir.path().join("out.png");
    for args in [
        vec!["check", preset.to_str().expect("utf-8")],
        vec!["render", preset.to_str().expect("utf-8"), "-o", out.to_str().expect("utf-8")],
    ] {
        let output = common::binary().args(&args).output().expect("runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert_eq!(output.status.code(), Some(1), "{args:?}: {stderr}");
        assert!(stderr.contains("panics.frag:1:1: naga's GLSL frontend panicked on this shader"), "{args:?}: {stderr}");
        assert!(!stderr.contains("panicked at"), "the caught panic is not printed as a crash: {stderr}");
    }
    let harness = crate::editor::editor(&preset);
    let log = &harness.state().workbench.log;
    assert!(
        log.iter().any(|entry| entry.text.contains("panicked on this shader")),
        "{:?}",
        log.iter().map(|e| &e.text).collect::<Vec<_>>()
    );
}

const HELPER: &str = "// A helper of the author's, included.\nfloat halve(float x) {\n    return 0.5 * x;\n}\n";

const INCLUDER: &str = r#"#version 450
#include "lib/helper.glsl"
layout(set = 2, binding = 0) uniform texture2D source;
layout(set = 2, binding = 1) uniform sampler source_sampler;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
void main() {
    vec4 texel = texture(sampler2D(source, source_sampler), uv);
    colour = vec4(halve(texel.r), texel.gb, 1.0);
}
"#;

#[test]
fn a_glsl_include_is_part_of_the_shader_with_every_line_in_its_own_file() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir(dir.path().join("lib")).expect("folder");
    std::fs::write(dir.path().join("lib/helper.glsl"), HELPER).expect("writes");
    std::fs::write(dir.path().join("halve.frag"), INCLUDER).expect("writes");
    let preset = r#"Preset(version: 1, name: "p", size: (32, 32), scene: (model: "torus"),
        passes: [(name: "original", scene: "phong.wgsl"), (name: "halved", filter: "halve.frag", inputs: ["original"])],
        output: "halved")"#;
    std::fs::write(dir.path().join("p.ron"), preset).expect("writes");
    let [original, halved] = render(preset, dir.path(), &["original", "halved"]).try_into().expect("two");
    let (o, h) = (original.texel(16, 16), halved.texel(16, 16));
    assert!(o[0] > 0.0 && (h[0] - 0.5 * o[0]).abs() <= 1e-3, "{o:?} → {h:?}");

    let check = |file: &str, text: &str| {
        std::fs::write(dir.path().join(file), text).expect("writes");
        let output = common::binary().arg("check").arg(dir.path().join("p.ron")).output().expect("runs");
        String::from_utf8_lossy(&output.stderr).into_owned()
    };
    // An error after the include is at the including file's own line …
    let stderr = check("halve.frag", &INCLUDER.replace("texel.gb, 1.0", "texel.gb, 1.0,"));
    assert!(stderr.contains("halve.frag:9:"), "{stderr}");
    std::fs::write(dir.path().join("halve.frag"), INCLUDER).expect("writes");
    // … and one inside the included file at that file's line.
    let stderr = check("lib/helper.glsl", &HELPER.replace("0.5 * x", "0.5 * x +"));
    assert!(stderr.contains("helper.glsl:3:") || stderr.contains("helper.glsl:4:"), "{stderr}");
    let stderr = check("halve.frag", &INCLUDER.replace("lib/helper.glsl", "lib/missing.glsl"));
    assert!(stderr.contains("halve.frag:2:"), "{stderr}");

    // An export carries the include beside the shader and renders the same.
    std::fs::write(dir.path().join("halve.frag"), INCLUDER).expect("writes");
    std::fs::write(dir.path().join("lib/helper.glsl"), HELPER).expect("writes");
    let export = dir.path().join("export");
    common::export(&dir.path().join("p.ron"), &export);
    let carried = std::fs::read_dir(&export)
        .expect("lists")
        .flatten()
        .any(|entry| walk(&entry.path()).iter().any(|path| path.ends_with("lib/helper.glsl")));
    assert!(carried, "the export carries lib/helper.glsl");
}

/// Every file under `path`.
fn walk(path: &Path) -> Vec<std::path::PathBuf> {
    if path.is_dir() {
        std::fs::read_dir(path).expect("lists").flatten().flat_map(|entry| walk(&entry.path())).collect()
    } else {
        vec![path.to_path_buf()]
    }
}
