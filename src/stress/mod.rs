//! `shaderlab stress`: every built-in preset and variant under hostile
//! inputs — NaN, ±∞, huge, negative and denormal texels, parameters at and
//! past their edges, degenerate geometry, extreme sizes — each case judged
//! on panics, non-finite or out-of-range texels, and, where an f64
//! reference applies, its error.

mod cases;
mod run;

pub use cases::{Check, Expect, Hostile, StressCase, cases};
pub use run::{CaseResult, CaseSelection, Verdict, run_case, run_cases};
