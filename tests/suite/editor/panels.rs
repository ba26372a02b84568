//! The editor's panels beyond the pass list, driven as a user would with
//! egui_kittest on the real adapter: the inspector's difference mode and
//! histogram, the code panel (engine modules read-only, a syntax error
//! marked at its line, Ctrl+S saving the fix, *Show as* another engine's
//! language) and the debug panel stepping
//! through a pinned texel's trace.

use crate::common;
use crate::editor::{bring_inspector_to_front, editor, small_bloom};

use std::time::{Duration, Instant};

use egui::Key;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shaderlab::app::EditorApp;

#[test]
fn the_difference_mode_shows_the_figures_of_b_against_a() {
    use shaderlab::app::{Compare, Split, SplitMode};
    use shaderlab::compare::{Figures, displayed, flip};

    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    bring_inspector_to_front(&mut harness);
    let split = Split { a: "original".into(), b: Compare::Pass("combine".into()), divider: 0.5, mode: SplitMode::Wipe };
    harness.state_mut().panels.inspector.split = Some(split);
    harness.run_steps(2);
    harness.get_by_label("difference").click();
    harness.run_steps(3);
    assert_eq!(harness.state().panels.inspector.split.as_ref().map(|split| split.mode), Some(SplitMode::Difference));

    let a = harness.state_mut().workbench.texture_data("original").cloned().expect("original");
    let b = harness.state_mut().workbench.texture_data("combine").cloned().expect("combine");
    let shown = harness.state().panels.inspector.difference.figures.expect("figures for the pair");
    assert_eq!(shown, Figures::of(&a, &b), "the figures are those of the two textures");
    assert!(shown.max_abs > 0.0, "the bloom adds light");

    // FLIP runs on a thread and shows when done.
    let deadline = Instant::now() + Duration::from_secs(20);
    while harness.state().panels.inspector.difference.flip_mean().is_none() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
        harness.run_steps(1);
    }
    let expected = flip(&displayed(&a), &displayed(&b)).mean();
    assert_eq!(harness.state().panels.inspector.difference.flip_mean(), Some(expected));
    harness.query_by_label_contains("FLIP 0.").expect("FLIP's mean is shown");
    harness.state_mut().workbench.log.clear();
    harness.run_steps(1);
    harness.snapshot("difference_mode");
}

#[test]
fn auto_fit_on_the_histogram_sets_black_and_white_to_the_range_shown() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    bring_inspector_to_front(&mut harness);
    let first = harness.state().panels.inspector.chosen.first().cloned().expect("a pass in the grid");
    harness.query_all_by_label("view").next().expect("a view menu").click();
    harness.run_steps(2);
    harness.get_by_label("histogram");
    harness.get_by_label("auto-fit").click();
    harness.run_steps(2);

    let data = harness.state_mut().workbench.texture_data(&first).cloned().expect("its texture");
    let values = data.texels.iter().flat_map(|texel| texel[..3].to_vec()).filter(|value| value.is_finite());
    let (min, max) = values.fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let settings = harness.state().panels.inspector.settings.get(&first).copied().expect("settings");
    assert_eq!((settings.black, settings.white), (min, max), "{first}");
}

/// An engine module (`shaders/lib/`), opened from a trace or the file list,
/// is shown read-only: typing changes nothing and a save is refused.
#[test]
fn the_code_panel_shows_an_engine_module_read_only() {
    use shaderlab::app::Tab;

    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    let module = common::project("shaders/lib/guards.wgsl");
    let original = std::fs::read_to_string(&module).expect("reads");
    harness.state_mut().show_tab(Tab::Code);
    harness.run_steps(2);
    // As the debug panel's "Show in the code panel" asks for a line of a trace.
    harness.state_mut().send(shaderlab::app::EditorCommand::ShowSource { file: module.clone(), line: 1 });
    harness.run_steps(2);
    assert!(harness.state().panels.code.is_read_only(), "{:?}", harness.state().panels.code.file);
    harness.get_by_label("engine module: read-only");
    harness.get_by_label("shader source").focus();
    harness.run_steps(1);
    harness.event(egui::Event::Text("@@@ ".into()));
    harness.run_steps(2);
    assert_eq!(harness.state().panels.code.text, original, "typing changes nothing");
    let app = harness.state_mut();
    app.panels.code.text.insert_str(0, "// edited\n");
    app.panels.code.save(&mut app.workbench);
    assert_eq!(std::fs::read_to_string(&module).ok(), Some(original), "the module is not written");
    let last = app.workbench.log.last().expect("a refusal");
    assert!(last.text.contains("read-only"), "{}", last.text);
}

