//! Debug this pixel: the interpreter of naga's IR against what the GPU
//! wrote — a fault found at its line with the trace that led there, every
//! bundled filter pass's f32 evaluation equal to its texel within f16
//! rounding, constructs it does not interpret refused with their place,
//! and the invalid-shader corpus never panicking it.

use crate::common;
use crate::reference::cross_check::evaluate_all_kinds;

use shaderlab::debug::{PassInputs, debug_filter_pixel};
use shaderlab::document::Document;
use shaderlab::job::{JobOptions, debug_pixel};
use shaderlab::shader::ShaderSource;

/// A filter whose line 9 takes the square root of red − 0.75.
const FAULTY: &str = "\
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let colour = textureSampleLevel(source, source_sampler, uv, 0.0);
    let offset = colour.r - 0.75;
    var scaled = offset * 2.0;
    let root = sqrt(offset);
    scaled = scaled + root;
    return vec4<f32>(scaled, colour.g, colour.b, 1.0);
}
";

fn probe_preset(dir: &std::path::Path, shader: &str) -> std::path::PathBuf {
    std::fs::write(dir.join("probe.wgsl"), shader).expect("write");
    let preset = dir.join("probe.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "probe", size: (16, 8), passes: [
            (name: "original", scene: "phong.wgsl"),
            (name: "probe", filter: "probe.wgsl", inputs: ["original"]),
        ], output: "probe")"#,
    )
    .expect("write");
    let input = dir.join("in.exr");
    shaderlab::image_file::write_image(&input, &shaderlab::gpu::TextureData::filled(16, 8, [0.5, 0.25, 0.125, 1.0]))
        .expect("writes");
    preset
}

#[test]
fn debug_names_the_line_of_the_first_fault_and_the_values_that_led_there() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = probe_preset(dir.path(), FAULTY);
    let input = format!("original={}", dir.path().join("in.exr").display());
    let output = common::binary()
        .args([
            "debug",
            preset.to_str().expect("utf-8"),
            "--pass",
            "probe",
            "--pixel",
            "3,2",
            "--input",
            &input,
            "--json",
        ])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    let fault = &report["first_fault"];
    assert_eq!(fault["line"], 9, "{report:#}");
    assert_eq!(fault["kind"], "domain");
    assert!(fault["message"].as_str().is_some_and(|m| m.contains("sqrt of a negative number")), "{fault}");
    let trace = report["trace"].as_array().expect("a trace");
    let line_of = |name: &str| trace.iter().find(|entry| entry["name"] == name).map(|entry| entry["line"].clone());
    assert_eq!(line_of("colour"), Some(6.into()), "{trace:?}");
    assert_eq!(line_of("offset"), Some(7.into()));
    assert_eq!(line_of("root"), Some(9.into()));
    let offset = trace.iter().find(|entry| entry["name"] == "offset").expect("offset");
    assert_eq!(offset["f64"], serde_json::json!(-0.25));
    let stores: Vec<_> = trace.iter().filter(|entry| entry["name"] == "scaled").collect();
    assert_eq!(stores.len(), 2, "the var's initialisation and its store: {trace:?}");
    assert_eq!(stores[1]["line"], 10);
    assert_eq!(report["gpu"][1], serde_json::json!(0.25), "the GPU's texel");
    assert_eq!(report["result"]["f32"][1], serde_json::json!(0.25));
    // The listing says the same for people.
    let listing = common::binary()
        .args(["debug", preset.to_str().expect("utf-8"), "--pass", "probe", "--pixel", "3,2", "--input", &input])
        .output()
        .expect("runs");
    let text = String::from_utf8_lossy(&listing.stdout);
    assert!(text.contains("first fault: ") && text.contains("probe.wgsl:9:"), "{text}");
}

/// pow of a negative base is undefined in WGSL and GLSL; GPUs compute it as
/// exp2(y · log2 x), NaN, and so must the debugger's f32 lane (f32::powf
/// would say (−0.5)³ = −0.125, a value no GPU wrote), with the fault named.
#[test]
fn pow_of_a_negative_base_is_nan_in_the_f32_lane_as_on_the_gpu() {
    let shader = FAULTY.replace("let root = sqrt(offset);", "let root = pow(offset * 2.0, 3.0);");
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = probe_preset(dir.path(), &shader);
    let input = format!("original={}", dir.path().join("in.exr").display());
    let output = common::binary()
        .args(["debug", preset.to_str().expect("utf-8"), "--pass", "probe", "--pixel", "3,2", "--input", &input])
        .arg("--json")
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    assert_eq!(report["first_fault"]["line"], 9, "{report:#}");
    assert!(report["first_fault"]["message"].as_str().is_some_and(|m| m.contains("pow of a negative base")));
    // The GPU's red and the f32 lane's agree on NaN; f64 keeps the exact value, (−0.5)³ − 0.5.
    assert_eq!(report["gpu"][0], "NaN", "the GPU's texel: {report:#}");
    assert_eq!(report["result"]["f32"][0], "NaN", "{report:#}");
    assert_eq!(report["result"]["f64"][0], -0.625, "{report:#}");
}

