//! The keyboard input: the site's 256×3 texture, filled from `--keys` on
//! the command line and from the keys pressed over the viewport in the
//! editor, and what `import` makes of a JSON's keyboard channel. Each frame
//! is checked against the state the test works out from the script itself:
//! down where the key's last event is a press, pressed where it went down
//! since the frame before, toggled where it has gone down an odd number of
//! times.

use crate::common;
use crate::editor::editor;

use std::path::Path;

/// The keys the shader reads, one a column of the picture: each texel
/// (down, pressed, toggled) of the key its column stands for.
const KEYS: [u8; 4] = [32, 37, 65, 255];

const READ_KEYS: &str = "const int KEYS[4] = int[4](32, 37, 65, 255);
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    int key = KEYS[int(fragCoord.x) % 4];
    fragColor = vec4(texelFetch(iChannel0, ivec2(key, 0), 0).x,
                     texelFetch(iChannel0, ivec2(key, 1), 0).x,
                     // The site's sampling of a row's centre reads it too.
                     texture(iChannel0, vec2((float(key) + 0.5) / 256.0, 2.5 / 3.0)).x,
                     1.0);
}
";

/// A preset of a keyboard pass read by `READ_KEYS` in `dir`, 4×1 texels.
fn keys_preset(dir: &Path) -> std::path::PathBuf {
    std::fs::write(dir.join("keys.glsl"), READ_KEYS).expect("writes");
    let preset = dir.join("keys.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "k", size: (4, 1), passes: [
            (name: "keys", keyboard: true),
            (name: "image", shadertoy: "keys.glsl", inputs: ["keys"], samplers: [(filter: Nearest)])],
          output: "image")"#,
    )
    .expect("writes");
    preset
}

/// The script's (down, pressed, toggled) of `key` at the frame at `time`,
/// the frame before it at `previous`: worked out apart from shaderlab.
fn expected(script: &[(f32, u8, bool)], key: u8, previous: f32, time: f32) -> [f32; 3] {
    let (mut down, mut pressed, mut presses) = (false, false, 0);
    for &(at, _, goes_down) in script.iter().filter(|event| event.1 == key && event.0 <= time) {
        if goes_down && !down {
            presses += 1;
            pressed |= at > previous;
        }
        down = goes_down;
    }
    [f32::from(u8::from(down)), f32::from(u8::from(pressed)), f32::from(u8::from(presses % 2 == 1))]
}

#[test]
fn a_key_script_is_the_sites_down_pressed_and_toggled_rows_frame_by_frame() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = keys_preset(dir.path());
    let script: Vec<(f32, u8, bool)> = vec![
        (0.05, 32, true),
        (0.10, 37, true),
        (0.12, 32, false),
        (0.13, 32, true),
        (0.20, 65, true),
        (0.20, 65, false),
        (0.30, 37, false),
        (0.31, 255, true),
        (0.31, 255, true),
    ];
    let text: Vec<String> = script
        .iter()
        .map(|(time, code, down)| format!("t={time}:{}:{code}", if *down { "down" } else { "up" }))
        .collect();
    let file = dir.path().join("keys.txt");
    std::fs::write(&file, format!("# the test's presses\n{}\n", text.join("\n"))).expect("writes");
    // Frames 1/60 s apart: the last at `frame / 60`, each seen against the one before.
    for frame in [0u32, 3, 6, 7, 8, 12, 18, 19, 30] {
        let time = frame as f32 / 60.0;
        let frames = (frame + 1).to_string();
        let picture = common::render_exr(&preset, &["--frames", &frames, "--keys", file.to_str().expect("utf-8")]);
        let previous = (frame as f32 - 1.0) / 60.0;
        for (column, &key) in KEYS.iter().enumerate() {
            let [down, pressed, toggled, _] = picture.texel(column as u32, 0);
            assert_eq!(
                [down, pressed, toggled],
                expected(&script, key, previous, time),
                "frame {frame} (t = {time}), key {key}"
            );
        }
    }
    // The same as one line on the command line.
    let picture = common::render_exr(&preset, &["--time", "0.5", "--keys", "t=0.1:down:Space,t=0.2:down:A"]);
    assert_eq!(picture.texel(0, 0)[..3], [1.0, 0.0, 1.0], "Space down since 0.1");
    assert_eq!(picture.texel(2, 0)[..3], [1.0, 0.0, 1.0], "A by its name");
}

