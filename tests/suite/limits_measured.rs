//! What real shaders measure against shaderlab's limits on shader text
//! (`shader::limits`, `docs/limits.md`): every Shadertoy pass of
//! `../shared/shadertoy/` and `more/` (with its Common code), naga's own
//! WGSL inputs in `../shared/naga-wgsl/`, and the project's shaders. The
//! maxima are printed; each limit must stay at least `HEADROOM` times
//! above what any of them reaches, so a real shader never meets one.

use crate::common;

use std::path::Path;

use shaderlab::shader::{Companion, Language, ShaderSource, Shadertoy, TextFigures, text_figures};

/// How far above the deepest real shader each limit must stay.
const HEADROOM: usize = 4;

/// Each Shadertoy pass of the site's JSONs in `folder`, with its Common code, as (name, source).
pub fn site_passes(folder: &Path) -> Vec<(String, ShaderSource)> {
    let mut passes = Vec::new();
    let mut files: Vec<_> = std::fs::read_dir(folder).into_iter().flatten().flatten().map(|e| e.path()).collect();
    files.sort();
    for file in files.iter().filter(|file| file.extension().is_some_and(|e| e == "json")) {
        let Ok(json) = serde_json::from_str::<serde_json::Value>(&std::fs::read_to_string(file).unwrap_or_default())
        else {
            continue;
        };
        let shader = json.get("Shader").unwrap_or(&json);
        let renderpasses = shader["renderpass"].as_array().cloned().unwrap_or_default();
        let code_of = |kind: &'static str| renderpasses.iter().filter(move |pass| pass["type"] == kind);
        let common = code_of("common")
            .next()
            .and_then(|pass| pass["code"].as_str())
            .map_or(Companion::None, |code| Companion::Common(Box::new(ShaderSource::new("common.glsl", code))));
        for pass in code_of("image").chain(code_of("buffer")) {
            let Some(code) = pass["code"].as_str() else { continue };
            let name = format!("{}:{}", file.file_stem().unwrap_or_default().to_string_lossy(), pass["name"]);
            let source = ShaderSource {
                language: Language::Shadertoy(Shadertoy::default()),
                companion: common.clone(),
                ..ShaderSource::new(format!("{name}.glsl"), code)
            };
            passes.push((name, source));
        }
    }
    passes
}

/// Each shader file with `extension` in `folder`, as (name, source).
fn files(folder: &Path, extensions: &[&str]) -> Vec<(String, ShaderSource)> {
    let mut found: Vec<_> = std::fs::read_dir(folder).into_iter().flatten().flatten().map(|e| e.path()).collect();
    found.sort();
    found
        .into_iter()
        .filter(|path| path.extension().is_some_and(|e| extensions.iter().any(|x| e == *x)))
        .filter_map(|path| Some((path.display().to_string(), ShaderSource::read(&path).ok()?)))
        .collect()
}

#[test]
fn real_shader_maxima_stay_far_below_the_limits() {
    let shared = common::project("../shared");
    let mut sets =
        vec![("the project's shaders", files(&common::project("shaders"), &["wgsl", "frag", "comp", "vert"]))];
    for (label, folder) in [("Shadertoy sample", "shadertoy/json"), ("Shadertoy more/", "shadertoy/more/json")] {
        if shared.join(folder).is_dir() {
            sets.push((label, site_passes(&shared.join(folder))));
        } else {
            common::skipped("real_shader_maxima", &format!("../shared/{folder}"));
        }
    }
    if shared.join("naga-wgsl").is_dir() {
        sets.push(("naga's WGSL inputs", files(&shared.join("naga-wgsl"), &["wgsl"])));
    } else {
        common::skipped("real_shader_maxima", "../shared/naga-wgsl");
    }
    let mut overall = TextFigures::default();
    for (label, shaders) in &sets {
        let mut maxima = TextFigures::default();
        let mut deepest = (0, String::new());
        let mut measured = 0;
        for (name, source) in shaders {
            // A file that does not compose (an import of naga's test harness) has nothing to measure.
            let Ok(figures) = text_figures(source) else { continue };
            measured += 1;
            if figures.nesting > deepest.0 {
                deepest = (figures.nesting, name.clone());
            }
            maxima = TextFigures {
                bytes: maxima.bytes.max(figures.bytes),
                longest_line: maxima.longest_line.max(figures.longest_line),
                tokens: maxima.tokens.max(figures.tokens),
                nesting: maxima.nesting.max(figures.nesting),
                statement_tokens: maxima.statement_tokens.max(figures.statement_tokens),
                block_depth: maxima.block_depth.max(figures.block_depth),
            };
        }
        println!(
            "{label}: {measured} of {} measured, maxima {maxima:?} (deepest nesting: {})",
            shaders.len(),
            deepest.1
        );
        overall = TextFigures {
            bytes: overall.bytes.max(maxima.bytes),
            longest_line: overall.longest_line.max(maxima.longest_line),
            tokens: overall.tokens.max(maxima.tokens),
            nesting: overall.nesting.max(maxima.nesting),
            statement_tokens: overall.statement_tokens.max(maxima.statement_tokens),
            block_depth: overall.block_depth.max(maxima.block_depth),
        };
    }
    use shaderlab::shader::text_limits as l;
    let pairs = [
        ("file bytes", overall.bytes, l::MAX_FILE_BYTES),
        ("line bytes", overall.longest_line, l::MAX_LINE_BYTES),
        ("expanded tokens", overall.tokens, l::MAX_EXPANDED_TOKENS),
        ("bracket nesting", overall.nesting, l::MAX_NESTING),
        ("statement tokens", overall.statement_tokens, l::MAX_STATEMENT_TOKENS),
        ("block depth", overall.block_depth.unwrap_or(0), l::MAX_BLOCK_DEPTH),
    ];
    for (what, reached, limit) in pairs {
        println!("{what}: real shaders reach {reached}, the limit is {limit}");
        assert!(reached * HEADROOM <= limit, "{what}: {reached} reached, within {HEADROOM}× of the limit {limit}");
    }
}
