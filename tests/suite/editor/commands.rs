//! Every editor command sent through the one queue, as a key, a button or a
//! panel sends it, and its effect checked on the editor's state. The list
//! is matched exhaustively (`every_command_is_listed`): a command added to
//! the editor does not compile here until it is tested.

use std::path::PathBuf;

use egui_kittest::Harness;
use shaderlab::app::{EditorApp, EditorCommand, PathChooser, PathPurpose, Tab};

use crate::editor::{editor, small_bloom};

type Editor = Harness<'static, EditorApp>;

fn state(harness: &Editor) -> &EditorApp {
    harness.state()
}

/// Sends `command` and lets the editor do it.
fn send(harness: &mut Editor, command: EditorCommand) {
    harness.state_mut().send(command);
    harness.run_steps(3);
}

/// Each command has a line in `every_command_is_done_through_the_queue`;
/// this match fails to compile when one is added without one.
#[test]
fn every_command_is_listed() {
    let listed = |command: &EditorCommand| match command {
        EditorCommand::Ask(_)
        | EditorCommand::Chosen { .. }
        | EditorCommand::Open(_)
        | EditorCommand::Save
        | EditorCommand::Undo
        | EditorCommand::Redo
        | EditorCommand::ReloadAll
        | EditorCommand::PlayPause
        | EditorCommand::Step
        | EditorCommand::ResetFrames
        | EditorCommand::SelectPlace(_)
        | EditorCommand::ToggleInspector
        | EditorCommand::ToggleSplit
        | EditorCommand::ResetView
        | EditorCommand::ToggleHelp
        | EditorCommand::ResetLayout
        | EditorCommand::OpenFromShadertoy
        | EditorCommand::ShowSource { .. }
        | EditorCommand::DebugTexel { .. }
        | EditorCommand::Close => true,
    };
    assert!(listed(&EditorCommand::Save));
}

#[test]
fn every_command_is_done_through_the_queue() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(&small_bloom(dir.path()));
    harness.state_mut().paths = PathChooser::new(false);

    send(&mut harness, EditorCommand::Ask(PathPurpose::OpenPreset));
    assert_eq!(state(&harness).paths.asking(), Some(&PathPurpose::OpenPreset), "Ask asks");

    let written = dir.path().join("bright.png");
    send(
        &mut harness,
        EditorCommand::Chosen { purpose: PathPurpose::ExportPass("bright".into()), path: written.clone() },
    );
    assert!(written.is_file(), "Chosen does what the path was for: {:?}", state(&harness).workbench.log);

    send(&mut harness, EditorCommand::PlayPause);
    assert!(state(&harness).playing, "PlayPause plays");
    send(&mut harness, EditorCommand::PlayPause);
    assert!(!state(&harness).playing, "and pauses");

    send(&mut harness, EditorCommand::ResetFrames);
    let time = |harness: &Editor| state(harness).workbench.renderer().expect("built").time();
    assert_eq!(time(&harness), 0.0, "ResetFrames");
    send(&mut harness, EditorCommand::Step);
    assert!((time(&harness) - 1.0 / 60.0).abs() < 1e-6, "Step: {}", time(&harness));
    send(&mut harness, EditorCommand::ResetFrames);
    assert_eq!(time(&harness), 0.0, "ResetFrames again");
    assert_eq!(state(&harness).workbench.renderer().expect("built").frame_index(), 0);

    send(&mut harness, EditorCommand::SelectPlace(1));
    let second = state(&harness).workbench.preset().passes[1].name.clone();
    assert_eq!(state(&harness).workbench.selected.as_deref(), Some(second.as_str()), "SelectPlace");

    let in_front = state(&harness).inspector_in_front();
    send(&mut harness, EditorCommand::ToggleInspector);
    assert_ne!(state(&harness).inspector_in_front(), in_front, "ToggleInspector");
    send(&mut harness, EditorCommand::ResetLayout);
    assert_eq!(state(&harness).inspector_in_front(), in_front, "ResetLayout puts the tabs back");

    send(&mut harness, EditorCommand::ToggleSplit);
    assert!(state(&harness).panels.inspector.split.is_some(), "ToggleSplit");
    send(&mut harness, EditorCommand::ToggleHelp);
    assert!(state(&harness).help_open, "ToggleHelp");
    send(&mut harness, EditorCommand::ToggleHelp);
    assert!(!state(&harness).help_open);

    let mut scene = state(&harness).workbench.preset().scene.clone();
    scene.camera.yaw += 30.0;
    harness.state_mut().workbench.set_scene(scene.clone());
    harness.state_mut().workbench.history.close();
    send(&mut harness, EditorCommand::ResetView);
    let camera = |harness: &Editor| state(harness).workbench.preset().scene.camera.clone();
    assert_eq!(camera(&harness), shaderlab::scene::OrbitCamera::default(), "ResetView");
    send(&mut harness, EditorCommand::Undo);
    assert_eq!(camera(&harness), scene.camera, "Undo");
    send(&mut harness, EditorCommand::Redo);
    assert_eq!(camera(&harness), shaderlab::scene::OrbitCamera::default(), "Redo");

    assert!(state(&harness).workbench.is_modified());
    send(&mut harness, EditorCommand::Save);
    assert!(!state(&harness).workbench.is_modified(), "Save: {:?}", state(&harness).workbench.log);

    send(&mut harness, EditorCommand::ReloadAll);
    let logged = |harness: &Editor, text: &str| state(harness).workbench.log.iter().any(|e| e.text.contains(text));
    assert!(logged(&harness, "passes from disk"), "ReloadAll: {:?}", state(&harness).workbench.log);

    send(&mut harness, EditorCommand::OpenFromShadertoy);
    assert!(state(&harness).from_shadertoy.open, "OpenFromShadertoy");
    harness.state_mut().from_shadertoy.open = false;

    let shader: PathBuf = dir.path().join("shaders/brightpass.wgsl");
    send(&mut harness, EditorCommand::ShowSource { file: shader.clone(), line: 2 });
    assert_eq!(state(&harness).panels.code.file.as_deref(), Some(shader.as_path()), "ShowSource");

    send(&mut harness, EditorCommand::DebugTexel { pass: "bright".into(), texel: (3, 4) });
    let debugged = state(&harness).panels.debug.debugged.as_ref().expect("DebugTexel interprets the texel");
    assert_eq!((debugged.pass.as_str(), debugged.texel), ("bright", (3, 4)));

    let other = small_bloom(&dir.path().join("other"));
    send(&mut harness, EditorCommand::Open(other.clone()));
    assert_eq!(state(&harness).workbench.preset_path.as_deref(), Some(other.as_path()), "Open");

    harness.state_mut().show_tab(Tab::Viewport);
    send(&mut harness, EditorCommand::Close);
    assert!(state(&harness).is_closing(), "Close");
}
