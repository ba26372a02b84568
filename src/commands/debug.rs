//! `shaderlab debug`: one pixel of a filter pass evaluated on the CPU, its
//! trace printed line by line (each named value in f32 and exactly), the
//! colour both ways beside the GPU's texel, and the first fault; or all of
//! it as one JSON object.

use std::path::Path;

use crate::gpu::GpuContext;
use crate::job::{JobOptions, debug_pixel};

pub fn run(
    gpu: &GpuContext,
    preset: &Path,
    options: &JobOptions,
    pass: &str,
    pixel: (u32, u32),
    json: bool,
) -> anyhow::Result<()> {
    let report = debug_pixel(gpu, preset, options, pass, pixel)?;
    if json {
        println!("{}", report.json());
        return Ok(());
    }
    println!("{pass} at {},{} — each named value as the GPU computes it (f32), and exactly (f64):", pixel.0, pixel.1);
    for entry in &report.debug.trace {
        println!(
            "  {}:{:<4} {:<16} {}   (exactly {})",
            entry.at.file,
            entry.at.line,
            entry.name,
            entry.value.display(false),
            entry.value.display(true)
        );
    }
    match &report.debug.result {
        Some(value) => println!("result: {}   (exactly {})", value.display(false), value.display(true)),
        None => println!("result: the fragment is discarded"),
    }
    println!("GPU:    ({})", report.gpu.map(|v| v.to_string()).join(", "));
    match &report.debug.fault {
        Some(fault) => {
            println!(
                "first fault: {}:{}:{}: {}: {}",
                fault.at.file, fault.at.line, fault.at.column, fault.kind, fault.message
            );
        }
        None => println!("first fault: none"),
    }
    Ok(())
}
