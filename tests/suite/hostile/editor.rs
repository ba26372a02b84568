//! Hostile text pasted into the editor's code panel (`hostile_text.rs`'s
//! three cases: 20 000 parentheses, 5 000 nested `if`s, a macro doubling
//! itself 39 times): the UI keeps answering — validation runs off its
//! thread — and the panel shows the error at its line, naming the limit,
//! while the last good picture stays. The slowest UI step is printed.

use crate::editor::editor;
use crate::hostile::text::{deep_parentheses, macro_bomb, nested_ifs};

use std::time::{Duration, Instant};

use egui_kittest::kittest::Queryable;

/// Longer than any step or validation takes here, even beside a build.
const PATIENCE: Duration = Duration::from_secs(60);

const IMAGE: &str = r#"void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    float v = 1.0;
    fragColor = vec4(v);
}
"#;

#[test]
fn hostile_text_pasted_into_the_code_panel_is_an_error_and_the_ui_answers() {
    use shaderlab::app::Tab;

    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("image.glsl"), IMAGE).expect("writes");
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "h", size: (32, 32), passes: [(name: "image", shadertoy: "image.glsl")], output: "image")"#,
    )
    .expect("writes");
    let mut harness = editor(&preset);
    harness.get_by_role_and_label(egui::Role::Button, "image").click();
    harness.run_steps(2);
    harness.state_mut().show_tab(Tab::Code);
    harness.run_steps(3);
    assert!(harness.state().panels.code.file.is_some(), "the pass's shader is shown");
    let picture = harness.state_mut().workbench.texture_data("image").cloned();
    let mut slowest = Duration::ZERO;

    let cases = [
        ("parentheses", format!("v += {};\n", deep_parentheses(20_000)), "nesting of (, [ and {"),
        ("nested ifs", nested_ifs(5_000, "v"), "nesting of (, [ and {"),
        ("macro bomb", format!("{}v += B39;\n", macro_bomb(39)), "macro expansion"),
    ];
    for (case, text, limit) in cases {
        // Line 4, where the body's assignment is: the paste goes in before it.
        harness.get_by_label("Line").focus();
        harness.run_steps(1);
        harness.get_by_label("Line").type_text("4");
        harness.key_press(egui::Key::Enter);
        harness.run_steps(2);
        harness.event(egui::Event::Paste(text.clone()));
        let pasted = Instant::now();
        let shown = loop {
            let step = Instant::now();
            harness.run_steps(1);
            slowest = slowest.max(step.elapsed());
            let code = &harness.state().panels.code;
            if let Some(diagnostic) = code.diagnostic.as_ref().filter(|d| d.message.contains(limit))
                && !code.is_validating()
            {
                break diagnostic.clone();
            }
            assert!(pasted.elapsed() < PATIENCE, "{case}: no error after {PATIENCE:?}: {:?}", code.diagnostic);
            std::thread::sleep(Duration::from_millis(20));
        };
        assert!(shown.line.is_some() && shown.path.ends_with("image.glsl"), "{case}: {}", shown.render());
        println!("{case}: shown after {:.2} s: {}", pasted.elapsed().as_secs_f64(), shown.message);
        // Back to the file as it was: every pasted character undone by taking the disk's text.
        let original = std::fs::read_to_string(dir.path().join("image.glsl")).expect("reads");
        harness.state_mut().panels.code.text = original;
        harness.state_mut().panels.code.diagnostic = None;
        while harness.state().panels.code.is_validating() {
            harness.run_steps(1);
            std::thread::sleep(Duration::from_millis(20));
        }
    }
    assert_eq!(harness.state_mut().workbench.texture_data("image").cloned(), picture, "the last good picture stays");
    println!("slowest UI step while validating: {:.3} s", slowest.as_secs_f64());
    assert!(slowest < PATIENCE / 4, "the UI waited {slowest:?} in one step");
}
