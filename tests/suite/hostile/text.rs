//! Shader text from a stranger: nesting 20 000 parentheses deep, 5 000
//! nested `if` blocks, a macro that doubles itself 39 times. Each, in a
//! Shadertoy pass, a GLSL filter and (where the language has it) a WGSL
//! filter, is one `error:` naming the file, the line and the limit, from
//! `check` and from `render` (and, for the Shadertoy passes, from a render
//! of what `import` made of the file) — never an abort (a stack overflow)
//! or a hang.
//! A watchdog kills a command that runs past `WATCHDOG`; the time each took
//! is printed (the goal is under 5 s on an idle machine, `docs/limits.md`).

use crate::common;

use std::path::Path;
use std::time::{Duration, Instant};

/// Far past the goal: a command still running then is hung.
const WATCHDOG: Duration = Duration::from_secs(90);

/// `command`, killed at `WATCHDOG`: its output, or `None` where it hung.
fn bounded(mut command: std::process::Command) -> Option<(std::process::Output, Duration)> {
    let started = Instant::now();
    let mut child =
        command.stdout(std::process::Stdio::piped()).stderr(std::process::Stdio::piped()).spawn().expect("starts");
    // The pipes are read beside the wait so a full pipe cannot stall the child.
    let stderr = child.stderr.take().expect("stderr");
    let reader = std::thread::spawn(move || std::io::read_to_string(stderr).unwrap_or_default());
    loop {
        if child.try_wait().expect("waits").is_some() {
            break;
        }
        if started.elapsed() > WATCHDOG {
            child.kill().expect("kills");
            child.wait().expect("reaped");
            return None;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let elapsed = started.elapsed();
    let mut output = child.wait_with_output().expect("output");
    output.stderr = reader.join().expect("reader").into_bytes();
    Some((output, elapsed))
}

/// An expression nested `depth` parentheses deep.
pub fn deep_parentheses(depth: usize) -> String {
    format!("{}1.0{}", "(".repeat(depth), ")".repeat(depth))
}

/// `depth` nested `if` blocks around one assignment to `target`.
pub fn nested_ifs(depth: usize, target: &str) -> String {
    format!("{}{target} += 1.0;{}", "if (v < 2.0) {\n".repeat(depth), "}\n".repeat(depth))
}

/// A macro that doubles itself `levels` times: 2^levels tokens once expanded.
pub fn macro_bomb(levels: usize) -> String {
    let mut text = "#define A(x) x x\n#define B1 A(1.0)\n".to_string();
    for level in 2..=levels {
        text.push_str(&format!("#define B{level} A(B{})\n", level - 1));
    }
    text
}

/// The three cases in each language that can carry them, as (file, text, the limit's words).
fn cases() -> Vec<(&'static str, String, &'static str)> {
    let shadertoy = |body: &str, before: &str| {
        format!(
            r#"{before}void mainImage(out vec4 fragColor, in vec2 fragCoord)
{{
    float v = 1.0;
    {body}
    fragColor = vec4(v);
}}
"#
        )
    };
    let glsl = |body: &str, before: &str| {
        format!(
            r#"#version 450
{before}layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 colour;
void main()
{{
    float v = 1.0;
    {body}
    colour = vec4(v);
}}
"#
        )
    };
    let wgsl = |body: &str| {
        format!(
            r#"#import shaderlab::frame
@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {{
    var v = 1.0;
    {body}
    return vec4<f32>(v);
}}
"#
        )
    };
    let parens = format!("v += {};", deep_parentheses(20_000));
    let ifs = nested_ifs(5_000, "v");
    let bomb = macro_bomb(39);
    vec![
        ("parens.glsl", shadertoy(&parens, ""), "nest"),
        ("ifs.glsl", shadertoy(&ifs, ""), "nest"),
        ("bomb.glsl", shadertoy("v += B39;", &bomb), "B39"),
        ("parens.frag", glsl(&parens, ""), "nest"),
        ("ifs.frag", glsl(&ifs, ""), "nest"),
        ("bomb.frag", glsl("v += B39;", &bomb), "B39"),
        ("parens.wgsl", wgsl(&parens), "nest"),
        ("ifs.wgsl", wgsl(&nested_ifs(5_000, "v")), "nest"),
    ]
}

/// A preset with the one pass `file`.
fn preset_for(dir: &Path, file: &str) -> std::path::PathBuf {
    let kind = if file.ends_with(".glsl") { "shadertoy" } else { "filter" };
    let preset = dir.join(format!("{file}.ron"));
    std::fs::write(
        &preset,
        format!(
            r#"Preset(version: 1, name: "hostile", size: (16, 16), passes: [(name: "pass", {kind}: "{file}")], output: "pass")"#
        ),
    )
    .expect("writes");
    preset
}

#[test]
fn deep_nesting_and_a_macro_bomb_are_one_error_at_their_line_in_check_and_render() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut failures = Vec::new();
    for (file, text, limit) in cases() {
        std::fs::write(dir.path().join(file), &text).expect("writes");
        let preset = preset_for(dir.path(), file);
        let mut check = common::binary();
        check.arg("check").arg(&preset);
        let mut render = common::binary();
        render.arg("render").arg(&preset).arg("-o").arg(dir.path().join(format!("{file}.png")));
        // Each command, and the file its error must name.
        let mut commands = vec![("check", check, file), ("render", render, file)];
        if file.ends_with(".glsl") {
            // Import takes the text as it is (its channels counted by the bounded preprocessor); the render refuses it.
            let folder = dir.path().join(format!("{file}.imported"));
            let imported = bounded({
                let mut import = common::binary();
                import.arg("import").arg(dir.path().join(file)).arg("-o").arg(&folder);
                import
            });
            assert!(imported.is_some_and(|(output, _)| output.status.success()), "{file}: import");
            let mut render = common::binary();
            render.arg("render").arg(folder.join("preset.ron")).arg("-o").arg(dir.path().join(format!("{file}.i.png")));
            commands.push(("render of the import", render, "image.glsl"));
        }
        for (command_name, command, file) in commands {
            let Some((output, elapsed)) = bounded(command) else {
                failures.push(format!("{command_name} {file}: still running after {WATCHDOG:?}"));
                continue;
            };
            let stderr = String::from_utf8_lossy(&output.stderr);
            let stdout = String::from_utf8_lossy(&output.stdout);
            println!("{command_name} {file}: {:.2} s, exit {:?}", elapsed.as_secs_f64(), output.status.code());
            let said = format!("{stdout}{stderr}");
            let error = said.lines().find(|line| line.contains(file) && line.contains("limit"));
            if output.status.code() != Some(1) || error.is_none() || !said.contains(limit) {
                failures.push(format!(
                    "{command_name} {file}: exit {:?}, said: {}",
                    output.status,
                    said.chars().take(600).collect::<String>()
                ));
                continue;
            }
            let error = error.unwrap_or_default();
            // `FILE:LINE:COLUMN:` (the preset's name, `FILE.ron`, may come first).
            let located = error.split(&format!("{file}:")).skip(1).any(|rest| {
                let mut parts = rest.split(':');
                parts.next().is_some_and(|line| line.parse::<u32>().is_ok())
                    && parts.next().is_some_and(|column| column.parse::<u32>().is_ok())
            });
            if !located {
                failures.push(format!("{command_name} {file}: no line in {error:?}"));
            }
        }
    }
    assert!(failures.is_empty(), "{failures:#?}");
}
