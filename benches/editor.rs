//! The editor's frame times, measured on the real app through egui_kittest's
//! wgpu renderer at a 1600×1000 window (each UI frame drawn and read back,
//! so it waits for the GPU work queued before it, as a presented frame does):
//!
//! - `bloom.ron` at 1280×720: how long a camera change takes to reach the
//!   screen (every pass reruns and the views redraw), median and worst of
//!   10, the UI frames' times with nothing to render, and the passes run
//!   over 100 idle UI frames;
//! - `bloom-gaussian.ron` (about a second of GPU per frame here): a camera
//!   drag across the viewport, the UI frames' times while the chain renders
//!   in the background, the frames it finished, and its final picture
//!   against a fresh render; then the same drag with every frame recorded
//!   whole, as the editor did before frames were spread over UI frames.
//!
//! Run: `cargo bench --bench editor`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // A bench fails by panicking.

use std::path::Path;
use std::time::Instant;

use egui_kittest::Harness;
use egui_kittest::kittest::Queryable;
use shaderlab::app::{EditorApp, wgpu_configuration};
use shaderlab::graph::RenderRequest;

fn editor(preset: &str) -> Harness<'static, EditorApp> {
    let preset = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets").join(preset);
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .wgpu_setup(wgpu_configuration().wgpu_setup)
        .with_accessibility_check(false)
        .build_eframe(move |cc| EditorApp::new(cc, &preset, None).expect("the editor opens"));
    settle(&mut harness);
    harness
}

/// Milliseconds of one UI frame as a window has it: the app's update
/// (recording and waiting for its share of the chain), then egui drawn.
#[derive(Clone, Copy)]
struct UiFrame {
    update: f64,
    paint: f64,
}

impl UiFrame {
    fn total(self) -> f64 {
        self.update + self.paint
    }
}

fn ui_frame(harness: &mut Harness<'_, EditorApp>) -> UiFrame {
    let started = Instant::now();
    harness.step();
    let update = started.elapsed().as_secs_f64() * 1e3;
    let started = Instant::now();
    harness.render().expect("the UI renders");
    UiFrame { update, paint: started.elapsed().as_secs_f64() * 1e3 }
}

/// "median M ms (update U, paint P), worst W ms" of `frames`.
fn describe(frames: &[UiFrame]) -> String {
    let (median, worst) = median_and_worst(frames.iter().map(|f| f.total()).collect());
    let (update, _) = median_and_worst(frames.iter().map(|f| f.update).collect());
    let (paint, _) = median_and_worst(frames.iter().map(|f| f.paint).collect());
    format!("median {median:.1} ms (update {update:.1}, paint {paint:.1}), worst {worst:.1} ms")
}

/// UI frames until no frame is under way and nothing is left to render; returns how many.
fn settle(harness: &mut Harness<'_, EditorApp>) -> usize {
    let mut frames = 0;
    while frames < 2 || harness.state().workbench.renderer().is_some_and(|renderer| renderer.needs_frame()) {
        ui_frame(harness);
        frames += 1;
    }
    frames
}

fn median_and_worst(mut times: Vec<f64>) -> (f64, f64) {
    times.sort_by(f64::total_cmp);
    (times[times.len() / 2], times[times.len() - 1])
}

fn camera_change_on_the_default() {
    let mut harness = editor("bloom.ron");
    println!("editor on bloom.ron at 1280×720 ({})", harness.state().workbench.gpu.adapter_name());
    let mut latencies = Vec::new();
    let mut ui_frames = Vec::new();
    for frame in 0..10 {
        let mut scene = harness.state().workbench.preset().scene.clone();
        scene.camera.yaw += 5.0 + frame as f32;
        harness.state_mut().workbench.set_scene(scene);
        let started = Instant::now();
        let generation = harness.state().workbench.generation;
        // The UI frame that ends the frame redraws the views with it.
        while harness.state().workbench.generation == generation {
            ui_frames.push(ui_frame(&mut harness));
        }
        latencies.push(started.elapsed().as_secs_f64() * 1e3);
    }
    let (median, worst) = median_and_worst(latencies);
    println!("  a camera change on screen after: median {median:.1} ms, worst {worst:.1} ms");
    println!("  UI frames meanwhile: {}", describe(&ui_frames));
    let idle: Vec<UiFrame> = (0..10).map(|_| ui_frame(&mut harness)).collect();
    println!("  UI frames with nothing to render: {}", describe(&idle));

    let generation = harness.state().workbench.generation;
    let started = Instant::now();
    harness.run_steps(100);
    let idle = started.elapsed().as_secs_f64();
    let ran = harness.state().workbench.generation - generation;
    println!(
        "  idle: {ran} frames with passes in 100 UI frames ({:.2} ms per UI frame without work)",
        idle * 1e3 / 100.0
    );
}

/// Drags the camera across the viewport for `steps` UI frames; returns
/// each UI frame's milliseconds and how many of them had a frame under way.
fn drag_camera(harness: &mut Harness<'_, EditorApp>, steps: usize) -> (Vec<UiFrame>, usize) {
    let centre = harness.get_by_label("viewport showing bloom").rect().center();
    harness.hover_at(centre);
    ui_frame(harness);
    harness.drag_at(centre);
    let mut times = Vec::new();
    let mut under_way = 0;
    for step in 1..=steps {
        harness.hover_at(centre + egui::vec2(6.0 * step as f32, 0.0));
        times.push(ui_frame(harness));
        under_way += usize::from(harness.state().workbench.renderer().is_some_and(|r| r.frame_progress().is_some()));
    }
    harness.drop_at(centre + egui::vec2(6.0 * steps as f32, 0.0));
    (times, under_way)
}

fn drag_on_a_heavy_chain(budget: Option<f64>) {
    let mut harness = editor("bloom-gaussian.ron");
    harness.state_mut().workbench.pacing.floor_ms = budget;
    let steps = 40;
    let generation = harness.state().workbench.generation;
    let started = Instant::now();
    let (times, under_way) = drag_camera(&mut harness, steps);
    let dragging = started.elapsed().as_secs_f64();
    let finished_while_dragging = harness.state().workbench.generation - generation;
    let after = settle(&mut harness);
    match budget {
        Some(budget) => println!(
            "editor on bloom-gaussian.ron at 1280×720, frames spread over UI frames (at least {budget} ms of GPU each):"
        ),
        None => println!("the same, every frame recorded whole (the editor before):"),
    }
    println!(
        "  a {steps}-frame camera drag: UI frames {} ({dragging:.1} s in all); a frame under way in {under_way}; \
         {finished_while_dragging} frames finished, then {after} UI frames to the last",
        describe(&times)
    );

    let workbench = &mut harness.state_mut().workbench;
    let shown = workbench.texture_data("bloom").cloned().expect("the output");
    let request = RenderRequest { outputs: vec!["bloom".to_string()], ..Default::default() };
    let mut fresh = workbench.document().build(&workbench.gpu, &workbench.base_dir, &request).expect("builds");
    fresh.render(&workbench.gpu).expect("renders");
    let expected = fresh.read(&workbench.gpu, "bloom").expect("reads");
    let differing =
        shown.texels.iter().zip(&expected.texels).filter(|(a, b)| a.map(f32::to_bits) != b.map(f32::to_bits)).count();
    println!("  the final picture against a fresh render of the dragged camera: {differing} values differ");
}

fn main() {
    camera_change_on_the_default();
    drag_on_a_heavy_chain(Some(shaderlab::app::FRAME_BUDGET_MS));
    drag_on_a_heavy_chain(None);
}
