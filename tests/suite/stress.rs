//! The stress suite in its bounded form: every case but the heavy ones (a
//! million-triangle mesh) at the cases' small sizes, on the real adapter.

use crate::common;

use shaderlab::stress::{CaseSelection, Verdict, run_cases};

#[test]
fn every_stress_case_passes() {
    let gpu = common::gpu();
    let results = run_cases(&gpu, CaseSelection::Light, |result| println!("{}: {:?}", result.case, result.verdict))
        .expect("runs");
    assert!(results.len() >= 60, "only {} cases", results.len());
    let failed: Vec<String> =
        results.iter().filter(|r| r.verdict == Verdict::Fail).map(|r| format!("{}: {}", r.case, r.note)).collect();
    assert!(failed.is_empty(), "failed cases:\n{}", failed.join("\n"));
    assert!(results.iter().any(|r| r.reference_error.is_some()), "some cases compare with an f64 reference");
}
