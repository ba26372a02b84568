//! Shader specialisation: a parameter at the value that switches its term
//! off (`@specialise`) compiles a pipeline without that term through a WGSL
//! override constant, cached per combination — and the picture is the one
//! the general pipeline draws (a copy of the shader without the annotation).

use crate::common;

use std::path::Path;

use shaderlab::document::Document;
use shaderlab::graph::{PassStatus, RenderRequest};
use shaderlab::shader::ParamValue;

const SIZE: (u32, u32) = (64, 48);

/// `preset` at SIZE with `settings`, rendered once: its output and the
/// specialisation its scene pass ran with.
fn render(dir: &Path, preset: &str, settings: &[&str]) -> (shaderlab::gpu::TextureData, Vec<String>) {
    let gpu = common::gpu();
    let mut prepared = common::preset(preset, SIZE, settings, None);
    prepared.base_dir = dir.to_path_buf();
    let document = Document::new(prepared.preset.clone());
    let mut renderer = document.build(&gpu, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    let report = renderer.render(&gpu).expect("renders");
    let scene = report.passes.iter().find(|pass| pass.name == "original").expect("a scene pass");
    assert_eq!(scene.status, PassStatus::Ran);
    (renderer.read(&gpu, &prepared.preset.output).expect("reads"), scene.specialised.clone())
}

/// A folder holding `shader` as the project has it, and one holding it with
/// `annotation` taken out (so it never specialises). Where the annotation is
/// in an engine module the shader imports (`module`), both folders hold a
/// copy of that module, imported by file instead.
fn with_and_without(shader: &str, module: Option<&str>, annotation: &str) -> (tempfile::TempDir, tempfile::TempDir) {
    let mut text = std::fs::read_to_string(common::project(&format!("shaders/{shader}"))).expect("reads");
    let (with, without) = (tempfile::tempdir().expect("dir"), tempfile::tempdir().expect("dir"));
    let annotated = match module {
        Some(module) => {
            let import = format!("#import shaderlab::{module}");
            assert!(text.contains(&import), "{shader} imports {module}");
            text = text.replace(&import, &format!("#import \"{module}.wgsl\""));
            let module_text =
                std::fs::read_to_string(common::project(&format!("shaders/lib/{module}.wgsl"))).expect("reads");
            std::fs::write(with.path().join(format!("{module}.wgsl")), &module_text).expect("writes");
            std::fs::write(without.path().join(format!("{module}.wgsl")), module_text.replace(annotation, ""))
                .expect("writes");
            std::fs::write(without.path().join(shader), &text).expect("writes");
            module_text
        }
        None => {
            std::fs::write(without.path().join(shader), text.replace(annotation, "")).expect("writes");
            text.clone()
        }
    };
    assert!(annotated.contains(annotation), "{shader} has {annotation}");
    std::fs::write(with.path().join(shader), &text).expect("writes");
    (with, without)
}

#[test]
fn ks_zero_compiles_phong_without_its_specular_term() {
    let (with, without) = with_and_without("phong.wgsl", Some("phong_lighting"), "@specialise(SPECULAR)");
    let (specialised, off) = render(with.path(), "phong.ron", &["original.ks=0"]);
    assert_eq!(off, ["SPECULAR"]);
    let (general, off) = render(without.path(), "phong.ron", &["original.ks=0"]);
    assert!(off.is_empty());
    assert_eq!(specialised, general, "the same picture without the term");
    let (lit, off) = render(with.path(), "phong.ron", &[]);
    assert!(off.is_empty(), "ks 0.6 needs the general pipeline");
    assert_ne!(lit, specialised);
}

#[test]
fn a_one_level_ramp_compiles_toon_without_the_lookup() {
    let (with, without) = with_and_without("toon.wgsl", None, "@specialise(RAMP, 1)");
    let (specialised, off) = render(with.path(), "toon.ron", &["original.levels=1", "original.outline_width=0"]);
    assert_eq!(off, ["RAMP"]);
    let (general, _) = render(without.path(), "toon.ron", &["original.levels=1", "original.outline_width=0"]);
    assert_eq!(specialised, general);
}

#[test]
fn each_combination_is_compiled_once() {
    let gpu = common::gpu();
    let prepared = common::preset("phong.ron", SIZE, &[], None);
    let mut document = Document::new(prepared.preset.clone());
    let mut renderer = document.build(&gpu, &prepared.base_dir, &RenderRequest::default()).expect("builds");
    for ks in [0.6, 0.0, 0.3, 0.0, 0.6] {
        document.set_param(&mut renderer, &gpu, "original", "ks", ParamValue::Number(ks)).expect("sets");
        let report = renderer.render(&gpu).expect("renders");
        assert_eq!(report.passes[0].specialised.is_empty(), ks != 0.0, "ks {ks}");
    }
    assert_eq!(renderer.compiled_variants("original"), 2, "the general pipeline and the one without specular");
}