#[test]
fn every_bundled_filter_and_compute_pass_evaluates_to_its_gpu_texel() {
    let gpu = common::gpu();
    let mut checked = Vec::new();
    let cases: [(&str, &[&str]); 6] = [
        ("bloom-seed.ron", &[]),
        ("bloom.ron", &["bloom.method=gaussian", "bloom.sigma=0.04,0.1,0.2"]),
        ("bloom.ron", &["bloom.method=gaussian-mip", "bloom.sigma=0.04,0.1,0.2"]),
        ("bloom.ron", &["bloom.method=dual", "bloom.sigma=0.04,0.1,0.2"]),
        ("bloom.ron", &["bloom.method=pyramid", "bloom.sigma=0.04,0.1,0.2"]),
        ("bloom.ron", &["bloom.method=gaussian-compute", "bloom.sigma=0.04,0.1,0.2"]),
    ];
    for (preset, sets) in cases {
        let options = JobOptions {
            size: Some((64, 40)),
            sets: sets.iter().map(|s| s.to_string()).collect(),
            ..Default::default()
        };
        let job =
            shaderlab::job::Job::prepare(&common::project(&format!("presets/{preset}")), &options).expect("loads");
        let passes = job.expanded().expect("expands").passes;
        for pass in passes.iter().filter(|pass| pass.filter.is_some() || pass.compute.is_some()) {
            for pixel in [(0, 0), (31, 17), (63, 39)] {
                let pixel = (pixel.0.min(63), pixel.1.min(39));
                let report = match debug_pixel(
                    &gpu,
                    &common::project(&format!("presets/{preset}")),
                    &options,
                    &pass.name,
                    pixel,
                ) {
                    Ok(report) => report,
                    // A pixel outside a smaller pass's texels.
                    Err(error) if error.to_string().contains("outside its") => continue,
                    Err(error) => panic!("{preset} {sets:?} {}: {error}", pass.name),
                };
                let result = report.debug.result.as_ref().expect("a colour");
                let nums = result.nums();
                let gpu_path: Vec<f64> = nums.iter().map(|n| f64::from(n.gpu)).collect();
                let exact: Vec<f64> = nums.iter().map(|n| n.exact).collect();
                let (steps, exact_steps) =
                    (common::f16_steps(&gpu_path, report.gpu), common::f16_steps(&exact, report.gpu));
                assert!(
                    steps <= 1.0 && exact_steps <= 1.5,
                    "{preset} {sets:?} {} at {pixel:?}: f32 {gpu_path:?} (f64 {exact:?}) against the texel {:?}: {steps:.2} and {exact_steps:.2} f16 steps",
                    pass.name,
                    report.gpu
                );
                assert!(report.debug.fault.is_none(), "{} at {pixel:?}: {:?}", pass.name, report.debug.fault);
            }
            checked.push(format!("{preset}:{}", pass.name));
        }
    }
    println!("checked: {}", checked.join(", "));
    assert!(checked.len() >= 30, "{checked:?}");
    assert!(checked.iter().any(|name| name.ends_with("bloom-blur1_h")), "the compute Gaussian's rows");
}

/// Four 2×2 grey textures to interpret a filter on.
fn one_texture() -> PassInputs {
    common::cpu_filter_inputs((2, 2), |_| [0.5, 0.5, 0.5, 1.0])
}

#[test]
fn what_the_debugger_does_not_interpret_it_refuses_with_its_place() {
    let text = "\
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let slope = dpdx(uv.x);
    return vec4<f32>(slope);
}
";
    let source = ShaderSource::new("slope.wgsl", text);
    let error = debug_filter_pixel(&source, &one_texture(), (0, 0)).expect_err("refused");
    let message = error.to_string();
    assert!(
        message.starts_with("not supported by the debugger: dpdx") && message.contains("slope.wgsl:6:"),
        "{message}"
    );
}

/// Each file of the corpus is evaluated or refused; the ones that fail only
/// the binding convention (not WGSL) may well evaluate.
#[test]
fn the_invalid_shader_corpus_never_panics_the_debugger() {
    let mut refused = 0;
    for entry in std::fs::read_dir(common::project("tests/invalid_shaders")).expect("the corpus") {
        let path = entry.expect("entry").path();
        let source = ShaderSource::read(&path).expect("reads");
        match debug_filter_pixel(&source, &one_texture(), (1, 1)) {
            Ok(_) => {}
            Err(error) => {
                refused += 1;
                assert!(!error.to_string().is_empty());
            }
        }
    }
    // 25 of the 47 are not valid WGSL at all.
    assert!(refused >= 20, "only {refused} refused");
}

