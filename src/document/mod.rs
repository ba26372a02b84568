//! The document: the preset as the user wrote it, and its expansion — each
//! effect node replaced by the ordinary passes that make it at the preset's
//! size (`crate::effect`). It is the one owner of the values: every change
//! of a parameter or of the scene comes here, is kept in both, and is handed
//! to the renderer built from it (`edit.rs`). The expansion is made here and
//! nowhere else, once per change that can alter it; the engine below
//! (`crate::graph`) only ever sees ordinary passes.

mod edit;

use std::path::Path;

use crate::effect::{EffectError, Expansion, expand};
use crate::gpu::GpuContext;
use crate::graph::{GraphError, RenderRequest, Renderer};
use crate::preset::{PassDesc, Preset};

/// A preset as authored and as expanded for its size.
#[derive(Clone, Debug, PartialEq)]
pub struct Document {
    authored: Preset,
    /// The authored preset with its nodes expanded; where a node cannot be
    /// (`refusal`), the authored preset as it is, with nothing generated.
    expansion: Expansion,
    /// Why the nodes could not be expanded, where they could not: such a
    /// document can be read and edited, not built.
    refusal: Option<EffectError>,
}

impl Document {
    /// The document of `authored`, its nodes expanded: the one place effect
    /// nodes become passes (an edit of a node makes a new document).
    pub fn new(authored: Preset) -> Self {
        let (expansion, refusal) = match expand(&authored) {
            Ok(expansion) => (expansion, None),
            Err(error) => (Expansion { preset: authored.clone(), generated: Default::default() }, Some(error)),
        };
        Self { authored, expansion, refusal }
    }

    /// The preset as authored, with the values and scene set since: what is
    /// saved, exported and shown as the preset's own passes.
    pub fn authored(&self) -> &Preset {
        &self.authored
    }

    /// The preset with its effect nodes expanded: every pass a renderer
    /// builds, each node's generated passes where the node stands.
    pub fn expansion(&self) -> &Expansion {
        &self.expansion
    }

    /// The expanded preset, or why the nodes could not be expanded.
    pub fn built(&self) -> Result<&Preset, GraphError> {
        match &self.refusal {
            Some(error) => Err(engine_error(error.clone())),
            None => Ok(&self.expansion.preset),
        }
    }

    /// The node that generated pass `name`, where one did.
    pub(crate) fn node_of(&self, name: &str) -> Option<&str> {
        self.expansion.generated.get(name).map(String::as_str)
    }

    /// A pass of the document: an authored one, or one a node generated.
    pub fn pass(&self, name: &str) -> Option<&PassDesc> {
        self.authored.pass(name).or_else(|| self.expansion.preset.pass(name))
    }

    /// The renderer of this document for `request`; relative paths resolve
    /// against `base_dir`.
    pub fn build(&self, gpu: &GpuContext, base_dir: &Path, request: &RenderRequest) -> Result<Renderer, GraphError> {
        Renderer::new(gpu, self.built()?, base_dir, request)
    }
}

/// An expansion's refusal as the engine reports errors, naming the node.
fn engine_error(error: EffectError) -> GraphError {
    match error {
        EffectError::Node { node, reason } => GraphError::Pass { pass: node, reason },
        EffectError::NameTaken { node, name } => GraphError::Pass {
            pass: node,
            reason: format!("it generates a pass {name}, but the preset already has one: rename one of them"),
        },
    }
}