/// Steps the editor past the code panel's debounce until its validation of
/// the buffer, which runs on a thread of its own, has come back.
fn validated(harness: &mut Harness<'_, EditorApp>) {
    std::thread::sleep(Duration::from_millis(400));
    harness.run_steps(1);
    let deadline = Instant::now() + Duration::from_secs(30);
    while harness.state().panels.code.is_validating() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(10));
        harness.run_steps(1);
    }
    harness.run_steps(1);
}

#[test]
fn a_syntax_error_typed_in_the_code_panel_is_marked_and_ctrl_s_saves_the_fix() {
    use shaderlab::app::Tab;

    let dir = tempfile::tempdir().expect("temp dir");
    let shader = dir.path().join("shaders/brightpass.wgsl");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.get_by_role_and_label(egui::Role::Button, "bright").click();
    harness.run_steps(2);
    harness.state_mut().show_tab(Tab::Code);
    harness.run_steps(3);
    let shown = harness.state().panels.code.file.clone().expect("the selected pass's shader is shown");
    assert_eq!(shown.canonicalize().ok(), shader.canonicalize().ok());
    let original = std::fs::read_to_string(&shader).expect("reads");
    let picture = harness.state_mut().workbench.texture_data("bright").cloned();

    // To the first line, then type something that is not WGSL.
    harness.get_by_label("Line").focus();
    harness.run_steps(1);
    harness.get_by_label("Line").type_text("1");
    harness.key_press(Key::Enter);
    harness.run_steps(2);
    harness.event(egui::Event::Text("@@@ ".into()));
    harness.run_steps(1);
    validated(&mut harness);
    let code = &harness.state().panels.code;
    assert!(code.text.starts_with("@@@ "), "typed at the start: {:?}", &code.text[..20.min(code.text.len())]);
    assert_eq!(code.diagnostic.as_ref().and_then(|d| d.line), Some(1), "{:?}", code.diagnostic);
    assert_eq!(std::fs::read_to_string(&shader).ok(), Some(original.clone()), "nothing written while typing");
    assert_eq!(harness.state_mut().workbench.texture_data("bright").cloned(), picture, "the last good picture stays");
    // The book's picture of it, without the (blinking) cursor.
    harness.key_press(Key::Escape);
    harness.state_mut().workbench.log.clear();
    harness.run_steps(2);
    harness.snapshot("code_panel_error");
    harness.get_by_label("shader source").focus();
    harness.run_steps(1);

    // Fixed, with a comment of its own, and saved with Ctrl+S.
    for _ in 0..4 {
        harness.key_press(Key::Backspace);
        harness.run_steps(1);
    }
    harness.event(egui::Event::Text("// edited in place\n".into()));
    harness.run_steps(1);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, Key::S);
    harness.run_steps(1);
    let expected = format!("// edited in place\n{original}");
    assert_eq!(std::fs::read_to_string(&shader).ok(), Some(expected), "the new text is on disk");
    let names: Vec<_> =
        std::fs::read_dir(dir.path().join("shaders")).expect("lists").flatten().map(|e| e.file_name()).collect();
    assert_eq!(names, ["brightpass.wgsl"], "no temporary file is left");

    let deadline = Instant::now() + Duration::from_secs(10);
    // The watcher's reload, and the buffer's own check once typing has paused.
    let reloaded = |harness: &Harness<'_, EditorApp>| {
        harness.state().workbench.log.iter().any(|entry| entry.text.starts_with("reloaded bright"))
            && harness.state().panels.code.diagnostic.is_none()
    };
    while !reloaded(&harness) && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(50));
        harness.run_steps(1);
    }
    assert!(reloaded(&harness), "the watcher reloaded the pass: {:?}", harness.state().workbench.log);
    assert!(harness.state().panels.code.diagnostic.is_none() && !harness.state().panels.code.is_modified());
}

