//! The hand-written f64 references of `src/reference` checked against the
//! interpreter of naga's IR (`src/debug`): every pass of every bloom method,
//! compute passes included, and the scene shaders at every interior texel,
//! each on the very inputs the GPU read. Where two independent exact
//! evaluations of one shader disagree, one of them is wrong.

use crate::common;

/// A built pass's inputs as the GPU read them and the interpreter's exact
/// evaluation of the whole pass, with its parameters.
pub(crate) struct Evaluated {
    /// The pass's shader file.
    pub shader: String,
    pub compute: bool,
    /// The pass's texture as the GPU rendered it.
    pub gpu: Vec<[f32; 4]>,
    pub inputs: Vec<shaderlab::reference::Image64>,
    pub exact: shaderlab::reference::Image64,
    pub params: std::collections::BTreeMap<String, shaderlab::shader::ParamValue>,
}

/// A built bloom preset's filter and compute passes evaluated.
pub(crate) fn evaluate_all_kinds(
    gpu: &shaderlab::gpu::GpuContext,
    preset: &str,
    sets: &[&str],
) -> std::collections::BTreeMap<String, Evaluated> {
    use shaderlab::document::Document;
    use shaderlab::graph::RenderRequest;
    let job = common::preset(preset, (48, 32), sets, None);
    let built = job.expanded().expect("expands");
    let request = RenderRequest { outputs: job.enabled_passes().expect("expands"), ..Default::default() };
    let mut renderer = Document::new(job.preset.clone()).build(gpu, &job.base_dir, &request).expect("builds");
    renderer.render(gpu).expect("renders");
    let mut evaluated = std::collections::BTreeMap::new();
    for pass in built.passes.iter().filter(|pass| pass.filter.is_some() || pass.compute.is_some()) {
        let (inputs, source) =
            shaderlab::job::fragment_inputs(gpu, &renderer, &pass.name, &job.base_dir).expect("captures");
        let program = shaderlab::debug::PassProgram::new(&source, &inputs).expect("interprets");
        let exact = shaderlab::debug::reference_pass(&program).expect("evaluates").image;
        let images = inputs
            .textures
            .iter()
            .map(|texture| shaderlab::reference::Image64 {
                width: texture.width,
                height: texture.height,
                texels: texture.texels.iter().map(|texel| texel.map(f64::from)).collect(),
            })
            .collect();
        let compute = inputs.compute;
        let gpu = renderer.read(gpu, &pass.name).expect("reads").texels;
        let params = pass.params.clone();
        let shader = pass.filter.clone().or_else(|| pass.compute.clone()).unwrap_or_default();
        evaluated.insert(pass.name.clone(), Evaluated { shader, inputs: images, exact, params, compute, gpu });
    }
    evaluated
}

