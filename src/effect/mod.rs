//! Effects: a pass described by how it looks rather than how it is wired
//! (`(name: "bloom", effect: "bloom", inputs: ["original"], params: {…})`).
//! Before a preset is built, `expand` replaces each effect node by the
//! ordinary passes that make it at the size the preset runs at: their shape
//! and their numbers follow the size and the node's parameters, so the look
//! stays the same at every size. The generated passes are named
//! `NODE-PART`, except the last, which carries the node's own name: the
//! node's output is that pass's texture, whatever reads the node reads it.

mod bloom;
mod bloom_passes;
mod bloom_target;
mod pyramid;

use std::collections::BTreeMap;

pub use bloom::{BLOOM, BloomMethod, BloomSettings, DEFAULT_SIGMA};
pub use bloom_target::{BloomTarget, bloom_term_error, level_sigmas};
pub use pyramid::{MIN_LEVEL_TEXELS, PyramidFit, fit_pyramid, halvings_for, level_sizes};

use crate::preset::{PassDesc, PassKind, Preset};
use crate::shader::ParamValue;

/// The effects a preset may name.
pub(crate) const EFFECTS: [&str; 1] = [BLOOM];

/// Why an effect node could not be expanded.
#[derive(Clone, Debug, PartialEq, thiserror::Error)]
pub enum EffectError {
    #[error("pass {node}: {reason}")]
    Node { node: String, reason: String },
    #[error("pass {node} generates a pass {name}, but the preset already has one: rename one of them")]
    NameTaken { node: String, name: String },
}

impl EffectError {
    fn node(node: &str, reason: impl Into<String>) -> Self {
        EffectError::Node { node: node.to_string(), reason: reason.into() }
    }
}

/// A preset with its effects expanded.
#[derive(Clone, Debug, PartialEq)]
pub struct Expansion {
    /// Every pass ordinary: each node's passes stand where the node stood.
    pub preset: Preset,
    /// Each generated pass's node, by the pass's name.
    pub generated: BTreeMap<String, String>,
}

impl Expansion {
    /// Every generated pass, in order.
    pub(crate) fn passes_of_every_node(&self) -> impl Iterator<Item = &PassDesc> + '_ {
        self.preset.passes.iter().filter(|pass| self.generated.contains_key(&pass.name))
    }

    /// The generated passes of node `node`, in order (the last is the node's output).
    pub fn passes_of<'a>(&'a self, node: &'a str) -> impl Iterator<Item = &'a PassDesc> + 'a {
        self.preset.passes.iter().filter(move |pass| self.generated.get(&pass.name).is_some_and(|n| n == node))
    }
}

/// The name of part `part` of node `node`.
pub fn part_name(node: &str, part: &str) -> String {
    format!("{node}-{part}")
}

/// Whether `pass` is an effect node.
pub(crate) fn is_node(pass: &PassDesc) -> bool {
    matches!(pass.kind(), Ok(PassKind::Effect(_)))
}

/// `preset` with each effect node replaced by its passes for the preset's
/// size. A preset without nodes comes back as it is.
pub fn expand(preset: &Preset) -> Result<Expansion, EffectError> {
    let mut passes = Vec::with_capacity(preset.passes.len());
    let mut generated = BTreeMap::new();
    for pass in &preset.passes {
        let Ok(PassKind::Effect(effect)) = pass.kind() else {
            passes.push(pass.clone());
            continue;
        };
        let parts = match effect {
            BLOOM => bloom_passes::passes(pass, preset.size)?,
            other => {
                return Err(EffectError::node(
                    &pass.name,
                    format!("there is no effect {other:?} (the effects: {})", EFFECTS.join(", ")),
                ));
            }
        };
        for part in parts {
            generated.insert(part.name.clone(), pass.name.clone());
            passes.push(part);
        }
    }
    for (name, node) in &generated {
        let authored = preset.passes.iter().any(|pass| &pass.name == name && &pass.name != node);
        if authored {
            return Err(EffectError::NameTaken { node: node.clone(), name: name.clone() });
        }
    }
    Ok(Expansion { preset: Preset { passes, ..preset.clone() }, generated })
}

/// A generated filter pass of `shader` over `inputs`.
fn filter(
    name: String,
    shader: &str,
    inputs: Vec<String>,
    params: BTreeMap<String, ParamValue>,
    scale: f32,
) -> PassDesc {
    PassDesc { filter: Some(shader.to_string()), inputs, params, scale, ..PassDesc::named(&name) }
}

/// The same as a compute pass.
fn compute(
    name: String,
    shader: &str,
    inputs: Vec<String>,
    params: BTreeMap<String, ParamValue>,
    scale: f32,
) -> PassDesc {
    PassDesc { filter: None, compute: Some(shader.to_string()), ..filter(name, shader, inputs, params, scale) }
}

/// The node's one input, checked.
fn single_input<'a>(node: &'a PassDesc, effect: &str) -> Result<&'a str, EffectError> {
    match node.inputs.as_slice() {
        [input] => Ok(input),
        inputs => Err(EffectError::node(
            &node.name,
            format!("the {effect} effect reads one input (the image it works on), but {} are listed", inputs.len()),
        )),
    }
}