/// Debug this pixel in the editor: a pinned texel of the selected pass,
/// interpreted from the inspector's button; the trace steps back and
/// forward, and the colour shown is the texture's.
#[test]
fn a_pinned_texel_opens_its_trace_in_the_debug_panel() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.get_by_role_and_label(egui::Role::Button, "bright").click();
    bring_inspector_to_front(&mut harness);
    harness.state_mut().panels.inspector.pinned = Some([0.4, 0.45]);
    harness.run_steps(2);
    harness.get_by_label("Debug this pixel").click();
    harness.run_steps(3);
    let (count, step, texel) = {
        let debugged = harness.state().panels.debug.debugged.as_ref().expect("a texel debugged");
        assert_eq!(debugged.pass, "bright");
        assert_eq!(debugged.texel, ((0.4f32 * 64.0) as u32, (0.45f32 * 48.0) as u32));
        (debugged.debug.trace.len(), harness.state().panels.debug.step, debugged.texel)
    };
    assert!(count > 10, "{count} entries");
    assert_eq!(step, count - 1, "the trace opens at its last step");
    harness.get_by_label("Back").click();
    harness.run_steps(1);
    harness.get_by_label("Back").click();
    harness.run_steps(1);
    harness.get_by_label("Next").click();
    harness.run_steps(1);
    assert_eq!(harness.state().panels.debug.step, count - 2);
    harness.query_by_label_contains(&format!("step {} of {count}", count - 1)).expect("the step shown");

    let expected = harness.state_mut().workbench.texture_data("bright").expect("bright").texel(texel.0, texel.1);
    let debugged = harness.state().panels.debug.debugged.as_ref().expect("a texel debugged");
    assert_eq!(debugged.gpu, expected, "the GPU texel shown is the texture's");
    let result = debugged.debug.result.as_ref().expect("a colour");
    for (computed, texel) in result.nums().iter().zip(expected) {
        assert!((f64::from(computed.gpu) - f64::from(texel)).abs() <= 1e-3, "{computed:?} against {texel}");
    }
    let shown = result.display(false);
    assert!(harness.query_all_by_label(&shown).next().is_some(), "the result {shown} is shown");
    harness.state_mut().workbench.log.clear();
    harness.run_steps(1);
    harness.snapshot("debug_panel");

    // The selected pass against exact arithmetic, from the inspector, on a thread: the UI keeps drawing meanwhile.
    harness.state_mut().show_tab(shaderlab::app::Tab::Inspector);
    harness.run_steps(1);
    harness.get_by_label("Measure bright against exact arithmetic").click();
    let deadline = Instant::now() + Duration::from_secs(60);
    while harness.state().panels.inspector.exact.stats().is_none() && Instant::now() < deadline {
        harness.run_steps(1);
        std::thread::sleep(Duration::from_millis(20));
    }
    let stats = harness.state().panels.inspector.exact.stats().cloned().expect("measured");
    assert!(stats.max_abs <= 1e-3 && stats.count == 64 * 48, "{stats:?}");
    harness.query_by_label_contains("bright (all 3072 texels): max abs").expect("the figures shown");
}

#[test]
fn the_timings_panel_splits_the_ui_frames_into_their_parts() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.get_by_label("Timings").click();
    harness.run_steps(5);
    let medians = harness.state().probe.medians().expect("frames measured");
    for part in ["passes", "viewport", "toolbar", "timings", shaderlab::app::EGUI_PART, shaderlab::app::DRAWING_PART] {
        assert!(medians.parts.iter().any(|(name, _)| name == part), "no {part} in {:?}", medians.parts);
    }
    let last = harness.state().probe.recent().back().cloned().expect("a frame");
    let sum: f64 = last.parts.iter().map(|(_, ms)| ms).sum();
    assert!((sum - last.total_ms).abs() < 1e-6, "the parts add up to the frame: {last:?}");
    assert!(harness.query_by_label_contains("UI frame:").is_some(), "the panel shows the medians");
}