/// The hand-written f64 references of `src/reference` and the interpreter's
/// f64 evaluation of the same shaders agree within 1e-9 of the largest value,
/// pass by pass, on the very inputs the GPU read.
#[test]
fn the_hand_written_references_agree_with_the_interpreter() {
    use shaderlab::reference::{self as r, Image64};
    use shaderlab::shader::ParamValue;
    let gpu = common::gpu();
    // The values as the GPU holds them: f32 in the uniform buffer.
    let number = |params: &std::collections::BTreeMap<String, ParamValue>, name: &str| match params.get(name) {
        Some(value) => f64::from(value.as_number().expect("a number") as f32),
        None => panic!("no {name} in {params:?}"),
    };
    // A switch the preset leaves at its default, 0.
    let flag = |params: &std::collections::BTreeMap<String, ParamValue>, name: &str| {
        params.get(name).and_then(ParamValue::as_number).is_some_and(|value| value != 0.0)
    };
    let agree = |label: &str, exact: &Image64, reference: &Image64| {
        let peak = reference.texels.iter().flat_map(|t| t[..3].iter().map(|v| v.abs())).fold(1e-30, f64::max);
        let worst = exact
            .texels
            .iter()
            .zip(&reference.texels)
            .flat_map(|(a, b)| (0..3).map(move |c| (a[c] - b[c]).abs()))
            .fold(0.0, f64::max);
        println!("{label}: {:.2e} of the peak", worst / peak);
        assert!(worst <= 1e-9 * peak, "{label}: the interpreter and the reference differ by {worst:e} (peak {peak})");
    };
    let size = |image: &Image64| (image.width, image.height);
    let mut checked = 0;
    for (preset, sets) in [
        ("bloom-seed.ron", vec![]),
        ("bloom.ron", vec!["bloom.method=gaussian", "bloom.sigma=0.04,0.1,0.2"]),
        ("bloom.ron", vec!["bloom.method=gaussian-linear", "bloom.sigma=0.04,0.1,0.2"]),
        ("bloom.ron", vec!["bloom.method=gaussian-mip", "bloom.sigma=0.04,0.1,0.2"]),
        // The second level, 4.5 px at half size, upsampled by the B-spline as the final pass's first input.
        ("bloom.ron", vec!["bloom.method=gaussian-mip", "bloom.sigma=0.2,0.140625,0.3"]),
        ("bloom.ron", vec!["bloom.method=dual", "bloom.sigma=0.1,0.2,0.4"]),
        ("bloom.ron", vec!["bloom.method=pyramid", "bloom.sigma=0.1,0.2,0.4"]),
        ("bloom.ron", vec!["bloom.method=gaussian-compute", "bloom.sigma=0.04,0.1,0.2"]),
    ] {
        // Every pass, the compute ones included.
        let passes = evaluate_all_kinds(&gpu, preset, &sets);
        for (name, pass) in passes {
            let label = format!("{preset} {sets:?} {name}");
            let p = &pass.params;
            let input = &pass.inputs;
            let out = size(&pass.exact);
            let reference = if name.ends_with("bright") {
                r::bright_pass(&input[0], number(p, "threshold"))
            } else if name.ends_with("half") {
                r::tent_downsample(&input[0], out)
            } else if name.contains("blur") && p.contains_key("sample_distance") {
                r::box_blur(&input[0], number(p, "sample_distance"), flag(p, "horizontal"))
            } else if name.contains("blur") && preset == "bloom.ron" && sets[0].ends_with("linear") {
                r::gaussian_blur_linear(&input[0], number(p, "sigma"), flag(p, "horizontal"))
            } else if name.contains("blur") {
                // The compute Gaussian's axis is its file's: rows for the `_h` pass.
                let horizontal = if pass.compute { name.ends_with("_h") } else { flag(p, "horizontal") };
                let factor = if horizontal { 48.0 / f64::from(out.0) } else { 32.0 / f64::from(out.1) };
                let sigma = number(p, "sigma");
                let texels = match p.get("resampled").and_then(ParamValue::as_number) {
                    Some(resampled) if resampled != 0.0 => r::mip_sigma(sigma, factor, resampled == 2.0),
                    _ => sigma / factor,
                };
                r::gaussian_blur(&input[0], texels, horizontal, (4.0 * texels).ceil() as i64)
            } else if name.contains("down") && sets[0].ends_with("mip") {
                r::tent_downsample(&input[0], out)
            } else if name.contains("down") && sets[0].ends_with("dual") {
                r::dual_downsample(&input[0], out)
            } else if name.contains("down") {
                r::cod_downsample(&input[0], out, flag(p, "karis"))
            } else if name.contains("up") {
                let (coarse, fine) = (number(p, "coarse_weight"), number(p, "fine_weight"));
                if sets[0].ends_with("dual") {
                    r::dual_upsample(&input[0], &input[1], coarse, fine)
                } else {
                    r::tent_upsample(&input[0], &input[1], coarse, fine)
                }
            } else {
                let weights = match p.get("weights") {
                    Some(ParamValue::Vector(weights)) => weights.iter().map(|w| f64::from(*w as f32)).collect(),
                    _ => vec![1.0; input.len() - 1],
                };
                let levels: Vec<&Image64> = input[1..].iter().collect();
                let combine = if pass.shader == "combine_cubic.wgsl" { r::combine_cubic } else { r::combine };
                combine(&input[0], &levels, number(p, "intensity"), &weights)
            };
            agree(&label, &pass.exact, &reference);
            if pass.compute {
                // The compute Gaussian's workgroups, run whole, against the GPU too.
                let steps =
                    pass.exact.texels.iter().zip(&pass.gpu).map(|(e, t)| common::f16_steps(e, *t)).fold(0.0, f64::max);
                assert!(steps <= 1.5, "{label}: {steps} f16 steps from the GPU's texture");
            }
            checked += 1;
        }
    }
    assert!(checked >= 40, "{checked}");
}

