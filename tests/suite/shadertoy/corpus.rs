//! The shaders people published on shadertoy.com in `../shared/shadertoy/`:
//! the sample in `json/` and the wider set in `more/json/` (the site's own
//! JSON; read where present, skipped with a line where not): each imported
//! (the stock textures found in `textures/` beside a copy of the JSON, as
//! the import looks for them) and rendered, small (64×36 at t = 1 s,
//! multipass sets over three frames: what this test wants is that nothing
//! crashes, not the pictures). No process may crash; a panic inside naga is
//! counted as a refusal. The counts and the most common first errors are
//! printed.

use crate::common;

use std::collections::BTreeMap;

#[test]
fn the_shared_shadertoy_sample_imports_checks_and_renders_without_a_crash() {
    // 40 of 40 on 2026-12-24: a mat2 in a struct, which naga lays out as std140, is stored as mat2x3.
    corpus("the shared Shadertoy sample", "../shared/shadertoy", 40);
}

#[test]
fn the_wider_shadertoy_set_imports_and_renders_without_a_crash() {
    // 75 of 76 on 2026-12-24; prince_necklace samples an untyped channel as a cube, which OpenGL refuses too.
    corpus("the wider Shadertoy set", "../shared/shadertoy/more", 75);
}

/// Imports and renders every JSON of `folder/json`, requiring no crash and
/// at least `at_least` rendered.
fn corpus(label: &str, folder: &str, at_least: usize) {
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
        let preset = folder.join("preset.ron");
        let multipass = std::fs::read_to_string(&preset).is_ok_and(|text| text.contains("@prev"));
        let frames = if multipass { "3" } else { "1" };
        let out = dir.path().join(format!("{name}.png"));
        let args = ["render", preset.to_str().expect("utf-8"), "-o", out.to_str().expect("utf-8")];
        let clock = ["--size", "64x36", "--time", "1", "--frames", frames, "--date", "2025-01-01T12:00:00"];
        let all: Vec<&std::ffi::OsStr> = args.iter().chain(&clock).map(|a| a.as_ref()).collect();
        let (ok, stderr) = run(&all);
        // A render that fails at its shaders did not compile; one that fails later did.
        let at_a_shader = stderr.contains(".glsl:");
        compiled += usize::from(ok || !at_a_shader);
        if ok { rendered += 1 } else { failed(&stderr) }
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
    assert!(crashed.is_empty(), "crashed: {crashed:#?}");
    assert!(rendered >= at_least, "only {rendered} of {} rendered", files.len());
}
