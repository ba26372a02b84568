//! Where the site shows black, an imported shader shows black too, and says
//! why: each JSON of `tests/shadertoy_degraded/` (an unbound channel, a
//! missing texture, a microphone input, a read of an output no
//! pass writes, a channel read only through a Common macro)
//! imports with the `warning:` its `expect` field names, kept in
//! `import.json`, and renders (1, 0.5, 0.25, 1) minus what it reads: the
//! black channel's (0, 0, 0, 0).

use crate::common;

#[test]
fn what_the_site_shows_black_imports_with_a_warning_and_renders_black() {
    let corpus = common::project("tests/shadertoy_degraded");
    let mut files: Vec<_> = std::fs::read_dir(&corpus).expect("the corpus").map(|e| e.expect("entry").path()).collect();
    files.sort();
    assert!(files.len() >= 6, "{} degraded files", files.len());
    let out = tempfile::tempdir().expect("temp dir");
    for file in files {
        let text = std::fs::read_to_string(&file).expect("reads");
        let expect =
            text.split("\"expect\": \"").nth(1).and_then(|rest| rest.split('"').next()).expect("an expect field");
        let stem = file.file_stem().expect("a name").to_string_lossy().into_owned();
        let target = out.path().join(&stem);
        let output = common::import(&file, &target);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(output.status.success(), "{stem} was refused: {stderr}");
        assert!(stderr.lines().any(|line| line.starts_with("warning: ") && line.contains(expect)), "{stem}: {stderr}");
        let record = std::fs::read_to_string(target.join("import.json")).expect("import.json");
        assert!(record.contains(expect), "{stem}: the warning is kept in import.json: {record}");

        let image = common::render_exr(&target.join("preset.ron"), &["--frames", "2", "--size", "8x8"]);
        let [red, green, blue, alpha] = image.texel(3, 3);
        let [red, green, blue] = [red, green, blue].map(shaderlab::srgb::linear_to_srgb);
        let expected = [1.0, 0.5, 0.25, 1.0];
        // The canvas keeps 8-bit codes: within half of one.
        for (got, want) in [red, green, blue, alpha].into_iter().zip(expected) {
            assert!(
                (got - want).abs() < 0.5 / 255.0 + 1e-4,
                "{stem}: {:?} against {expected:?}",
                [red, green, blue, alpha]
            );
        }
    }
}
