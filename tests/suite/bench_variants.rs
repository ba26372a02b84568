//! The benchmark's blur variants, each against its own f64 emulation (the
//! same taps, the same bilinear sampling, the same downsampling), fed the
//! test image; and the benchmark itself in a smoke mode so it cannot rot.
//! Bounds: rgba16float rounding, as in bloom_reference.rs.

use crate::common;

use shaderlab::reference::{
    Image64, PyramidKernel, bright_pass, cod_downsample, combine, combine_cubic, dual_downsample, dual_upsample,
    gaussian_blur, gaussian_blur_linear, mip_sigma, tent_downsample, tent_upsample,
};

const SIZE: (u32, u32) = (128, 80);

/// The bloom node with `method` and σ of 2.7, 8 and 24 px at the test's
/// height, wide enough for every method's shape (mip levels, a pyramid of
/// several levels) at a test's size.
fn node(preset: &str, method: &str) -> common::Rendered {
    let fractions: Vec<String> = [8.0 / 3.0, 8.0, 24.0].iter().map(|px| (px / f64::from(SIZE.1)).to_string()).collect();
    let sigma = format!("bloom.sigma={}", fractions.join(","));
    common::render_injected_with(preset, SIZE, &[&sigma, &format!("bloom.method={method}")])
}

#[test]
fn gaussian_linear_matches_its_bilinear_emulation_and_the_exact_gaussian() {
    let rendered = node("bloom-linear.ron", "gaussian-linear");
    let bright = rendered.get(&common::part("bright"));
    for level in 1..=3 {
        let vertical = common::part(&format!("blur{level}"));
        let horizontal = format!("{vertical}_h");
        let sigma = rendered.param(&vertical, "sigma");
        common::assert_close(&horizontal, rendered.get(&horizontal), &gaussian_blur_linear(bright, sigma, true), 1e-3);
        common::assert_close(
            &vertical,
            rendered.get(&vertical),
            &gaussian_blur_linear(rendered.get(&horizontal), sigma, false),
            1e-3,
        );
        // Merging taps changes nothing but rounding: the same as one tap per texel.
        let radius = (4.0 * sigma).ceil() as i64;
        common::assert_close(
            &format!("{vertical} vs one tap per texel"),
            rendered.get(&vertical),
            &gaussian_blur(&gaussian_blur(bright, sigma, true, radius), sigma, false, radius),
            2e-3,
        );
    }
}

#[test]
fn gaussian_mip_matches_its_downsampled_emulation() {
    check_mip(node("bloom.ron", "gaussian-mip"));
}

#[test]
fn gaussian_mip_upsamples_a_narrow_half_size_level_by_the_cubic_b_spline() {
    // 4.5 px at half size spans 2.25 texels: under CUBIC_BELOW_TEXELS.
    let fractions: Vec<String> = [4.5, 12.0, 24.0].iter().map(|px| (px / f64::from(SIZE.1)).to_string()).collect();
    let sigma = format!("bloom.sigma={}", fractions.join(","));
    let rendered = common::render_injected_with("bloom.ron", SIZE, &[&sigma, "bloom.method=gaussian-mip"]);
    let output = rendered.built.pass("bloom").expect("the node's output");
    assert_eq!(output.filter.as_deref(), Some("combine_cubic.wgsl"));
    assert_eq!(rendered.param(&common::part("blur1"), "resampled"), 2.0, "blurred for the B-spline");
    check_mip(rendered);
}

