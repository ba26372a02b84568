//! Measuring the variants — the bloom node of `bloom.ron` with each of its
//! methods, built for each size: one device, one input per size, the target
//! computed once per input, warm-up frames, then the median of the timed ones.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};
use std::time::{Duration, Instant};

use super::BenchError;
use super::pictures::Picture;
use super::target_cache::{TargetFile, computed_target};
use crate::document::Document;
use crate::effect::{BLOOM, BloomMethod, BloomSettings, bloom_term_error, part_name};
use crate::gpu::{GpuContext, TextureData};
use crate::graph::{RenderRequest, Renderer, load_image_input};
use crate::job::{Job, JobOptions};
use crate::reference::{ErrorStats, Image64, bilinear_resample, compare};
use crate::shader::ParamValue;

/// Every variant: each method of the bloom node.
pub const VARIANTS: [BloomMethod; 7] = BloomMethod::ALL;

/// The variant bloom.ron runs: the fastest within its bound on every picture at every size.
pub const DEFAULT_VARIANT: &str = "gaussian-mip";

/// The preset whose bloom node every variant runs, its method set.
const NODE_PRESET: &str = "bloom.ron";

/// The sizes measured when none are given.
pub const DEFAULT_SIZES: [(u32, u32); 5] = [(320, 180), (640, 360), (1280, 720), (1920, 1080), (3840, 2160)];

/// What to measure.
#[derive(Clone, Debug)]
pub struct BenchOptions {
    pub sizes: Vec<(u32, u32)>,
    /// Variant names; empty for all.
    pub variants: Vec<String>,
    /// Settings (`KEY=VALUE`) of the node preset every variant runs.
    pub sets: Vec<String>,
    /// An image to bloom instead of the pictures.
    pub input: Option<PathBuf>,
    /// The pictures each variant's error is measured on, the worst reported
    /// (`Picture::ALL` is the set; the first is also the one timed).
    pub pictures: Vec<Picture>,
    /// Timed frames per variant and size (after two warm-up frames, one for
    /// a slow variant; fewer, three at least, past 15 s of them); 0 measures
    /// the errors only (the times are then NaN).
    pub frames: usize,
    /// Where the pictures' exact targets are kept between benches
    /// (`bench::cache_folder()` for the command line); `None` computes
    /// them every time.
    pub target_cache: Option<PathBuf>,
}

/// One variant at one size.
#[derive(Clone, Debug, serde::Serialize)]
pub struct BenchRow {
    pub size: (u32, u32),
    pub variant: String,
    /// GPU time of the post chain (bright, blur levels, combine), median, ms.
    pub ms: f64,
    /// Wall time of a frame, median, ms.
    pub wall_ms: f64,
    /// GPU time of a one-tap copy at the same size, median, ms, measured
    /// just before this variant.
    pub copy_ms: f64,
    /// `ms` in copies.
    pub copies: f64,
    /// Error of the bloom term (combine − original) against the target, on
    /// the picture where it is largest (`worst_picture`).
    pub bloom: ErrorStats,
    pub worst_picture: String,
    /// The median over the pictures of the bloom term's relative RMS.
    pub median_rel_rms: f64,
    /// Each picture's relative RMS of the bloom term.
    pub pictures: Vec<(String, f64)>,
    /// Relative RMS error of each blur level against the target's on the
    /// first picture, for the variants that have the levels as passes (a
    /// pyramid's are folded into its one chain).
    pub level_rel_rms: Option<[f64; 3]>,
    /// Median GPU ms of each pass that ran.
    pub passes: Vec<(String, f64)>,
}

/// The post chain's cost at one σ (all three levels at that σ).
#[derive(Clone, Debug, serde::Serialize)]
pub struct SigmaRow {
    pub variant: String,
    pub sigma: f64,
    pub ms: f64,
}

fn median(mut values: Vec<f64>) -> f64 {
    if values.is_empty() {
        return f64::NAN;
    }
    values.sort_by(f64::total_cmp);
    values[values.len() / 2]
}

