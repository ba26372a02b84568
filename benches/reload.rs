//! The time from saving a shader to its new frame being rendered, as an
//! author feels it: 50 saves of the scene shader of a 1280×720 Phong preset
//! (everything reruns) and of the combine shader of the Gaussian bloom (only
//! combine reruns), each split into the file watcher (notify and the 20 ms
//! debounce), naga (parse and validate), pipeline creation, and the render.
//!
//! Run: `cargo bench --bench reload`. Prints the median and the worst.
#![allow(clippy::unwrap_used, clippy::expect_used)] // A test fails by panicking.

use std::path::Path;
use std::time::{Duration, Instant};

use shaderlab::document::Document;
use shaderlab::gpu::GpuContext;
use shaderlab::graph::RenderRequest;
use shaderlab::preset::parse_preset;
use shaderlab::reload::{DEBOUNCE, ShaderWatcher};
use shaderlab::shader::{ComposedShader, ShaderSource, validate};

const SAVES: usize = 50;

struct Split {
    watcher: f64,
    naga: f64,
    pipeline: f64,
    render: f64,
}

impl Split {
    fn total(&self) -> f64 {
        self.watcher + self.naga + self.pipeline + self.render
    }
}

fn ms(duration: Duration) -> f64 {
    duration.as_secs_f64() * 1e3
}

fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn worst(values: &[f64]) -> f64 {
    values.iter().copied().fold(0.0, f64::max)
}

fn measure(gpu: &GpuContext, label: &str, preset_text: &str, shader: &str, pass: &str, edit: &str) {
    let dir = tempfile::tempdir().expect("a temporary folder");
    let source = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders").join(shader))
        .expect("the shader");
    assert!(source.contains(edit), "{shader} no longer contains {edit:?}");
    let path = dir.path().join(shader);
    std::fs::write(&path, &source).expect("write");
    let preset = parse_preset(preset_text, Path::new("bench.ron")).expect("the preset");
    let mut document = Document::new(preset.clone());
    let mut renderer = document.build(gpu, dir.path(), &RenderRequest::default()).expect("builds");
    renderer.render(gpu).expect("renders");
    let watcher = ShaderWatcher::new([path.clone()], DEBOUNCE).expect("watches");

    let mut splits = Vec::with_capacity(SAVES);
    for save in 0..SAVES {
        // Each save really changes the code, as an author's would.
        let text = source.replace(edit, &format!("{edit} * {}.0 / {}.0", 100 + save, 100 + save));
        let saved = Instant::now();
        std::fs::write(&path, &text).expect("save");
        let changes = watcher.wait(Duration::from_secs(10)).expect("watches");
        assert!(!changes.is_empty(), "the save was not seen");
        let seen = Instant::now();
        let saved_source = ShaderSource { path: Some(path.clone()), ..ShaderSource::new(shader, text) };
        validate(&ComposedShader::compose(&saved_source).expect("composes")).expect("valid");
        let validated = Instant::now();
        document.reload_pass(&mut renderer, gpu, pass).expect("reloads");
        let reloaded = Instant::now();
        renderer.render(gpu).expect("renders");
        let rendered = Instant::now();
        // reload_pass validates again before building the pipeline: take that out of its share.
        let naga = ms(validated - seen);
        splits.push(Split {
            watcher: ms(seen - saved),
            naga,
            pipeline: (ms(reloaded - validated) - naga).max(0.0),
            render: ms(rendered - reloaded),
        });
    }
    let column = |f: fn(&Split) -> f64| splits.iter().map(f).collect::<Vec<f64>>();
    println!("{label} ({SAVES} saves, {}):", gpu.adapter_name());
    for (name, values) in [
        ("save to frame", column(Split::total)),
        ("watcher + debounce", column(|s| s.watcher)),
        ("naga", column(|s| s.naga)),
        ("pipeline", column(|s| s.pipeline)),
        ("render", column(|s| s.render)),
    ] {
        println!("  {name:<20} median {:>8.2} ms   worst {:>8.2} ms", median(values.clone()), worst(&values));
    }
}

fn main() {
    let gpu = GpuContext::new_headless().expect("a GPU adapter");
    measure(
        &gpu,
        "phong.wgsl in a 1280×720 Phong preset (the whole frame reruns)",
        r#"Preset(version: 1, name: "bench", size: (1280, 720), passes: [(name: "original", scene: "phong.wgsl")], output: "original")"#,
        "phong.wgsl",
        "original",
        "phong_lighting(normal, to_eye)",
    );
    let bloom = std::fs::read_to_string(Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/bloom-gaussian.ron"))
        .expect("bloom-gaussian.ron");
    measure(
        &gpu,
        "combine.wgsl in bloom-gaussian.ron at 1280×720 (the node's final pass alone reruns)",
        &bloom,
        "combine.wgsl",
        "bloom",
        "params.intensity",
    );
}
