//! Why a benchmark or the soak could not run or write its results.

use std::path::PathBuf;

use crate::gpu::GpuError;
use crate::graph::GraphError;
use crate::image_file::ImageError;
use crate::job::JobError;
use crate::preset::PresetError;

/// What stopped a measurement.
#[derive(Debug, thiserror::Error)]
pub enum BenchError {
    #[error("the benchmark reads its presets from {}: {error}", path.display())]
    Preset { path: PathBuf, error: Box<JobError> },
    #[error(transparent)]
    Parse(#[from] Box<PresetError>),
    #[error(transparent)]
    Graph(Box<GraphError>),
    #[error(transparent)]
    Gpu(#[from] GpuError),
    #[error(transparent)]
    Image(#[from] ImageError),
    #[error("the adapter has no timestamp queries: the benchmark needs them")]
    NoTimestamps,
    #[error("{preset} has no pass {pass}")]
    MissingPass { preset: String, pass: String },
    #[error("{preset}: the bloom node's settings: {reason}")]
    Setting { preset: String, reason: String },
    #[error("--variant {name}: no such variant (this build has {known})")]
    UnknownVariant { name: String, known: String },
    #[error("no frames after the warm-up")]
    NoFrames,
    #[error("no picture to measure on: give --picture NAME or --input IMAGE")]
    NoPictures,
    #[error("--picture {name}: no such picture (the set is {known})")]
    UnknownPicture { name: String, known: String },
    #[error("{}: {reason}", path.display())]
    Write { path: PathBuf, reason: String },
    #[error("the plot: {0}")]
    Plot(String),
}

impl BenchError {
    /// The GPU error behind this one, where there is one.
    pub fn gpu(&self) -> Option<&GpuError> {
        match self {
            BenchError::Gpu(error) => Some(error),
            BenchError::Graph(error) => error.gpu(),
            BenchError::Preset { error, .. } => error.gpu(),
            _ => None,
        }
    }
}

impl From<GraphError> for BenchError {
    fn from(error: GraphError) -> Self {
        BenchError::Graph(Box::new(error))
    }
}
