//! Every post pass of the bloom presets against its f64 reference, fed an
//! exact image through `--input`-style injection. Each pass is compared with
//! the reference applied to the GPU's own input texture, so an error is the
//! pass's own and does not pile up along the chain.
//!
//! Bounds (lavapipe, llvmpipe 15): the passes write rgba16float, whose
//! rounding step is 4.9e-4 relative; the figures measured are printed with
//! `cargo test --test bloom_reference -- --nocapture`.

use crate::common;

use shaderlab::reference::{box_blur, bright_pass, combine, compare, gaussian_blur, gaussian_blur_2d};

const SIZE: (u32, u32) = (120, 80);

fn render_all(preset: &str) -> common::Rendered {
    common::render_injected(preset, SIZE)
}

#[test]
fn seed_bloom_passes_match_their_references() {
    let rendered = render_all("bloom-seed.ron");
    let original = rendered.get("original");
    assert_eq!(
        original.texels[0][1] as f32,
        common::test_image(SIZE).texels[0][1],
        "the injected image is held exactly"
    );
    common::assert_close("bright", rendered.get("bright"), &bright_pass(original, 0.8), 1e-3);
    let levels = [("blur1", "bright", 0.01), ("blur2", "blur1", 0.02), ("blur3", "blur2", 0.04)];
    for (level, source, distance) in levels {
        let horizontal = format!("{level}_h");
        common::assert_close(
            &horizontal,
            rendered.get(&horizontal),
            &box_blur(rendered.get(source), distance, true),
            1e-3,
        );
        common::assert_close(level, rendered.get(level), &box_blur(rendered.get(&horizontal), distance, false), 1e-3);
    }
    let blurs = [rendered.get("blur1"), rendered.get("blur2"), rendered.get("blur3")];
    common::assert_close("combine", rendered.get("combine"), &combine(original, &blurs, 1.0, &[1.0; 3]), 4e-3);
}

/// σ of 2.7, 8 and 24 px at the test's height, as the bloom node takes them.
fn sigma_setting(height: u32) -> String {
    let fractions: Vec<String> = [8.0 / 3.0, 8.0, 24.0].iter().map(|px| (px / f64::from(height)).to_string()).collect();
    format!("bloom.sigma={}", fractions.join(","))
}

#[test]
fn gaussian_bloom_passes_match_their_references() {
    let rendered = common::render_injected_with("bloom-gaussian.ron", SIZE, &[&sigma_setting(SIZE.1)]);
    let original = rendered.get("original");
    let bright = rendered.get(&common::part("bright"));
    common::assert_close("bright", bright, &bright_pass(original, 0.8), 1e-3);
    for (level, expected) in [(1, 8.0 / 3.0), (2, 8.0), (3, 24.0)] {
        let level = common::part(&format!("blur{level}"));
        let sigma = rendered.param(&level, "sigma");
        assert!((sigma - expected).abs() < 1e-9, "{level}: σ {sigma} px, not {expected}");
        let horizontal = format!("{level}_h");
        let radius = (4.0 * sigma).ceil() as i64;
        common::assert_close(&horizontal, rendered.get(&horizontal), &gaussian_blur(bright, sigma, true, radius), 1e-3);
        common::assert_close(
            &level,
            rendered.get(&level),
            &gaussian_blur(rendered.get(&horizontal), sigma, false, radius),
            1e-3,
        );
        // Against an independent Gaussian, cut far beyond the shader's 4σ.
        let exact = gaussian_blur_2d(bright, sigma, 8.0);
        let stats = compare(rendered.get(&level), &exact, |_, _| true);
        println!("{level} against the exact Gaussian of bright: {stats:?}");
        assert!(stats.rel_rms <= 1e-2, "{level}: relative RMS {}", stats.rel_rms);
    }
    let blurs = [1, 2, 3].map(|level| rendered.get(&common::part(&format!("blur{level}"))));
    common::assert_close("bloom", rendered.get("bloom"), &combine(original, &blurs, 1.0, &[1.0; 3]), 4e-3);
}