/// The scene shaders' hand-written f64 references (`shade_gbuffer`) and the
/// interpreter's f64 evaluation of the same shaders agree within 1e-9 of
/// the largest value at every interior texel of the surface (toon without
/// its outline, which the hand-written reference does not draw).
#[test]
fn the_hand_written_shading_references_agree_with_the_interpreter() {
    use shaderlab::document::Document;
    use shaderlab::graph::capture_gbuffer;
    use shaderlab::graph::{RenderRequest, ramp_values};
    use shaderlab::reference::{ShadingModel, shade_gbuffer};
    let gpu = common::gpu();
    let size = (64, 48);
    // The parameters as the GPU holds them, f32 in the uniform buffer.
    let held = |value: f32| f64::from(value);
    let (ka, kd, ks) = (held(0.2), held(0.8), held(0.6));
    let tint = [1.0, held(0.55), held(0.2)];
    // The ramp's 8-bit levels as its texture returns them: f32.
    let ramp = ramp_values(7.0).iter().map(|&level| held(level as f32)).collect();
    let cases = [
        ("phong.ron", vec![], ShadingModel::Phong { ka, kd, ks }),
        ("gouraud.ron", vec![], ShadingModel::Gouraud { ka, kd, ks }),
        ("toon.ron", vec!["original.outline_width=0"], ShadingModel::Toon { ramp, tint }),
    ];
    for (preset, sets, shading) in cases {
        let job = common::preset(preset, size, &sets, None);
        let request = RenderRequest { outputs: vec!["original".to_string()], ..Default::default() };
        let mut renderer = Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &request).expect("builds");
        renderer.render(&gpu).expect("renders");
        let (inputs, source) =
            shaderlab::job::fragment_inputs(&gpu, &renderer, "original", &job.base_dir).expect("captures");
        let program = shaderlab::debug::PassProgram::new(&source, &inputs).expect("interprets");
        let exact = shaderlab::debug::reference_pass(&program).expect("evaluates").image;
        let mesh = shaderlab::scene::load_model(&job.preset.scene.model, &job.base_dir).expect("model");
        let gbuffer = capture_gbuffer(&gpu, &job.preset.scene, &mesh, size).expect("captures");
        let reference = shade_gbuffer(&gbuffer, &shading);
        let peak = reference.image.texels.iter().flat_map(|t| t[..3].iter().map(|v| v.abs())).fold(1e-30, f64::max);
        let (mut worst, mut compared) = (0.0_f64, 0);
        for (index, (a, b)) in exact.texels.iter().zip(&reference.image.texels).enumerate() {
            if reference.comparable[index] {
                compared += 1;
                worst = (0..3).map(|c| (a[c] - b[c]).abs()).fold(worst, f64::max);
            }
        }
        println!("{preset}: {compared} texels, {:.2e} of the peak", worst / peak);
        assert!(compared > 500, "{preset}: {compared} texels compared");
        assert!(worst <= 1e-9 * peak, "{preset}: the interpreter and the reference differ by {worst:e} (peak {peak})");
    }
}
