//! `shaderlab bench`: blur variants of the bloom measured run time against
//! error, in one run on one device — each variant's GPU time per pass, the
//! time of a one-tap copy at the same size (so costs read as "copies"), and
//! the error of its bloom term and of each blur level against an f64 target;
//! and the soak, which counts what stays alive over thousands of frames.

mod error;
mod plot;
mod pyramid;
mod run;
mod scipy;
mod soak;
mod target;
mod variants;

pub use error::BenchError;
pub use plot::write_plot;
pub use pyramid::{
    MIN_LEVEL_TEXELS, PyramidFit, bright_halvings, chain_passes, fit_weights, halvings_for, level_sizes, refit_preset,
};
pub use run::{BenchOptions, BenchProgress, BenchRow, SigmaRow, run, sigma_sweep, write_csv};
pub use scipy::{ScipyTiming, time_scipy};
pub use soak::{LiveCounts, RESIDENT_SLACK_BYTES, SoakReport, soak};
pub use target::{BloomTarget, level_sigmas};
pub use variants::{DEFAULT_VARIANT, Levels, VARIANTS, Variant};
