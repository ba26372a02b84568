//! A reference for any pass: its entry point evaluated exactly (f64) at
//! every texel, rows shared out over the CPU's threads; a scene pass's
//! texels its surface's, its outline's or its background; a compute pass whose invocations share
//! workgroup memory a workgroup at a time (each runs its invocations on
//! threads of its own).

use std::collections::BTreeMap;

use super::compiled::{Outcome, Runner};
use super::{DebugError, Fault, PassProgram, Value};
use crate::reference::Image64;
use crate::shader::deep_stack_thread;

/// The exact colour at texel `pixel` and what happened there: a scene
/// pass's background where neither its outline nor a triangle covers it
/// (or its fragment was discarded), else what the entry point returned or
/// stored.
///
/// Where there is compiled code (`runner`) it runs first, and the
/// interpreter where that code stops short.
fn texel_colour(
    program: &PassProgram,
    runner: &mut Option<Runner>,
    pixel: (u32, u32),
) -> Result<(Option<[f64; 4]>, Option<Fault>), DebugError> {
    let (colour, fault) = written_colour(program, runner, pixel)?;
    Ok((colour.map(|colour| if program.inputs.canvas { canvas_stored(colour) } else { colour }), fault))
}

/// The colour the pass writes at `pixel` (`texel_colour`, before its texture stores it).
fn written_colour(
    program: &PassProgram,
    runner: &mut Option<Runner>,
    pixel: (u32, u32),
) -> Result<(Option<[f64; 4]>, Option<Fault>), DebugError> {
    if let Some(runner) = runner {
        match program.run_compiled(runner, pixel) {
            Outcome::Returned(value) => return Ok((Some(exact_colour(Some(&value))), None)),
            Outcome::Discarded => return Ok((None, None)),
            Outcome::Retry => runner.retried += 1,
        }
    }
    if let Some(geometry) = &program.inputs.scene {
        let at = (pixel.1 * program.inputs.size.0 + pixel.0) as usize;
        let outlined = geometry.outlined.get(at).copied().unwrap_or(false);
        if !outlined && !matches!(geometry.coverage.get(at), Some(Some(_))) {
            return Ok((Some(geometry.background.map(f64::from)), None));
        }
    }
    let evaluated = program.run(pixel, false)?;
    let colour = match (evaluated.result, &program.inputs.scene) {
        (Some(value), _) => Some(exact_colour(Some(&value))),
        // A discarded fragment leaves what the pass cleared to.
        (None, Some(geometry)) => Some(geometry.background.map(f64::from)),
        (None, None) => None,
    };
    Ok((colour, evaluated.fault))
}

/// A whole pass evaluated exactly.
#[derive(Clone, Debug)]
pub struct PassReference {
    pub image: Image64,
    /// The first fault in row order, and its texel.
    pub first_fault: Option<((u32, u32), Fault)>,
    /// Texels the shader discarded (left zero).
    pub discarded: usize,
    /// Texels the compiled code evaluated; the interpreter did the rest.
    pub compiled: usize,
}

/// What a worker thread came back with: its result, or why it has none.
fn joined<T>(
    worker: std::io::Result<std::thread::ScopedJoinHandle<'_, Result<T, DebugError>>>,
) -> Result<T, DebugError> {
    match worker {
        Ok(worker) => worker.join().unwrap_or_else(|_| Err(DebugError::Pass("a worker panicked".into()))),
        Err(error) => Err(DebugError::Pass(format!("a worker could not start: {error}"))),
    }
}

/// The exact colour of every texel of `program`'s pass.
pub fn reference_pass(program: &PassProgram) -> Result<PassReference, DebugError> {
    if program.shares_workgroup_memory() {
        return reference_by_workgroups(program);
    }
    let (width, height) = program.inputs.size;
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).min(height as usize).max(1);
    let rows_per_thread = (height as usize).div_ceil(threads);
    type Rows = Result<(Vec<[f64; 4]>, Option<((u32, u32), Fault)>, usize, usize), DebugError>;
    let parts: Vec<Rows> = std::thread::scope(|scope| {
        let workers: Vec<_> = (0..threads)
            .map(|part| {
                deep_stack_thread("reference rows").spawn_scoped(scope, move || -> Rows {
                    let rows = (part * rows_per_thread) as u32..(((part + 1) * rows_per_thread) as u32).min(height);
                    let mut texels = Vec::with_capacity(rows.len() * width as usize);
                    let (mut fault, mut discarded) = (None, 0);
                    let mut runner = program.runner();
                    for y in rows {
                        for x in 0..width {
                            let (colour, found) = texel_colour(program, &mut runner, (x, y))?;
                            if fault.is_none() {
                                fault = found.map(|found| ((x, y), found));
                            }
                            discarded += usize::from(colour.is_none());
                            texels.push(colour.unwrap_or([0.0; 4]));
                        }
                    }
                    let compiled = runner.map_or(0, |runner| texels.len() - runner.retried);
                    Ok((texels, fault, discarded, compiled))
                })
            })
            .collect();
        workers.into_iter().map(joined).collect()
    });
    let mut image = Image64 { width, height, texels: Vec::with_capacity((width * height) as usize) };
    let (mut first_fault, mut discarded, mut compiled) = (None, 0, 0);
    for part in parts {
        let (texels, fault, count, by_compiled_code) = part?;
        image.texels.extend(texels);
        first_fault = first_fault.or(fault);
        discarded += count;
        compiled += by_compiled_code;
    }
    Ok(PassReference { image, first_fault, discarded, compiled })
}

