//! Deciding what each pass does in a frame, apart from recording it: from
//! what the renderer knows of each pass (its plan status, inputs, parameter
//! values, whether it changed, what its probe last found) and what is
//! demanded, one decision per pass — run, clear, keep its texture, skip (and
//! why), or the plan's culled, input and disabled — with the pipeline
//! variant and draws a run needs. No GPU is involved, so every rule here is
//! tested on its own; the renderer records what this returns.

use std::collections::BTreeMap;

use super::PassStatus;
use crate::shader::{ParamLayout, ParamValue};

/// What runs in a pass, as far as scheduling cares.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum WorkKind {
    /// Its texture is given (an image, or `--input`): nothing to run.
    Source,
    /// Draws the mesh.
    Scene,
    /// A full-screen pass over its inputs.
    Filter,
}

/// What the scheduler knows of one pass.
#[derive(Clone, Debug)]
pub struct PassFacts<'a> {
    /// The passes it reads, by index, in binding order.
    pub inputs: &'a [usize],
    /// Its status in the compiled plan.
    pub status: PassStatus,
    /// For a bypassed (disabled) pass: the input standing in for it.
    pub bypassed: Option<usize>,
    pub kind: WorkKind,
    /// Its shader's reflected parameters, where it runs one.
    pub layout: Option<&'a ParamLayout>,
    pub values: &'a BTreeMap<String, ParamValue>,
    /// Its shader says `// @zero_preserving`.
    pub zero_preserving: bool,
    /// It changed since it last ran.
    pub dirty: bool,
    /// Its probe found its texture all zero the last time it ran.
    pub probed_zero: bool,
    /// Its texture was cleared to zero since it last ran.
    pub cleared: bool,
}

/// Why a needed pass does not run this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum SkipReason {
    /// Nothing demanded this frame depends on it.
    NotDemanded,
    /// Its only readers do not read it at their parameters' values (`@zero_skips_inputs`).
    InputUnread,
    /// Everything it reads is known to be zero, so its output is (`@zero_preserving`).
    ZeroInputs,
}

/// What one pass does this frame.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Action {
    Run,
    /// Its inputs are all zero and it is zero-preserving: its texture is
    /// cleared instead, once.
    Clear,
    /// Its texture from an earlier frame is still right.
    Cached,
    Skip(SkipReason),
    Culled,
    Input,
    Disabled,
}

impl Action {
    /// The status a frame report gives it.
    pub fn status(self) -> PassStatus {
        match self {
            Action::Run => PassStatus::Ran,
            Action::Clear | Action::Skip(_) => PassStatus::Skipped,
            Action::Cached => PassStatus::Cached,
            Action::Culled => PassStatus::Culled,
            Action::Input => PassStatus::Input,
            Action::Disabled => PassStatus::Disabled,
        }
    }
}

/// One pass's decision.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Decision {
    pub action: Action,
    /// For a scene pass that runs: the override constants its pipeline is
    /// compiled without (`@specialise`), the key of its variant.
    pub variant: Vec<String>,
    /// For a scene pass that runs: whether its outline is drawn.
    pub outline: bool,
}

/// A frame's decisions, by pass index.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Schedule {
    pub decisions: Vec<Decision>,
    /// Which passes keep their change for a later frame (skipped this one
    /// while changed), by index.
    pub still_dirty: Vec<bool>,
}

impl Schedule {
    /// True when some pass runs.
    pub(crate) fn has_work(&self) -> bool {
        self.decisions.iter().any(|decision| decision.action == Action::Run)
    }
}

