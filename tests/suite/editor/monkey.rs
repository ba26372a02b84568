//! The monkey: a seeded stream of random pointer and key events — moves,
//! clicks, drags, wheel, keys, shortcuts, typed text — over every panel of
//! the real editor on the real (software) adapter, on two presets. Nothing
//! may panic, nothing may be logged but the refusals an edit can get (and
//! the errors of shaders it typed into and saved, in its own copies), and
//! what is alive on the GPU must stay flat: counted with the editor put back
//! in the same state at the start, every quarter and at the end.
//!
//! Left out, because they open a native dialog (which blocks without a
//! desktop) or would make the run too slow on a CPU adapter: the Open,
//! Save as and Export buttons and shortcuts, the OBJ picker, a pass's
//! export, opening a log line in an external editor, and sizes above
//! 256×256. `SHADERLAB_MONKEY_SEED` replays (or explores) another seed;
//! `SHADERLAB_MONKEY_EVENTS` changes the length.

use std::path::{Path, PathBuf};

use egui::{Event, Key, Modifiers, PointerButton, Pos2};
use egui_kittest::Harness;
use egui_kittest::kittest::NodeT;
use shaderlab::app::{EditorApp, Inspector, Level};
use shaderlab::bench::LiveCounts;

use crate::common;
use crate::editor::editor_harness;

/// Events per preset.
const EVENTS: usize = 10_000;

/// How often the editor is put back in its first state and counted.
const CHECKPOINTS: usize = 4;

/// At most this many events reach one frame (each frame gets 1 … this many).
const EVENTS_PER_FRAME: usize = 5;

/// The window the harness gives the editor, in points (`editor_harness`'s).
const WINDOW: (f32, f32) = (1280.0, 860.0);

/// Labels of the widgets that open a native dialog or another program.
const EXCLUDED: [&str; 8] =
    ["Open…", "Save as…", "Export…", "From Shadertoy…", "Record…", "OBJ file…", "export", "open"];

/// SplitMix64: small, seedable, the same on every machine.
struct Random(u64);

impl Random {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    fn below(&mut self, n: usize) -> usize {
        (self.next() % n as u64) as usize
    }

    fn unit(&mut self) -> f32 {
        (self.next() >> 40) as f32 / (1u64 << 24) as f32
    }

    fn pick<T: Copy>(&mut self, items: &[T]) -> T {
        items[self.below(items.len())]
    }
}

fn env_or<T: std::str::FromStr>(name: &str, default: T) -> T {
    std::env::var(name).ok().and_then(|value| value.parse().ok()).unwrap_or(default)
}

/// True where a press at `pos` would land on a widget the monkey leaves alone.
fn excluded_at(harness: &Harness<'_, EditorApp>, pos: Pos2) -> bool {
    let project = env!("CARGO_MANIFEST_DIR");
    harness.root().children_recursive().any(|node| {
        let label = node.accesskit_node().label().unwrap_or_default();
        // The project's own files (the engine's shader modules in the code
        // panel's file list) are not the monkey's to edit.
        let projects_file = label.starts_with(project);
        let too_large = label
            .split_once('×')
            .and_then(|(w, h)| Some(w.trim().parse::<u32>().ok()? * h.trim().parse::<u32>().ok()?))
            .is_some_and(|texels| texels > 256 * 256);
        (EXCLUDED.contains(&label.as_str()) || too_large || projects_file)
            && node.accesskit_node().bounding_box().is_some()
            && node.rect().expand(2.0).contains(pos)
    })
}

fn key(key: Key, pressed: bool, modifiers: Modifiers) -> Event {
    Event::Key { key, physical_key: None, pressed, repeat: false, modifiers }
}

