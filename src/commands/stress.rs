//! `shaderlab stress`: runs every case, prints the table (or one JSON
//! object), and fails if a case did.

use crate::gpu::GpuContext;
use crate::stress::{CaseResult, CaseSelection, Verdict, run_cases};

fn row(result: &CaseResult) {
    let reference = result.reference_error.map(|e| format!("{e:.2e}")).unwrap_or_else(|| "—".into());
    let verdict = match result.verdict {
        Verdict::Pass => "pass",
        Verdict::Fail => "FAIL",
    };
    println!(
        "{:<58} {:<10} {:>12.4e} {:>5} {:>5} {:>10}  {verdict} {}",
        result.case, result.pass, result.largest, result.nan_count, result.infinite_count, reference, result.note
    );
}

/// Runs every case and prints them; an error when any failed.
pub fn run(gpu: &GpuContext, json: bool) -> anyhow::Result<()> {
    if !json {
        println!(
            "{:<58} {:<10} {:>12} {:>5} {:>5} {:>10}  verdict",
            "case", "pass", "largest", "NaN", "inf", "ref error"
        );
    }
    let results = run_cases(gpu, CaseSelection::All, |result| {
        if !json {
            row(result);
        }
    })?;
    let failed = results.iter().filter(|r| r.verdict == Verdict::Fail).count();
    if json {
        println!("{}", serde_json::json!({"adapter": gpu.adapter_name(), "cases": results, "failed": failed}));
    } else {
        println!("\n{} passed, {} failed", results.len() - failed, failed);
    }
    if failed > 0 { Err(anyhow::anyhow!("{failed} stress case(s) failed")) } else { Ok(()) }
}
