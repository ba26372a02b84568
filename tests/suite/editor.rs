//! The editor driven as a user would, with egui_kittest and its wgpu
//! renderer on the real (software) adapter: select a pass, toggle it, change
//! a parameter through its widget, probe a pixel in the inspector, break a
//! shader on disk and watch the row turn to error while the picture stays.

use crate::common;

use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use egui::Key;
use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shaderlab::app::{EditorApp, texel_at, wgpu_configuration};
use shaderlab::graph::PassStatus;
use shaderlab::shader::ParamValue;

/// A copy of the seed's bloom at a small size in a temporary folder, with
/// its bright pass reading a shader copied beside it (for the reload test).
pub fn small_bloom(dir: &Path) -> PathBuf {
    std::fs::create_dir_all(dir.join("shaders")).expect("folder");
    std::fs::copy(common::project("shaders/brightpass.wgsl"), dir.join("shaders/brightpass.wgsl")).expect("copy");
    let text = std::fs::read_to_string(common::project("presets/bloom-seed.ron"))
        .expect("reads")
        .replace("size: (1280, 720)", "size: (64, 48)")
        .replace("filter: \"brightpass.wgsl\"", "filter: \"shaders/brightpass.wgsl\"");
    let path = dir.join("bloom.ron");
    std::fs::write(&path, text).expect("write");
    path
}

/// The harness the editor tests share: a 1280×860 window on the editor's own wgpu setup.
pub fn editor_harness() -> egui_kittest::HarnessBuilder<EditorApp> {
    Harness::builder()
        .with_size(egui::vec2(1280.0, 860.0))
        .wgpu_setup(wgpu_configuration().wgpu_setup)
        // kittest's own check also lists egui_dock's unnamed splitters; `assert_named` checks ours.
        .with_accessibility_check(false)
}

pub fn editor(preset: &Path) -> Harness<'static, EditorApp> {
    let preset = preset.to_path_buf();
    let mut harness =
        editor_harness().build_eframe(move |cc| EditorApp::new(cc, &preset, None).expect("the editor opens"));
    harness.run_steps(4);
    assert_named(&harness);
    harness
}

/// Every input widget of the editor has an accessible name. The only ones
/// exempt are egui_dock's splitters between panels, which it leaves unnamed.
fn assert_named(harness: &Harness<'_, EditorApp>) {
    let unnamed: Vec<String> =
        harness.unnamed_widgets().into_iter().filter(|widget| !widget.starts_with("Splitter")).collect();
    assert!(unnamed.is_empty(), "widgets without an accessible name:\n{}", unnamed.join("\n"));
}

#[test]
fn selecting_toggling_and_editing_a_parameter_change_the_output() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    assert!(harness.state().workbench.renderer().is_some(), "{:?}", harness.state().workbench.log);
    assert_eq!(harness.state().workbench.generation, 1, "the first frame rendered every pass once");

    harness.get_by_role_and_label(egui::Role::Button, "bright").click();
    harness.run_steps(2);
    assert_eq!(harness.state().workbench.selected.as_deref(), Some("bright"));
    assert_named(&harness);

    // The threshold slider, found by its label, moved with the keyboard.
    let before = harness.state_mut().workbench.texture_data("bright").cloned().expect("bright");
    harness.get_by_role_and_label(egui::Role::Slider, "threshold").focus();
    harness.run_steps(1);
    for _ in 0..20 {
        harness.key_press(Key::ArrowLeft);
        harness.run_steps(1);
    }
    harness.run_steps(2);
    let threshold = harness.state().workbench.preset().pass("bright").and_then(|p| p.params.get("threshold")).cloned();
    assert_ne!(threshold, Some(shaderlab::shader::ParamValue::Number(0.8)), "the slider changed the parameter");
    assert!(harness.state().workbench.is_modified());
    let after = harness.state_mut().workbench.texture_data("bright").cloned().expect("bright");
    assert_ne!(before, after, "the pass's output changed");

    // Disabling a filter bypasses it: its readers see its input, and the output changes.
    let combine = harness.state_mut().workbench.texture_data("combine").cloned().expect("combine");
    harness.get_by_label("enable bright").click();
    harness.run_steps(3);
    assert!(harness.state().workbench.preset().pass("bright").is_some_and(|p| !p.enabled), "bright is disabled");
    assert_ne!(harness.state_mut().workbench.texture_data("combine").cloned().expect("combine"), combine);
    // A scene pass that others read cannot be bypassed: refused, with the reason in the log.
    harness.get_by_label("enable original").click();
    harness.run_steps(2);
    assert!(harness.state().workbench.preset().pass("original").is_some_and(|p| p.enabled), "refused");
    assert!(harness.state().workbench.log.iter().any(|e| e.text.contains("refused") && e.text.contains("original")));
}

