//! `export --as` on every bundled preset: every pass that runs a shader
//! written by naga's five writers, each file checked (WGSL parsed back by
//! naga; SPIR-V by `spirv-val` and GLSL by `glslangValidator` where they are
//! installed, a line saying so where not), `params.json` naming what a host
//! uploads at the offsets the WGSL declares, and `preset-wgsl.ron` giving
//! every pass the same texels as the preset it came from — max abs 0, for the
//! WGSL is the very IR the renderer compiles, written and read back.

use std::path::Path;

use shaderlab::gpu::{GpuContext, TextureData};
use shaderlab::graph::{RenderRequest, Renderer};
use shaderlab::job::{Job, JobOptions, export_telling};
use shaderlab::shader::TargetLanguage;

use crate::common;

const SIZE: (u32, u32) = (64, 40);

/// The preset at `path` at the test's size, every enabled pass rendered once.
fn render_every_pass(gpu: &GpuContext, path: &Path) -> (Renderer, Vec<String>) {
    render_every_pass_at(gpu, path, SIZE)
}

/// The preset at `path` at `size`, every enabled pass rendered once.
fn render_every_pass_at(gpu: &GpuContext, path: &Path, size: (u32, u32)) -> (Renderer, Vec<String>) {
    let job = Job::prepare(path, &JobOptions { size: Some(size), ..Default::default() }).expect("loads");
    let passes = job.enabled_passes().expect("expands");
    let request = RenderRequest { outputs: passes.clone(), ..Default::default() };
    let mut renderer = job.build(gpu, &request, path).expect("builds");
    renderer.render(gpu).expect("renders");
    (renderer, passes)
}

/// The texels of `a` that `b` does not hold bit for bit (a NaN in both is the same).
fn texels_differing(a: &TextureData, b: &TextureData) -> usize {
    assert_eq!((a.width, a.height), (b.width, b.height), "the same size");
    a.texels.iter().zip(&b.texels).filter(|(a, b)| a.map(f32::to_bits) != b.map(f32::to_bits)).count()
}

#[test]
fn every_bundled_preset_exports_every_pass_in_five_languages_and_its_wgsl_renders_the_same() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("temp dir");
    let mut presets: Vec<_> = std::fs::read_dir(common::project("presets"))
        .expect("presets")
        .map(|entry| entry.expect("entry").path())
        .filter(|path| path.extension().is_some_and(|extension| extension == "ron"))
        .collect();
    presets.sort();
    let mut unchecked = std::collections::BTreeSet::new();
    for preset in &presets {
        let name = preset.file_stem().expect("a name").to_string_lossy().into_owned();
        let export = dir.path().join(&name);
        let job = Job::prepare(preset, &JobOptions { size: Some(SIZE), ..Default::default() }).expect("loads");
        let manifest = export_telling(&gpu, &job, (&export, &TargetLanguage::ALL), |_| {}).expect("exports");
        let engines = manifest.engines.expect("the languages asked for");
        assert!(engines.refused.is_empty(), "{name}: refused {:#?}", engines.refused);
        for language in TargetLanguage::ALL {
            assert!(engines.files.iter().any(|file| file.language == language.name()), "{name}: no {language:?}");
        }
        for file in &engines.files {
            assert!(!file.checked.contains("invalid"), "{name}: {} is {}", file.path, file.checked);
            if file.checked.starts_with("not checked") {
                unchecked.insert(file.checked.clone());
            }
            let path = export.join(&file.path);
            let header = match file.language {
                "spirv" => std::fs::read_to_string(format!("{}.txt", path.display())).expect("a header beside it"),
                _ => std::fs::read_to_string(&path).expect("written"),
            };
            let first = header.lines().next().unwrap_or_default();
            assert!(first.contains(" of preset "), "{name}: {} opens with {first:?}", file.path);
        }

        let (original, passes) = render_every_pass(&gpu, &export.join("preset.ron"));
        let (as_wgsl, wgsl_passes) = render_every_pass(&gpu, &export.join("preset-wgsl.ron"));
        assert_eq!(passes, wgsl_passes, "{name}: the same passes");
        for pass in &passes {
            let (a, b) = (original.read(&gpu, pass).expect("reads"), as_wgsl.read(&gpu, pass).expect("reads"));
            assert_eq!(texels_differing(&a, &b), 0, "{name}: pass {pass} differs as WGSL");
        }

        // params.json: each member where the WGSL's own layout puts it.
        let params: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(export.join("params.json")).expect("written")).expect("JSON");
        for entry in params["passes"].as_array().expect("passes") {
            let pass = entry["pass"].as_str().expect("a name");
            let Some((layout, _)) = as_wgsl.params(pass) else { continue };
            for member in entry["params"].as_array().expect("params") {
                let member_name = member["name"].as_str().expect("a name");
                let declared = layout.get(member_name).unwrap_or_else(|| panic!("{name}: {pass}.{member_name}"));
                assert_eq!(member["offset"], declared.offset, "{name}: {pass}.{member_name}");
            }
        }
    }
    for line in unchecked {
        common::skipped("export's outside checks", &line);
    }
}

