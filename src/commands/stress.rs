//! `shaderlab stress`: runs every case, prints the table (or one JSON
//! object), and reports whether all passed.

use crate::gpu::GpuContext;
use crate::stress::{CaseResult, Verdict, cases, run_case};

/// Runs the cases (all, or only the light ones for a bounded run) and prints them.
pub fn run(gpu: &GpuContext, json: bool, include_heavy: bool) -> anyhow::Result<Vec<CaseResult>> {
    let scratch = tempfile_dir()?;
    let max_texture = gpu.device.limits().max_texture_dimension_2d;
    let mut results = Vec::new();
    if !json {
        println!(
            "{:<58} {:<10} {:>12} {:>5} {:>5} {:>10}  verdict",
            "case", "pass", "largest", "NaN", "inf", "ref error"
        );
    }
    for case in cases(max_texture).iter().filter(|case| include_heavy || !case.heavy) {
        let result = run_case(gpu, case, &scratch);
        if !json {
            let reference = result.reference_error.map(|e| format!("{e:.2e}")).unwrap_or_else(|| "—".into());
            let verdict = match result.verdict {
                Verdict::Pass => "pass",
                Verdict::Fail => "FAIL",
            };
            println!(
                "{:<58} {:<10} {:>12.4e} {:>5} {:>5} {:>10}  {verdict} {}",
                result.case,
                result.pass,
                result.largest,
                result.nan_count,
                result.infinite_count,
                reference,
                result.note
            );
        }
        results.push(result);
    }
    let _ = std::fs::remove_dir_all(&scratch);
    let failed = results.iter().filter(|r| r.verdict == Verdict::Fail).count();
    if json {
        println!("{}", serde_json::json!({"adapter": gpu.adapter_name(), "cases": results, "failed": failed}));
    } else {
        println!("\n{} passed, {} failed", results.len() - failed, failed);
    }
    Ok(results)
}

/// A fresh folder for the generated models.
fn tempfile_dir() -> anyhow::Result<std::path::PathBuf> {
    let dir = std::env::temp_dir().join(format!("shaderlab-stress-{}", std::process::id()));
    std::fs::create_dir_all(&dir)?;
    Ok(dir)
}