#[test]
fn an_idle_editor_runs_no_pass_and_asks_for_no_frame() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    let generation = harness.state().workbench.generation;
    // `run` returns once no repaint is requested: a reactive editor settles at once.
    let steps = harness.run();
    assert!(steps <= 3, "the idle editor kept asking for frames ({steps} steps)");
    harness.run_steps(10);
    assert_eq!(harness.state().workbench.generation, generation, "no pass ran while nothing changed");
    let mut scene = harness.state().workbench.preset().scene.clone();
    scene.camera.yaw += 15.0;
    harness.state_mut().workbench.set_scene(scene);
    harness.run();
    assert_eq!(harness.state().workbench.generation, generation + 1, "a camera change renders one frame");
}

/// The editor's demand is what its panels show: with the viewport on the
/// bright pass and the inspector on the original alone, a camera change runs
/// those two and skips the blur levels and combine.
#[test]
fn the_editor_renders_only_what_it_shows() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    {
        let app = harness.state_mut();
        app.workbench.selected = Some("bright".to_string());
        app.viewport.show_selected = true;
        app.inspector.chosen = vec!["original".to_string()];
        app.inspector.customised = true;
        app.inspector.enlarged = None;
        app.inspector.split = None;
    }
    harness.run_steps(3);
    let mut scene = harness.state().workbench.preset().scene.clone();
    scene.camera.yaw += 15.0;
    harness.state_mut().workbench.set_scene(scene);
    harness.run();
    let report = harness.state().workbench.last_report.clone().expect("a frame");
    let ran: Vec<&str> =
        report.passes.iter().filter(|p| p.status == PassStatus::Ran).map(|p| p.name.as_str()).collect();
    assert_eq!(ran, ["original", "bright"]);
    assert!(report.passes.iter().any(|p| p.name == "combine" && p.status == PassStatus::Skipped));
}

#[test]
fn the_probe_shows_every_pass_at_the_hovered_texel() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.get_by_label("Inspector").click();
    harness.run_steps(3);
    harness.get_by_label("combine texture").hover();
    harness.run_steps(2);
    let uv = harness.state().inspector.hovered.expect("the pointer is over a texture");
    let (x, y) = texel_at(uv, (64, 48));
    harness.get_by_label("combine texture").click();
    harness.run_steps(2);
    assert!(harness.state().inspector.pinned.is_some(), "a click pins the probe");
    let texel = harness.state_mut().workbench.texel("original", x, y).expect("a texel");
    let shown = format!("{:.5}", texel[0]);
    assert!(harness.query_all_by_label(&shown).next().is_some(), "the probe shows {shown} for original at ({x}, {y})");
    assert_named(&harness);
    // The log names the temporary folder, which differs on every run.
    harness.get_by_label("Clear").click();
    harness.run_steps(2);
    harness.snapshot("inspector_probe");
}

#[test]
fn a_broken_shader_turns_its_row_to_error_and_the_picture_stays() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    let before = harness.state_mut().workbench.texture_data("combine").cloned().expect("combine");
    std::fs::write(dir.path().join("shaders/brightpass.wgsl"), "@fragment fn fs_main( -> {").expect("write");
    let started = Instant::now();
    while !harness.state().workbench.pass_errors.contains_key("bright") {
        assert!(started.elapsed() < Duration::from_secs(20), "no error after 20 s");
        std::thread::sleep(Duration::from_millis(30));
        harness.step();
    }
    harness.run_steps(2);
    assert!(harness.query_by_label("error").is_some(), "the row shows an error badge");
    let entry = harness
        .state()
        .workbench
        .log
        .iter()
        .rev()
        .find(|e| e.location.is_some())
        .cloned()
        .expect("an error with its line");
    assert_eq!(entry.location.map(|(_, line, _)| line), Some(1));
    assert_eq!(
        harness.state_mut().workbench.texture_data("combine").cloned().expect("combine"),
        before,
        "the last good picture stays"
    );
}

/// The value of the bright pass's threshold in the edited preset.
fn threshold(harness: &Harness<'_, EditorApp>) -> Option<shaderlab::shader::ParamValue> {
    harness.state().workbench.preset().pass("bright").and_then(|p| p.params.get("threshold")).cloned()
}

