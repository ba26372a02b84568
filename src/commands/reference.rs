//! `shaderlab reference`: a filter pass evaluated exactly at every texel,
//! written as an EXR, with the GPU's error against it (max abs, rel RMS,
//! PSNR) printed or as one JSON object.

use std::path::Path;

use serde_json::json;

use crate::gpu::GpuContext;
use crate::image_file::write_image;
use crate::job::{JobOptions, reference_of_pass};

pub fn run(
    gpu: &GpuContext,
    preset: &Path,
    options: &JobOptions,
    pass: &str,
    output: &Path,
    json: bool,
) -> anyhow::Result<()> {
    let report = reference_of_pass(gpu, preset, options, pass)?;
    write_image(output, &report.reference)?;
    let stats = &report.stats;
    let fault = report.first_fault.as_ref().map(|((x, y), fault)| {
        json!({"pixel": [x, y], "file": fault.at.file, "line": fault.at.line, "column": fault.at.column, "kind": fault.kind, "message": fault.message})
    });
    if json {
        let psnr = if stats.psnr.is_finite() { json!(stats.psnr) } else { json!(null) };
        println!(
            "{}",
            json!({
                "pass": report.pass,
                "size": [report.size.0, report.size.1],
                "max_abs": stats.max_abs,
                "rel_rms": stats.rel_rms,
                "psnr": psnr,
                "ms": report.ms,
                "discarded": report.discarded,
                "compiled_texels": report.compiled_texels,
                "first_fault": fault,
                "outputs": [output],
            })
        );
        return Ok(());
    }
    println!(
        "{pass} ({}×{}) evaluated exactly in {:.0} ms; the GPU against it: max abs {:.3e}, rel RMS {:.3e}, PSNR {:.1} dB",
        report.size.0, report.size.1, report.ms, stats.max_abs, stats.rel_rms, stats.psnr
    );
    if let Some(((x, y), fault)) = &report.first_fault {
        println!(
            "first fault at {x},{y}: {}:{}:{}: {}: {}",
            fault.at.file, fault.at.line, fault.at.column, fault.kind, fault.message
        );
    }
    println!("wrote {}", output.display());
    Ok(())
}
