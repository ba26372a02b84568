//! `shaderlab bench`: the bloom node's methods (the variants) measured run
//! time against error, in one run on one device — each variant's GPU time per pass, the
//! time of a one-tap copy at the same size (so costs read as "copies"), and
//! the error of its bloom term and of each blur level against an f64 target;
//! and the soak, which counts what stays alive over thousands of frames.

mod error;
mod pictures;
mod plot;
mod run;
mod scipy;
mod soak;
mod target_cache;

pub use error::BenchError;
pub use pictures::{Picture, pictures_named};
pub use plot::write_plot;
pub use run::{BenchOptions, BenchProgress, BenchRow, SigmaRow, run, sigma_sweep, write_csv};
pub use run::{DEFAULT_SIZES, DEFAULT_VARIANT, VARIANTS};
pub use scipy::{ScipyTiming, time_scipy};
pub use soak::{LiveCounts, RESIDENT_SLACK_BYTES, SoakReport, soak};
pub use target_cache::{TargetFile, cache_folder};