#[test]
fn a_wgsl_pass_reads_the_same_texture_the_sites_row_0_its_last() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(
        dir.path().join("keys.wgsl"),
        "#import shaderlab::frame
@group(2) @binding(0) var keys: texture_2d<f32>;
@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return vec4(textureLoad(keys, vec2(39, 2), 0).x, textureLoad(keys, vec2(39, 0), 0).x, 0.0, 1.0);
}
",
    )
    .expect("writes");
    let preset = dir.path().join("keys.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "k", size: (2, 2), passes: [
            (name: "keys", keyboard: true),
            (name: "image", filter: "keys.wgsl", inputs: ["keys"])], output: "image")"#,
    )
    .expect("writes");
    let picture = common::render_exr(&preset, &["--time", "1", "--keys", "t=0.5:down:39,t=0.6:up:39"]);
    assert_eq!(picture.texel(0, 0)[..2], [0.0, 1.0], "up again, toggled");
    let keyboard = dir.path().join("keyboard.exr");
    let output = common::binary()
        .args(["render", preset.to_str().expect("utf-8"), "--pass", "keys", "-o", keyboard.to_str().expect("utf-8")])
        .args(["--keys", "t=0:down:Right"])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let texture = shaderlab::image_file::read_image(&keyboard).expect("reads");
    assert_eq!((texture.width, texture.height), (256, 3), "the site's size, whatever the preset's");
    assert_eq!(texture.texel(39, 2), [1.0, 0.0, 0.0, 1.0], "down, in the last row");
    assert_eq!(texture.texel(39, 1), [1.0, 0.0, 0.0, 1.0], "pressed on its frame");
    assert_eq!(texture.texel(40, 2), [0.0, 0.0, 0.0, 1.0]);
}

#[test]
fn a_wrong_key_script_is_an_error_naming_its_file_and_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = keys_preset(dir.path());
    let file = dir.path().join("keys.txt");
    std::fs::write(&file, "t=0.1:down:32\nt=0.2:sideways:32\n").expect("writes");
    let output = common::binary()
        .arg("render")
        .arg(&preset)
        .args(["-o", dir.path().join("out.exr").to_str().expect("utf-8"), "--keys"])
        .arg(&file)
        .output()
        .expect("runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success());
    assert!(stderr.contains(&format!("{}:2:", file.display())) && stderr.contains("neither down nor up"), "{stderr}");
    assert!(!stderr.contains("panicked"), "{stderr}");
    let preset_text =
        r#"Preset(version: 1, name: "k", passes: [(name: "keys", keyboard: true, inputs: ["keys"])], output: "keys")"#;
    std::fs::write(dir.path().join("bad.ron"), preset_text).expect("writes");
    let output = common::binary().arg("check").arg(dir.path().join("bad.ron")).output().expect("runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(!output.status.success() && stderr.contains("keyboard pass reads no inputs"), "{stderr}");
}

#[test]
fn import_gives_a_jsons_keyboard_channel_the_keyboard_pass() {
    let dir = tempfile::tempdir().expect("temp dir");
    let json = serde_json::json!({"Shader": {"info": {"name": "keys"}, "renderpass": [{
        "name": "Image", "type": "image",
        "code": READ_KEYS,
        "inputs": [{"channel": 0, "type": "keyboard", "id": "k", "filepath": "/presets/tex00.jpg",
                    "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true"}}],
        "outputs": [{"id": "o", "channel": 0}]}]}});
    let (stderr, imported, preset) = super::imported(dir.path(), &json);
    assert!(!stderr.contains("keyboard"), "no warning about the keyboard");
    let reader = preset.pass("image").expect("the image pass");
    let keyboard = preset.pass(&reader.inputs[0]).expect("its channel's pass");
    assert!(keyboard.keyboard, "{keyboard:?}");
    let picture = common::render_exr(&imported.join("preset.ron"), &["--size", "4x1", "--keys", "t=0:down:37"]);
    assert_eq!(picture.texel(1, 0)[..3], [1.0, 1.0, 1.0], "the left arrow, through the import");
}

#[test]
fn the_viewport_hands_the_keys_to_the_shader_once_clicked_and_escape_takes_them_back() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = keys_preset(dir.path());
    let mut harness = editor(&preset);
    let rect = harness.state().panels.viewport.picture_rect.expect("the picture is shown");
    let key_texel = |harness: &mut egui_kittest::Harness<'_, shaderlab::app::EditorApp>| {
        harness.run_steps(3);
        harness.state_mut().workbench.texel("image", 1, 0).expect("the image's texel")
    };
    harness.key_down(egui::Key::ArrowLeft);
    assert_eq!(key_texel(&mut harness)[0], 0.0, "before a click the keys are the editor's");
    harness.key_up(egui::Key::ArrowLeft);

    harness.drag_at(rect.center());
    harness.drop_at(rect.center());
    harness.run_steps(2);
    assert!(harness.state().panels.viewport.keys.held(&harness.ctx), "the click gave the picture the keys");
    let playing = harness.state().playing;
    harness.key_down(egui::Key::ArrowLeft);
    let down = key_texel(&mut harness);
    assert_eq!(down[0], 1.0, "the left arrow is down: {down:?}");
    assert_eq!(down[1], 1.0, "pressed, in the frame that shows it: {down:?}");
    assert_eq!(down[2], 1.0, "and toggled: {down:?}");
    harness.state_mut().send(shaderlab::app::EditorCommand::Step);
    let next = key_texel(&mut harness);
    assert_eq!(next[..3], [1.0, 0.0, 1.0], "the next frame: still down, no longer pressed");
    harness.key_down(egui::Key::Space);
    harness.key_up(egui::Key::Space);
    harness.run_steps(2);
    assert_eq!(harness.state().playing, playing, "Space went to the shader, not to play and pause");

    harness.key_down(egui::Key::Escape);
    harness.run_steps(2);
    assert!(!harness.state().panels.viewport.keys.held(&harness.ctx), "Escape took the keys back");
    assert_eq!(key_texel(&mut harness)[0], 0.0, "and the key still down went up");
}
