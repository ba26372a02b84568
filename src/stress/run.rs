//! Running one case: build and render it as the command line would, read
//! back every pass, and judge it.

use std::collections::BTreeMap;
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::Path;

use super::cases::{Check, Expect, Hostile, StressCase};
use crate::effect::{BLOOM, part_name};
use crate::gpu::{GpuContext, TextureData};
use crate::graph::{RenderRequest, scaled_size};
use crate::job::{Job, JobError, JobOptions};
use crate::reference::{Image64, bright_pass, compare};

/// How a case ended.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum Verdict {
    Pass,
    Fail,
}

/// The row of the table for one case.
#[derive(Clone, Debug, serde::Serialize)]
pub struct CaseResult {
    pub case: String,
    /// The pass with the largest magnitude (or the one that failed).
    pub pass: String,
    pub largest: f64,
    pub nan_count: usize,
    pub infinite_count: usize,
    /// Max abs error against the f64 reference, where the case has one.
    pub reference_error: Option<f64>,
    pub verdict: Verdict,
    /// Why it failed, or what it checked.
    pub note: String,
}

/// The bound on a reference comparison: rgba16float rounding of values up to
/// a few units (see tests/suite/reference/bloom.rs), relative for larger ones.
const REFERENCE_BOUND: f64 = 2e-3;

fn hostile_image(hostile: Hostile, (width, height): (u32, u32)) -> TextureData {
    let mut data = TextureData::filled(width, height, [0.0, 0.0, 0.0, 1.0]);
    match hostile {
        Hostile::Scattered(value) => {
            for (index, texel) in data.texels.iter_mut().enumerate() {
                let (x, y) = ((index as u32 % width) as f32, (index as u32 / width) as f32);
                *texel = [x / width as f32 * 1.2, y / height as f32, 0.5, 1.0];
                if index % 7 == 3 {
                    texel[0] = value;
                    texel[1] = value;
                    texel[2] = value;
                }
            }
        }
        Hostile::SingleNan => {
            let centre = (height / 2 * width + width / 2) as usize;
            data.texels[centre] = [f32::NAN; 4];
        }
        Hostile::Uniform(value) => data.texels.iter_mut().for_each(|t| *t = [value, value, value, 1.0]),
    }
    data
}

/// Whether the pass `name` is a blur level of some variant: a `blur<k>` pass,
/// a tent halving (`half`, gaussian-mip's `down<N>`), or a pyramid's `down<N>`/`up<N>`.
fn is_level(name: &str) -> bool {
    let part = bloom_part(name);
    part == "half"
        || ["blur", "down", "up"].iter().any(|prefix| part.strip_prefix(prefix).is_some_and(|rest| !rest.is_empty()))
}

/// The part of the bloom a pass is, whether a bloom node generated it
/// (`bloom-bright`) or it is wired by hand (`bright`, bloom-seed.ron).
fn bloom_part(name: &str) -> &str {
    name.strip_prefix(BLOOM).and_then(|rest| rest.strip_prefix('-')).unwrap_or(name)
}

fn fail(case: &StressCase, note: String) -> CaseResult {
    CaseResult {
        case: case.name.clone(),
        pass: String::new(),
        largest: f64::NAN,
        nan_count: 0,
        infinite_count: 0,
        reference_error: None,
        verdict: Verdict::Fail,
        note,
    }
}

/// Which cases to run.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum CaseSelection {
    All,
    /// All but the heavy ones (a million triangles): a bounded run for the test suite.
    Light,
}

/// Runs the selected cases in a scratch folder of their own, calling
/// `each` with every result as it comes.
pub fn run_cases(
    gpu: &GpuContext,
    selection: CaseSelection,
    mut each: impl FnMut(&CaseResult),
) -> std::io::Result<Vec<CaseResult>> {
    let scratch = std::env::temp_dir().join(format!("shaderlab-stress-{}", std::process::id()));
    std::fs::create_dir_all(&scratch)?;
    let max_texture = gpu.device.limits().max_texture_dimension_2d;
    let results = super::cases(max_texture)
        .iter()
        .filter(|case| selection == CaseSelection::All || !case.heavy)
        .map(|case| {
            let result = run_case(gpu, case, &scratch);
            each(&result);
            result
        })
        .collect();
    // Leftover generated models are harmless; the folder is per process.
    let _ = std::fs::remove_dir_all(&scratch);
    Ok(results)
}

/// Runs `case` (its generated files go to `scratch`), never panicking.
pub fn run_case(gpu: &GpuContext, case: &StressCase, scratch: &Path) -> CaseResult {
    match catch_unwind(AssertUnwindSafe(|| judge(gpu, case, scratch))) {
        Ok(result) => result,
        Err(panic) => {
            let message =
                panic.downcast_ref::<String>().cloned().or_else(|| panic.downcast_ref::<&str>().map(|s| s.to_string()));
            fail(case, format!("panicked: {}", message.unwrap_or_default()))
        }
    }
}

