//! WGSL shared by `#import`: an author's shader importing a file of its own
//! and the engine's modules renders, reports an error inside the imported
//! file at that file's line (in the library and on the command line),
//! reloads when the imported file is saved, and exports with it.

use crate::common;

use std::collections::BTreeMap;
use std::path::Path;
use std::sync::Arc;
use std::time::Duration;

use shaderlab::document::Document;
use shaderlab::graph::{GraphError, RenderRequest, Renderer};
use shaderlab::preset::parse_preset;
use shaderlab::reload::{ReloadEvent, Reloader};
use shaderlab::shader::{PassInterface, ShaderSource, check_shader};

/// A filter that halves its input through a function of an imported file.
const SHADER: &str = r#"#import shaderlab::guards
#import "lib/helpers.wgsl"

@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return scaled(texel_under(source, uv));
}
"#;

const HELPERS: &str = r#"// Helpers of the author's own.

fn scaled(value: vec4<f32>) -> vec4<f32> {
    return vec4<f32>(value.rgb * 0.5, value.a);
}
"#;

/// The same helpers with a type error on line 4.
const BROKEN_HELPERS: &str = r#"// Helpers of the author's own.

fn scaled(value: vec4<f32>) -> vec4<f32> {
    let half: f32 = 1u;
    return vec4<f32>(value.rgb * half, value.a);
}
"#;

const PRESET: &str = r#"Preset(version: 1, name: "imports", size: (32, 32), passes: [
    (name: "original", scene: "phong.wgsl"),
    (name: "halved", filter: "halve.wgsl", inputs: ["original"]),
], output: "halved")"#;

/// A folder with the preset, its shader and the imported helpers.
fn project(helpers: &str) -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("a temporary folder");
    std::fs::write(dir.path().join("preset.ron"), PRESET).expect("writes");
    std::fs::write(dir.path().join("halve.wgsl"), SHADER).expect("writes");
    std::fs::create_dir_all(dir.path().join("lib")).expect("creates");
    std::fs::write(dir.path().join("lib/helpers.wgsl"), helpers).expect("writes");
    dir
}

fn renderer(gpu: &shaderlab::gpu::GpuContext, dir: &Path) -> Result<(Document, Renderer), GraphError> {
    let preset = parse_preset(PRESET, &dir.join("preset.ron")).expect("parses");
    let request = RenderRequest { outputs: vec!["original".into(), "halved".into()], ..Default::default() };
    let document = Document::new(preset);
    let renderer = document.build(gpu, dir, &request)?;
    Ok((document, renderer))
}

#[test]
fn an_imported_file_of_the_authors_is_part_of_the_shader() {
    let gpu = common::gpu();
    let dir = project(HELPERS);
    let (_, mut renderer) = renderer(&gpu, dir.path()).expect("builds");
    renderer.render(&gpu).expect("renders");
    let (original, halved) =
        (renderer.read(&gpu, "original").expect("reads"), renderer.read(&gpu, "halved").expect("reads"));
    let [r, g, b, _] = original.texel(16, 16);
    let [hr, hg, hb, _] = halved.texel(16, 16);
    for (half, whole) in [(hr, r), (hg, g), (hb, b)] {
        assert!((half - 0.5 * whole).abs() <= 1e-3, "{half} is not half of {whole}");
    }
    let files: Vec<String> = renderer.shader_files().keys().map(|path| path.display().to_string()).collect();
    assert!(files.iter().any(|file| file.ends_with("lib/helpers.wgsl")), "the import is one of its files: {files:?}");
}

#[test]
fn an_error_inside_an_imported_file_is_reported_at_that_files_line() {
    let dir = project(BROKEN_HELPERS);
    let source = ShaderSource::read(&dir.path().join("halve.wgsl")).expect("reads");
    let diagnostic = check_shader(&source, PassInterface::Filter { inputs: 1 }).expect_err("a type error");
    assert!(diagnostic.path.ends_with("lib/helpers.wgsl"), "{}", diagnostic.render());
    assert_eq!(diagnostic.line, Some(4), "{}", diagnostic.render());
    assert_eq!(diagnostic.source_line.as_deref(), Some("    let half: f32 = 1u;"));

    let output = common::binary().arg("check").arg(dir.path().join("preset.ron")).output().expect("runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success());
    assert!(stderr.contains("lib/helpers.wgsl:4:"), "{stderr}");
}

#[test]
fn saving_an_imported_file_reloads_the_passes_that_import_it() {
    let gpu = common::gpu();
    let dir = project(HELPERS);
    let (mut document, mut renderer) = renderer(&gpu, dir.path()).expect("builds");
    renderer.render(&gpu).expect("renders");
    let mut reloader = Reloader::new(&renderer, Arc::new(|| {})).expect("watches");
    std::fs::write(dir.path().join("lib/helpers.wgsl"), BROKEN_HELPERS).expect("saves");
    let events = reloader.poll(&gpu, (&mut document, &mut renderer), Duration::from_secs(10)).expect("polls");
    match &events[..] {
        [ReloadEvent::Failed { pass, error: GraphError::Shader { diagnostic, .. }, .. }] => {
            assert_eq!(pass, "halved");
            assert!(diagnostic.path.ends_with("lib/helpers.wgsl") && diagnostic.line == Some(4), "{diagnostic}");
        }
        other => panic!("expected one failed reload of halved, got {other:?}"),
    }
    std::fs::write(dir.path().join("lib/helpers.wgsl"), HELPERS.replace("0.5", "0.25")).expect("saves");
    let events = reloader.poll(&gpu, (&mut document, &mut renderer), Duration::from_secs(10)).expect("polls");
    assert!(matches!(&events[..], [ReloadEvent::Reloaded { pass, .. }] if pass == "halved"), "{events:?}");
    renderer.render(&gpu).expect("renders");
    let original = renderer.read(&gpu, "original").expect("reads").texel(16, 16)[0];
    let quartered = renderer.read(&gpu, "halved").expect("reads").texel(16, 16)[0];
    assert!((quartered - 0.25 * original).abs() <= 1e-3, "{quartered} vs {original}");
}

#[test]
fn an_export_carries_the_imported_files_and_renders_the_same() {
    let gpu = common::gpu();
    let dir = project(HELPERS);
    let export = tempfile::tempdir().expect("a temporary folder");
    let output = common::binary()
        .args(["export"])
        .arg(dir.path().join("preset.ron"))
        .arg("--dir")
        .arg(export.path())
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(export.path().join("shaders/lib/helpers.wgsl").is_file(), "the import is copied beside its shader");
    let moved = tempfile::tempdir().expect("a temporary folder");
    let copy = moved.path().join("elsewhere");
    std::fs::rename(export.path(), &copy).expect("moves");
    let preset = shaderlab::preset::load_preset(&copy.join("preset.ron")).expect("loads");
    let request = RenderRequest { outputs: vec!["halved".into()], injected: BTreeMap::new(), ..Default::default() };
    let document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, &copy, &request).expect("builds where it was moved");
    renderer.render(&gpu).expect("renders");
    let exported = shaderlab::image_file::read_image(&copy.join("passes/halved.exr")).expect("reads");
    assert_eq!(renderer.read(&gpu, "halved").expect("reads"), exported);
}
