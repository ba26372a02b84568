//! Helpers the end-to-end tests share: the GPU, the project's folders, and
//! building a preset from the project as the command line would.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use shaderlab::document::Document;
use shaderlab::gpu::{GpuContext, TextureData};
use shaderlab::graph::RenderRequest;
use shaderlab::job::{Job, JobOptions};
use shaderlab::reference::Image64;

/// The real adapter: lavapipe on a machine without a GPU.
pub fn gpu() -> GpuContext {
    GpuContext::new_headless().expect("a GPU adapter (install mesa-vulkan-drivers on a machine without a GPU)")
}

/// A file of the project, by its path from the project's root.
pub fn project(path: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join(path)
}

/// The shared test models beside the checkout (`../shared/models`).
pub fn shared_models() -> PathBuf {
    project("../shared/models")
}

/// Says that a test of data outside the project found none and checked
/// nothing: a clone of the project alone has no `../shared`. Written to the
/// process's stderr itself, past the test harness's capture, so that the
/// run's output shows it.
pub fn skipped(test: &str, missing: &str) {
    use std::io::Write;
    let _ = writeln!(std::io::stderr(), "skipped: {test}: {missing} is not beside this checkout");
}

/// A bundled preset at `size`, with `settings` applied (`KEY=VALUE`).
pub fn preset(name: &str, size: (u32, u32), settings: &[&str], model: Option<&str>) -> Job {
    let options = JobOptions {
        size: Some(size),
        sets: settings.iter().map(|s| s.to_string()).collect(),
        model: model.map(str::to_string),
        ..Default::default()
    };
    Job::prepare(&project(&format!("presets/{name}")), &options).expect("the bundled preset loads")
}

/// The largest difference of the interpreter's colour from the texel, in
/// units of the texel's f16 rounding step (2⁻¹⁰ relative, 2⁻¹⁴ at least).
pub fn f16_steps(computed: &[f64], texel: [f32; 4]) -> f64 {
    computed
        .iter()
        .zip(texel)
        .map(|(c, t)| {
            let step = (f64::from(t.abs()) * 2f64.powi(-10)).max(2f64.powi(-14));
            (c - f64::from(t)).abs() / step
        })
        .fold(0.0, f64::max)
}

/// Inputs a filter can be interpreted on without a GPU: four textures of
/// `size` whose texel `i` (row-major) is `texel(i)`, linearly sampled, the
/// Frame and Params uniforms zero.
pub fn cpu_filter_inputs(size: (u32, u32), texel: impl Fn(usize) -> [f32; 4]) -> shaderlab::debug::PassInputs {
    let texels: Vec<[f32; 4]> = (0..(size.0 * size.1) as usize).map(texel).collect();
    shaderlab::debug::PassInputs {
        scene: None,
        canvas: false,
        compute: false,
        frame: vec![0; 512],
        params: vec![0; 256],
        textures: (0..4)
            .map(|_| shaderlab::debug::BoundTexture {
                width: size.0,
                height: size.1,
                depth: 1,
                texels: texels.clone(),
                linear: true,
                repeat: false,
                levels: 1,
                mipmap: false,
                shape: shaderlab::shader::ChannelDimension::D2,
            })
            .collect(),
        size,
    }
}

/// The shaderlab binary.
pub fn binary() -> std::process::Command {
    let mut command = std::process::Command::new(env!("CARGO_BIN_EXE_shaderlab"));
    command.current_dir(env!("CARGO_MANIFEST_DIR"));
    command
}

/// `shaderlab render PRESET -o PRESET.exr ARGS`, required to succeed, and its picture.
pub fn render_exr(preset: &Path, args: &[&str]) -> TextureData {
    let out = preset.with_extension("exr");
    let output = binary().arg("render").arg(preset).arg("-o").arg(&out).args(args).output().expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    shaderlab::image_file::read_image(&out).expect("reads")
}

