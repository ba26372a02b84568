//! The editor driven as a user would, with egui_kittest and its wgpu
//! renderer on the real (software) adapter: select a pass, toggle it, change
//! a parameter through its widget, probe a pixel in the inspector, break a
//! shader on disk and watch the row turn to error while the picture stays.

pub mod commands;
pub mod dialogs;
pub mod monkey;
pub mod panels;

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
        app.panels.viewport.show_selected = true;
        app.panels.inspector.chosen = vec!["original".to_string()];
        app.panels.inspector.customised = true;
        app.panels.inspector.enlarged = None;
        app.panels.inspector.split = None;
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
    let uv = harness.state().panels.inspector.hovered.expect("the pointer is over a texture");
    let (x, y) = texel_at(uv, (64, 48));
    harness.get_by_label("combine texture").click();
    harness.run_steps(2);
    assert!(harness.state().panels.inspector.pinned.is_some(), "a click pins the probe");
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
    use shaderlab::app::{EditorCommand, SHORTCUTS};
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
    let shortcut = |command: EditorCommand| {
        SHORTCUTS.iter().find(|entry| entry.command == command).map(|entry| entry.shortcut).expect("in the table")
    };
    let run = |harness: &mut Harness<'_, EditorApp>, command: EditorCommand| {
        let keys = shortcut(command);
        press(harness, keys.modifiers, keys.logical_key);
    };
    run(&mut harness, EditorCommand::PlayPause);
    assert!(harness.state().playing, "space plays");
    run(&mut harness, EditorCommand::PlayPause);
    assert!(!harness.state().playing, "and pauses");
    press(&mut harness, none, Key::Num2);
    assert_eq!(harness.state().workbench.selected.as_deref(), Some("bright"), "2 selects the second pass");
    run(&mut harness, EditorCommand::ToggleSplit);
    assert!(harness.state().panels.inspector.split.is_some(), "B splits");
    run(&mut harness, EditorCommand::ToggleSplit);
    assert!(harness.state().panels.inspector.split.is_none());
    let in_front = harness.state().inspector_in_front();
    run(&mut harness, EditorCommand::ToggleInspector);
    assert_ne!(harness.state().inspector_in_front(), in_front, "I switches viewport and inspector");
    run(&mut harness, EditorCommand::ToggleInspector);
    assert_eq!(harness.state().inspector_in_front(), in_front);

    let mut scene = harness.state().workbench.preset().scene.clone();
    scene.camera.yaw += 40.0;
    harness.state_mut().workbench.set_scene(scene);
    harness.run_steps(2);
    run(&mut harness, EditorCommand::ResetView);
    assert_eq!(harness.state().workbench.preset().scene.camera, shaderlab::scene::OrbitCamera::default());
    run(&mut harness, EditorCommand::Undo);
    assert_ne!(harness.state().workbench.preset().scene.camera, shaderlab::scene::OrbitCamera::default(), "undo");
    run(&mut harness, EditorCommand::Redo);
    assert_eq!(harness.state().workbench.preset().scene.camera, shaderlab::scene::OrbitCamera::default(), "redo");

    run(&mut harness, EditorCommand::ReloadAll);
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
    run(&mut harness, EditorCommand::Save);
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
pub fn bring_inspector_to_front(harness: &mut Harness<'_, EditorApp>) {
    if !harness.state().inspector_in_front() {
        harness.key_press(Key::I);
        harness.run_steps(2);
    }
}

/// The book's picture `name` of the editor as it stands, its log cleared
/// and its GPU times left out: they differ from run to run.
pub fn snapshot_without_timings(harness: &mut Harness<'_, EditorApp>, name: &str) {
    harness.state_mut().workbench.log.clear();
    for pass in harness.state_mut().workbench.last_report.iter_mut().flat_map(|report| report.passes.iter_mut()) {
        pass.ms = None;
    }
    harness.run_steps(2);
    harness.snapshot(name);
}