#[test]
fn undo_after_a_slider_drag_restores_the_exact_value_in_one_step() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.get_by_role_and_label(egui::Role::Button, "bright").click();
    harness.run_steps(2);
    let before = threshold(&harness);
    let picture = harness.state_mut().workbench.texture_data("bright").cloned().expect("bright");

    // A drag along the slider: many frames, many values, one step.
    let rect = harness.get_by_role_and_label(egui::Role::Slider, "threshold").rect();
    let start = rect.center();
    let press = |harness: &mut Harness<'_, EditorApp>, pos: egui::Pos2, pressed: bool| {
        harness.event(egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        });
        harness.run_steps(1);
    };
    harness.event(egui::Event::PointerMoved(start));
    harness.run_steps(1);
    press(&mut harness, start, true);
    let mut values = Vec::new();
    for step in 1..=8 {
        harness.event(egui::Event::PointerMoved(start - egui::vec2(6.0 * step as f32, 0.0)));
        harness.run_steps(1);
        values.push(threshold(&harness));
    }
    press(&mut harness, start - egui::vec2(48.0, 0.0), false);
    harness.run_steps(2);
    let dragged = threshold(&harness);
    values.dedup();
    assert!(values.len() > 2, "the drag went through several values: {values:?}");
    assert_ne!(dragged, before);

    harness.key_press_modifiers(egui::Modifiers::COMMAND, Key::Z);
    harness.run_steps(3);
    assert_eq!(threshold(&harness), before, "one undo restores the value before the drag");
    assert_eq!(harness.state_mut().workbench.texture_data("bright").cloned().expect("bright"), picture);
    assert!(!harness.state().workbench.history.can_undo(), "the drag was one step");

    harness.key_press_modifiers(egui::Modifiers::COMMAND | egui::Modifiers::SHIFT, Key::Z);
    harness.run_steps(3);
    assert_eq!(threshold(&harness), dragged, "redo brings the dragged value back");
    harness.key_press_modifiers(egui::Modifiers::COMMAND, Key::Z);
    harness.run_steps(2);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, Key::Y);
    harness.run_steps(2);
    assert_eq!(threshold(&harness), dragged, "Ctrl+Y redoes too");

    // A graph edit is a step too: disabling a pass, undone, enables it again.
    harness.get_by_label("enable bright").click();
    harness.run_steps(3);
    assert!(harness.state().workbench.preset().pass("bright").is_some_and(|p| !p.enabled));
    harness.key_press_modifiers(egui::Modifiers::COMMAND, Key::Z);
    harness.run_steps(3);
    assert!(harness.state().workbench.preset().pass("bright").is_some_and(|p| p.enabled));
    assert_eq!(threshold(&harness), dragged, "the undo of the edit leaves the value");
}

