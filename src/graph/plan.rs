//! Compiling a preset's passes into a plan: checked (unique names, known
//! inputs, no cycles, nothing needed that is disabled), ordered so every
//! pass runs after its inputs, and culled by demand — walking back from the
//! requested outputs, as Frostbite's FrameGraph does, so that a pass nobody
//! reads never runs. A pass fed from a file (`--input`) is a source: what
//! only fed it is culled too.

use std::collections::{BTreeSet, HashMap};

use super::GraphError;
use crate::preset::{Preset, input_pass};

/// What happened to a pass in a frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq, serde::Serialize)]
#[serde(rename_all = "lowercase")]
pub enum PassStatus {
    /// It ran.
    Ran,
    /// No requested output depends on it.
    Culled,
    /// It was needed but had no work to do.
    Skipped,
    /// Its texture from an earlier frame was still valid.
    Cached,
    /// Its texture came from a file.
    Input,
    /// The user disabled it, and nothing that runs needs it.
    Disabled,
}

/// The compiled graph: which passes run, in which order.
#[derive(Clone, Debug, PartialEq)]
pub struct Plan {
    /// Indices into `preset.passes` of the needed passes, inputs before readers.
    pub order: Vec<usize>,
    /// The status of each pass of the preset, by index.
    pub statuses: Vec<PassStatus>,
    /// For a disabled pass that an enabled one reads: the input whose
    /// texture stands in for its own (the pass is bypassed).
    pub bypassed: Vec<Option<usize>>,
    /// The passes a needed pass reads as the previous frame left them
    /// (`NAME@prev`): their texture is kept a frame longer.
    pub history: Vec<bool>,
}

/// Compiles `preset` for the `outputs` asked for (empty: the preset's
/// output). `injected` names passes whose texture comes from a file.
pub fn compile_plan(preset: &Preset, outputs: &[String], injected: &BTreeSet<String>) -> Result<Plan, GraphError> {
    let mut index_of = HashMap::new();
    for (index, pass) in preset.passes.iter().enumerate() {
        if index_of.insert(pass.name.as_str(), index).is_some() {
            return Err(GraphError::DuplicatePass(pass.name.clone()));
        }
    }
    let all_names = || preset.passes.iter().map(|pass| pass.name.as_str()).collect::<Vec<_>>().join(", ");
    // Every input, and the same-frame ones that order the passes (a pass may
    // read its own or a later pass's previous frame: that is no cycle).
    let mut inputs_of = Vec::with_capacity(preset.passes.len());
    let mut same_frame_of = Vec::with_capacity(preset.passes.len());
    let mut previous_read = vec![Vec::new(); preset.passes.len()];
    for (reader, pass) in preset.passes.iter().enumerate() {
        let (mut inputs, mut same_frame) = (Vec::with_capacity(pass.inputs.len()), Vec::new());
        for input in &pass.inputs {
            let (name, previous) = input_pass(input);
            let &index = index_of
                .get(name)
                .ok_or_else(|| GraphError::UnknownInput { pass: pass.name.clone(), input: input.clone() })?;
            inputs.push(index);
            // A file's cube or volume never changes: what it was last frame is what it is.
            let source = &preset.passes[index];
            if previous && (source.cube_image.is_some() || source.volume.is_some()) {
                return Err(GraphError::pass(
                    &pass.name,
                    format!(
                        "it reads {input}, the last frame of a file's cube or volume, which does not change: read {name}"
                    ),
                ));
            }
            if previous {
                previous_read[index].push(reader);
            } else {
                same_frame.push(index);
            }
        }
        inputs_of.push(inputs);
        same_frame_of.push(same_frame);
    }
    for name in injected {
        if !index_of.contains_key(name.as_str()) {
            return Err(GraphError::UnknownPass(name.clone(), all_names()));
        }
    }

    let order_all = topological_order(preset, &same_frame_of)?;

    // Demand: walk back from the outputs; an injected pass stops the walk.
    let demanded: Vec<&str> =
        if outputs.is_empty() { vec![preset.output.as_str()] } else { outputs.iter().map(String::as_str).collect() };
    let mut needed = vec![false; preset.passes.len()];
    let mut stack = Vec::new();
    for name in demanded {
        let &index = index_of.get(name).ok_or_else(|| GraphError::UnknownPass(name.to_string(), all_names()))?;
        stack.push((index, None::<usize>));
    }
    let mut bypassed = vec![None; preset.passes.len()];
    while let Some((index, reader)) = stack.pop() {
        let pass = &preset.passes[index];
        let is_injected = injected.contains(&pass.name);
        if !pass.enabled && !is_injected {
            match (reader, inputs_of[index].first()) {
                // A disabled filter is bypassed: its readers see its first input.
                (Some(_), Some(&input)) => {
                    bypassed[index] = Some(input);
                    if !needed[index] {
                        needed[index] = true;
                        stack.push((input, Some(index)));
                    }
                    continue;
                }
                (Some(reader), None) => {
                    return Err(GraphError::DisabledNeeded {
                        needed: pass.name.clone(),
                        by: preset.passes[reader].name.clone(),
                    });
                }
                (None, _) => {
                    return Err(GraphError::pass(&pass.name, "it is disabled, but it was asked for as an output"));
                }
            }
        }
        if needed[index] {
            continue;
        }
        needed[index] = true;
        if !is_injected {
            stack.extend(inputs_of[index].iter().map(|&input| (input, Some(index))));
        }
    }

    let statuses = preset
        .passes
        .iter()
        .enumerate()
        .map(|(index, pass)| match (needed[index], injected.contains(&pass.name), pass.enabled) {
            (true, true, _) => PassStatus::Input,
            (true, false, true) => PassStatus::Ran,
            (_, _, false) => PassStatus::Disabled,
            (false, _, true) => PassStatus::Culled,
        })
        .collect();
    let order = order_all.into_iter().filter(|&index| needed[index]).collect();
    let history = previous_read.iter().map(|readers| readers.iter().any(|&reader| needed[reader])).collect();
    Ok(Plan { order, statuses, bypassed, history })
}