/// An exact colour as the site's canvas holds it and a reader samples it:
/// each channel's nearest 8-bit code (clamped to 0…1, NaN as 0, as the GPU
/// converts it), the colour's three decoded from sRGB.
fn canvas_stored(colour: [f64; 4]) -> [f64; 4] {
    let code = |value: f64| (if value.is_nan() { 0.0 } else { value.clamp(0.0, 1.0) } * 255.0).round() as usize;
    let [r, g, b, a] = colour.map(code);
    let decoded = crate::srgb::decoded_codes();
    [f64::from(decoded[r]), f64::from(decoded[g]), f64::from(decoded[b]), a as f64 / 255.0]
}

/// The exact colour of a stored value, black where nothing was stored.
fn exact_colour(value: Option<&Value>) -> [f64; 4] {
    let nums = value.map(Value::nums).unwrap_or_default();
    std::array::from_fn(|c| nums.get(c).map_or(0.0, |num| num.exact))
}

/// `reference_pass` for a compute pass sharing workgroup memory: each
/// workgroup run once, and every texel what its invocations stored there.
fn reference_by_workgroups(program: &PassProgram) -> Result<PassReference, DebugError> {
    let (width, height) = program.inputs.size;
    let (group_width, group_height) = program.workgroup_size()?;
    let mut stored: Vec<Option<Value>> = vec![None; (width * height) as usize];
    let mut first_fault: Option<((u32, u32), Fault)> = None;
    for group_y in 0..height.div_ceil(group_height) {
        for group_x in 0..width.div_ceil(group_width) {
            for invocation in program.run_workgroup((group_x, group_y), None)? {
                let (x, y) = invocation.global;
                let earlier = first_fault.as_ref().is_none_or(|((fx, fy), _)| (y, x) < (*fy, *fx));
                if let (true, Some(fault)) = (earlier, invocation.fault) {
                    first_fault = Some(((x, y), fault));
                }
                for ((x, y), value) in invocation.stores {
                    if (0..i64::from(width)).contains(&x) && (0..i64::from(height)).contains(&y) {
                        stored[(y * i64::from(width) + x) as usize] = Some(value);
                    }
                }
            }
        }
    }
    let discarded = stored.iter().filter(|value| value.is_none()).count();
    let texels = stored.iter().map(|value| exact_colour(value.as_ref())).collect();
    Ok(PassReference { image: Image64 { width, height, texels }, first_fault, discarded, compiled: 0 })
}

/// The exact colours of `program` at `texels` only, shared over the
/// threads: a reference for a pass too large to evaluate whole in a moment.
pub fn reference_texels(program: &PassProgram, texels: &[(u32, u32)]) -> Result<Vec<[f64; 4]>, DebugError> {
    if program.shares_workgroup_memory() {
        return texels_by_workgroups(program, texels);
    }
    let threads = std::thread::available_parallelism().map_or(1, |n| n.get()).max(1);
    let chunk = texels.len().div_ceil(threads).max(1);
    let parts: Vec<Result<Vec<[f64; 4]>, DebugError>> = std::thread::scope(|scope| {
        let workers: Vec<_> = texels
            .chunks(chunk)
            .map(|part| {
                deep_stack_thread("reference texels").spawn_scoped(scope, move || {
                    let mut runner = program.runner();
                    part.iter()
                        .map(|&texel| Ok(texel_colour(program, &mut runner, texel)?.0.unwrap_or([0.0; 4])))
                        .collect()
                })
            })
            .collect();
        workers.into_iter().map(joined).collect()
    });
    let mut colours = Vec::with_capacity(texels.len());
    for part in parts {
        colours.extend(part?);
    }
    Ok(colours)
}

/// `reference_texels` for a compute pass sharing workgroup memory: each
/// workgroup holding one of `texels` run once.
fn texels_by_workgroups(program: &PassProgram, texels: &[(u32, u32)]) -> Result<Vec<[f64; 4]>, DebugError> {
    let (group_width, group_height) = program.workgroup_size()?;
    let mut stored: BTreeMap<(i64, i64), Value> = BTreeMap::new();
    let mut groups: Vec<(u32, u32)> = texels.iter().map(|&(x, y)| (x / group_width, y / group_height)).collect();
    groups.sort_unstable();
    groups.dedup();
    for group in groups {
        for invocation in program.run_workgroup(group, None)? {
            stored.extend(invocation.stores);
        }
    }
    Ok(texels.iter().map(|&(x, y)| exact_colour(stored.get(&(i64::from(x), i64::from(y))))).collect())
}