/// `shaderlab check PRESET` and `shaderlab render PRESET -o DIR/out.png`, as each ended, by command.
pub fn check_and_render(preset: &Path, dir: &Path) -> [(&'static str, std::process::Output); 2] {
    ["check", "render"].map(|command| {
        let mut run = binary();
        run.arg(command).arg(preset);
        if command == "render" {
            run.arg("-o").arg(dir.join("out.png"));
        }
        (command, run.output().expect("runs"))
    })
}

/// `shaderlab import FILE -o DIR`, as it ended.
pub fn import(file: &Path, dir: &Path) -> std::process::Output {
    binary().arg("import").arg(file).arg("-o").arg(dir).output().expect("runs")
}

/// A test image: a smooth gradient, a hard-edged rectangle just below the
/// bloom threshold and one above it, and a few HDR highlights.
pub fn test_image((width, height): (u32, u32)) -> TextureData {
    let spots = [(30.0, 20.0, 3.0, 2.5), (80.0, 50.0, 5.0, 1.4), (100.0, 15.0, 1.5, 4.0)];
    let texels = (0..height)
        .flat_map(|y| (0..width).map(move |x| (x as f32, y as f32)))
        .map(|(x, y)| {
            let mut value = [0.6 * x / width as f32, 0.3 + 0.4 * y / height as f32, 0.5, 1.0];
            if (10.0..40.0).contains(&x) && (50.0..70.0).contains(&y) {
                value[..3].copy_from_slice(&[0.95, 0.85, 0.75]);
            }
            for (sx, sy, radius, peak) in spots {
                let falloff = (-((x - sx).powi(2) + (y - sy).powi(2)) / (2.0 * radius * radius)).exp();
                for channel in &mut value[..3] {
                    *channel += peak * falloff;
                }
            }
            value
        })
        .collect();
    TextureData { width, height, texels }
}

/// The name of part `part` of the bloom node of the bundled presets (`bloom-bright`).
pub fn part(part: &str) -> String {
    shaderlab::effect::part_name(shaderlab::effect::BLOOM, part)
}

/// Every pass's texture of a bundled preset fed the test image as
/// `original`, with the passes as they were built (a node's too).
pub struct Rendered {
    pub textures: BTreeMap<String, Image64>,
    pub built: shaderlab::preset::Preset,
}

impl Rendered {
    pub fn get(&self, name: &str) -> &Image64 {
        self.textures.get(name).unwrap_or_else(|| panic!("no pass {name} among {:?}", self.textures.keys()))
    }

    /// Number parameter `name` of built pass `pass`.
    pub fn param(&self, pass: &str, name: &str) -> f64 {
        match self.built.pass(pass).and_then(|p| p.params.get(name)) {
            Some(shaderlab::shader::ParamValue::Number(value)) => *value,
            other => panic!("{pass}.{name}: {other:?}"),
        }
    }
}

/// Renders every pass of `preset` at `size` with the test image injected as `original`.
pub fn render_injected(preset: &str, size: (u32, u32)) -> Rendered {
    render_injected_with(preset, size, &[])
}

/// The same with `settings` applied (`KEY=VALUE`).
pub fn render_injected_with(preset: &str, size: (u32, u32), settings: &[&str]) -> Rendered {
    let gpu = gpu();
    let prepared = self::preset(preset, size, settings, None);
    let built = prepared.expanded().expect("expands");
    let names: Vec<String> = built.passes.iter().map(|pass| pass.name.clone()).collect();
    let request = RenderRequest {
        outputs: names.clone(),
        injected: BTreeMap::from([("original".to_string(), test_image(size))]),
        ..Default::default()
    };
    let mut renderer =
        Document::new(prepared.preset.clone()).build(&gpu, &prepared.base_dir, &request).expect("builds");
    renderer.render(&gpu).expect("renders");
    let textures =
        names.iter().map(|name| (name.clone(), Image64::from(&renderer.read(&gpu, name).expect("reads")))).collect();
    Rendered { textures, built }
}

/// Asserts that `measured` is within `max_abs` of `reference` (RGB), printing the figures.
pub fn assert_close(label: &str, measured: &Image64, reference: &Image64, max_abs: f64) {
    let stats = shaderlab::reference::compare(measured, reference, |_, _| true);
    println!("{label}: {stats:?}");
    assert!(stats.max_abs <= max_abs, "{label}: max abs {} above {max_abs}", stats.max_abs);
}

/// Threads that keep every core busy until dropped, as a CI build beside
/// the tests does: timing-sensitive paths are tested under this load.
pub struct BusyCores {
    stop: std::sync::Arc<std::sync::atomic::AtomicBool>,
    threads: Vec<std::thread::JoinHandle<()>>,
}

impl BusyCores {
    pub fn start() -> Self {
        let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let cores = std::thread::available_parallelism().map_or(2, usize::from);
        let threads = (0..cores)
            .map(|_| {
                let stop = std::sync::Arc::clone(&stop);
                std::thread::spawn(move || {
                    let mut x = 0u64;
                    while !stop.load(std::sync::atomic::Ordering::Relaxed) {
                        x = std::hint::black_box(x.wrapping_mul(6364136223846793005).wrapping_add(1));
                    }
                })
            })
            .collect();
        Self { stop, threads }
    }
}

impl Drop for BusyCores {
    fn drop(&mut self) {
        self.stop.store(true, std::sync::atomic::Ordering::Relaxed);
        for thread in self.threads.drain(..) {
            let _ = thread.join();
        }
    }
}

/// `shaderlab debug ARGS --json`'s report, the run required to succeed, with
/// the texel the GPU wrote checked against the interpreter's f32 result to
/// within `tolerance`.
pub fn debug_report(args: &[&str], tolerance: f64) -> serde_json::Value {
    let output = binary().arg("debug").args(args).arg("--json").output().expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let gpu = report["gpu"].as_array().expect("the texel");
    let result = report["result"]["f32"][0].as_array().expect("the result");
    for (g, r) in gpu.iter().zip(result) {
        assert!((g.as_f64().expect("a number") - r.as_f64().expect("a number")).abs() < tolerance, "{report}");
    }
    report
}

/// `shaderlab reference PRESET --pass PASS --json` with `extra` arguments,
/// required to succeed: its figures (the exact evaluation goes to a
/// temporary EXR).
pub fn reference_report(preset: &Path, pass: &str, extra: &[&str]) -> serde_json::Value {
    let dir = tempfile::tempdir().expect("temp dir");
    let output = binary()
        .arg("reference")
        .arg(preset)
        .args(["--pass", pass, "--json", "-o"])
        .arg(dir.path().join("exact.exr"))
        .args(extra)
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    serde_json::from_slice(&output.stdout).expect("one JSON object")
}

/// `shaderlab export PRESET --dir DIR`, required to succeed.
pub fn export(preset: &Path, dir: &Path) {
    let output = binary().arg("export").arg(preset).arg("--dir").arg(dir).output().expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
}
