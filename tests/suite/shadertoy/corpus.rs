//! The shaders people published on shadertoy.com in `../shared/shadertoy/`:
//! the sample in `json/` and the wider set in `more/json/` (the site's own
//! JSON; read where present, skipped with a line where not): each imported
//! (the stock textures found in `textures/` beside a copy of the JSON, as
//! the import looks for them) and rendered, small (64×36 at t = 1 s,
//! multipass sets over three frames: what this test wants is that nothing
//! crashes, not the pictures). No process may crash; a panic inside naga is
//! counted as a refusal. The counts and the most common first errors are
//! printed.
//!
//! Each one that renders is exported for other engines too (`export --as`
//! all five languages): the export never fails, a pass a writer refuses is
//! named with its reason, and where `preset-wgsl.ron` is written it renders
//! the same texels as the import (max abs 0: the same IR, through WGSL).
//! The shaders that have every input they read (no channel black for a kind
//! of input shaderlab lacks; a file missing from the sample aside) are
//! counted, and the kinds still missing.

use crate::common;

use std::collections::BTreeMap;
use std::ffi::OsStr;

use shaderlab::image_file::read_image;
use shaderlab::shader::TargetLanguage;

#[test]
fn the_shared_shadertoy_sample_imports_checks_and_renders_without_a_crash() {
    // 40 of 40 on 2026-12-24: a mat2 in a struct, which naga lays out as std140, is stored as mat2x3.
    // Exported whole (every pass in all five languages): 40 of 40.
    // Every input they read: 40 of 40 (36 by their JSON before the keyboard, music and Sound passes).
    corpus("the shared Shadertoy sample", "../shared/shadertoy", (40, 40, 40));
}

#[test]
fn the_wider_shadertoy_set_imports_and_renders_without_a_crash() {
    // 75 of 76 on 2026-12-24; prince_necklace samples an untyped channel as a cube, which OpenGL refuses too.
    // Exported whole: 75 of the 75 (two fall through a switch's case, which WGSL says another way).
    // Every input they read: 76 of 76 (58 before cubemaps, the Cube A pass and volumes; 25 before the
    // keyboard, music and Sound passes).
    corpus("the wider Shadertoy set", "../shared/shadertoy/more", (75, 75, 76));
}