#[test]
fn every_shortcut_in_the_help_overlay_does_what_it_says() {
    use shaderlab::app::{Command, SHORTCUTS};
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = small_bloom(dir.path());
    let mut harness = editor(&preset);
    let press = |harness: &mut Harness<'_, EditorApp>, modifiers: egui::Modifiers, key: Key| {
        harness.key_press_modifiers(modifiers, key);
        harness.run_steps(3);
    };
    let none = egui::Modifiers::NONE;

    // F1 lists every shortcut with what it does; Escape closes the list.
    press(&mut harness, none, Key::F1);
    assert!(harness.state().help_open);
    for entry in &SHORTCUTS {
        assert!(harness.query_all_by_label(entry.does).next().is_some(), "the overlay lists {:?}", entry.command);
    }
    press(&mut harness, none, Key::Escape);
    assert!(!harness.state().help_open);

    // Each shortcut, found in the table, does what its line says. (Open, save
    // as and export open the system's file dialogs, which a test cannot drive.)
    let shortcut = |command: Command| {
        SHORTCUTS.iter().find(|entry| entry.command == command).map(|entry| entry.shortcut).expect("in the table")
    };
    let run = |harness: &mut Harness<'_, EditorApp>, command: Command| {
        let keys = shortcut(command);
        press(harness, keys.modifiers, keys.logical_key);
    };
    run(&mut harness, Command::PlayPause);
    assert!(harness.state().playing, "space plays");
    run(&mut harness, Command::PlayPause);
    assert!(!harness.state().playing, "and pauses");
    press(&mut harness, none, Key::Num2);
    assert_eq!(harness.state().workbench.selected.as_deref(), Some("bright"), "2 selects the second pass");
    run(&mut harness, Command::ToggleSplit);
    assert!(harness.state().inspector.split.is_some(), "B splits");
    run(&mut harness, Command::ToggleSplit);
    assert!(harness.state().inspector.split.is_none());
    let in_front = harness.state().inspector_in_front();
    run(&mut harness, Command::ToggleInspector);
    assert_ne!(harness.state().inspector_in_front(), in_front, "I switches viewport and inspector");
    run(&mut harness, Command::ToggleInspector);
    assert_eq!(harness.state().inspector_in_front(), in_front);

    let mut scene = harness.state().workbench.preset().scene.clone();
    scene.camera.yaw += 40.0;
    harness.state_mut().workbench.set_scene(scene);
    harness.run_steps(2);
    run(&mut harness, Command::ResetView);
    assert_eq!(harness.state().workbench.preset().scene.camera, shaderlab::scene::OrbitCamera::default());
    run(&mut harness, Command::Undo);
    assert_ne!(harness.state().workbench.preset().scene.camera, shaderlab::scene::OrbitCamera::default(), "undo");
    run(&mut harness, Command::Redo);
    assert_eq!(harness.state().workbench.preset().scene.camera, shaderlab::scene::OrbitCamera::default(), "redo");

    run(&mut harness, Command::ReloadAll);
    assert!(
        harness
            .state()
            .workbench
            .log
            .iter()
            .any(|e| e.text.starts_with("reloaded ") && e.text.ends_with("passes from disk")),
        "F5 reloads: {:?}",
        harness.state().workbench.log.last()
    );

    harness.state_mut().workbench.set_param("bright", "threshold", shaderlab::shader::ParamValue::Number(0.25));
    harness.run_steps(2);
    assert!(harness.state().workbench.is_modified());
    run(&mut harness, Command::Save);
    assert!(!harness.state().workbench.is_modified(), "Ctrl+S saves");
    let saved = shaderlab::preset::load_preset(&preset).expect("loads");
    assert_eq!(
        saved.pass("bright").and_then(|p| p.params.get("threshold")),
        Some(&shaderlab::shader::ParamValue::Number(0.25))
    );
}

#[test]
fn a_size_the_device_cannot_hold_is_refused_and_the_graph_stays() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    let limit = harness.state().workbench.gpu.device.limits().max_texture_dimension_2d;
    let before = harness.state_mut().workbench.texture_data("combine").cloned().expect("combine");
    let size = (limit + 1, 64);
    harness.state_mut().workbench.edit_or_log("changing the size", |preset| {
        preset.size = size;
        Ok(())
    });
    harness.run_steps(2);
    let workbench = &mut harness.state_mut().workbench;
    assert_eq!(workbench.preset().size, (64, 48), "the edit is rolled back");
    let refusal = workbench.log.last().map(|entry| entry.text.clone()).unwrap_or_default();
    assert!(refusal.contains("refused") && refusal.contains(&format!("{}×64", limit + 1)), "{refusal}");
    assert!(refusal.contains(&limit.to_string()), "names the device's limit: {refusal}");
    assert_eq!(workbench.texture_data("combine").cloned().expect("combine"), before, "the previous graph renders on");
}

/// Puts the inspector in front of the viewport where they share a dock node.
fn bring_inspector_to_front(harness: &mut Harness<'_, EditorApp>) {
    if !harness.state().inspector_in_front() {
        harness.key_press(Key::I);
        harness.run_steps(2);
    }
}

