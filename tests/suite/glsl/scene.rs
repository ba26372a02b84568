//! GLSL scene passes: a vertex file and a fragment file (`scene:
//! "phong.frag", vertex: "phong.vert"`) parsed each on its own by naga's
//! GLSL frontend and merged into the one module a WGSL scene pass is. They
//! render as `phong.wgsl` does, bit for bit; an error in either file is at
//! that file's line; a save of either reloads the pass; the debugger's trace
//! is on the fragment file's lines; an export carries both files.

use crate::common;

use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use shaderlab::document::Document;
use shaderlab::graph::{GraphError, RenderRequest};
use shaderlab::reload::{ReloadEvent, Reloader};

const SCENE: &str = r#"Preset(version: 1, name: "p", size: (64, 48), scene: (model: "torus"),
    passes: [(name: "original", SCENE, params: {"ka": 0.3, "kd": 0.7, "ks": 0.5})], output: "original")"#;

fn render(preset: &str, dir: &Path) -> shaderlab::gpu::TextureData {
    let gpu = common::gpu();
    let preset = shaderlab::preset::parse_preset(preset, &dir.join("p.ron")).expect("parses");
    let document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, dir, &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    renderer.read(&gpu, "original").expect("reads")
}

#[test]
fn a_glsl_scene_pass_renders_as_its_wgsl_twin_and_is_debugged_at_its_own_lines() {
    let dir = common::project("shaders");
    let glsl = render(&SCENE.replace("SCENE", r#"scene: "phong.frag", vertex: "phong.vert""#), &dir);
    let wgsl = render(&SCENE.replace("SCENE", r#"scene: "phong.wgsl""#), &dir);
    assert!(glsl.texels.iter().any(|t| t[0] > 0.1), "the torus is drawn");
    assert_eq!(glsl.texels, wgsl.texels, "phong.frag + phong.vert differ from phong.wgsl");

    let text = std::fs::read_to_string(common::project("shaders/phong.frag")).expect("reads");
    let report =
        common::debug_report(&["presets/glsl.ron", "--pass", "original", "--pixel", "32,32", "--size", "64x64"], 2e-3);
    let trace = report["trace"].as_array().expect("a trace");
    let lobe_line = text.lines().position(|l| l.contains("float lobe =")).expect("there") + 1;
    assert!(
        trace.iter().any(|step| step["name"] == "lobe" && step["line"].as_u64() == Some(lobe_line as u64)),
        "lobe is traced at phong.frag:{lobe_line}: {report}"
    );
    let figures = common::reference_report(Path::new("presets/glsl.ron"), "original", &["--size", "48x48"]);
    assert!(figures["rel_rms"].as_f64().is_some_and(|e| e < 1e-3), "{figures}");
}

/// A project of its own with copies of the GLSL Phong pair.
fn project_with_the_pair() -> (tempfile::TempDir, String, String) {
    let dir = tempfile::tempdir().expect("temp dir");
    let fragment = std::fs::read_to_string(common::project("shaders/phong.frag")).expect("reads");
    let vertex = std::fs::read_to_string(common::project("shaders/phong.vert")).expect("reads");
    std::fs::write(dir.path().join("lit.frag"), &fragment).expect("writes");
    std::fs::write(dir.path().join("lit.vert"), &vertex).expect("writes");
    std::fs::write(dir.path().join("p.ron"), SCENE.replace("SCENE", r#"scene: "lit.frag", vertex: "lit.vert""#))
        .expect("writes");
    (dir, fragment, vertex)
}

fn check(dir: &Path) -> String {
    let preset = ["p.ron", "preset.ron"].map(|name| dir.join(name)).into_iter().find(|path| path.is_file());
    let output = common::binary().arg("check").arg(preset.expect("a preset")).output().expect("runs");
    String::from_utf8_lossy(&output.stderr).into_owned()
}

#[test]
fn each_file_of_a_glsl_scene_pass_has_its_errors_at_its_own_lines_and_both_go_with_an_export() {
    let (dir, fragment, vertex) = project_with_the_pair();
    assert_eq!(check(dir.path()), "", "the pair checks");
    let line_of = |text: &str, needle: &str| text.lines().position(|l| l.contains(needle)).expect("there") + 1;
    std::fs::write(dir.path().join("lit.vert"), vertex.replace("vec4(position, 1.0)", "position")).expect("writes");
    let stderr = check(dir.path());
    assert!(stderr.contains(&format!("lit.vert:{}:", line_of(&vertex, "vec4(position, 1.0)"))), "{stderr}");
    std::fs::write(dir.path().join("lit.vert"), &vertex).expect("writes");
    std::fs::write(dir.path().join("lit.frag"), fragment.replace("float n_dot_l =", "flot n_dot_l =")).expect("writes");
    let stderr = check(dir.path());
    assert!(stderr.contains(&format!("lit.frag:{}:", line_of(&fragment, "float n_dot_l ="))), "{stderr}");
    std::fs::write(dir.path().join("lit.frag"), &fragment).expect("writes");

    // The two stages must agree on a binding both declare.
    let params = "layout(set = 1, binding = 0) uniform Params { vec4 ka; } params;\n";
    std::fs::write(dir.path().join("lit.vert"), vertex.replace("void main() {", &format!("{params}void main() {{")))
        .expect("writes");
    let stderr = check(dir.path());
    assert!(stderr.contains("lit.vert:") && stderr.contains("both stages must declare it alike"), "{stderr}");
    std::fs::write(dir.path().join("lit.vert"), &vertex).expect("writes");

    // Without its vertex file, or with one for a filter, the pass is refused by name.
    let lone = SCENE.replace("SCENE", r#"scene: "lit.frag""#);
    std::fs::write(dir.path().join("p.ron"), lone).expect("writes");
    assert!(check(dir.path()).contains(r#"vertex: "x.vert""#), "{}", check(dir.path()));
    let filter = SCENE.replace("SCENE", r#"filter: "lit.frag", vertex: "lit.vert""#);
    std::fs::write(dir.path().join("p.ron"), filter).expect("writes");
    assert!(check(dir.path()).contains("only a scene pass"), "{}", check(dir.path()));

    std::fs::write(dir.path().join("p.ron"), SCENE.replace("SCENE", r#"scene: "lit.frag", vertex: "lit.vert""#))
        .expect("writes");
    let export = dir.path().join("export");
    common::export(&dir.path().join("p.ron"), &export);
    assert!(export.join("shaders/lit.vert").is_file() && export.join("shaders/lit.frag").is_file());
    let exported = std::fs::read_to_string(export.join("preset.ron")).expect("the preset");
    assert!(exported.contains(r#"vertex: "shaders/lit.vert""#), "{exported}");
    assert_eq!(check(&export), "", "the export checks on its own");
}

#[test]
fn a_save_of_either_file_reloads_a_glsl_scene_pass_and_a_broken_one_keeps_the_last_picture() {
    let gpu = common::gpu();
    let (dir, fragment, vertex) = project_with_the_pair();
    let preset = shaderlab::preset::load_preset(&dir.path().join("p.ron")).expect("loads");
    let mut document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, dir.path(), &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");
    let before = renderer.read(&gpu, "original").expect("reads");
    let mut reloader = Reloader::new(&renderer, Arc::new(|| {})).expect("watches");

    std::fs::write(
        dir.path().join("lit.vert"),
        vertex.replace("world_position = world.xyz;", "world_position = world;"),
    )
    .expect("saves");
    let events = reloader.poll(&gpu, (&mut document, &mut renderer), Duration::from_secs(10)).expect("polls");
    match &events[..] {
        [ReloadEvent::Failed { error: GraphError::Shader { diagnostic, .. }, .. }] => {
            assert!(diagnostic.path.ends_with("lit.vert"), "{diagnostic}");
        }
        other => panic!("expected one failed reload, got {other:?}"),
    }
    renderer.render(&gpu).expect("the last good pipeline still renders");
    assert_eq!(renderer.read(&gpu, "original").expect("reads").texels, before.texels);

    // Moving the model's vertices in the vertex file moves the picture.
    let shifted = vertex.replace("vec4(position, 1.0)", "vec4(position + vec3(0.5, 0.0, 0.0), 1.0)");
    std::fs::write(dir.path().join("lit.vert"), shifted).expect("saves");
    let events = reloader.poll(&gpu, (&mut document, &mut renderer), Duration::from_secs(10)).expect("polls");
    assert!(matches!(&events[..], [ReloadEvent::Reloaded { pass, .. }] if pass == "original"), "{events:?}");
    renderer.render(&gpu).expect("renders");
    assert_ne!(renderer.read(&gpu, "original").expect("reads").texels, before.texels, "the vertex save shows");

    std::fs::write(
        dir.path().join("lit.frag"),
        fragment.replace("colour = vec4(ambient", "colour = vec4(0.0 * ambient"),
    )
    .expect("saves");
    let events = reloader.poll(&gpu, (&mut document, &mut renderer), Duration::from_secs(10)).expect("polls");
    assert!(matches!(&events[..], [ReloadEvent::Reloaded { .. }]), "{events:?}");
}