fn project_preset(name: &str) -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("presets").join(name)
}

fn prepared(name: &str, size: (u32, u32), sets: &[String]) -> Result<Job, BenchError> {
    let path = project_preset(name);
    Job::prepare(&path, &JobOptions { size: Some(size), sets: sets.to_vec(), ..Default::default() })
        .map_err(|error| BenchError::Preset { path: path.clone(), error: Box::new(error) })
}

/// What is bloomed at `size`: the options' image, or each picture of the
/// set (the Phong scene of the bloom presets rendered, the others generated).
fn inputs(
    gpu: &GpuContext,
    options: &BenchOptions,
    size: (u32, u32),
) -> Result<Vec<(String, TextureData)>, BenchError> {
    if let Some(path) = &options.input {
        let name = path.file_name().map_or_else(|| path.display().to_string(), |n| n.to_string_lossy().into_owned());
        return Ok(vec![(name, load_image_input(path, size)?)]);
    }
    let mut inputs = Vec::new();
    for &picture in &options.pictures {
        let data = match picture.generate(size) {
            Some(data) => data,
            None => {
                let scene = prepared(NODE_PRESET, size, &[])?;
                let request = RenderRequest { outputs: vec!["original".into()], ..Default::default() };
                let mut renderer = scene.document().build(gpu, &scene.base_dir, &request)?;
                renderer.render(gpu)?;
                renderer.read(gpu, "original")?
            }
        };
        inputs.push((picture.name().to_string(), data));
    }
    Ok(inputs)
}

/// A variant slower than this a frame is warmed up once, not twice: its
/// first frame's pipeline compile is a small part of it.
const SLOW_FRAME: Duration = Duration::from_secs(2);

/// The time a variant's timed frames may take before they stop (at three
/// at least): at 1920x1080 here the exact Gaussian takes 28 s a frame, and
/// its twelve frames alone would hold a bench for six minutes.
const TIMED_BUDGET: Duration = Duration::from_secs(15);

/// Median GPU ms per pass and median wall ms over `frames` frames after two
/// warm-up ones (one for a frame slower than `SLOW_FRAME`), fewer where they
/// pass `TIMED_BUDGET`.
fn time_frames(
    gpu: &GpuContext,
    renderer: &mut Renderer,
    frames: usize,
) -> Result<(BTreeMap<String, f64>, f64), BenchError> {
    let mut per_pass: BTreeMap<String, Vec<f64>> = BTreeMap::new();
    let mut walls = Vec::new();
    let mut warm_ups = 2;
    let mut timed_since = None;
    for frame in 0..frames + 2 {
        if walls.len() >= frames
            || walls.len() >= 3 && timed_since.is_some_and(|since: Instant| since.elapsed() > TIMED_BUDGET)
        {
            break;
        }
        if frame == warm_ups {
            timed_since = Some(Instant::now());
        }
        // A new time dirties every pass: each frame reruns the whole chain.
        renderer.set_time(frame as f32);
        let report = renderer.render(gpu)?;
        if frame == 0 && report.wall_ms > SLOW_FRAME.as_secs_f64() * 1e3 {
            warm_ups = 1;
        }
        if frame < warm_ups {
            continue;
        }
        walls.push(report.wall_ms);
        for pass in report.passes {
            // The census of a pass's tiles is the work of the passes on them, counted beside it.
            if let Some(ms) = pass.census_ms {
                per_pass.entry(format!("{}.census", pass.name)).or_default().push(ms);
            }
            if let Some(ms) = pass.ms {
                per_pass.entry(pass.name).or_default().push(ms);
            }
        }
    }
    Ok((per_pass.into_iter().map(|(name, values)| (name, median(values))).collect(), median(walls)))
}

fn injected(original: &TextureData) -> BTreeMap<String, TextureData> {
    BTreeMap::from([("original".to_string(), original.clone())])
}