/// Decides the frame for `passes` (by index), run in `order`, when
/// `demanded` are the passes whose textures are wanted.
pub fn schedule(order: &[usize], passes: &[PassFacts], demanded: &[usize]) -> Schedule {
    let reachable = wanted(order, passes, demanded, false);
    let wanted = wanted(order, passes, demanded, true);
    let zero = zero_inputs(order, passes);
    // A change reaches a reader only through an input that passes it on this
    // frame: one that runs (or is cleared), not one that is skipped and keeps it.
    let passes_on = |index: usize| wanted[index] && !(zero[index] && passes[index].cleared);
    let mut changed = vec![false; passes.len()];
    for &index in order {
        changed[index] =
            passes[index].dirty || passes[index].inputs.iter().any(|&input| changed[input] && passes_on(input));
    }
    let decisions = passes
        .iter()
        .enumerate()
        .map(|(index, pass)| {
            let action = match pass.status {
                PassStatus::Culled => Action::Culled,
                PassStatus::Input => Action::Input,
                PassStatus::Disabled => Action::Disabled,
                _ if !reachable[index] => Action::Skip(SkipReason::NotDemanded),
                _ if !wanted[index] => Action::Skip(SkipReason::InputUnread),
                _ if zero[index] && changed[index] && !pass.cleared => Action::Clear,
                _ if zero[index] => Action::Skip(SkipReason::ZeroInputs),
                _ if !changed[index] => Action::Cached,
                _ => Action::Run,
            };
            let runs_scene = action == Action::Run && pass.kind == WorkKind::Scene;
            let layout = pass.layout.filter(|_| runs_scene);
            Decision {
                action,
                variant: layout.map(|layout| layout.switched_off(pass.values)).unwrap_or_default(),
                outline: layout.is_some_and(|layout| !layout.outline_skipped(pass.values)),
            }
        })
        .collect();
    let still_dirty = (0..passes.len()).map(|index| changed[index] && (!wanted[index] || zero[index])).collect();
    Schedule { decisions, still_dirty }
}

/// The passes the demanded ones depend on, walking back through inputs; with
/// `read_only`, only through the inputs each pass reads at its parameters'
/// values (`@zero_skips_inputs`: combine at intensity 0 reads no blur level).
fn wanted(order: &[usize], passes: &[PassFacts], demanded: &[usize], read_only: bool) -> Vec<bool> {
    let mut wanted = vec![false; passes.len()];
    for &index in demanded {
        wanted[index] = true;
    }
    for &index in order.iter().rev() {
        let pass = &passes[index];
        if !wanted[index] {
            continue;
        }
        if let Some(input) = pass.bypassed {
            wanted[input] = true;
            continue;
        }
        if pass.kind == WorkKind::Source {
            continue;
        }
        let unread = match pass.layout {
            Some(layout) if read_only => layout.unread_inputs(pass.values),
            _ => Vec::new(),
        };
        for (slot, &input) in pass.inputs.iter().enumerate() {
            if !unread.contains(&slot) {
                wanted[input] = true;
            }
        }
    }
    wanted
}