/// Kahn's algorithm, taking ready passes in preset order so the order is
/// stable; whatever is left over lies on a cycle.
fn topological_order(preset: &Preset, inputs_of: &[Vec<usize>]) -> Result<Vec<usize>, GraphError> {
    let count = preset.passes.len();
    let mut missing_inputs: Vec<usize> = inputs_of.iter().map(Vec::len).collect();
    let mut readers = vec![Vec::new(); count];
    for (reader, inputs) in inputs_of.iter().enumerate() {
        for &input in inputs {
            readers[input].push(reader);
        }
    }
    let mut ready: BTreeSet<usize> = (0..count).filter(|&i| missing_inputs[i] == 0).collect();
    let mut order = Vec::with_capacity(count);
    while let Some(index) = ready.pop_first() {
        order.push(index);
        for &reader in &readers[index] {
            missing_inputs[reader] -= 1;
            if missing_inputs[reader] == 0 {
                ready.insert(reader);
            }
        }
    }
    if order.len() < count {
        return Err(GraphError::Cycle(cycle_names(preset, inputs_of, &missing_inputs)));
    }
    Ok(order)
}

/// One cycle among the passes still waiting for inputs, as names, closed.
fn cycle_names(preset: &Preset, inputs_of: &[Vec<usize>], missing_inputs: &[usize]) -> Vec<String> {
    let stuck = |i: usize| missing_inputs[i] > 0;
    let Some(start) = (0..preset.passes.len()).find(|&i| stuck(i)) else { return Vec::new() };
    // Every stuck pass has a stuck input: follow them until one repeats.
    let mut path = vec![start];
    loop {
        let current = *path.last().unwrap_or(&start);
        let Some(&next) = inputs_of[current].iter().find(|&&input| stuck(input)) else { break };
        if let Some(at) = path.iter().position(|&seen| seen == next) {
            let mut cycle: Vec<String> = path[at..].iter().rev().map(|&i| preset.passes[i].name.clone()).collect();
            cycle.push(cycle[0].clone());
            return cycle;
        }
        path.push(next);
    }
    path.iter().map(|&i| preset.passes[i].name.clone()).collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::preset::parse_preset;

    fn bloom_like(extra: &str) -> Preset {
        let text = format!(
            r#"Preset(version: 1, name: "t", passes: [
                (name: "original", scene: "phong.wgsl"),
                (name: "bright", filter: "brightpass.wgsl", inputs: ["original"]),
                (name: "blur", filter: "blur_box.wgsl", inputs: ["bright"]),
                (name: "combine", filter: "combine.wgsl", inputs: ["original", "blur"]),
                (name: "unused", filter: "brightpass.wgsl", inputs: ["original"]),
                {extra}
            ], output: "combine")"#
        );
        parse_preset(&text, std::path::Path::new("t.ron")).expect("parses")
    }

    fn names(preset: &Preset, plan: &Plan) -> Vec<String> {
        plan.order.iter().map(|&i| preset.passes[i].name.clone()).collect()
    }

    #[test]
    fn only_what_the_outputs_need_runs_in_dependency_order() {
        let preset = bloom_like("");
        let plan = compile_plan(&preset, &[], &BTreeSet::new()).expect("compiles");
        assert_eq!(names(&preset, &plan), ["original", "bright", "blur", "combine"]);
        assert_eq!(plan.statuses[4], PassStatus::Culled);
        let plan = compile_plan(&preset, &["bright".to_string()], &BTreeSet::new()).expect("compiles");
        assert_eq!(names(&preset, &plan), ["original", "bright"]);
    }

    #[test]
    fn an_injected_pass_culls_what_only_fed_it() {
        let preset = bloom_like("");
        let injected = BTreeSet::from(["bright".to_string()]);
        let plan = compile_plan(&preset, &["blur".to_string()], &injected).expect("compiles");
        assert_eq!(names(&preset, &plan), ["bright", "blur"]);
        assert_eq!(plan.statuses[0], PassStatus::Culled);
        assert_eq!(plan.statuses[1], PassStatus::Input);
    }

    #[test]
    fn a_disabled_filter_that_is_read_is_bypassed_by_its_first_input() {
        let mut preset = bloom_like("");
        preset.passes[1].enabled = false;
        let plan = compile_plan(&preset, &[], &BTreeSet::new()).expect("compiles");
        assert_eq!(plan.statuses[1], PassStatus::Disabled);
        assert_eq!(plan.bypassed[1], Some(0), "bright stands for original");
        assert_eq!(names(&preset, &plan), ["original", "bright", "blur", "combine"]);
    }

    #[test]
    fn graph_errors_name_the_passes() {
        let cases = [
            (r#"(name: "bright", filter: "x.wgsl", inputs: ["original"]),"#, "\"bright\""),
            (r#"(name: "extra", filter: "x.wgsl", inputs: ["nowhere"]),"#, "extra reads \"nowhere\""),
            (
                r#"(name: "a", filter: "x.wgsl", inputs: ["b"]), (name: "b", filter: "x.wgsl", inputs: ["a"]),"#,
                "b → a → b",
            ),
        ];
        for (extra, expected) in cases {
            let error = compile_plan(&bloom_like(extra), &[], &BTreeSet::new()).expect_err(extra).to_string();
            assert!(error.contains(expected), "{extra}: {error}");
        }
        let mut preset = bloom_like("");
        preset.passes[0].enabled = false;
        let error = compile_plan(&preset, &[], &BTreeSet::new()).expect_err("disabled").to_string();
        assert!(error.contains("original is disabled") && error.contains("needs"), "{error}");
        let error = compile_plan(&bloom_like(""), &["nope".to_string()], &BTreeSet::new()).expect_err("unknown");
        assert!(error.to_string().contains("\"nope\""));
    }
}