/// Checks every pass of a gaussian-mip node against its f64 emulation,
/// each fed the very textures the GPU read, then the final pass.
fn check_mip(rendered: common::Rendered) {
    let bright = rendered.get(&common::part("bright"));
    common::assert_close("bright", bright, &bright_pass(rendered.get("original"), 0.8), 1e-3);
    for level in 1..=3 {
        let vertical = common::part(&format!("blur{level}"));
        let horizontal = format!("{vertical}_h");
        let sigma = rendered.param(&vertical, "sigma");
        // The level blurs the tent halving its blur pass reads, or, where σ is
        // too narrow to downsample, the bright pass itself.
        let down = rendered.get(&rendered.built.pass(&horizontal).expect("built").inputs[0]);
        let factor = f64::from(SIZE.1) / f64::from(down.height);
        let cubic = rendered.param(&vertical, "resampled") == 2.0;
        let texels = if down.height == SIZE.1 { sigma } else { mip_sigma(sigma, factor, cubic) };
        let radius = (4.0 * texels).ceil() as i64;
        common::assert_close(&horizontal, rendered.get(&horizontal), &gaussian_blur(down, texels, true, radius), 1e-3);
        common::assert_close(
            &vertical,
            rendered.get(&vertical),
            &gaussian_blur(rendered.get(&horizontal), texels, false, radius),
            1e-3,
        );
    }
    // Each halving is the tent of the pass it reads (the bright pass is the first where it is smaller).
    let halvings: Vec<&str> =
        rendered.textures.keys().filter(|name| name.contains("-down")).map(String::as_str).collect();
    assert!(halvings.len() >= 2, "the widest level is blurred downsampled: {halvings:?}");
    for name in halvings {
        let (down, source) = (rendered.get(name), rendered.get(&rendered.built.pass(name).expect("built").inputs[0]));
        common::assert_close(name, down, &tent_downsample(source, (down.width, down.height)), 1e-3);
    }
    // The final pass upsamples the levels bilinearly, or its first by the B-spline.
    check_output(&rendered);
}

/// The number of levels of a pyramid node (its `down<N>` passes).
fn pyramid_depth(rendered: &common::Rendered) -> usize {
    (1..).take_while(|level| rendered.textures.contains_key(&common::part(&format!("down{level}")))).count()
}

/// Checks every pass of a pyramid node against the kernel's emulation,
/// each fed the very textures the GPU read, then the final pass.
fn check_pyramid(method: &str, kernel: PyramidKernel) {
    let rendered = node("bloom.ron", method);
    let levels = pyramid_depth(&rendered);
    assert!(levels >= 2, "{method} has {levels} levels");
    let part = |name: String| common::part(&name);
    // The bright pass at full size, and where the chain starts at half of it, its tent.
    let original = rendered.get("original");
    let mut bright = rendered.get(&common::part("bright"));
    common::assert_close("bright", bright, &bright_pass(original, 0.8), 1e-3);
    if let Some(half) = rendered.textures.get(&common::part("half")) {
        common::assert_close("half", half, &tent_downsample(bright, (half.width, half.height)), 1e-3);
        bright = half;
    }
    for level in 1..=levels {
        let name = part(format!("down{level}"));
        let source = if level == 1 { bright } else { rendered.get(&part(format!("down{}", level - 1))) };
        let down = rendered.get(&name);
        let size = (down.width, down.height);
        let expected = match kernel {
            PyramidKernel::CallOfDuty => cod_downsample(source, size, level == 1),
            PyramidKernel::Dual => dual_downsample(source, size),
        };
        common::assert_close(&name, down, &expected, 1e-3);
    }
    for level in (1..levels).rev() {
        let name = part(format!("up{level}"));
        let coarse = if level + 1 == levels { part(format!("down{levels}")) } else { part(format!("up{}", level + 1)) };
        let (coarse, fine) = (rendered.get(&coarse), rendered.get(&part(format!("down{level}"))));
        let (coarse_weight, fine_weight) =
            (rendered.param(&name, "coarse_weight"), rendered.param(&name, "fine_weight"));
        let expected = match kernel {
            PyramidKernel::CallOfDuty => tent_upsample(coarse, fine, coarse_weight, fine_weight),
            PyramidKernel::Dual => dual_upsample(coarse, fine, coarse_weight, fine_weight),
        };
        common::assert_close(&name, rendered.get(&name), &expected, 2e-3);
    }
    // A level the chain does not make is blurred exactly, at the bright pass's size.
    for level in 1..=3 {
        let vertical = part(format!("blur{level}"));
        if !rendered.textures.contains_key(&vertical) {
            continue;
        }
        let sigma = rendered.param(&vertical, "sigma");
        let factor = f64::from(SIZE.1) / f64::from(bright.height);
        let texels =
            if rendered.param(&vertical, "resampled") != 0.0 { mip_sigma(sigma, factor, false) } else { sigma };
        let radius = (4.0 * texels).ceil() as i64;
        let exact = gaussian_blur(&gaussian_blur(bright, texels, true, radius), texels, false, radius);
        common::assert_close(&vertical, rendered.get(&vertical), &exact, 2e-3);
    }
    check_output(&rendered);
}

