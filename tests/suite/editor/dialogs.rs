//! Every path the editor asks for on a desktop where no file dialog can
//! open (no XDG desktop portal, no zenity — as under kittest): the log says
//! so once, and the question is answered in the editor's own path field,
//! typed as a user types, with Tab completing from the folder typed. Open,
//! save as, export, import a Shadertoy file (the file, then the folder),
//! create pasted code in a folder, record a clip, write a pass's texture and
//! show an OBJ each go through it to the end.

use std::path::Path;

use egui_kittest::Harness;
use egui_kittest::kittest::{NodeT, Queryable};
use shaderlab::app::{EditorApp, PathChooser, Tab};

use crate::editor::{editor, small_bloom};

type Editor = Harness<'static, EditorApp>;

/// The editor on a copy of the small bloom, asking for paths in its own field.
fn editor_without_dialogs(dir: &Path) -> Editor {
    let mut harness = editor(&small_bloom(dir));
    harness.state_mut().paths = PathChooser::new(false);
    harness
}

/// Types `path` over what the path field holds and presses OK.
fn answer(harness: &mut Editor, path: &Path) {
    harness.run_steps(2);
    let asked = harness.state().paths.asking().cloned().expect("a path is asked for");
    harness.get_by_label("Path").focus();
    harness.run_steps(1);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.get_by_label("Path").type_text(&path.display().to_string());
    harness.run_steps(2);
    harness.get_by_label("OK").click();
    harness.run_steps(4);
    let now = harness.state().paths.asking().cloned();
    assert_ne!(now, Some(asked), "the question is answered: {:?}", harness.state().workbench.log);
}

fn logged(harness: &Editor, text: &str) -> bool {
    harness.state().workbench.log.iter().any(|entry| entry.text.contains(text))
}

#[test]
fn open_save_as_and_export_are_answered_in_the_path_field() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor_without_dialogs(dir.path());

    harness.get_by_label("Save as…").click();
    harness.run_steps(2);
    assert!(logged(&harness, "no file dialog can open"), "the log says why: {:?}", harness.state().workbench.log);
    let saved = dir.path().join("saved.ron");
    answer(&mut harness, &saved);
    assert!(saved.is_file(), "saved as {}", saved.display());

    let export = dir.path().join("exported");
    std::fs::create_dir(&export).expect("creates");
    harness.get_by_label("Export…").click();
    answer(&mut harness, &export);
    assert!(export.join("manifest.json").is_file(), "exported: {:?}", harness.state().workbench.log);

    let other = small_bloom(&dir.path().join("other"));
    harness.get_by_label("Open…").click();
    answer(&mut harness, &other);
    assert_eq!(harness.state().workbench.preset_path.as_deref(), Some(other.as_path()));
    assert_eq!(
        harness.state().workbench.log.iter().filter(|entry| entry.text.contains("no file dialog can open")).count(),
        1,
        "said once"
    );
}

#[test]
fn a_path_that_cannot_answer_keeps_ok_off_and_tab_completes_from_the_folder() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::create_dir(dir.path().join("presets-of-mine")).expect("creates");
    let mut harness = editor_without_dialogs(dir.path());
    harness.get_by_label("Export…").click();
    harness.run_steps(2);
    harness.get_by_label("Path").focus();
    harness.run_steps(1);
    harness.key_press_modifiers(egui::Modifiers::COMMAND, egui::Key::A);
    harness.get_by_label("Path").type_text(&format!("{}/pres", dir.path().display()));
    harness.run_steps(2);
    assert!(harness.get_by_label("OK").accesskit_node().is_disabled(), "no folder of that name");
    harness.key_press(egui::Key::Tab);
    harness.run_steps(2);
    assert!(!harness.get_by_label("OK").accesskit_node().is_disabled(), "Tab completed the folder's name");
    harness.get_by_label("OK").click();
    harness.run_steps(4);
    assert!(dir.path().join("presets-of-mine/manifest.json").is_file(), "{:?}", harness.state().workbench.log);
}

#[test]
fn a_shadertoy_file_and_pasted_code_are_imported_where_the_path_field_says() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor_without_dialogs(dir.path());

    // A Shadertoy file, then the folder it goes in.
    let shader = dir.path().join("waves.glsl");
    std::fs::write(&shader, "void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.5, 1.0); }\n")
        .expect("writes");
    let imports = dir.path().join("imports");
    std::fs::create_dir(&imports).expect("creates");
    harness.get_by_label("From Shadertoy…").click();
    harness.run_steps(2);
    harness.get_by_label("Open a file…").click();
    answer(&mut harness, &shader);
    answer(&mut harness, &imports);
    let imported = imports.join("waves/preset.ron");
    assert_eq!(harness.state().workbench.preset_path.as_deref(), Some(imported.as_path()));
    assert!(!harness.state().from_shadertoy.open, "the window closes once imported");

    // Pasted code, created in a folder.
    harness.get_by_label("From Shadertoy…").click();
    harness.run_steps(2);
    let code = harness.get_by_role(egui::accesskit::Role::MultilineTextInput);
    code.focus();
    code.type_text("void mainImage(out vec4 c, in vec2 p) { c = vec4(0.25); }");
    harness.run_steps(2);
    harness.get_by_label("Create in…").click();
    answer(&mut harness, dir.path());
    let created = dir.path().join("shadertoy/preset.ron");
    assert_eq!(harness.state().workbench.preset_path.as_deref(), Some(created.as_path()));
}

#[test]
fn a_model_a_pass_and_a_clip_are_written_where_the_path_field_says() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor_without_dialogs(dir.path());

    // An OBJ for the scene, from the viewport's model menu.
    let model = dir.path().join("triangle.obj");
    std::fs::write(&model, "v 0 0 0\nv 1 0 0\nv 0 1 0\nvn 0 0 1\nf 1//1 2//1 3//1\n").expect("writes");
    harness.get_by_label("Model").click();
    harness.run_steps(2);
    harness.get_by_label("OBJ file…").click();
    answer(&mut harness, &model);
    assert_eq!(harness.state().workbench.preset().scene.model, model.display().to_string());

    // A clip of two frames, to a folder of PNGs.
    harness.state_mut().clips.frames = 2;
    harness.get_by_label("Record").click();
    harness.run_steps(2);
    harness.get_by_label("Record…").click();
    let clip = dir.path().join("clip");
    answer(&mut harness, &clip);
    for _ in 0..500 {
        if harness.state().clips.recording.is_none() {
            break;
        }
        harness.run_steps(1);
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let frames = clip.read_dir().map_or(0, |files| files.count());
    assert_eq!(frames, 2, "{:?}", harness.state().workbench.log);

    // A pass's texture, from the inspector's export button.
    harness.state_mut().show_tab(Tab::Inspector);
    harness.run_steps(3);
    harness.get_all_by_label("export").next().expect("a pass's export button").click();
    let written = dir.path().join("pass.exr");
    answer(&mut harness, &written);
    assert!(written.is_file(), "{:?}", harness.state().workbench.log);
}
