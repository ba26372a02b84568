//! `shaderlab diff` on PNG pairs made for it (`tests/diff/`: a reference,
//! the same with noise, shifted by a pixel, and 10 % darker): FLIP's mean
//! against NVIDIA's reference implementation (flip-evaluator 1.7, the
//! `flip` Python package, LDR, default 67 pixels per degree), the other
//! figures against the test's own arithmetic, and the exit statuses.

use std::path::PathBuf;
use std::process::Output;

use crate::common;

/// FLIP means from `flip_evaluator.evaluate("reference.png", NAME, "LDR")`, version 1.7.
const REFERENCE_FLIP: [(&str, f64); 4] = [
    ("noisy.png", 0.0941537618637085),
    ("shifted.png", 0.15384723246097565),
    ("darker.png", 0.3370099365711212),
    ("reference.png", 0.0),
];

fn image(name: &str) -> PathBuf {
    common::project(&format!("tests/diff/{name}"))
}

fn diff(args: &[&str]) -> Output {
    common::binary().arg("diff").args(args).output().expect("the binary runs")
}

fn json(output: &Output) -> serde_json::Value {
    serde_json::from_slice(&output.stdout).expect("one JSON object")
}

/// The RGB values of a PNG as stored, over 255 (in f32, as textures hold them).
fn stored(name: &str) -> Vec<f64> {
    let image = image::open(image(name)).expect("reads").into_rgb8();
    image.as_raw().iter().map(|&code| f64::from(f32::from(code) / 255.0)).collect()
}

#[test]
fn flip_matches_the_reference_implementation_and_the_figures_are_exact() {
    let reference = stored("reference.png");
    for (name, expected_flip) in REFERENCE_FLIP {
        let output = diff(&[image("reference.png").to_str().unwrap(), image(name).to_str().unwrap(), "--json"]);
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let figures = json(&output);
        let flip = figures["flip"].as_f64().expect("flip");
        assert!(
            (flip - expected_flip).abs() < 1e-3,
            "{name}: FLIP {flip}, the reference implementation {expected_flip}"
        );

        let test = stored(name);
        let squared: f64 = reference.iter().zip(&test).map(|(a, b)| (b - a) * (b - a)).sum();
        let count = reference.len() as f64;
        let rel_rms =
            if squared == 0.0 { 0.0 } else { (squared / reference.iter().map(|a| a * a).sum::<f64>()).sqrt() };
        let max_abs = reference.iter().zip(&test).map(|(a, b)| (b - a).abs()).fold(0.0, f64::max);
        let mean_abs = reference.iter().zip(&test).map(|(a, b)| (b - a).abs()).sum::<f64>() / count;
        // The same sums in the same order: equal to the last bits of rounding.
        let same = |key: &str, expected: f64| {
            let shown = figures[key].as_f64().expect(key);
            assert!((shown - expected).abs() <= 1e-12 * expected.abs(), "{name} {key}: {shown} against {expected}");
        };
        same("rel_rms", rel_rms);
        same("max_abs", max_abs);
        same("mean_abs", mean_abs);
        if squared == 0.0 {
            assert!(figures["psnr"].is_null(), "identical images have an infinite PSNR, null in JSON");
        } else {
            same("psnr", 10.0 * (count / squared).log10());
        }
        assert_eq!(figures["values"], "display");
    }
}

#[test]
fn limits_decide_the_exit_status_and_the_heat_map_is_written() {
    let dir = tempfile::tempdir().expect("temp dir");
    let heatmap = dir.path().join("flip.png");
    let (a, b) = (image("reference.png"), image("noisy.png"));
    let (a, b) = (a.to_str().unwrap(), b.to_str().unwrap());

    let within = diff(&[a, b, "--max-flip", "0.2", "--max-rel-rms", "0.5", "--heatmap", heatmap.to_str().unwrap()]);
    assert_eq!(within.status.code(), Some(0), "{}", String::from_utf8_lossy(&within.stderr));
    let text = String::from_utf8_lossy(&within.stdout);
    for figure in ["max abs", "mean abs", "rel RMS", "PSNR", "FLIP"] {
        assert!(text.contains(figure), "{figure} missing from:\n{text}");
    }
    let map = image::open(&heatmap).expect("the heat map is a PNG");
    assert_eq!((map.width(), map.height()), (96, 64));

    let over = diff(&[a, b, "--max-flip", "0.05"]);
    assert_eq!(over.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&over.stderr).contains("above --max-flip 0.05"));
    let over = diff(&[a, b, "--max-rel-rms", "0.001", "--json"]);
    assert_eq!(over.status.code(), Some(1));
    assert_eq!(json(&over)["within_limits"], false);

    let missing = diff(&[a, "no-such.png"]);
    assert_eq!(missing.status.code(), Some(2));
    let stderr = String::from_utf8_lossy(&missing.stderr);
    assert!(stderr.starts_with("error:") && stderr.contains("no-such.png"), "{stderr}");

    let small = dir.path().join("small.png");
    image::RgbImage::new(8, 8).save(&small).expect("writes");
    let mismatch = diff(&[a, small.to_str().unwrap()]);
    assert_eq!(mismatch.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&mismatch.stderr).contains("96×64"), "the sizes are named");
}

#[test]
fn two_exr_files_are_compared_on_their_float_values() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (a, b) = (dir.path().join("a.exr"), dir.path().join("b.exr"));
    let texels = |scale: f32| (0..16).map(|i| [i as f32 * scale, 2.0, 0.5, 1.0]).collect::<Vec<_>>();
    let write = |path: &PathBuf, scale| {
        let data = shaderlab::gpu::TextureData { width: 4, height: 4, texels: texels(scale) };
        shaderlab::image_file::write_image(path, &data).expect("writes");
    };
    write(&a, 1.0);
    write(&b, 1.5);
    let output = diff(&[a.to_str().unwrap(), b.to_str().unwrap(), "--json"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let figures = json(&output);
    assert_eq!(figures["values"], "float");
    assert_eq!(figures["max_abs"].as_f64(), Some(7.5), "HDR values are not clamped");
}