/// The GPU ms of one copy pass over `original`.
fn copy_ms(gpu: &GpuContext, original: &TextureData, frames: usize) -> Result<f64, BenchError> {
    let text = format!(
        r#"Preset(version: 1, name: "copy", size: ({}, {}), passes: [
            (name: "original", scene: "phong.wgsl"),
            (name: "copy", filter: "copy.wgsl", inputs: ["original"]),
        ], output: "copy")"#,
        original.width, original.height
    );
    let preset = crate::preset::parse_preset(&text, Path::new("copy.ron")).map_err(Box::new)?;
    let request = RenderRequest { outputs: vec!["copy".into()], injected: injected(original), ..Default::default() };
    let mut renderer = Document::new(preset).build(gpu, Path::new(env!("CARGO_MANIFEST_DIR")), &request)?;
    // The unit every variant is counted in: worth more frames than one variant gets.
    let (passes, _) = time_frames(gpu, &mut renderer, frames.max(30))?;
    passes.get("copy").copied().ok_or(BenchError::NoTimestamps)
}

/// The node preset at `size` with the options' settings, `method`, and
/// where given the three σ (pixels); and the node's settings.
fn variant_preset(
    options: &BenchOptions,
    method: BloomMethod,
    size: (u32, u32),
    sigmas: Option<[f64; 3]>,
) -> Result<(Job, BloomSettings), BenchError> {
    let mut prepared = prepared(NODE_PRESET, size, &options.sets)?;
    let node = prepared
        .preset
        .pass_mut(BLOOM)
        .ok_or_else(|| BenchError::MissingPass { preset: NODE_PRESET.to_string(), pass: BLOOM.into() })?;
    node.params.insert("method".into(), ParamValue::Name(method.name().to_string()));
    if let Some(sigmas) = sigmas {
        let fractions = sigmas.map(|sigma| sigma / f64::from(size.1));
        node.params.insert("sigma".into(), ParamValue::Vector(fractions.to_vec()));
    }
    let settings = BloomSettings::from_params(&node.params)
        .map_err(|reason| BenchError::Setting { preset: NODE_PRESET.to_string(), reason })?;
    Ok((prepared, settings))
}

/// The names of a method's three levels, where it has them as passes.
fn level_passes(method: BloomMethod) -> Option<[String; 3]> {
    method.has_separate_levels().then(|| std::array::from_fn(|level| part_name(BLOOM, &format!("blur{}", level + 1))))
}

/// A renderer of `prepared` over `original` that keeps the outputs the
/// errors are taken on.
fn variant_renderer(
    gpu: &GpuContext,
    method: BloomMethod,
    prepared: &Job,
    original: &TextureData,
) -> Result<Renderer, BenchError> {
    let mut outputs = vec![BLOOM.to_string()];
    outputs.extend(level_passes(method).into_iter().flatten());
    let request = RenderRequest { outputs, injected: injected(original), ..Default::default() };
    Ok(prepared.document().build(gpu, &prepared.base_dir, &request)?)
}

/// The same with the node's output in full floats, for the errors: its f16
/// rounding of the original (about 5e-4 of values near 1) would otherwise
/// swamp the error of a faint bloom term. Timings use the preset's own format.
fn accuracy_renderer(
    gpu: &GpuContext,
    method: BloomMethod,
    prepared: &Job,
    original: &TextureData,
) -> Result<Renderer, BenchError> {
    let mut prepared = prepared.clone();
    prepared
        .preset
        .pass_mut(BLOOM)
        .ok_or_else(|| BenchError::MissingPass { preset: NODE_PRESET.to_string(), pass: BLOOM.into() })?
        .format = crate::preset::PassFormat::Rgba32Float;
    variant_renderer(gpu, method, &prepared, original)
}

fn chosen(options: &BenchOptions) -> Result<Vec<BloomMethod>, BenchError> {
    if options.variants.is_empty() {
        return Ok(VARIANTS.to_vec());
    }
    options
        .variants
        .iter()
        .map(|name| {
            BloomMethod::from_name(name).ok_or_else(|| {
                let names: Vec<&str> = VARIANTS.iter().map(|method| method.name()).collect();
                BenchError::UnknownVariant { name: name.clone(), known: names.join(", ") }
            })
        })
        .collect()
}

