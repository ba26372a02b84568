//! Hot reload with real files in a temporary folder and real notify, through
//! `shaderlab watch` as an author would run it beside their own editor.

use crate::common;

use std::io::{BufRead, BufReader};
use std::path::{Path, PathBuf};
use std::process::{Child, Stdio};
use std::sync::mpsc::{Receiver, channel};
use std::time::Duration;

use shaderlab::document::Document;
use shaderlab::graph::RenderRequest;
use shaderlab::image_file::read_image;
use shaderlab::shader::ParamValue;

/// The line of phong.wgsl that produces the colour; each test edit replaces it.
const COLOUR_LINE: &str = "    return vec4<f32>(phong_lighting(normal, to_eye), 1.0);";

struct Session {
    dir: tempfile::TempDir,
    child: Child,
    lines: Receiver<serde_json::Value>,
}

impl Session {
    fn start() -> Self {
        let dir = tempfile::tempdir().expect("temp dir");
        std::fs::create_dir(dir.path().join("shaders")).expect("folder");
        std::fs::copy(common::project("shaders/phong.wgsl"), dir.path().join("shaders/phong.wgsl")).expect("copy");
        std::fs::write(
            dir.path().join("preset.ron"),
            r#"Preset(version: 1, name: "reload", size: (32, 32), scene: (model: "sphere:16"),
                passes: [(name: "original", scene: "shaders/phong.wgsl")], output: "original")"#,
        )
        .expect("preset");
        let mut child = common::binary()
            .args(["watch", "preset.ron", "-o", "out.exr"])
            .current_dir(dir.path())
            .stdout(Stdio::piped())
            .stderr(Stdio::inherit())
            .spawn()
            .expect("watch starts");
        let stdout = child.stdout.take().expect("stdout");
        let (sender, lines) = channel();
        std::thread::spawn(move || {
            for line in BufReader::new(stdout).lines().map_while(Result::ok) {
                let value = serde_json::from_str(&line).unwrap_or_else(|_| panic!("not JSON: {line}"));
                if sender.send(value).is_err() {
                    break;
                }
            }
        });
        let session = Self { dir, child, lines };
        assert_eq!(session.next()["event"], "rendered");
        session
    }

    fn shader(&self) -> PathBuf {
        self.dir.path().join("shaders/phong.wgsl")
    }

    fn output(&self) -> PathBuf {
        self.dir.path().join("out.exr")
    }

    fn next(&self) -> serde_json::Value {
        self.lines.recv_timeout(Duration::from_secs(30)).expect("an event within 30 s")
    }

    /// Events until the next `rendered` (or `error`), inclusive.
    fn until_settled(&self) -> Vec<serde_json::Value> {
        let mut events = Vec::new();
        loop {
            let event = self.next();
            let done = event["event"] == "rendered" || event["event"] == "error";
            events.push(event);
            if done {
                return events;
            }
        }
    }

    fn centre(&self) -> [f32; 4] {
        read_image(&self.output()).expect("the output").texel(16, 16)
    }
}