#[test]
fn the_difference_mode_shows_the_figures_of_b_against_a() {
    use shaderlab::app::{Compare, Split, SplitMode};
    use shaderlab::compare::{Figures, displayed, flip};

    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    bring_inspector_to_front(&mut harness);
    let split = Split { a: "original".into(), b: Compare::Pass("combine".into()), divider: 0.5, mode: SplitMode::Wipe };
    harness.state_mut().inspector.split = Some(split);
    harness.run_steps(2);
    harness.get_by_label("difference").click();
    harness.run_steps(3);
    assert_eq!(harness.state().inspector.split.as_ref().map(|split| split.mode), Some(SplitMode::Difference));

    let a = harness.state_mut().workbench.texture_data("original").cloned().expect("original");
    let b = harness.state_mut().workbench.texture_data("combine").cloned().expect("combine");
    let shown = harness.state().inspector.difference.figures.expect("figures for the pair");
    assert_eq!(shown, Figures::of(&a, &b), "the figures are those of the two textures");
    assert!(shown.max_abs > 0.0, "the bloom adds light");

    // FLIP runs on a thread and shows when done.
    let deadline = Instant::now() + Duration::from_secs(20);
    while harness.state().inspector.difference.flip_mean().is_none() && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(20));
        harness.run_steps(1);
    }
    let expected = flip(&displayed(&a), &displayed(&b)).mean();
    assert_eq!(harness.state().inspector.difference.flip_mean(), Some(expected));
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
    let first = harness.state().inspector.chosen.first().cloned().expect("a pass in the grid");
    harness.query_all_by_label("view").next().expect("a view menu").click();
    harness.run_steps(2);
    harness.get_by_label("histogram");
    harness.get_by_label("auto-fit").click();
    harness.run_steps(2);

    let data = harness.state_mut().workbench.texture_data(&first).cloned().expect("its texture");
    let values = data.texels.iter().flat_map(|texel| texel[..3].to_vec()).filter(|value| value.is_finite());
    let (min, max) = values.fold((f32::INFINITY, f32::NEG_INFINITY), |(lo, hi), v| (lo.min(v), hi.max(v)));
    let settings = harness.state().inspector.settings.get(&first).copied().expect("settings");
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
    harness.state_mut().workbench.code_request = Some((module.clone(), 1));
    harness.run_steps(2);
    assert!(harness.state().code.is_read_only(), "{:?}", harness.state().code.file);
    harness.get_by_label("engine module: read-only");
    harness.get_by_label("WGSL source").focus();
    harness.run_steps(1);
    harness.event(egui::Event::Text("@@@ ".into()));
    harness.run_steps(2);
    assert_eq!(harness.state().code.text, original, "typing changes nothing");
    let app = harness.state_mut();
    app.code.text.insert_str(0, "// edited\n");
    app.code.save(&mut app.workbench);
    assert_eq!(std::fs::read_to_string(&module).ok(), Some(original), "the module is not written");
    let last = app.workbench.log.last().expect("a refusal");
    assert!(last.text.contains("read-only"), "{}", last.text);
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
    let shown = harness.state().code.file.clone().expect("the selected pass's shader is shown");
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
    std::thread::sleep(Duration::from_millis(400));
    harness.run_steps(2);
    let code = &harness.state().code;
    assert!(code.text.starts_with("@@@ "), "typed at the start: {:?}", &code.text[..20.min(code.text.len())]);
    assert_eq!(code.diagnostic.as_ref().and_then(|d| d.line), Some(1), "{:?}", code.diagnostic);
    assert_eq!(std::fs::read_to_string(&shader).ok(), Some(original.clone()), "nothing written while typing");
    assert_eq!(harness.state_mut().workbench.texture_data("bright").cloned(), picture, "the last good picture stays");
    // The README's picture of it, without the (blinking) cursor.
    harness.key_press(Key::Escape);
    harness.state_mut().workbench.log.clear();
    harness.run_steps(2);
    harness.snapshot("code_panel_error");
    harness.get_by_label("WGSL source").focus();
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
            && harness.state().code.diagnostic.is_none()
    };
    while !reloaded(&harness) && Instant::now() < deadline {
        std::thread::sleep(Duration::from_millis(50));
        harness.run_steps(1);
    }
    assert!(reloaded(&harness), "the watcher reloaded the pass: {:?}", harness.state().workbench.log);
    assert!(harness.state().code.diagnostic.is_none() && !harness.state().code.is_modified());
}

/// The bloom node's σ as the preset holds it.
fn harness_sigma(harness: &Harness<'_, EditorApp>) -> Vec<f64> {
    match harness.state().workbench.preset().pass("bloom").and_then(|p| p.params.get("sigma")) {
        Some(ParamValue::Vector(sigma)) => sigma.clone(),
        _ => shaderlab::effect::DEFAULT_SIGMA.to_vec(),
    }
}

/// The default bloom, one node, at a small size in a temporary folder.
fn small_node(dir: &Path) -> PathBuf {
    let text = std::fs::read_to_string(common::project("presets/bloom.ron"))
        .expect("reads")
        .replace("size: (1280, 720)", "size: (96, 64)");
    let path = dir.join("bloom.ron");
    std::fs::write(&path, text).expect("write");
    path
}