/// One random event (a key combination is a few), for the next frame.
fn act(harness: &Harness<'_, EditorApp>, random: &mut Random, pointer: &mut Pos2) -> Vec<Event> {
    const KEYS: [Key; 24] = [
        Key::Tab,
        Key::Enter,
        Key::Escape,
        Key::ArrowLeft,
        Key::ArrowRight,
        Key::ArrowUp,
        Key::ArrowDown,
        Key::Space,
        Key::Backspace,
        Key::Delete,
        Key::Home,
        Key::End,
        Key::PageUp,
        Key::F1,
        Key::F5,
        Key::I,
        Key::B,
        Key::A,
        Key::Num1,
        Key::Num2,
        Key::Num3,
        Key::Num5,
        Key::Num9,
        Key::Minus,
    ];
    const TEXT: [&str; 8] = ["a", "x", "0", "0.5", "-", "1e9", "_", " "];
    let roll = random.below(100);
    match roll {
        0..35 => {
            // Mostly near the last position (drags), sometimes anywhere.
            *pointer = if random.below(4) == 0 {
                Pos2::new(random.unit() * WINDOW.0, random.unit() * WINDOW.1)
            } else {
                Pos2::new(
                    (pointer.x + (random.unit() - 0.5) * 80.0).clamp(0.0, WINDOW.0 - 1.0),
                    (pointer.y + (random.unit() - 0.5) * 80.0).clamp(0.0, WINDOW.1 - 1.0),
                )
            };
            vec![Event::PointerMoved(*pointer)]
        }
        35..58 => {
            let pressed = roll < 47;
            if pressed && excluded_at(harness, *pointer) {
                return Vec::new();
            }
            let button = if random.below(8) == 0 { PointerButton::Secondary } else { PointerButton::Primary };
            let modifiers = if random.below(10) == 0 { Modifiers::SHIFT } else { Modifiers::NONE };
            vec![Event::PointerButton { pos: *pointer, button, pressed, modifiers }]
        }
        58..65 => vec![Event::MouseWheel {
            unit: egui::MouseWheelUnit::Line,
            delta: egui::vec2(0.0, (random.unit() - 0.5) * 6.0),
            phase: egui::TouchPhase::Move,
            source: egui::MouseWheelSource::Unknown,
            modifiers: Modifiers::NONE,
        }],
        65..88 => {
            let pressed = random.pick(&KEYS);
            vec![key(pressed, true, Modifiers::NONE), key(pressed, false, Modifiers::NONE)]
        }
        88..94 => {
            let (modifiers, pressed) = random.pick(&[
                (Modifiers::COMMAND, Key::Z),
                (Modifiers::COMMAND | Modifiers::SHIFT, Key::Z),
                (Modifiers::COMMAND, Key::Y),
                (Modifiers::COMMAND, Key::S),
            ]);
            vec![
                Event::ModifiersChanged(modifiers),
                key(pressed, true, modifiers),
                key(pressed, false, modifiers),
                Event::ModifiersChanged(Modifiers::NONE),
            ]
        }
        _ => vec![Event::Text(random.pick(&TEXT).to_string())],
    }
}

/// Up to `EVENTS_PER_FRAME` events into the next frame, as a window system
/// delivers them; returns how many.
fn frame_of_events(harness: &mut Harness<'_, EditorApp>, random: &mut Random, pointer: &mut Pos2) -> usize {
    let wanted = 1 + random.below(EVENTS_PER_FRAME);
    let mut events = Vec::new();
    while events.len() < wanted {
        events.extend(act(harness, random, pointer));
    }
    let count = events.len();
    harness.input_mut().events.extend(events);
    harness.run_steps(1);
    count
}

/// The project's shaders (not its engine modules) copied to `dir/shaders`,
/// where the preset there finds them first: what the monkey types into the
/// code panel and saves lands there.
fn copy_shaders(dir: &Path) {
    let folder = dir.join("shaders");
    std::fs::create_dir_all(&folder).expect("folder");
    for entry in std::fs::read_dir(common::project("shaders")).expect("the project's shaders").flatten() {
        if entry.path().extension().is_some_and(|extension| extension == "wgsl") {
            std::fs::copy(entry.path(), folder.join(entry.file_name())).expect("copies");
        }
    }
}

