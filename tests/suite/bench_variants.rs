//! The benchmark's blur variants, each against its own f64 emulation (the
//! same taps, the same bilinear sampling, the same downsampling), fed the
//! test image; and the benchmark itself in a smoke mode so it cannot rot.
//! Bounds: rgba16float rounding, as in bloom_reference.rs.

use crate::common;

use shaderlab::bench::{bright_halvings, fit_weights, halvings_for, level_sigmas};
use shaderlab::reference::{
    Image64, PyramidKernel, box_downsample, bright_pass_averaged, cod_downsample, combine, dual_downsample,
    dual_upsample, gaussian_blur, gaussian_blur_linear, mip_sigma, tent_upsample,
};
use shaderlab::shader::ParamValue;

const SIZE: (u32, u32) = (128, 80);
const SIGMAS: [f64; 3] = [2.6666667f32 as f64, 8.0, 24.0];

#[test]
fn gaussian_linear_matches_its_bilinear_emulation_and_the_exact_gaussian() {
    let rendered = common::render_injected("bloom-linear.ron", SIZE);
    let bright = rendered.get("bright");
    for (level, sigma) in SIGMAS.iter().enumerate() {
        let horizontal = format!("blur{}_h", level + 1);
        let vertical = format!("blur{}", level + 1);
        common::assert_close(&horizontal, rendered.get(&horizontal), &gaussian_blur_linear(bright, *sigma, true), 1e-3);
        common::assert_close(
            &vertical,
            rendered.get(&vertical),
            &gaussian_blur_linear(rendered.get(&horizontal), *sigma, false),
            1e-3,
        );
        // Merging taps changes nothing but rounding: the same as one tap per texel.
        let radius = (4.0 * sigma).ceil() as i64;
        common::assert_close(
            &format!("{vertical} vs one tap per texel"),
            rendered.get(&vertical),
            &gaussian_blur(&gaussian_blur(bright, *sigma, true, radius), *sigma, false, radius),
            2e-3,
        );
    }
}

#[test]
fn gaussian_mip_matches_its_downsampled_emulation() {
    let rendered = common::render_injected("bloom-mip.ron", SIZE);
    let bright = rendered.get("bright");
    let mut levels = Vec::new();
    for (level, (sigma, factor)) in SIGMAS.iter().zip([2.0, 4.0, 16.0]).enumerate() {
        let down = rendered.get(&format!("level{}", level + 1));
        common::assert_close(
            &format!("level{}", level + 1),
            down,
            &box_downsample(bright, (down.width, down.height)),
            1e-3,
        );
        let texels = mip_sigma(*sigma, factor);
        let radius = (4.0 * texels).ceil() as i64;
        let horizontal = format!("blur{}_h", level + 1);
        let vertical = format!("blur{}", level + 1);
        common::assert_close(&horizontal, rendered.get(&horizontal), &gaussian_blur(down, texels, true, radius), 1e-3);
        common::assert_close(
            &vertical,
            rendered.get(&vertical),
            &gaussian_blur(rendered.get(&horizontal), texels, false, radius),
            1e-3,
        );
        levels.push(rendered.get(&vertical));
    }
    // combine upsamples the levels bilinearly.
    common::assert_close(
        "combine",
        rendered.get("combine"),
        &combine(rendered.get("original"), &levels, 1.0, &[1.0; 3]),
        4e-3,
    );
}

/// The number of levels of a pyramid preset (its `down<N>` passes).
fn pyramid_depth(rendered: &common::Rendered) -> usize {
    (1..).take_while(|level| rendered.textures.contains_key(&format!("down{level}"))).count()
}

/// Checks every pass of a pyramid preset against the kernel's emulation,
/// each fed the very textures the GPU read, then the combine.
fn check_pyramid(preset: &str, kernel: PyramidKernel) {
    let rendered = common::render_injected(preset, SIZE);
    let prepared = common::preset(preset, SIZE, &[], None);
    let levels = pyramid_depth(&rendered);
    assert!(levels >= 2, "{preset} has {levels} levels");
    // The bright pass at full size, or averaging 2×2 blocks at half of it.
    let bright = rendered.get("bright");
    let original = rendered.get("original");
    let expected = bright_pass_averaged(original, (bright.width, bright.height), 0.8);
    common::assert_close("bright", bright, &expected, 1e-3);
    for level in 1..=levels {
        let name = format!("down{level}");
        let source = if level == 1 { rendered.get("bright") } else { rendered.get(&format!("down{}", level - 1)) };
        let down = rendered.get(&name);
        let size = (down.width, down.height);
        let expected = match kernel {
            PyramidKernel::CallOfDuty => cod_downsample(source, size, level == 1),
            PyramidKernel::Dual => dual_downsample(source, size),
        };
        common::assert_close(&name, down, &expected, 1e-3);
    }
    let param = |pass: &str, name: &str| match prepared.preset.pass(pass).and_then(|p| p.params.get(name)) {
        Some(ParamValue::Number(value)) => *value,
        other => panic!("{pass}.{name}: {other:?}"),
    };
    for level in (1..levels).rev() {
        let name = format!("up{level}");
        let coarse = if level + 1 == levels { format!("down{levels}") } else { format!("up{}", level + 1) };
        let (coarse, fine) = (rendered.get(&coarse), rendered.get(&format!("down{level}")));
        let (coarse_weight, fine_weight) = (param(&name, "coarse_weight"), param(&name, "fine_weight"));
        let expected = match kernel {
            PyramidKernel::CallOfDuty => tent_upsample(coarse, fine, coarse_weight, fine_weight),
            PyramidKernel::Dual => dual_upsample(coarse, fine, coarse_weight, fine_weight),
        };
        common::assert_close(&name, rendered.get(&name), &expected, 2e-3);
    }
    common::assert_close(
        "combine",
        rendered.get("combine"),
        &combine(rendered.get("original"), &[rendered.get("up1")], 1.0, &[1.0]),
        4e-3,
    );
}