/// Shadertoy code `code` imported, exported at `size` with `--as wgsl`
/// (nothing refused), and its Image pass rendered from the preset and from
/// `preset-wgsl.ron`: the two textures.
fn image_and_its_wgsl(code: &str, size: (u32, u32)) -> (TextureData, TextureData) {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("shader.glsl"), code).expect("writes");
    let imported = dir.path().join("imported");
    let output = common::import(&dir.path().join("shader.glsl"), &imported);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let export = dir.path().join("export");
    let output = common::binary()
        .arg("export")
        .arg(imported.join("preset.ron"))
        .args(["--dir", export.to_str().expect("utf-8"), "--size", &format!("{}x{}", size.0, size.1), "--as", "wgsl"])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(output.stderr.is_empty(), "nothing refused: {}", String::from_utf8_lossy(&output.stderr));
    let gpu = common::gpu();
    let (original, _) = render_every_pass_at(&gpu, &export.join("preset.ron"), size);
    let (as_wgsl, _) = render_every_pass_at(&gpu, &export.join("preset-wgsl.ron"), size);
    (original.read(&gpu, "image").expect("reads"), as_wgsl.read(&gpu, "image").expect("reads"))
}

/// A Shadertoy pass whose `switch` cases fall into one another (WGSL has
/// none of that: shaderlab says it as one case of several values, each body
/// guarded, `shader/writers/wgsl_stand_ins.rs`), a conditional `break`
/// among them: its WGSL renders the same texels as the GLSL, texel by texel
/// over every path through the switch.
#[test]
fn cases_falling_into_one_another_render_the_same_as_wgsl() {
    let (a, b) = image_and_its_wgsl(
        "void mainImage(out vec4 c, in vec2 p) {\n\
         \x20   int k = int(p.x) % 5;\n\
         \x20   vec4 v = vec4(0.0, 0.0, 0.0, 1.0);\n\
         \x20   switch (k) {\n\
         \x20   case 0: v.r += 0.25;\n\
         \x20   case 1: v.g += 0.5; if (p.y < 8.0) break;\n\
         \x20   case 2: v.b += 0.75; break;\n\
         \x20   case 3: { v.r = 1.0; break; }\n\
         \x20   default: v.a = 0.5;\n\
         \x20   }\n\
         \x20   c = v;\n\
         }\n",
        (40, 16),
    );
    assert_eq!(texels_differing(&a, &b), 0, "the same texels as WGSL");
    let distinct: std::collections::BTreeSet<[u32; 4]> = a.texels.iter().map(|texel| texel.map(f32::to_bits)).collect();
    assert!(distinct.len() >= 6, "every path through the switch is drawn: {} colours", distinct.len());
}

/// GLSL's `isnan` and `isinf` in a Shadertoy pass, tested by their bits
/// (`glsl/naga_rewrites.rs`): true for a NaN and an infinity made at run
/// time, false for a plain value, scalar and vector alike, on the GPU and as
/// WGSL, whose writer takes no `isnan` of naga's own.
#[test]
fn isnan_and_isinf_see_a_nan_and_an_infinity_and_export_as_wgsl() {
    let (a, b) = image_and_its_wgsl(
        "void mainImage(out vec4 c, in vec2 p) {\n\
         \x20   float zero = p.x - p.x;\n\
         \x20   vec3 v = vec3(p.y, zero / zero, 1.0);\n\
         \x20   c = vec4(isnan(zero / zero) ? 1.0 : 0.0, isinf(-1.0 / zero) ? 1.0 : 0.0,\n\
         \x20            isnan(v).y && !isnan(v).x ? 1.0 : 0.0, isinf(p.y) || isnan(p.y) ? 0.0 : 1.0);\n\
         }\n",
        (8, 4),
    );
    assert!(a.texels.iter().all(|texel| *texel == [1.0; 4]), "every test true: {:?}", &a.texels[..2]);
    assert_eq!(texels_differing(&a, &b), 0, "the same texels as WGSL");
}

/// A Shadertoy pass with a `switch` whose `default` falls through into the
/// next case: WGSL has no fall-through, and a run of falling cases that
/// takes in `default` is one shaderlab does not say another way
/// (`shader/writers/wgsl_stand_ins.rs`), so naga's WGSL writer refuses it.
/// The export names the pass, the writer and its reason, and writes
/// everything else.
#[test]
fn a_pass_a_writer_refuses_is_named_and_the_rest_is_written() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(
        dir.path().join("falls.glsl"),
        "void mainImage(out vec4 c, in vec2 p) {\n\
         \x20   int k = int(p.x) % 3;\n\
         \x20   float v = 0.0;\n\
         \x20   switch (k) {\n\
         \x20   default: v += 0.25;\n\
         \x20   case 1: v += 0.5; break;\n\
         \x20   case 2: v = 1.0;\n\
         \x20   }\n\
         \x20   c = vec4(v);\n\
         }\n",
    )
    .expect("writes");
    let imported = dir.path().join("imported");
    let output = common::import(&dir.path().join("falls.glsl"), &imported);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let export = dir.path().join("export");
    let output = common::binary()
        .arg("export")
        .arg(imported.join("preset.ron"))
        .args(["--dir", export.to_str().expect("utf-8"), "--size", "32x16"])
        .args(["--as", "wgsl", "--as", "glsl", "--as", "spirv", "--as", "msl"])
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(stderr.contains("warning: pass image: not exported as wgsl: naga's WGSL writer refused it"), "{stderr}");
    for written in ["glsl/image.fs_main.frag", "spirv/image.spv", "msl/image.metal", "passes/image.exr"] {
        assert!(export.join(written).is_file(), "{written} missing");
    }
    assert!(!export.join("wgsl/image.wgsl").exists());
    assert!(!export.join("preset-wgsl.ron").exists(), "not a preset with a pass missing");
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(export.join("manifest.json")).expect("written")).expect("JSON");
    let refused = manifest["engines"]["refused"].as_array().expect("refusals");
    assert!(refused.iter().any(|r| r["pass"] == "image" && r["language"] == "wgsl"), "{refused:#?}");
}