/// Puts the editor back on the preset at `pristine` with its shaders as
/// they first were, panels as they first were, and counts what is alive
/// once it has settled.
fn settle(harness: &mut Harness<'_, EditorApp>, pristine: &Path) -> LiveCounts {
    harness.event(Event::PointerGone);
    for button in [PointerButton::Primary, PointerButton::Secondary] {
        harness.event(Event::PointerButton { pos: Pos2::ZERO, button, pressed: false, modifiers: Modifiers::NONE });
    }
    harness.run_steps(1);
    copy_shaders(pristine.parent().and_then(Path::parent).expect("the pristine copy's folder"));
    let app = harness.state_mut();
    app.workbench.load(pristine);
    app.panels.code = Default::default();
    app.panels.inspector = Inspector::default();
    app.panels.viewport = Default::default();
    app.panels.pass_list = Default::default();
    app.playing = false;
    app.help_open = false;
    app.reset_layout();
    harness.run_steps(6);
    // What the last frames submitted is retired (and wgpu's staging freed) before counting.
    harness.state().workbench.gpu.wait_idle().expect("the device is alive");
    LiveCounts::now(&harness.state().workbench.gpu)
}

/// The bundled preset `name` at 48×32 in `dir`, and a pristine copy of it.
fn small_copy(dir: &Path, name: &str) -> (PathBuf, PathBuf) {
    let text = std::fs::read_to_string(common::project(&format!("presets/{name}")))
        .expect("reads")
        .replace("size: (1280, 720)", "size: (48, 32)");
    copy_shaders(dir);
    let (edited, pristine) = (dir.join(name), dir.join("pristine").join(name));
    std::fs::create_dir_all(dir.join("pristine")).expect("folder");
    std::fs::write(&edited, &text).expect("writes");
    std::fs::write(&pristine, &text).expect("writes");
    (edited, pristine)
}

fn monkey(preset: &str) {
    let seed = env_or("SHADERLAB_MONKEY_SEED", 0x5EED_u64 + preset.len() as u64);
    let events = env_or("SHADERLAB_MONKEY_EVENTS", EVENTS);
    println!("monkey on {preset}: seed {seed} (SHADERLAB_MONKEY_SEED={seed} replays it), {events} events");
    let dir = tempfile::tempdir().expect("temp dir");
    let (path, pristine) = small_copy(dir.path(), preset);
    let mut harness = editor_harness()
        // egui's own colour picker labels a button "📋", a glyph its bundled fonts lack: tofu, not a panic.
        .allow_missing_glyphs()
        .build_eframe(move |cc| EditorApp::new(cc, &path, None).expect("the editor opens"));
    harness.run_steps(4);
    let mut random = Random(seed);
    let mut pointer = Pos2::new(WINDOW.0 / 2.0, WINDOW.1 / 2.0);

    let mut counts = vec![settle(&mut harness, &pristine)];
    let mut sent = 0;
    for checkpoint in 1..=CHECKPOINTS {
        while sent < checkpoint * events / CHECKPOINTS {
            sent += frame_of_events(&mut harness, &mut random, &mut pointer);
        }
        counts.push(settle(&mut harness, &pristine));
        println!("after {sent} events: {:?}", counts[checkpoint]);
    }

    let unexpected: Vec<String> = harness
        .state()
        .workbench
        .log
        .iter()
        .filter(|entry| entry.level != Level::Info && !entry.text.contains(" refused: "))
        // What it typed into a shader and saved may not compile: located, in its own copies.
        .filter(|entry| !entry.location.as_ref().is_some_and(|(path, ..)| path.starts_with(dir.path())))
        .map(|entry| entry.text.clone())
        .collect();
    assert!(unexpected.is_empty(), "seed {seed}: logged beyond refusals:\n{}", unexpected.join("\n"));
    // In the same state, what is alive varies by a buffer or two with what was
    // in flight (a zero probe, a readback); a leak grows with the events, past
    // everything counted before.
    let (end, earlier) = counts.split_last().expect("counted");
    let grew: Vec<String> = end
        .objects()
        .iter()
        .enumerate()
        .filter_map(|(index, &(name, last))| {
            let most = earlier.iter().map(|counts| counts.objects()[index].1).max().unwrap_or(last);
            (last > most).then(|| format!("{name}: at most {most} before, {last} at the end"))
        })
        .collect();
    assert!(grew.is_empty(), "seed {seed}: live objects grew: {}", grew.join(", "));
}

#[test]
fn the_monkey_finds_nothing_on_the_default_bloom() {
    monkey("bloom.ron");
}

#[test]
fn the_monkey_finds_nothing_on_the_toon_bloom() {
    monkey("toon-bloom.ron");
}