/// A bloom node in the editor: one row, its generated passes under it once
/// opened (each selectable, its texture there to inspect), its parameters
/// as a method picker and σ in pixels; a new method rebuilds the node's
/// passes, the inspector's grid follows its levels, and undo brings the
/// method back.
#[test]
fn a_bloom_node_shows_its_passes_and_its_parameters() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_node(dir.path()));
    harness.get_by_role_and_label(egui::Role::Button, "bloom").click();
    harness.run_steps(2);
    harness.get_by_label("method");
    harness.get_by_role_and_label(egui::Role::Slider, "σ1 (px)");
    assert!(harness.query_by_label("bloom-bright").is_none(), "the node's passes are folded");
    // A σ of the dual filter applies when the slider is let go, not at each step of the drag.
    let before = harness_sigma(&harness);
    let rect = harness.get_by_role_and_label(egui::Role::Slider, "σ3 (px)").rect();
    harness.hover_at(rect.center());
    harness.drag_at(rect.center());
    harness.run_steps(1);
    for step in 1..=4 {
        harness.hover_at(rect.center() + egui::vec2(6.0 * step as f32, 0.0));
        harness.run_steps(1);
    }
    assert_eq!(harness_sigma(&harness), before, "nothing refitted while dragging");
    harness.drop_at(rect.center() + egui::vec2(24.0, 0.0));
    harness.run_steps(2);
    let after = harness_sigma(&harness);
    assert!(after[2] > before[2] && after[..2] == before[..2], "{before:?} → {after:?}");
    harness.get_by_label("show the passes of bloom").click();
    harness.run_steps(2);
    harness.get_by_role_and_label(egui::Role::Button, "bloom-bright").click();
    harness.run_steps(2);
    assert_eq!(harness.state().workbench.selected.as_deref(), Some("bloom-bright"));
    harness.query_by_label_contains("Generated by the node bloom").expect("a generated pass says so");
    assert!(harness.state_mut().workbench.texture_data("bloom-bright").is_some());

    harness.state_mut().workbench.set_param("bloom", "method", ParamValue::Name("gaussian".into()));
    harness.run_steps(4);
    bring_inspector_to_front(&mut harness);
    harness.run_steps(2);
    let chosen = harness.state().inspector.chosen.clone();
    for level in ["bloom-blur1", "bloom-blur2", "bloom-blur3", "bloom"] {
        assert!(chosen.iter().any(|pass| pass == level), "{level} in the default grid: {chosen:?}");
    }
    assert!(harness.state().workbench.pass_errors.is_empty(), "{:?}", harness.state().workbench.pass_errors);
    harness.state_mut().workbench.undo();
    harness.run_steps(2);
    let method = harness.state().workbench.preset().pass("bloom").and_then(|p| p.params.get("method")).cloned();
    assert_eq!(method, Some(ParamValue::Name("dual".into())));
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
    harness.state_mut().inspector.pinned = Some([0.4, 0.45]);
    harness.run_steps(2);
    harness.get_by_label("Debug this pixel").click();
    harness.run_steps(3);
    let (count, step, texel) = {
        let debugged = harness.state().debug.debugged.as_ref().expect("a texel debugged");
        assert_eq!(debugged.pass, "bright");
        assert_eq!(debugged.texel, ((0.4f32 * 64.0) as u32, (0.45f32 * 48.0) as u32));
        (debugged.debug.trace.len(), harness.state().debug.step, debugged.texel)
    };
    assert!(count > 10, "{count} entries");
    assert_eq!(step, count - 1, "the trace opens at its last step");
    harness.get_by_label("Back").click();
    harness.run_steps(1);
    harness.get_by_label("Back").click();
    harness.run_steps(1);
    harness.get_by_label("Next").click();
    harness.run_steps(1);
    assert_eq!(harness.state().debug.step, count - 2);
    harness.query_by_label_contains(&format!("step {} of {count}", count - 1)).expect("the step shown");

    let expected = harness.state_mut().workbench.texture_data("bright").expect("bright").texel(texel.0, texel.1);
    let debugged = harness.state().debug.debugged.as_ref().expect("a texel debugged");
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
    while harness.state().inspector.exact.stats().is_none() && Instant::now() < deadline {
        harness.run_steps(1);
        std::thread::sleep(Duration::from_millis(20));
    }
    let stats = harness.state().inspector.exact.stats().cloned().expect("measured");
    assert!(stats.max_abs <= 1e-3 && stats.count == 64 * 48, "{stats:?}");
    harness.query_by_label_contains("bright (all 3072 texels): max abs").expect("the figures shown");
}