/// How far a benchmark has come, as it goes.
#[derive(Clone, Copy, Debug)]
pub enum BenchProgress<'a> {
    /// The exact target of `picture` at `size` is being made: read from the
    /// cache (`cached`), or computed in f64 (seconds to minutes at 1080p).
    Target { size: (u32, u32), picture: &'a str, cached: bool },
    /// `variant` at `size` is being measured on `picture` (a slow one takes tens of seconds).
    Measuring { size: (u32, u32), variant: &'a str, picture: &'a str },
    /// A row is done.
    Measured(&'a BenchRow),
}

/// Measures every chosen variant at every size, telling `progress` as it goes.
pub fn run(
    gpu: &GpuContext,
    options: &BenchOptions,
    mut progress: impl FnMut(BenchProgress),
) -> Result<Vec<BenchRow>, BenchError> {
    let variants = chosen(options)?;
    let mut rows = Vec::new();
    for &size in &options.sizes {
        let inputs = inputs(gpu, options, size)?;
        let Some((_, timed_input)) = inputs.first() else { return Err(BenchError::NoPictures) };
        let settings = variant_preset(options, BloomMethod::Dual, size, None)?.1;
        // Each picture's target, once for every variant (and kept for the next
        // bench, `target_cache.rs`); the first keeps its levels.
        let mut first_levels = None;
        let mut targets = Vec::with_capacity(inputs.len());
        for (index, (name, original)) in inputs.iter().enumerate() {
            let original = Image64::from(original);
            let target = match &options.target_cache {
                Some(folder) => {
                    let file = TargetFile::new(&original, &settings, index == 0, folder);
                    progress(BenchProgress::Target { size, picture: name, cached: file.is_cached() });
                    file.load_or_compute(&original, &settings)
                }
                None => {
                    progress(BenchProgress::Target { size, picture: name, cached: false });
                    computed_target(&original, &settings, index == 0)
                }
            };
            if index == 0 {
                first_levels = target.levels;
            }
            targets.push(target.bloom);
        }
        for &method in &variants {
            let (prepared, _) = variant_preset(options, method, size, None)?;
            // One build for every picture: each after the first replaces the input's texels.
            let mut renderer = accuracy_renderer(gpu, method, &prepared, timed_input)?;
            let mut pictures: Vec<(String, ErrorStats)> = Vec::with_capacity(inputs.len());
            let mut level_rel_rms = None;
            for (index, ((name, original), target)) in inputs.iter().zip(&targets).enumerate() {
                progress(BenchProgress::Measuring { size, variant: method.name(), picture: name });
                if index > 0 {
                    renderer.replace_given(gpu, "original", original)?;
                }
                renderer.render(gpu)?;
                pictures.push((name.clone(), bloom_term_error(original, &renderer.read(gpu, BLOOM)?, target)));
                if let (0, Some(passes), Some(targets)) = (index, level_passes(method), &first_levels) {
                    let mut level_errors = [0.0; 3];
                    for (error, (pass, target)) in level_errors.iter_mut().zip(passes.iter().zip(targets)) {
                        // Sampled bilinearly at the full size, as the final pass samples a smaller level.
                        let measured = bilinear_resample(&Image64::from(&renderer.read(gpu, pass)?), size);
                        *error = compare(&measured, target, |_, _| true).rel_rms;
                    }
                    level_rel_rms = Some(level_errors);
                }
            }
            // The unit, measured next to each variant: a software adapter's
            // speed drifts over a run, and the ratio should not.
            let (copy, passes, wall_ms) = if options.frames == 0 {
                (f64::NAN, BTreeMap::new(), f64::NAN)
            } else {
                let copy = copy_ms(gpu, timed_input, options.frames)?;
                let mut timed = variant_renderer(gpu, method, &prepared, timed_input)?;
                let (passes, wall_ms) = time_frames(gpu, &mut timed, options.frames)?;
                (copy, passes, wall_ms)
            };
            let ms: f64 = if passes.is_empty() { f64::NAN } else { passes.values().sum() };
            let worst = pictures
                .iter()
                .max_by(|a, b| a.1.rel_rms.total_cmp(&b.1.rel_rms))
                .cloned()
                .ok_or(BenchError::NoPictures)?;
            let row = BenchRow {
                size,
                variant: method.name().to_string(),
                ms,
                wall_ms,
                copy_ms: copy,
                copies: ms / copy,
                bloom: worst.1,
                worst_picture: worst.0,
                median_rel_rms: median(pictures.iter().map(|(_, stats)| stats.rel_rms).collect()),
                pictures: pictures.into_iter().map(|(name, stats)| (name, stats.rel_rms)).collect(),
                level_rel_rms,
                passes: passes.into_iter().collect(),
            };
            progress(BenchProgress::Measured(&row));
            rows.push(row);
        }
    }
    Ok(rows)
}

/// The post chain's GPU ms with all levels at each σ, at `size`, for the
/// variants that take σ: the exact Gaussian's cost grows with σ, the mip
/// ones' nearly not (a pyramid only grows a level each time σ doubles).
pub fn sigma_sweep(
    gpu: &GpuContext,
    options: &BenchOptions,
    size: (u32, u32),
    sigmas: &[f64],
) -> Result<Vec<SigmaRow>, BenchError> {
    let (_, original) = inputs(gpu, options, size)?.into_iter().next().ok_or(BenchError::NoPictures)?;
    let mut rows = Vec::new();
    for method in chosen(options)? {
        for &sigma in sigmas {
            let (prepared, _) = variant_preset(options, method, size, Some([sigma; 3]))?;
            let mut renderer = variant_renderer(gpu, method, &prepared, &original)?;
            let (passes, _) = time_frames(gpu, &mut renderer, options.frames.max(1))?;
            rows.push(SigmaRow { variant: method.name().to_string(), sigma, ms: passes.values().sum() });
        }
    }
    Ok(rows)
}

/// One CSV row per size and variant; the error columns are the worst
/// picture's, `median_rel_rms` the median over the pictures.
pub fn write_csv(path: &Path, rows: &[BenchRow]) -> Result<(), BenchError> {
    let mut text = String::from(
        "size,variant,ms,copies,rel_rms,max_abs,psnr,worst_picture,median_rel_rms,wall_ms,copy_ms,ms_per_megapixel,level1_rel_rms,level2_rel_rms,level3_rel_rms,passes\n",
    );
    for row in rows {
        let megapixels = f64::from(row.size.0) * f64::from(row.size.1) / 1e6;
        let passes: Vec<String> = row.passes.iter().map(|(name, ms)| format!("{name}={ms:.4}")).collect();
        // A pyramid has no separate levels: their columns stay empty.
        let levels = match row.level_rel_rms {
            Some(errors) => errors.map(|error| format!("{error:.6e}")).join(","),
            None => ",,".to_string(),
        };
        text.push_str(&format!(
            "{}x{},{},{:.4},{:.3},{:.6e},{:.6e},{:.2},{},{:.6e},{:.4},{:.4},{:.4},{},{}\n",
            row.size.0,
            row.size.1,
            row.variant,
            row.ms,
            row.copies,
            row.bloom.rel_rms,
            row.bloom.max_abs,
            row.bloom.psnr,
            row.worst_picture,
            row.median_rel_rms,
            row.wall_ms,
            row.copy_ms,
            row.ms / megapixels,
            levels,
            passes.join(";"),
        ));
    }
    crate::atomic_file::write_atomically(path, |file| std::io::Write::write_all(file, text.as_bytes()))
        .map_err(|error| BenchError::Write { path: path.to_path_buf(), reason: format!("cannot write it: {error}") })
}
