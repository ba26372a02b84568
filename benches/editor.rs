//! The editor's frame time at a 1280×720 viewport with `bloom.ron`, and its
//! idle cost, measured on the real app through egui_kittest's wgpu renderer:
//! the median and worst of 10 frames after a camera change (every pass
//! reruns, then the views redraw), and the passes run over 100 frames with
//! nothing changing.
//!
//! Run: `cargo bench --bench editor`.
#![allow(clippy::unwrap_used, clippy::expect_used)] // A test fails by panicking.

use std::path::Path;
use std::time::Instant;

use egui_kittest::Harness;
use shaderlab::app::{EditorApp, wgpu_configuration};

fn main() {
    let preset = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/bloom.ron");
    let mut harness = Harness::builder()
        .with_size(egui::vec2(1600.0, 1000.0))
        .wgpu_setup(wgpu_configuration().wgpu_setup)
        .with_accessibility_check(false)
        .build_eframe(move |cc| EditorApp::new(cc, &preset, None).expect("the editor opens"));
    harness.run_steps(4);
    println!("editor on bloom.ron at 1280×720 ({})", harness.state().workbench.gpu.adapter_name());

    let mut frames = Vec::new();
    for frame in 0..10 {
        let mut scene = harness.state().workbench.preset().scene.clone();
        scene.camera.yaw += 5.0 + frame as f32;
        harness.state_mut().workbench.set_scene(scene);
        let started = Instant::now();
        harness.step();
        frames.push(started.elapsed().as_secs_f64() * 1e3);
    }
    frames.sort_by(f64::total_cmp);
    println!(
        "  frame after a camera change: median {:.1} ms, worst {:.1} ms",
        frames[frames.len() / 2],
        frames[frames.len() - 1]
    );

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