/// The zero-preserving passes whose inputs are all known to be zero, so
/// their output is: a probed input found nothing the last time it ran, or is
/// itself such a pass.
fn zero_inputs(order: &[usize], passes: &[PassFacts]) -> Vec<bool> {
    let mut known_zero = vec![false; passes.len()];
    let mut zero = vec![false; passes.len()];
    for &index in order {
        let pass = &passes[index];
        if pass.probed_zero {
            known_zero[index] = true;
            continue;
        }
        if pass.zero_preserving && !pass.inputs.is_empty() && pass.inputs.iter().all(|&input| known_zero[input]) {
            known_zero[index] = true;
            zero[index] = true;
        }
    }
    zero
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shader::{PassInterface, ShaderSource, check_shader, embedded_shader};

    /// The reflected parameters of a built-in shader.
    fn layout(name: &str, interface: PassInterface) -> ParamLayout {
        let text = embedded_shader(name).expect("built in").to_string();
        let source = ShaderSource::new(name, text);
        check_shader(&source, interface).expect("valid").layout
    }

    /// A bloom's facts: original → bright → blur → combine(original, blur, blur, blur).
    struct Bloom {
        scene: ParamLayout,
        bright: ParamLayout,
        blur: ParamLayout,
        combine: ParamLayout,
        values: Vec<BTreeMap<String, ParamValue>>,
    }

    const ORDER: [usize; 4] = [0, 1, 2, 3];
    const COMBINE: usize = 3;

    impl Bloom {
        fn new() -> Self {
            Self {
                scene: layout("phong.wgsl", PassInterface::Scene),
                bright: layout("brightpass.wgsl", PassInterface::Filter { inputs: 1 }),
                blur: layout("blur_gaussian.wgsl", PassInterface::Filter { inputs: 1 }),
                combine: layout("combine.wgsl", PassInterface::Filter { inputs: 4 }),
                values: vec![BTreeMap::new(); 4],
            }
        }

        /// Every pass clean and needed.
        fn facts(&self) -> Vec<PassFacts<'_>> {
            let pass = |inputs: &'static [usize], kind, layout, zero_preserving, values| PassFacts {
                inputs,
                status: PassStatus::Ran,
                bypassed: None,
                kind,
                layout: Some(layout),
                values,
                zero_preserving,
                dirty: false,
                probed_zero: false,
                cleared: false,
            };
            vec![
                pass(&[], WorkKind::Scene, &self.scene, false, &self.values[0]),
                pass(&[0], WorkKind::Filter, &self.bright, false, &self.values[1]),
                pass(&[1], WorkKind::Filter, &self.blur, true, &self.values[2]),
                pass(&[0, 2, 2, 2], WorkKind::Filter, &self.combine, false, &self.values[3]),
            ]
        }
    }

    /// The name of the first parameter of `layout` that `annotated` picks:
    /// the engine, and so its tests, know parameters by their annotations.
    fn param_where(layout: &ParamLayout, annotated: impl Fn(&crate::shader::ParamInfo) -> bool) -> String {
        layout.params.iter().find(|param| annotated(param)).expect("an annotated parameter").name.clone()
    }

    /// Combine with its `@zero_skips_inputs` parameter (intensity) at zero.
    fn without_bloom(bloom: &mut Bloom) {
        let intensity = param_where(&bloom.combine, |param| !param.zero_skips.is_empty());
        bloom.values[COMBINE].insert(intensity, ParamValue::Number(0.0));
    }

    fn actions(schedule: &Schedule) -> Vec<Action> {
        schedule.decisions.iter().map(|decision| decision.action).collect()
    }

    #[test]
    fn a_change_reruns_only_what_lies_downstream() {
        let bloom = Bloom::new();
        let mut facts = bloom.facts();
        facts[1].dirty = true;
        let schedule = schedule(&ORDER, &facts, &[COMBINE]);
        assert_eq!(actions(&schedule), [Action::Cached, Action::Run, Action::Run, Action::Run]);
        assert!(schedule.has_work());
        let clean = super::schedule(&ORDER, &bloom.facts(), &[COMBINE]);
        assert!(!clean.has_work(), "nothing changed, nothing runs");
    }

    #[test]
    fn what_is_not_demanded_is_skipped_and_keeps_its_change() {
        let bloom = Bloom::new();
        let mut facts = bloom.facts();
        facts[0].dirty = true;
        let schedule = schedule(&ORDER, &facts, &[1]);
        assert_eq!(
            actions(&schedule),
            [Action::Run, Action::Run, Action::Skip(SkipReason::NotDemanded), Action::Skip(SkipReason::NotDemanded)]
        );
        assert_eq!(schedule.still_dirty, [false, false, true, true], "blur and combine catch up when shown");
    }

    #[test]
    fn a_change_kept_by_a_skipped_pass_does_not_rerun_its_readers() {
        let mut bloom = Bloom::new();
        without_bloom(&mut bloom);
        let mut facts = bloom.facts();
        facts[1].dirty = true;
        facts[2].dirty = true;
        let schedule = schedule(&ORDER, &facts, &[COMBINE]);
        assert_eq!(actions(&schedule)[COMBINE], Action::Cached, "combine reads neither bright nor blur now");
        assert!(!schedule.has_work());
        assert_eq!(schedule.still_dirty, [false, true, true, false]);
    }

    #[test]
    fn the_plans_culled_input_and_disabled_passes_stay_so() {
        let bloom = Bloom::new();
        let mut facts = bloom.facts();
        facts[0].status = PassStatus::Culled;
        facts[1].status = PassStatus::Input;
        facts[1].kind = WorkKind::Source;
        facts[2].dirty = true;
        let schedule = schedule(&ORDER, &facts, &[COMBINE]);
        assert_eq!(actions(&schedule)[..2], [Action::Culled, Action::Input]);
    }

    #[test]
    fn intensity_zero_skips_the_passes_that_only_feed_the_bloom() {
        let mut bloom = Bloom::new();
        without_bloom(&mut bloom);
        let mut facts = bloom.facts();
        facts[0].dirty = true;
        let schedule = schedule(&ORDER, &facts, &[COMBINE]);
        assert_eq!(
            actions(&schedule),
            [Action::Run, Action::Skip(SkipReason::InputUnread), Action::Skip(SkipReason::InputUnread), Action::Run]
        );
    }

    #[test]
    fn a_disabled_filter_is_bypassed_by_its_input() {
        let bloom = Bloom::new();
        let mut facts = bloom.facts();
        facts[2].status = PassStatus::Disabled;
        facts[2].bypassed = Some(1);
        facts[0].dirty = true;
        let schedule = schedule(&ORDER, &facts, &[COMBINE]);
        assert_eq!(actions(&schedule), [Action::Run, Action::Run, Action::Disabled, Action::Run]);
    }

    #[test]
    fn a_chain_with_nothing_to_work_on_is_cleared_once() {
        let bloom = Bloom::new();
        let mut facts = bloom.facts();
        facts[1].probed_zero = true;
        facts[0].dirty = true;
        let schedule = schedule(&ORDER, &facts, &[COMBINE]);
        assert_eq!(actions(&schedule), [Action::Run, Action::Run, Action::Clear, Action::Run]);
        facts[2].cleared = true;
        let again = super::schedule(&ORDER, &facts, &[COMBINE]);
        assert_eq!(actions(&again)[2], Action::Skip(SkipReason::ZeroInputs), "cleared already");
        assert!(again.still_dirty[2], "it reruns once its input has colour again");
    }

    #[test]
    fn specialisation_picks_the_variant_without_the_switched_off_term() {
        let mut bloom = Bloom::new();
        let mut facts = bloom.facts();
        facts[0].dirty = true;
        assert!(schedule(&ORDER, &facts, &[COMBINE]).decisions[0].variant.is_empty());
        let specular = param_where(&bloom.scene, |param| param.specialise.is_some());
        bloom.values[0].insert(specular, ParamValue::Number(0.0));
        let mut facts = bloom.facts();
        facts[0].dirty = true;
        assert_eq!(schedule(&ORDER, &facts, &[COMBINE]).decisions[0].variant, ["SPECULAR"]);
    }

    #[test]
    fn an_outline_of_width_zero_is_not_drawn() {
        let toon = layout("toon.wgsl", PassInterface::Scene);
        let facts = |values| {
            vec![PassFacts {
                inputs: &[],
                status: PassStatus::Ran,
                bypassed: None,
                kind: WorkKind::Scene,
                layout: Some(&toon),
                values,
                zero_preserving: false,
                dirty: true,
                probed_zero: false,
                cleared: false,
            }]
        };
        let drawn = BTreeMap::new();
        assert!(schedule(&[0], &facts(&drawn), &[0]).decisions[0].outline);
        let width = param_where(&toon, |param| param.zero_skips_outline);
        let none = BTreeMap::from([(width, ParamValue::Number(0.0))]);
        assert!(!schedule(&[0], &facts(&none), &[0]).decisions[0].outline);
    }
}