/// Imports, renders and exports every JSON of `folder/json`, requiring no
/// crash, at least `at_least.0` rendered, `at_least.1` exported whole and
/// `at_least.2` with every input they read.
fn corpus(label: &str, folder: &str, at_least: (usize, usize, usize)) {
    let sample = common::project(folder);
    let Ok(entries) = std::fs::read_dir(sample.join("json")) else {
        return common::skipped(label, &format!("{folder}/json"));
    };
    let mut files: Vec<_> = entries.map(|e| e.expect("entry").path()).collect();
    files.sort();
    let dir = tempfile::tempdir().expect("temp dir");
    let textures = dir.path().join("textures");
    std::fs::create_dir(&textures).expect("folder");
    for texture in std::fs::read_dir(sample.join("textures")).into_iter().flatten().flatten() {
        std::fs::copy(texture.path(), textures.join(texture.file_name())).expect("copies");
    }
    let (mut imported, mut compiled, mut rendered, mut naga_panics) = (0, 0, 0, 0);
    let mut first_errors: BTreeMap<String, usize> = BTreeMap::new();
    let mut crashed = Vec::new();
    let mut engines = EngineExports { dir: dir.path().to_path_buf(), ..Default::default() };
    let mut inputs = SiteInputs::default();
    for file in &files {
        let name = file.file_stem().expect("a name").to_string_lossy().into_owned();
        let json = dir.path().join(format!("{name}.json"));
        std::fs::copy(file, &json).expect("copies");
        let folder = dir.path().join(&name);
        let mut run = |args: &[&std::ffi::OsStr]| {
            let output = common::binary().args(args).output().expect("runs");
            if output.status.code().is_none() || output.status.code() == Some(101) {
                crashed.push(format!("{name}: {}", String::from_utf8_lossy(&output.stderr)));
            }
            (output.status.success(), String::from_utf8_lossy(&output.stderr).into_owned())
        };
        let (ok, stderr) = run(&["import".as_ref(), json.as_os_str(), "-o".as_ref(), folder.as_os_str()]);
        let mut failed = |stderr: &str| {
            let first = stderr.lines().find(|line| line.starts_with("error:")).unwrap_or("error: ?");
            let message = first.rsplit(": ").next().unwrap_or(first).chars().take(70).collect::<String>();
            naga_panics += usize::from(first.contains("panicked"));
            *first_errors.entry(message).or_default() += 1;
        };
        if !ok {
            failed(&stderr);
            continue;
        }
        imported += 1;
        inputs.count(&stderr);
        let preset = folder.join("preset.ron");
        // The site's cube faces are 1024 texels a side; a crash does not need so many.
        if let Ok(text) = std::fs::read_to_string(&preset)
            && text.contains("face_size: 1024")
        {
            std::fs::write(&preset, text.replace("face_size: 1024", "face_size: 16")).expect("writes");
        }
        let multipass = std::fs::read_to_string(&preset).is_ok_and(|text| text.contains("@prev"));
        let frames = if multipass { "3" } else { "1" };
        let out = dir.path().join(format!("{name}.exr"));
        let clock = ["--size", "64x36", "--time", "1", "--frames", frames, "--date", "2025-01-01T12:00:00"];
        let (ok, stderr) = run(&as_args(&render_args((&preset, &out), &clock)));
        // A render that fails at its shaders did not compile; one that fails later did.
        let at_a_shader = stderr.contains(".glsl:");
        compiled += usize::from(ok || !at_a_shader);
        if !ok {
            failed(&stderr);
            continue;
        }
        rendered += 1;

        engines.check(&name, (&preset, &out), &clock, &mut run);
    }
    println!(
        "{label}: {} shaders, {imported} imported, {compiled} compiled, {rendered} rendered, {naga_panics} naga panics caught",
        files.len()
    );
    let mut common_errors: Vec<(&String, &usize)> = first_errors.iter().collect();
    common_errors.sort_by(|a, b| b.1.cmp(a.1));
    for (message, count) in common_errors {
        println!("  {count} × {message}");
    }
    println!("  exported for other engines: {} of {rendered} whole", engines.whole);
    println!(
        "  every input they read, the missing files aside: {} of {imported}; the input kinds still missing: {:?}",
        inputs.complete, inputs.missing_kinds
    );
    for refusal in &engines.refusals {
        println!("    {refusal}");
    }
    assert!(crashed.is_empty(), "crashed: {crashed:#?}");
    assert!(rendered >= at_least.0, "only {rendered} of {} rendered", files.len());
    assert!(engines.failures.is_empty(), "exports failed: {:#?}", engines.failures);
    assert!(engines.wgsl_differs.is_empty(), "as WGSL, renders differ: {:#?}", engines.wgsl_differs);
    assert!(engines.whole >= at_least.1, "only {} of {rendered} exported whole", engines.whole);
    assert!(inputs.complete >= at_least.2, "only {} of {imported} have every input they read", inputs.complete);
}

/// Which imported shaders have every input they read: none of their
/// channels reads black for a kind of input shaderlab does not have (a
/// file missing from the sample, a texture's or a music stream's, aside).
#[derive(Default)]
struct SiteInputs {
    complete: usize,
    /// How many shaders miss each kind.
    missing_kinds: BTreeMap<String, usize>,
}

impl SiteInputs {
    /// Counts one import by its warnings (`stderr`).
    fn count(&mut self, stderr: &str) {
        let mut missing: Vec<String> = stderr
            .lines()
            .filter(|line| line.starts_with("warning: "))
            .filter_map(|line| {
                if let Some((_, kind)) = line.split_once(" is a ") {
                    return kind
                        .split_once(" input, which shaderlab does not have yet")
                        .map(|(kind, _)| kind.to_string());
                }
                if line.contains("is left out") {
                    return line
                        .split("the ")
                        .nth(1)
                        .and_then(|rest| rest.split(" pass").next())
                        .map(|p| format!("{p} pass"));
                }
                if line.contains("does not decode") {
                    return Some("music that does not decode".to_string());
                }
                line.contains("is the microphone").then(|| "mic".to_string())
            })
            .collect();
        missing.sort();
        missing.dedup();
        self.complete += usize::from(missing.is_empty());
        for kind in missing {
            *self.missing_kinds.entry(kind).or_default() += 1;
        }
    }
}