fn judge(gpu: &GpuContext, case: &StressCase, scratch: &Path) -> CaseResult {
    let model = match (case.geometry, case.model) {
        (Some(geometry), _) => {
            let path = scratch.join(format!("{geometry:?}.obj"));
            if let Err(error) = std::fs::write(&path, geometry.obj()) {
                return fail(case, format!("cannot write the model: {error}"));
            }
            Some(path.display().to_string())
        }
        (None, model) => model.map(str::to_string),
    };
    let options = JobOptions { size: Some(case.size), sets: case.settings.clone(), model, ..Default::default() };
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets").join(case.preset);
    let outcome = Job::prepare(&path, &options).and_then(|prepared| -> Result<_, JobError> {
        let built = prepared.expanded()?;
        let outputs = built.enabled_passes();
        let mut injected = BTreeMap::new();
        if let Some(hostile) = case.input {
            let scale = prepared.preset.pass("original").map_or(1.0, |p| p.scale);
            injected.insert("original".to_string(), hostile_image(hostile, scaled_size(prepared.preset.size, scale)));
        }
        let request = RenderRequest { outputs: outputs.clone(), injected, ..Default::default() };
        let mut renderer = prepared.document().build(gpu, &prepared.base_dir, &request)?;
        renderer.render(gpu)?;
        let mut textures = BTreeMap::new();
        for name in &outputs {
            textures.insert(name.clone(), renderer.read(gpu, name)?);
        }
        let formats: BTreeMap<String, f32> =
            built.passes.iter().map(|p| (p.name.clone(), p.format.max_value())).collect();
        let first_input: BTreeMap<String, String> =
            built.passes.iter().filter_map(|p| Some((p.name.clone(), p.inputs.first()?.clone()))).collect();
        Ok((textures, formats, first_input))
    });
    let (textures, formats, first_input) = match (outcome, &case.expect) {
        (Ok(rendered), Expect::Render) => rendered,
        (Ok(_), Expect::Error(expected)) => {
            return fail(case, format!("rendered, but an error with {expected:?} was expected"));
        }
        (Err(error), Expect::Render) => return fail(case, error.to_string()),
        (Err(error), Expect::Error(expected)) => {
            let message = error.to_string();
            let verdict = if message.contains(expected) { Verdict::Pass } else { Verdict::Fail };
            return CaseResult { verdict, note: format!("refused: {message}"), ..fail(case, String::new()) };
        }
    };

    let mut result = CaseResult {
        case: case.name.clone(),
        pass: String::new(),
        largest: 0.0,
        nan_count: 0,
        infinite_count: 0,
        reference_error: None,
        verdict: Verdict::Pass,
        note: String::new(),
    };
    let mut problems = Vec::new();
    for (name, data) in &textures {
        // The injected input is the hostile value itself, not a pass's output.
        if case.input.is_some() && name == "original" {
            continue;
        }
        let stats = data.stats();
        let largest = stats
            .min
            .iter()
            .chain(&stats.max)
            .map(|v| f64::from(v.abs()))
            .filter(|v| v.is_finite())
            .fold(0.0, f64::max);
        if largest >= result.largest {
            result.largest = largest;
            result.pass = name.clone();
        }
        result.nan_count += stats.nan_count;
        result.infinite_count += stats.infinite_count;
        if stats.nan_count + stats.infinite_count > 0 {
            problems.push(format!("{name} has {} NaN and {} infinite values", stats.nan_count, stats.infinite_count));
        }
        if largest > f64::from(formats.get(name).copied().unwrap_or(f32::MAX)) {
            problems.push(format!("{name} holds {largest}, beyond its format"));
        }
    }
    if let Some(check) = case.check {
        let error = reference_error(check, &textures, &first_input);
        match error {
            Some(error) => {
                result.reference_error = Some(error);
                // A NaN error fails too.
                if error.is_nan() || error > REFERENCE_BOUND {
                    problems.push(format!("error {error:.3e} against the reference, above {REFERENCE_BOUND:e}"));
                }
            }
            None => problems.push("the passes the reference needs are missing".to_string()),
        }
    }
    if !problems.is_empty() {
        result.verdict = Verdict::Fail;
        result.note = problems.join("; ");
    }
    result
}

/// The largest error of the passes `check` compares against their f64
/// reference; `None` where a pass it needs is missing.
fn reference_error(
    check: Check,
    textures: &BTreeMap<String, TextureData>,
    first_input: &BTreeMap<String, String>,
) -> Option<f64> {
    let image = |name: &str| textures.get(name).map(Image64::from);
    // The bloom's parts under a node's names or a hand-wired chain's.
    let part = |part: &str| image(&part_name(BLOOM, part)).or_else(|| image(part));
    let output = || image(BLOOM).or_else(|| image("combine"));
    match check {
        Check::BrightPass { threshold } => match (image("original"), part("bright")) {
            (Some(original), Some(bright)) => {
                let reference = bright_pass(&original, threshold);
                let stats = compare(&bright, &reference, |_, _| true);
                Some(stats.max_abs)
            }
            _ => None,
        },
        Check::LevelsZero => textures
            .iter()
            .filter(|(name, _)| is_level(name))
            .map(|(_, data)| data)
            .flat_map(|data| data.texels.iter().flat_map(|t| t[..3].iter().map(|v| f64::from(v.abs()))))
            .reduce(f64::max),
        Check::CombineIsOriginal => match (image("original"), output()) {
            (Some(original), Some(combine)) => Some(compare(&combine, &original, |_, _| true).max_abs),
            _ => None,
        },
        Check::BlurIsIdentity => {
            let worst = first_input
                .iter()
                .filter(|(pass, _)| bloom_part(pass).starts_with("blur"))
                .filter_map(|(blurred, source)| Some((image(blurred)?, image(source)?)))
                .map(|(blurred, source)| compare(&blurred, &source, |_, _| true).max_abs)
                .fold(0.0, f64::max);
            Some(worst)
        }
    }
}
