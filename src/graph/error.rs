//! Everything that can go wrong between a preset and its textures, each
//! message naming the passes (and files) involved.

use crate::gpu::GpuError;
use crate::image_file::ImageError;
use crate::preset::PassKindError;
use crate::scene::ModelError;
use crate::shader::{Diagnostic, ParamError, SourceError};

/// Why a graph could not be compiled, built or run.
#[derive(Debug, thiserror::Error)]
pub enum GraphError {
    #[error("two passes are called {0:?}: pass names must be unique (each names a texture)")]
    DuplicatePass(String),
    #[error("pass {pass} reads {input:?}, which is not a pass of this preset")]
    UnknownInput { pass: String, input: String },
    #[error("{0:?} is not a pass of this preset (its passes: {1})")]
    UnknownPass(String, String),
    #[error("the passes {} form a cycle: each needs the next's output", .0.join(" → "))]
    Cycle(Vec<String>),
    #[error("pass {needed} is disabled, but {by} needs its output: enable it or remove it from {by}'s inputs")]
    DisabledNeeded { needed: String, by: String },
    #[error("pass {pass}: {reason}")]
    Pass { pass: String, reason: String },
    #[error("pass {pass}: {diagnostic}")]
    Shader { pass: String, diagnostic: Box<Diagnostic> },
    #[error("pass {pass}: {error}")]
    Source { pass: String, error: SourceError },
    #[error("pass {pass}: {error}")]
    Param { pass: String, error: ParamError },
    #[error(transparent)]
    Kind(#[from] PassKindError),
    #[error("pass {pass}: {error}")]
    Image { pass: String, error: ImageError },
    #[error(transparent)]
    Model(#[from] ModelError),
    #[error(transparent)]
    Gpu(#[from] GpuError),
}

impl GraphError {
    /// The GPU error behind this one, where there is one.
    pub fn gpu(&self) -> Option<&GpuError> {
        match self {
            GraphError::Gpu(error) => Some(error),
            _ => None,
        }
    }

    /// A pass-specific error with a reason.
    pub fn pass(pass: &str, reason: impl Into<String>) -> Self {
        GraphError::Pass { pass: pass.to_string(), reason: reason.into() }
    }
}