impl Drop for Session {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

fn phong_with(colour_line: &str) -> String {
    let original = std::fs::read_to_string(common::project("shaders/phong.wgsl")).expect("reads");
    assert!(original.contains(COLOUR_LINE), "phong.wgsl changed: update COLOUR_LINE");
    original.replace(COLOUR_LINE, colour_line)
}

fn line_of(text: &str, needle: &str) -> u64 {
    text.lines().position(|line| line.contains(needle)).expect("the line") as u64 + 1
}

fn save_by_rename(path: &Path, text: &str) {
    let temporary = path.with_extension("wgsl~");
    std::fs::write(&temporary, text).expect("write");
    std::fs::rename(&temporary, path).expect("rename over");
}

#[test]
fn watch_reloads_keeps_the_last_good_picture_and_survives_deletion_and_bursts() {
    let session = Session::start();
    let good = std::fs::read(session.output()).expect("the first output");

    // A broken save: the error names its line, the output is untouched.
    let broken = phong_with("    return vec4<f32>(1.0, 0.0, 0.0 1.0);");
    std::fs::write(session.shader(), &broken).expect("write");
    let events = session.until_settled();
    let error = events.last().expect("an event");
    assert_eq!(error["event"], "error", "{events:?}");
    assert_eq!(error["line"].as_u64(), Some(line_of(&broken, "0.0 1.0")), "{error}");
    assert!(error["path"].as_str().is_some_and(|p| p.ends_with("phong.wgsl")), "{error}");
    assert_eq!(std::fs::read(session.output()).expect("reads"), good, "the last good picture stays");

    // Fixed: reloaded and rendered.
    std::fs::write(session.shader(), phong_with("    return vec4<f32>(1.0, 0.0, 0.0, 1.0);")).expect("write");
    let events = session.until_settled();
    assert!(events.iter().any(|e| e["event"] == "reloaded" && e["pass"] == "original"), "{events:?}");
    assert_eq!(session.centre(), [1.0, 0.0, 0.0, 1.0]);

    // Saved the way editors do: a new file renamed over the old one.
    save_by_rename(&session.shader(), &phong_with("    return vec4<f32>(0.0, 1.0, 0.0, 1.0);"));
    session.until_settled();
    assert_eq!(session.centre(), [0.0, 1.0, 0.0, 1.0]);

    // Deleted: reported, the picture stays; recreated: recovered.
    std::fs::remove_file(session.shader()).expect("delete");
    let events = session.until_settled();
    assert!(
        events
            .last()
            .is_some_and(|e| e["event"] == "error" && e["message"].as_str().is_some_and(|m| m.contains("deleted"))),
        "{events:?}"
    );
    assert_eq!(session.centre(), [0.0, 1.0, 0.0, 1.0]);
    std::fs::write(session.shader(), phong_with("    return vec4<f32>(0.0, 0.0, 1.0, 1.0);")).expect("write");
    session.until_settled();
    assert_eq!(session.centre(), [0.0, 0.0, 1.0, 1.0]);

    // A burst of 100 saves: no crash, and the picture ends as the last save.
    for round in 0..100 {
        std::fs::write(
            session.shader(),
            phong_with(&format!("    return vec4<f32>({}.0 / 128.0, 0.0, 0.0, 1.0);", round + 1)),
        )
        .expect("write");
    }
    // Quiet for 3 s: the last burst has been handled.
    while let Ok(event) = session.lines.recv_timeout(Duration::from_secs(3)) {
        assert_ne!(event["event"], "error", "{event}");
    }
    assert_eq!(session.centre(), [100.0 / 128.0, 0.0, 0.0, 1.0]);
}

/// Saves `text` the way editors that write in place do: the file truncated,
/// then its text in four chunks with pauses between them, some longer than
/// the debounce, so the watcher sees the file empty or half-written.
fn save_in_place(path: &Path, text: &str, round: usize) {
    use std::io::Write;
    let mut file = std::fs::File::create(path).expect("truncates");
    let bytes = text.as_bytes();
    let chunk = bytes.len().div_ceil(4);
    for (index, part) in bytes.chunks(chunk).enumerate() {
        std::thread::sleep(Duration::from_millis(((round + index) % 4 * 12) as u64));
        file.write_all(part).expect("writes");
        file.flush().expect("flushes");
    }
}

#[test]
fn saves_caught_half_written_never_show_an_error_while_the_cores_are_busy() {
    let session = Session::start();
    let _load = common::BusyCores::start();
    let rounds = 100;
    for round in 0..rounds {
        let colour = format!("    return vec4<f32>({}.0 / 128.0, 0.0, 0.0, 1.0);", round + 1);
        save_in_place(&session.shader(), &phong_with(&colour), round);
        while let Ok(event) = session.lines.try_recv() {
            assert_ne!(event["event"], "error", "save {round} was reported half-written: {event}");
        }
    }
    // Quiet for 3 s: every held read has been tried again.
    while let Ok(event) = session.lines.recv_timeout(Duration::from_secs(3)) {
        assert_ne!(event["event"], "error", "{event}");
    }
    assert_eq!(session.centre(), [rounds as f32 / 128.0, 0.0, 0.0, 1.0], "the last save's picture");
}

#[test]
fn a_changed_params_struct_keeps_values_by_name() {
    let dir = tempfile::tempdir().expect("temp dir");
    let shader = dir.path().join("phong.wgsl");
    // phong.wgsl with its lighting module written into it, so the test edits one file's Params.
    let module = std::fs::read_to_string(common::project("shaders/lib/phong_lighting.wgsl")).expect("reads");
    let phong = std::fs::read_to_string(common::project("shaders/phong.wgsl")).expect("reads");
    assert!(phong.contains("#import shaderlab::phong_lighting"));
    std::fs::write(&shader, phong.replace("#import shaderlab::phong_lighting", &module)).expect("writes");
    let preset = shaderlab::preset::parse_preset(
        r#"Preset(version: 1, name: "p", size: (16, 16),
            passes: [(name: "original", scene: "phong.wgsl", params: {"ka": 0.5, "kd": 0.25, "ks": 0.3})], output: "original")"#,
        Path::new("p.ron"),
    )
    .expect("parses");
    let gpu = common::gpu();
    let mut document = Document::new(preset.clone());
    let mut renderer = document.build(&gpu, dir.path(), &RenderRequest::default()).expect("builds");
    renderer.render(&gpu).expect("renders");

    // ks becomes a vec2 (retyped), kd disappears (its use replaced), and a new member arrives.
    let text = std::fs::read_to_string(&shader)
        .expect("reads")
        .replace(
            "@range(0, 1) @default(0.6) @specialise(SPECULAR)\n    ks: f32,\n}",
            "@default(0.6, 0.6)\n    ks: vec2<f32>,\n    /// @default(0.75)\n    rim: f32,\n}",
        )
        .replace("params.ks *", "params.ks.x *")
        .replace("params.kd *", "params.rim *")
        .replace(
            "    /// Diffuse coefficient (the seed's Kd).\n    /// @range(0, 1) @default(0.8)\n    kd: f32,\n",
            "",
        );
    std::fs::write(&shader, text).expect("write");
    let warnings = document.reload_pass(&mut renderer, &gpu, "original").expect("reloads");
    assert_eq!(warnings.len(), 2, "{warnings:?}");
    assert!(warnings.iter().any(|w| w.contains("kd") && w.contains("gone")), "{warnings:?}");
    assert!(warnings.iter().any(|w| w.contains("ks") && w.contains("reset")), "{warnings:?}");
    let (layout, values) = renderer.params("original").expect("params");
    assert_eq!(values.get("ka"), Some(&ParamValue::Number(0.5)), "kept by name");
    assert!(!values.contains_key("kd") && !values.contains_key("ks"));
    assert_eq!(layout.get("rim").map(|p| p.default.clone()), Some(ParamValue::Number(0.75)));
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(report.passes[0].status, shaderlab::graph::PassStatus::Ran);

    // A broken save is refused and the last good pipeline stays.
    std::fs::write(&shader, "this is not WGSL").expect("write");
    assert!(document.reload_pass(&mut renderer, &gpu, "original").is_err());
    assert_eq!(renderer.params("original").expect("params").1.get("ka"), Some(&ParamValue::Number(0.5)));
    renderer.render(&gpu).expect("still renders");
}