/// The node's output against combine's f64 version over the very inputs
/// and weights it was built with.
fn check_output(rendered: &common::Rendered) {
    let output = rendered.built.pass("bloom").expect("the node's output");
    let levels: Vec<&Image64> = output.inputs[1..].iter().map(|name| rendered.get(name)).collect();
    let weights = match output.params.get("weights") {
        Some(shaderlab::shader::ParamValue::Vector(weights)) => weights.clone(),
        _ => vec![1.0; levels.len()],
    };
    let final_pass = if output.filter.as_deref() == Some("combine_cubic.wgsl") { combine_cubic } else { combine };
    let expected = final_pass(rendered.get(&output.inputs[0]), &levels, rendered.param("bloom", "intensity"), &weights);
    common::assert_close("bloom", rendered.get("bloom"), &expected, 4e-3);
}

#[test]
fn pyramid_matches_its_emulation() {
    check_pyramid("pyramid", PyramidKernel::CallOfDuty);
}

#[test]
fn dual_matches_its_emulation() {
    check_pyramid("dual", PyramidKernel::Dual);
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

/// A level too narrow for a pyramid's half-resolution texels is blurred
/// exactly, with every level under 4 px, beside the chain that makes the
/// others, and the final pass adds both.
#[test]
fn a_pyramid_blurs_a_level_too_narrow_for_it_exactly() {
    // 1, 3 and 24 px at 80 high: the dual chain takes none below 2.5 px, and then nothing under 4.
    let fractions: Vec<String> = [1.0, 3.0, 24.0].iter().map(|px| (px / f64::from(SIZE.1)).to_string()).collect();
    let sigma = format!("bloom.sigma={}", fractions.join(","));
    let rendered = common::render_injected_with("bloom-dual.ron", SIZE, &[&sigma]);
    let bright = rendered.get(&common::part("bright"));
    assert_eq!((bright.width, bright.height), SIZE, "the bright pass at full size");
    for (level, expected) in [(1, 1.0), (2, 3.0)] {
        let vertical = common::part(&format!("blur{level}"));
        let sigma = rendered.param(&vertical, "sigma");
        assert!((sigma - expected).abs() < 1e-6, "{vertical}: σ {sigma}");
        let radius = (4.0 * sigma).ceil() as i64;
        let exact = gaussian_blur(&gaussian_blur(bright, sigma, true, radius), sigma, false, radius);
        common::assert_close(&vertical, rendered.get(&vertical), &exact, 2e-3);
    }
    assert!(!rendered.textures.contains_key(&common::part("blur3")), "the widest level is the chain's");
    assert!(rendered.textures.contains_key(&common::part("up1")));
    check_output(&rendered);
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

/// Where a method misses its bound on a picture of the set, measured
/// (2026-12-17, llvmpipe; `shaderlab bench --size 320x180 --size 640x360
/// --frames 0`, and with `--set bloom.sigma=…` for 2, 8 and 64 px): the
/// two fitted chains on lone bright texels, which their level shapes fit
/// worst (and the pyramid's Karis average holds back by design). Each
/// entry is (method, size, other σ, picture, ceiling): the measured error
/// with a quarter of headroom, so a change that makes one worse fails.
type KnownMiss = (&'static str, (u32, u32), bool, &'static str, f64);

const KNOWN_MISSES: [KnownMiss; 2] =
    [("pyramid", (640, 360), false, "texels", 0.23), ("dual", (640, 360), false, "texels", 0.028)];

/// The bloom node looks the same at every size and on every kind of
/// picture: at the two smallest sizes the benchmark measures, on each
/// picture of the set (`bench::Picture`: the rendered scene and six
/// generated ones, none of them what the pyramids are fitted on), every
/// method's bloom term is within its bound of the three Gaussians of the
/// bright pass — 0.1 % for the exact Gaussians, 0.5 % for gaussian-mip, 2 %
/// for the pyramids — with the default σ, and at the smallest with others
/// set on the node; `KNOWN_MISSES` are the exceptions, measured.
#[test]
fn every_method_is_within_its_bound_on_every_picture_at_the_small_sizes() {
    let gpu = common::gpu();
    let bound = |method: &str| {
        shaderlab::effect::BloomMethod::from_name(method).and_then(|method| method.bound()).expect("a bound")
    };
    let methods = ["gaussian", "gaussian-linear", "gaussian-compute", "gaussian-mip", "pyramid", "dual"];
    assert_eq!(methods.len() + 1, shaderlab::bench::VARIANTS.len(), "every method but the seed's box");
    // 2, 8 and 64 px at 1080p.
    let other_sigma = format!("bloom.sigma={},{},{}", 2.0 / 1080.0, 8.0 / 1080.0, 64.0 / 1080.0);
    let mut missed = Vec::new();
    for (sets, sizes) in [(vec![], vec![(320, 180), (640, 360)]), (vec![other_sigma], vec![(320, 180)])] {
        let options = shaderlab::bench::BenchOptions {
            sizes: sizes.clone(),
            variants: methods.iter().map(|m| m.to_string()).collect(),
            sets: sets.clone(),
            input: None,
            pictures: shaderlab::bench::Picture::ALL.to_vec(),
            frames: 0,
            // The targets computed here, not read from an earlier bench's cache.
            target_cache: None,
        };
        let rows = shaderlab::bench::run(&gpu, &options, |_| {}).expect("measures");
        assert_eq!(rows.len(), sizes.len() * methods.len());
        for row in rows {
            assert_eq!(row.pictures.len(), shaderlab::bench::Picture::ALL.len());
            for (picture, error) in &row.pictures {
                let known = KNOWN_MISSES.iter().find(|(method, size, other, name, _)| {
                    *method == row.variant && *size == row.size && *other != sets.is_empty() && name == picture
                });
                let allowed = known.map_or(bound(&row.variant), |known| known.4);
                println!("{:?} {} on {picture} {sets:?}: {:.3} %", row.size, row.variant, 100.0 * error);
                if error.is_nan() || *error > allowed {
                    missed.push(format!(
                        "{} at {:?} on {picture} with {sets:?}: {:.3} %",
                        row.variant,
                        row.size,
                        100.0 * error
                    ));
                }
            }
        }
    }
    assert!(missed.is_empty(), "outside the bound: {missed:#?}");
}

/// Highlights at the frame's edge and corner bloom from gaussian-mip's small
/// levels as the exact Gaussians of the picture mirrored past its edge do:
/// a coarse level repeating its edge texel outward (clamp-to-edge) would
/// stand for a whole strip of the picture and bloom them up to twice as much.
#[test]
fn highlights_at_the_edge_bloom_from_small_levels_as_the_exact_gaussians() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("temp dir");
    let input = dir.path().join("edge.png");
    let mut picture = image::RgbImage::new(320, 180);
    for (x, y) in [(0, 90), (1, 40), (3, 140), (160, 0), (318, 178), (319, 2), (200, 177)] {
        picture.put_pixel(x, y, image::Rgb([255, 255, 255]));
    }
    picture.save(&input).expect("writes");
    // 3.6, 10.8 and 36 px: the two wider levels at a half and an eighth of the size.
    let options = shaderlab::bench::BenchOptions {
        sizes: vec![(320, 180)],
        variants: vec!["gaussian-mip".to_string()],
        sets: vec!["bloom.sigma=0.02,0.06,0.2".to_string()],
        input: Some(input),
        pictures: Vec::new(),
        frames: 0,
        target_cache: None,
    };
    let rows = shaderlab::bench::run(&gpu, &options, |_| {}).expect("measures");
    let (picture, error) = &rows[0].pictures[0];
    assert!(*error < 5e-3, "{picture}: {:.3} % off the exact Gaussians", 100.0 * error);
}