/// The bloom node's σ as the preset holds it.
fn harness_sigma(harness: &Harness<'_, EditorApp>) -> Vec<f64> {
    match harness.state().workbench.preset().pass("bloom").and_then(|p| p.params.get("sigma")) {
        Some(ParamValue::Vector(sigma)) => sigma.clone(),
        _ => shaderlab::effect::DEFAULT_SIGMA.to_vec(),
    }
}

/// A bloom preset of one node, at a small size in a temporary folder.
fn small_node(dir: &Path, preset: &str) -> PathBuf {
    let text = std::fs::read_to_string(common::project(&format!("presets/{preset}")))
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
    let mut harness = editor(&small_node(dir.path(), "bloom-dual.ron"));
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
    let chosen = harness.state().panels.inspector.chosen.clone();
    for level in ["bloom-blur1", "bloom-blur2", "bloom-blur3", "bloom"] {
        assert!(chosen.iter().any(|pass| pass == level), "{level} in the default grid: {chosen:?}");
    }
    assert!(harness.state().workbench.pass_errors.is_empty(), "{:?}", harness.state().workbench.pass_errors);
    harness.state_mut().workbench.undo();
    harness.run_steps(2);
    let method = harness.state().workbench.preset().pass("bloom").and_then(|p| p.params.get("method")).cloned();
    assert_eq!(method, Some(ParamValue::Name("dual".into())));
}

/// The node's error on the picture on screen, on request: the measure runs
/// beside the UI and says how far the bloom term is from the exact
/// Gaussians of the node's input, beside the method's bound — for the exact
/// Gaussian method in full floats, within its 0.1 %.
#[test]
fn a_bloom_node_measures_its_error_on_the_picture_on_screen() {
    let dir = tempfile::tempdir().expect("temp dir");
    // The smallest size and the format the bounds are measured at (`docs/bloom.md`, "The bounds").
    let path = small_node(dir.path(), "bloom.ron");
    let text = std::fs::read_to_string(&path)
        .expect("reads")
        .replace("size: (96, 64)", "size: (320, 180)")
        .replace(r#"effect: "bloom","#, r#"effect: "bloom", format: Rgba32Float,"#);
    std::fs::write(&path, text).expect("writes");
    let mut harness = editor(&path);
    harness.state_mut().workbench.set_param("bloom", "method", ParamValue::Name("gaussian".into()));
    harness.run_steps(4);
    harness.get_by_role_and_label(egui::Role::Button, "bloom").click();
    harness.run_steps(2);
    harness.get_by_role_and_label(egui::Role::Button, "Measure on this picture").click();
    let mut said = None;
    for _ in 0..600 {
        harness.run_steps(1);
        if let Some(node) = harness.query_by_label_contains("off on this picture") {
            let node = egui_kittest::kittest::NodeT::accesskit_node(&node);
            said = node.label().or_else(|| node.value());
            break;
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let said = said.expect("the measure finishes");
    assert!(said.contains("within its bound of 0.1 %") && !said.contains("earlier"), "{said}");
    let percent: f64 = said.split(" %").next().and_then(|number| number.parse().ok()).expect("a figure");
    let workbench = &mut harness.state_mut().workbench;
    let original = workbench.texture_data("original").cloned().expect("the input");
    let output = workbench.texture_data("bloom").cloned().expect("the output");
    let node = workbench.preset().pass("bloom").expect("the node");
    let settings = shaderlab::effect::BloomSettings::from_params(&node.params).expect("its settings");
    let target = shaderlab::effect::BloomTarget::new(&shaderlab::reference::Image64::from(&original), &settings);
    let expected = 100.0 * shaderlab::effect::bloom_term_error(&original, &output, &target.bloom).rel_rms;
    assert!((percent - expected).abs() < 0.005 + 1e-9, "{said} against {expected:.4} %");
}