#[test]
fn a_glsl_pass_in_the_code_panel_is_coloured_as_glsl_and_its_error_marked_at_its_line() {
    use shaderlab::app::Tab;

    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::copy(common::project("shaders/brightpass.frag"), dir.path().join("bright.frag")).expect("copies");
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "GLSL", size: (64, 48), scene: (model: "torus"), passes: [
            (name: "original", scene: "phong.wgsl"),
            (name: "bright", filter: "bright.frag", inputs: ["original"], params: {"threshold": 0.5})], output: "bright")"#,
    )
    .expect("writes");
    let mut harness = editor(&preset);
    harness.get_by_role_and_label(egui::Role::Button, "bright").click();
    harness.run_steps(2);
    harness.state_mut().show_tab(Tab::Code);
    harness.run_steps(3);
    let text = harness.state().panels.code.text.clone();
    let line = text.lines().position(|l| l.contains("float t = params.threshold;")).expect("there") + 1;
    harness.get_by_label("Line").focus();
    harness.run_steps(1);
    harness.get_by_label("Line").type_text(&line.to_string());
    harness.key_press(Key::Enter);
    harness.run_steps(2);
    harness.event(egui::Event::Text("@ ".into()));
    harness.run_steps(1);
    validated(&mut harness);
    let diagnostic = harness.state().panels.code.diagnostic.clone().expect("the typed error is found");
    assert_eq!(diagnostic.line, Some(line as u32), "{diagnostic:?}");
    assert!(diagnostic.path.ends_with("bright.frag"), "{diagnostic:?}");
    let app = harness.state();
    assert_eq!(shaderlab::app::words_of(&app.panels.code.language(&app.workbench)), shaderlab::app::GLSL);
}

/// The code panel's *Show as*: the selected pass as naga writes it for
/// another engine (what `export --as` writes), read-only in place of the
/// source, and made again from the buffer when it changes.
#[test]
fn show_as_writes_the_selected_pass_for_another_engine_and_follows_the_buffer() {
    use shaderlab::app::Tab;

    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.get_by_role_and_label(egui::Role::Button, "bright").click();
    harness.run_steps(2);
    harness.state_mut().show_tab(Tab::Code);
    harness.run_steps(3);
    validated(&mut harness);
    harness.get_by_role_and_label(egui::Role::ComboBox, "Show as").click();
    harness.run_steps(2);
    harness.get_by_label("HLSL (shader model 5.1)").click();
    harness.run_steps(3);
    harness.query_by_label_contains("float threshold;").expect("the pass's Params as HLSL writes them");
    assert!(harness.query_by_label("shader source").is_none(), "the source is not shown to edit");
    // The book's picture of it.
    harness.state_mut().workbench.log.clear();
    harness.run_steps(2);
    harness.snapshot("code_panel_show_as");

    // A change of the buffer is shown once it validates.
    let code = &mut harness.state_mut().panels.code;
    code.text = code.text.replace("threshold", "knee");
    validated(&mut harness);
    harness.query_by_label_contains("float knee;").expect("made again from the buffer");
    harness.get_by_role_and_label(egui::Role::ComboBox, "Show as").click();
    harness.run_steps(2);
    harness.get_by_label("Source").click();
    harness.run_steps(2);
    harness.get_by_label("shader source");
}

/// The book's picture: the bloom's first level in the inspector with its
/// live tiles outlined, beside the bright pass they are of.
#[test]
fn the_inspector_outlines_the_live_tiles_of_a_level() {
    let mut harness = editor(std::path::Path::new("presets/bloom.ron"));
    {
        let app = harness.state_mut();
        app.panels.inspector.chosen = vec!["bloom-bright".to_string(), "bloom-blur1".to_string()];
        app.panels.inspector.customised = true;
        app.panels.inspector.tiles.shown.insert("bloom-blur1".to_string());
    }
    bring_inspector_to_front(&mut harness);
    harness.run_steps(4);
    let report = harness.state().workbench.last_report.clone().expect("a frame");
    let blur = report.passes.iter().find(|pass| pass.name == "bloom-blur1").expect("reported");
    let [drawn, of] = blur.tiles.expect("on live tiles");
    assert!(0 < drawn && drawn < of / 4, "{drawn} of {of}");
    let map = {
        let workbench = &harness.state().workbench;
        workbench.renderer().expect("built").live_tiles(&workbench.gpu, "bloom-blur1").expect("reads")
    };
    assert_eq!(map.map(|map| map.live.iter().filter(|live| **live).count() as u32), Some(drawn));
    // Off the live tiles the level is transparent black, as a zero-preserving pass cleared for zero input.
    assert_eq!(harness.state_mut().workbench.texel("bloom-blur1", 0, 0), Some([0.0; 4]));
    crate::editor::snapshot_without_timings(&mut harness, "inspector_live_tiles");
}