/// A user's own filter gets the accuracy figure the built-ins have: a
/// vignette with a Reinhard tone map, evaluated exactly at every texel, and
/// the GPU's texture within f16 rounding of it.
#[test]
fn reference_gives_a_users_filter_its_error_against_exact_arithmetic() {
    let dir = tempfile::tempdir().expect("temp dir");
    let shader = "\
struct Params {
    /// @range(0, 2) @default(0.8)
    strength: f32,
}

@group(1) @binding(0) var<uniform> params: Params;
@group(2) @binding(0) var source: texture_2d<f32>;
@group(2) @binding(1) var source_sampler: sampler;

@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    let colour = textureSampleLevel(source, source_sampler, uv, 0.0).rgb;
    let centred = uv - vec2<f32>(0.5);
    let fall = 1.0 - params.strength * dot(centred, centred);
    let mapped = colour * fall / (vec3<f32>(1.0) + colour * fall);
    return vec4<f32>(mapped, 1.0);
}
";
    let preset = probe_preset(dir.path(), shader);
    let out = dir.path().join("exact.exr");
    let output = common::binary()
        .args([
            "reference",
            preset.to_str().expect("utf-8"),
            "--pass",
            "probe",
            "--size",
            "48x32",
            "-o",
            out.to_str().expect("utf-8"),
            "--json",
        ])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("one JSON object");
    println!("{report}");
    let max_abs = report["max_abs"].as_f64().expect("max_abs");
    // The tone map keeps values under 1, where an f16 step is 2⁻¹¹; lavapipe truncates, so a whole step.
    assert!(max_abs <= 2f64.powi(-11), "{report}");
    assert!(report["rel_rms"].as_f64().expect("rel_rms") < 1e-3 && report["psnr"].as_f64().is_some(), "{report}");
    assert!(report["first_fault"].is_null());
    let exact = shaderlab::image_file::read_image(&out).expect("the EXR");
    assert_eq!((exact.width, exact.height), (48, 32));
}

/// A compute pass too: its invocation at the texel, the value it stores
/// there the result — the bundled vignette against its texels and against
/// its hand-written f64 reference; and the compute Gaussian, whose
/// workgroups share a row through workgroup memory behind a barrier, run a
/// workgroup at a time: a pixel's trace (its whole passes are checked
/// against the GPU's textures in `cross_check.rs`).
#[test]
fn a_compute_pass_is_debugged_at_its_invocation() {
    let gpu = common::gpu();
    let preset = common::project("presets/vignette.ron");
    let options = JobOptions { size: Some((48, 32)), ..Default::default() };
    for pixel in [(0, 0), (3, 4), (47, 31)] {
        let report = debug_pixel(&gpu, &preset, &options, "vignette", pixel).expect("debugs");
        let result = report.debug.result.as_ref().expect("a stored colour");
        let gpu_path: Vec<f64> = result.nums().iter().map(|n| f64::from(n.gpu)).collect();
        assert!(common::f16_steps(&gpu_path, report.gpu) <= 1.0, "{pixel:?}: {gpu_path:?} against {:?}", report.gpu);
        assert!(report.debug.trace.iter().any(|entry| entry.name == "textureStore"));
    }
    let evaluated = evaluate_all_kinds(&gpu, "vignette.ron", &[]);
    let vignette = &evaluated["vignette"];
    let strength = f64::from(vignette.params["strength"].as_number().expect("a number") as f32);
    let reference = shaderlab::reference::vignette(&vignette.inputs[0], strength);
    let peak = reference.texels.iter().flat_map(|t| t[..3].iter().map(|v| v.abs())).fold(1e-30, f64::max);
    let worst = vignette
        .exact
        .texels
        .iter()
        .zip(&reference.texels)
        .flat_map(|(a, b)| (0..3).map(move |c| (a[c] - b[c]).abs()))
        .fold(0.0, f64::max);
    assert!(worst <= 1e-9 * peak, "the vignette's reference differs by {worst:e}");

    let options = JobOptions { size: Some((200, 32)), ..Default::default() };
    let compute = common::project("presets/bloom-compute.ron");
    // Texel 150 is in the second workgroup of 128 along its row.
    for (pass, pixel) in [("bloom-blur1_h", (150, 20)), ("bloom-blur3", (150, 20))] {
        let report = debug_pixel(&gpu, &compute, &options, pass, pixel).expect("debugs");
        let result = report.debug.result.as_ref().expect("a stored colour");
        let exact: Vec<f64> = result.nums().iter().map(|n| n.exact).collect();
        assert!(common::f16_steps(&exact, report.gpu) <= 1.5, "{pass} {pixel:?}: {exact:?} against {:?}", report.gpu);
        assert!(report.debug.trace.iter().any(|entry| entry.name == "weight_sum"), "its own trace");
    }
}

