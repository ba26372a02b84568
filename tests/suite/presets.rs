//! Presets as files: every bundled preset renders, the format round-trips to
//! the byte, no input makes the loader panic, and an exported folder renders
//! to the same pixels wherever it is moved.

use crate::common;

use std::path::Path;

use shaderlab::image_file::read_image;
use shaderlab::preset::{load_preset, parse_preset, to_text};

fn bundled() -> Vec<std::path::PathBuf> {
    let mut presets: Vec<_> = std::fs::read_dir(common::project("presets"))
        .expect("presets/")
        .map(|entry| entry.expect("entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "ron"))
        .collect();
    presets.sort();
    presets
}

#[test]
fn the_bundled_presets_are_all_there_and_render() {
    let names: Vec<String> =
        bundled().iter().map(|p| p.file_name().expect("name").to_string_lossy().into_owned()).collect();
    for expected in ["phong.ron", "gouraud.ron", "toon.ron", "bloom-seed.ron", "bloom.ron", "toon-bloom.ron"] {
        assert!(names.iter().any(|name| name == expected), "{expected} missing from {names:?}");
    }
    let dir = tempfile::tempdir().expect("temp dir");
    for preset in bundled() {
        let out = dir.path().join("out.exr");
        let output = common::binary()
            .args(["render", preset.to_str().expect("utf-8"), "-o", out.to_str().expect("utf-8"), "--size", "64x48"])
            .output()
            .expect("runs");
        assert!(output.status.success(), "{}: {}", preset.display(), String::from_utf8_lossy(&output.stderr));
        let image = read_image(&out).expect("reads");
        assert!(
            image.texels.iter().all(|t| t.iter().all(|v| v.is_finite())),
            "{}: non-finite output",
            preset.display()
        );
    }
}

#[test]
fn load_save_load_round_trips_and_saving_is_stable() {
    let dir = tempfile::tempdir().expect("temp dir");
    for path in bundled() {
        let preset = load_preset(&path).expect("loads");
        let text = to_text(&preset).expect("serialises");
        let saved = dir.path().join("saved.ron");
        shaderlab::preset::save_preset(&preset, &saved).expect("saves");
        assert_eq!(std::fs::read_to_string(&saved).expect("reads"), text);
        let again = parse_preset(&text, Path::new("saved.ron")).expect("reloads");
        assert_eq!(again, preset, "{}", path.display());
        assert_eq!(to_text(&again).expect("serialises"), text, "{}: saving twice differs", path.display());
    }
}

/// A small, seeded xorshift generator: the same mutations on every run.
struct Mutations(u64);

impl Mutations {
    fn next(&mut self) -> u64 {
        self.0 ^= self.0 << 13;
        self.0 ^= self.0 >> 7;
        self.0 ^= self.0 << 17;
        self.0
    }
    fn below(&mut self, n: usize) -> usize {
        (self.next() % n.max(1) as u64) as usize
    }
}

/// Random and mutated bytes never make the loader panic: each gives a preset or an error.
#[test]
fn mutated_and_random_bytes_never_panic_the_loader() {
    let dir = tempfile::tempdir().expect("temp dir");
    let path = dir.path().join("fuzz.ron");
    let seeds: Vec<Vec<u8>> = bundled().iter().map(|p| std::fs::read(p).expect("reads")).collect();
    let tokens: [&[u8]; 12] = [b"(", b")", b"[", b"]", b"{", b"}", b",", b":", b"\"", b"inf", b"-1e39", b"Some("];
    let mut rng = Mutations(0x5eed_cafe_f00d_1234);
    let started = std::time::Instant::now();
    let mut errors = 0;
    for round in 0..3000 {
        let mut bytes = seeds[round % seeds.len()].clone();
        for _ in 0..1 + rng.below(8) {
            if bytes.is_empty() {
                bytes.push(b'(');
            }
            let at = rng.below(bytes.len());
            match rng.below(5) {
                0 => bytes[at] = rng.next() as u8,
                1 => {
                    bytes.remove(at);
                }
                2 => bytes.splice(at..at, tokens[rng.below(tokens.len())].iter().copied()).for_each(drop),
                3 => bytes.truncate(at),
                _ => {
                    let end = (at + rng.below(40)).min(bytes.len());
                    let chunk = bytes[at..end].to_vec();
                    let to = rng.below(bytes.len());
                    bytes.splice(to..to, chunk).for_each(drop);
                }
            }
        }
        if round % 10 == 0 {
            bytes = (0..rng.below(200)).map(|_| rng.next() as u8).collect();
        }
        std::fs::write(&path, &bytes).expect("write");
        if let Err(error) = load_preset(&path) {
            assert!(error.to_string().contains("fuzz.ron"), "an error that does not name the file: {error}");
            errors += 1;
        }
    }
    assert!(errors > 2000, "the mutations should break most files ({errors} errors)");
    assert!(started.elapsed().as_secs() < 60, "the property test must stay bounded");
}

#[test]
fn an_exported_folder_renders_to_the_same_pixels_elsewhere() {
    let dir = tempfile::tempdir().expect("temp dir");
    let export = dir.path().join("export");
    let output = common::binary()
        .args(["export", "presets/bloom-seed.ron", "--dir", export.to_str().expect("utf-8"), "--size", "48x32"])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(output.stderr.is_empty(), "piped, export prints no progress: {}", String::from_utf8_lossy(&output.stderr));
    for file in [
        "preset.ron",
        "manifest.json",
        "shaders/phong.wgsl",
        "shaders/blur_box.wgsl",
        "passes/combine.exr",
        "passes/bright.png",
    ] {
        assert!(export.join(file).is_file(), "{file} missing");
    }
    let manifest: serde_json::Value =
        serde_json::from_str(&std::fs::read_to_string(export.join("manifest.json")).expect("reads")).expect("JSON");
    assert_eq!(manifest["size"], serde_json::json!([48, 32]));
    assert!(manifest["adapter"].is_string());
    let combine =
        manifest["passes"].as_array().expect("passes").iter().find(|p| p["name"] == "combine").expect("combine");
    assert_eq!(combine["format"], "rgba16float");
    assert_eq!(combine["stats"]["max"].as_array().map(Vec::len), Some(4));

    let moved = dir.path().join("elsewhere");
    std::fs::rename(&export, &moved).expect("move");
    let again = dir.path().join("again");
    let output = common::binary()
        .current_dir(dir.path())
        .args(["render", "elsewhere/preset.ron", "-o", again.to_str().expect("utf-8"), "--pass", "all"])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    for pass in ["original", "bright", "blur1_h", "blur1", "blur2_h", "blur2", "blur3_h", "blur3", "combine"] {
        let exported = read_image(&moved.join(format!("passes/{pass}.exr"))).expect("exported");
        let rendered = read_image(&again.join(format!("{pass}.exr"))).expect("rendered");
        assert_eq!(exported, rendered, "{pass} differs after the move");
    }
}

/// An exported bloom node carries the shaders its passes are generated
/// from, and renders the same after the folder moves.
#[test]
fn an_exported_bloom_node_carries_its_passes_shaders() {
    let dir = tempfile::tempdir().expect("temp dir");
    let export = dir.path().join("export");
    let output = common::binary()
        // 192 high: the widest level (6.4 px) is the dual chain's, the narrower two exact.
        .args(["export", "presets/bloom-dual.ron", "--dir", export.to_str().expect("utf-8"), "--size", "256x192"])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    for file in [
        "shaders/brightpass.wgsl",
        "shaders/dual_down.wgsl",
        "shaders/dual_up.wgsl",
        "passes/bloom.exr",
        "passes/bloom-up1.exr",
    ] {
        assert!(export.join(file).is_file(), "{file} missing");
    }
    let text = std::fs::read_to_string(export.join("preset.ron")).expect("reads");
    assert!(text.contains("effect: \"bloom\""), "the node stays a node: {text}");
    let moved = dir.path().join("elsewhere");
    std::fs::rename(&export, &moved).expect("move");
    let again = dir.path().join("again.exr");
    let output = common::binary()
        .current_dir(dir.path())
        .args(["render", "elsewhere/preset.ron", "-o", again.to_str().expect("utf-8")])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let exported = read_image(&moved.join("passes/bloom.exr")).expect("exported");
    assert_eq!(exported, read_image(&again).expect("rendered"));
}
