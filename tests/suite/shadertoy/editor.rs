//! Shadertoy's `iMouse` in the editor: a drag over the viewport (through
//! kittest's pointer events, as a user's) gives the site's values — xy where
//! the button is, zw where it went down, z positive while down, w positive
//! only on the frame it went down, y up — and after the release z turns
//! negative while xy stay where the drag ended.

use crate::editor::editor;

use egui_kittest::kittest::{NodeT, Queryable};

/// iMouse over the pass's size, written to every texel.
const MOUSE: &str = r#"void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = iMouse / iResolution.xyxy;
}
"#;

#[test]
fn a_drag_over_the_viewport_is_imouse_with_the_sites_signs() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("mouse.glsl"), MOUSE).expect("writes");
    let preset = dir.path().join("mouse.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "m", size: (64, 64), passes: [(name: "image", shadertoy: "mouse.glsl")], output: "image")"#,
    )
    .expect("writes");
    let mut harness = editor(&preset);
    let rect = harness.state().panels.viewport.picture_rect.expect("the picture is shown");
    let at = |u: f32, v: f32| rect.min + egui::vec2(u * rect.width(), v * rect.height());
    let mouse = |harness: &mut egui_kittest::Harness<'_, shaderlab::app::EditorApp>| {
        harness.run_steps(3);
        harness.state_mut().workbench.texel("image", 5, 5).expect("the image's texel")
    };

    harness.drag_at(at(0.25, 0.25));
    let pressed = mouse(&mut harness);
    // Pressed a quarter in from the top-left: y up is three quarters.
    let near = |value: f32, want: f32| (value - want).abs() < 0.03;
    assert!(near(pressed[0], 0.25) && near(pressed[1], 0.75), "xy where the button went down: {pressed:?}");
    assert!(near(pressed[2], 0.25) && near(pressed[3], 0.75), "zw the click, w positive on its frame: {pressed:?}");

    harness.hover_at(at(0.75, 0.5));
    let dragged = mouse(&mut harness);
    assert!(near(dragged[0], 0.75) && near(dragged[1], 0.5), "xy follows the drag: {dragged:?}");
    assert!(near(dragged[2], 0.25) && near(dragged[3], -0.75), "zw the click, w negative after its frame: {dragged:?}");

    harness.drop_at(at(0.75, 0.5));
    let released = mouse(&mut harness);
    assert!(near(released[0], 0.75) && near(released[1], 0.5), "xy stay where the drag ended: {released:?}");
    assert!(near(released[2], -0.25), "z negative once released: {released:?}");
}

/// A shader pasted into *From Shadertoy…* becomes a preset folder of its own,
/// opened in the editor and rendered; a paste without `mainImage` cannot be
/// created.
#[test]
fn code_pasted_into_from_shadertoy_becomes_a_preset_that_renders() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut harness = editor(std::path::Path::new("presets/phong.ron"));
    harness.get_by_label("From Shadertoy…").click();
    harness.run_steps(2);
    assert!(harness.state().from_shadertoy.open, "the window opens");
    harness.get_by_label_contains("Paste a shader's code");
    assert!(harness.get_by_label("Create in…").accesskit_node().is_disabled(), "nothing to create from yet");

    let code = harness.get_by_role(egui::accesskit::Role::MultilineTextInput);
    code.focus();
    code.type_text("void mainImage(out vec4 c, in vec2 p) { c = vec4(p / iResolution.xy, 0.25, 1.0); }");
    harness.run_steps(2);
    assert!(!harness.get_by_label("Create in…").accesskit_node().is_disabled(), "the code can be created from");
    // The button asks for a folder in a system dialog; the test gives it one.
    let app = harness.state_mut();
    app.from_shadertoy.name = "pasted".into();
    let created = app.from_shadertoy.create_in(dir.path(), &mut app.workbench, &mut Vec::new());
    assert!(created, "{:?}", app.workbench.log);
    harness.run_steps(3);
    let workbench = &mut harness.state_mut().workbench;
    assert_eq!(workbench.preset_path.as_deref(), Some(dir.path().join("pasted/preset.ron").as_path()));
    let texel = workbench.texel("image", 0, 0).expect("the pasted pass rendered");
    // The site's canvas colour, kept as its 8-bit code, read decoded from sRGB.
    let blue = shaderlab::srgb::linear_to_srgb(texel[2]);
    assert!((blue * 255.0 - (0.25f32 * 255.0).round()).abs() < 1e-3, "{texel:?}");
}