/// What exporting the imported shaders for other engines found.
#[derive(Default)]
struct EngineExports {
    /// Where the exports go.
    dir: std::path::PathBuf,
    /// Shaders with every pass in all five languages.
    whole: usize,
    refusals: Vec<String>,
    /// Exports that failed outright.
    failures: Vec<String>,
    /// Shaders whose `preset-wgsl.ron` renders other texels.
    wgsl_differs: Vec<String>,
}

impl EngineExports {
    /// Exports shader `name` (`preset`, rendered to `rendered` at `clock`)
    /// in every language, through `run`, and renders its WGSL preset at `clock` to compare.
    fn check(
        &mut self,
        name: &str,
        (preset, rendered): (&std::path::Path, &std::path::Path),
        clock: &[&str],
        run: &mut impl FnMut(&[&OsStr]) -> (bool, String),
    ) {
        let export = self.dir.join(format!("{name}-export"));
        let mut args = vec![OsStr::new("export"), preset.as_os_str(), OsStr::new("--dir"), export.as_os_str()];
        args.extend(["--size", "64x36"].map(OsStr::new));
        for language in TargetLanguage::ALL {
            args.extend([OsStr::new("--as"), OsStr::new(language.name())]);
        }
        let (ok, stderr) = run(&args);
        if !ok {
            return self.failures.push(format!("{name}: {stderr}"));
        }
        let manifest: serde_json::Value =
            serde_json::from_str(&std::fs::read_to_string(export.join("manifest.json")).expect("a manifest"))
                .expect("JSON");
        let refused = manifest["engines"]["refused"].as_array().cloned().unwrap_or_default();
        self.whole += usize::from(refused.is_empty());
        for refusal in refused {
            let reason: String = refusal["reason"].as_str().unwrap_or_default().chars().take(90).collect();
            self.refusals.push(format!("{name}: {} as {}: {reason}", refusal["pass"], refusal["language"]));
        }
        let wgsl_preset = export.join("preset-wgsl.ron");
        if wgsl_preset.is_file() {
            let wgsl_out = self.dir.join(format!("{name}-wgsl.exr"));
            let (ok, stderr) = run(&as_args(&render_args((&wgsl_preset, &wgsl_out), clock)));
            let same = ok && same_bits(&read_image(rendered).expect("reads"), &read_image(&wgsl_out).expect("reads"));
            if !same {
                self.wgsl_differs.push(format!("{name}: {}", stderr.lines().next().unwrap_or("differs")));
            }
        }
    }
}

/// `render PRESET -o OUT` at `clock`.
fn render_args((preset, out): (&std::path::Path, &std::path::Path), clock: &[&str]) -> Vec<std::ffi::OsString> {
    let args = [OsStr::new("render"), preset.as_os_str(), OsStr::new("-o"), out.as_os_str()];
    args.into_iter().chain(clock.iter().map(OsStr::new)).map(OsStr::to_os_string).collect()
}

/// Whether two images hold the same bits, a NaN (fractals make them) included.
fn same_bits(a: &shaderlab::gpu::TextureData, b: &shaderlab::gpu::TextureData) -> bool {
    let bits = |data: &shaderlab::gpu::TextureData| -> Vec<u32> {
        data.texels.iter().flat_map(|texel| texel.map(f32::to_bits)).collect()
    };
    (a.width, a.height) == (b.width, b.height) && bits(a) == bits(b)
}

fn as_args(args: &[std::ffi::OsString]) -> Vec<&OsStr> {
    args.iter().map(|arg| arg.as_os_str()).collect()
}
