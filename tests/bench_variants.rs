//! The benchmark's blur variants, each against its own f64 emulation (the
//! same taps, the same bilinear sampling, the same downsampling), fed the
//! test image; and the benchmark itself in a smoke mode so it cannot rot.
//! Bounds: rgba16float rounding, as in bloom_reference.rs.

mod common;

use shaderlab::reference::{box_downsample, combine, gaussian_blur, gaussian_blur_linear, mip_sigma};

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
    assert_eq!(text.lines().count(), 1 + 4, "one row per variant: {text}");
    assert!(text.contains("32x24,gaussian,"));
    assert!(plot.is_file());
    let stdout = String::from_utf8_lossy(&output.stdout);
    assert!(stdout.contains("gaussian-mip") && stdout.contains("copies"), "{stdout}");
}