/// A scene pass at a pixel: `vs_main` at the covering triangle's vertices,
/// their outputs interpolated with the G-buffer's barycentrics, `fs_main`
/// given them — Phong, Gouraud and toon (its generated ramp bound as it is
/// on the GPU) within an f16 step of their texels at interior pixels; the
/// background is said to be the background.
#[test]
fn a_scene_pass_is_debugged_through_its_triangle() {
    let gpu = common::gpu();
    let options = JobOptions { size: Some((64, 48)), ..Default::default() };
    for preset in ["phong.ron", "gouraud.ron", "toon.ron"] {
        let path = common::project(&format!("presets/{preset}"));
        for pixel in [(32, 24), (26, 20), (38, 28)] {
            let report = debug_pixel(&gpu, &path, &options, "original", pixel).expect("debugs");
            let result = report.debug.result.as_ref().expect("a colour");
            let gpu_path: Vec<f64> = result.nums().iter().map(|n| f64::from(n.gpu)).collect();
            let exact: Vec<f64> = result.nums().iter().map(|n| n.exact).collect();
            assert!(
                common::f16_steps(&gpu_path, report.gpu) <= 1.5,
                "{preset} {pixel:?}: {gpu_path:?} against {:?}",
                report.gpu
            );
            assert!(
                common::f16_steps(&exact, report.gpu) <= 2.0,
                "{preset} {pixel:?}: {exact:?} against {:?}",
                report.gpu
            );
            assert!(report.debug.fault.is_none(), "{preset} {pixel:?}: {:?}", report.debug.fault);
        }
        let background = debug_pixel(&gpu, &path, &options, "original", (0, 0)).expect_err("no triangle");
        assert!(background.to_string().contains("background"), "{background}");
    }
}

/// A whole scene pass against exact arithmetic: every covered texel
/// interpreted through its triangle, toon's outline where the pass's own
/// draws show it (`fs_outline`), the rest the background it was cleared
/// to; the GPU's texture within f16 rounding of it at every texel.
#[test]
fn a_scene_pass_gets_a_whole_reference_its_outline_and_background_included() {
    use shaderlab::graph::RenderRequest;
    let gpu = common::gpu();
    let cases: [(&str, &[&str]); 4] =
        [("phong.ron", &[]), ("gouraud.ron", &[]), ("toon.ron", &[]), ("toon.ron", &["original.outline_width=0"])];
    for (preset, sets) in cases {
        let job = common::preset(preset, (64, 48), sets, None);
        let request = RenderRequest { outputs: vec!["original".to_string()], ..Default::default() };
        let mut renderer = Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &request).expect("builds");
        renderer.render(&gpu).expect("renders");
        let (inputs, source) =
            shaderlab::job::fragment_inputs(&gpu, &renderer, "original", &job.base_dir).expect("captures");
        let outlined = inputs.scene.as_ref().map_or(0, |scene| scene.outlined.iter().filter(|&&o| o).count());
        assert_eq!(
            outlined > 0,
            preset == "toon.ron" && sets.is_empty(),
            "{preset} {sets:?}: {outlined} outline texels"
        );
        let program = shaderlab::debug::PassProgram::new(&source, &inputs).expect("interprets");
        let reference = shaderlab::debug::reference_pass(&program).expect("evaluates");
        let texels = renderer.read(&gpu, "original").expect("reads").texels;
        let steps: Vec<f64> =
            reference.image.texels.iter().zip(&texels).map(|(e, t)| common::f16_steps(e, *t)).collect();
        let worst = steps.iter().copied().fold(0.0, f64::max);
        let off = steps.iter().filter(|&&s| s > 1.5).count();
        println!("{preset} {sets:?}: {outlined} outline texels, worst {worst:.2} f16 steps, {off} texels over 1.5");
        assert!(off == 0, "{preset}: {off} texels more than 1.5 f16 steps from the GPU (worst {worst:.1})");
        assert!(reference.first_fault.is_none(), "{preset}: {:?}", reference.first_fault);
        // An outline texel debugged on its own: fs_outline's black, as the GPU has it.
        if let Some(at) = inputs.scene.as_ref().and_then(|scene| scene.outlined.iter().position(|&o| o)) {
            let pixel = (at as u32 % 64, at as u32 / 64);
            let result = program.run(pixel, true).expect("debugs").result.expect("a colour");
            let exact: Vec<f64> = result.nums().iter().map(|n| n.exact).collect();
            assert_eq!(exact, [0.0, 0.0, 0.0, 1.0], "{pixel:?}");
            assert_eq!(texels[at], [0.0, 0.0, 0.0, 1.0], "{pixel:?}");
        }
    }
}
