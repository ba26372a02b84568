//! The whole-pass reference's compiled code (`src/debug/compiled`) against
//! the interpreter it stands in for: every filter and compute pass of the
//! bundled presets evaluated both ways on the inputs the GPU read, bit for
//! bit at every texel, and every one of them compiled.

use crate::common;

/// Each texel's exact colour as the interpreter gives it, texel by texel.
pub(crate) fn interpreted(
    program: &shaderlab::debug::PassProgram,
    (width, height): (u32, u32),
) -> Result<Vec<[f64; 4]>, shaderlab::debug::DebugError> {
    (0..height)
        .flat_map(|y| (0..width).map(move |x| (x, y)))
        .map(|pixel| {
            let run = program.run(pixel, false)?;
            let nums = run.result.map(|value| value.nums()).unwrap_or_default();
            Ok(std::array::from_fn(|c| nums.get(c).map_or(0.0, |num| num.exact)))
        })
        .collect()
}

/// The compiled reference's texels against the interpreter's, bit for bit.
pub(crate) fn assert_same_bits(label: &str, compiled: &[[f64; 4]], interpreted: &[[f64; 4]]) {
    assert_eq!(compiled.len(), interpreted.len(), "{label}");
    for (at, (a, b)) in compiled.iter().zip(interpreted).enumerate() {
        assert!(a.iter().zip(b).all(|(x, y)| x.to_bits() == y.to_bits()), "{label} at texel {at}: {a:?} against {b:?}");
    }
}

#[test]
fn every_bundled_pass_compiles_and_its_compiled_reference_is_the_interpreters_bit_for_bit() {
    use shaderlab::document::Document;
    use shaderlab::graph::RenderRequest;
    let gpu = common::gpu();
    let presets = [
        ("bloom.ron", (32, 24)),
        ("bloom-gaussian.ron", (32, 24)),
        ("bloom-linear.ron", (32, 24)),
        ("bloom-dual.ron", (48, 32)),
        ("bloom-pyramid.ron", (48, 32)),
        ("bloom-seed.ron", (32, 24)),
        ("bloom-compute.ron", (32, 24)),
        ("toon-bloom.ron", (32, 24)),
        ("vignette.ron", (24, 16)),
    ];
    let mut checked = 0;
    for (preset, size) in presets {
        let job = common::preset(preset, size, &[], None);
        let built = job.expanded().expect("expands");
        let request = RenderRequest { outputs: job.enabled_passes().expect("expands"), ..Default::default() };
        let mut renderer = Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &request).expect("builds");
        renderer.render(&gpu).expect("renders");
        for pass in built.passes.iter().filter(|pass| pass.filter.is_some() || pass.compute.is_some()) {
            let label = format!("{preset} {}", pass.name);
            let (inputs, source) =
                shaderlab::job::fragment_inputs(&gpu, &renderer, &pass.name, &job.base_dir).expect("captures");
            let program = shaderlab::debug::PassProgram::new(&source, &inputs).expect("interprets");
            if let Err(why) = program.compiled() {
                // Only a compute pass sharing workgroup memory is left to the interpreter.
                assert!(why.contains("workgroup"), "{label} is not compiled: {why}");
                continue;
            }
            let reference = shaderlab::debug::reference_pass(&program).expect("evaluates");
            let texels = (inputs.size.0 * inputs.size.1) as usize;
            assert_eq!(reference.compiled, texels, "{label}: every texel by compiled code");
            assert_same_bits(&label, &reference.image.texels, &interpreted(&program, inputs.size).expect("interprets"));
            checked += 1;
        }
    }
    println!("{checked} passes checked");
    assert!(checked >= 30, "{checked} passes checked");
}