#[test]
fn pyramid_matches_its_emulation() {
    check_pyramid("bloom-pyramid.ron", PyramidKernel::CallOfDuty);
}

#[test]
fn dual_matches_its_emulation() {
    check_pyramid("bloom.ron", PyramidKernel::Dual);
}

/// The Karis average on the first step holds a lone very bright texel back:
/// without it one texel of 1e4 puts all its energy into every level; with it
/// only the output texels whose five boxes all hold it keep their share
/// (about a quarter, measured 0.25).
#[test]
fn the_karis_average_tames_a_firefly() {
    let mut firefly = Image64::new(16, 16);
    firefly.texels[8 * 16 + 8] = [1e4, 1e4, 1e4, 1.0];
    let total = |image: &Image64| image.texels.iter().map(|texel| texel[0]).sum::<f64>();
    let plain = cod_downsample(&firefly, (8, 8), false);
    let karis = cod_downsample(&firefly, (8, 8), true);
    // A plain downsample keeps the energy (a quarter of the texels, each 4× the weight).
    assert!((total(&plain) * 4.0 - 1e4).abs() < 1e-6, "{}", total(&plain));
    assert!(total(&karis) * 4.0 < 1e4 * 0.3, "the Karis average left {}", total(&karis) * 4.0);
}

/// The weights in the pyramid presets are the fit at their own size.
#[test]
fn the_pyramid_presets_carry_their_fitted_weights() {
    for (preset, kernel) in [("bloom-pyramid.ron", PyramidKernel::CallOfDuty), ("bloom.ron", PyramidKernel::Dual)] {
        let path = common::project(&format!("presets/{preset}"));
        let loaded = shaderlab::preset::load_preset(&path).expect("loads");
        let sigmas = level_sigmas(loaded.size.1);
        assert_eq!(bright_halvings(&loaded), halvings_for(sigmas), "{preset}: the bright pass where the fit puts it");
        let fit = fit_weights(kernel, loaded.size, sigmas, bright_halvings(&loaded));
        let levels = fit.sizes.len();
        assert_eq!(loaded.passes.iter().filter(|pass| pass.name.starts_with("down")).count(), levels, "{preset}");
        let weight = |pass: &str, name: &str| match loaded.pass(pass).and_then(|p| p.params.get(name)) {
            Some(ParamValue::Number(value)) => *value,
            other => panic!("{preset}: {pass}.{name}: {other:?}"),
        };
        let mut carried = vec![weight(&format!("up{}", levels - 1), "coarse_weight")];
        carried.extend((1..levels).rev().map(|level| weight(&format!("up{level}"), "fine_weight")));
        carried.reverse();
        for (level, (carried, fitted)) in carried.iter().zip(&fit.weights).enumerate() {
            assert!((carried - fitted).abs() < 1e-4, "{preset} level {}: {carried} vs the fit's {fitted}", level + 1);
        }
    }
}

#[test]
fn the_benchmark_runs_in_smoke_mode() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (csv, plot) = (dir.path().join("bench.csv"), dir.path().join("bench.png"));
    let output = common::binary()
        .args([
            "bench",
            "--size",
            "32x24",
            "--frames",
            "2",
            "--csv",
            csv.to_str().expect("utf-8"),
            "--plot",
            plot.to_str().expect("utf-8"),
        ])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let text = std::fs::read_to_string(&csv).expect("the CSV");
    let header: Vec<&str> = text.lines().next().expect("a header").split(',').collect();
    for column in ["size", "variant", "ms", "copies", "rel_rms", "max_abs", "psnr"] {
        assert!(header.contains(&column), "{column} missing from {header:?}");
    }
    assert_eq!(text.lines().count(), 1 + shaderlab::bench::VARIANTS.len(), "one row per variant: {text}");
    assert!(text.contains("32x24,gaussian,"));
    assert!(plot.is_file());
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(stdout.contains("gaussian-mip") && stdout.contains("dual") && stdout.contains("copies"), "{stdout}");
}

/// The soak in a few frames, so that the mode cannot rot: it counts live
/// objects after its warm-up and at the end, and nothing may grow.
#[test]
fn the_soak_runs_in_smoke_mode() {
    let output = common::binary().args(["bench", "--soak", "20", "--size", "16x16"]).output().expect("runs");
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(output.status.success(), "{stdout}\n{}", String::from_utf8_lossy(&output.stderr));
    assert!(stdout.contains("buffers") && stdout.contains("nothing grew"), "{stdout}");
    assert!(stdout.contains("accumulate.ron"), "the feedback preset is soaked too: {stdout}");
}
