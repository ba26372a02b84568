//! `shaderlab bench`: prints the table of the blur variants (time against
//! error), the σ sweep, and writes the CSV and the plot.

use std::path::PathBuf;

use crate::bench::{BenchOptions, BenchRow, VARIANTS, run, sigma_sweep, write_csv, write_plot};
use crate::gpu::GpuContext;

/// The command's options besides those of the measurement.
pub struct BenchOutputs {
    pub csv: Option<PathBuf>,
    pub plot: Option<PathBuf>,
    /// Also sweep σ from 2 to 64 pixels at the first size.
    pub sigma_sweep: bool,
}

fn print_row(row: &BenchRow) {
    let megapixels = f64::from(row.size.0) * f64::from(row.size.1) / 1e6;
    let levels = match row.level_rel_rms {
        Some(errors) => errors.map(|error| format!("{error:.2e}")).join(" "),
        None => "(one chain for all three)".to_string(),
    };
    println!(
        "{:>9}  {:<16} {:>9.2} {:>7.2} {:>9.2} {:>10.3e} {:>10.3e} {:>7.1}   {}",
        format!("{}x{}", row.size.0, row.size.1),
        row.variant,
        row.ms,
        row.copies,
        row.ms / megapixels,
        row.bloom.rel_rms,
        row.bloom.max_abs,
        row.bloom.psnr,
        levels,
    );
}

pub fn run_bench(gpu: &GpuContext, options: &BenchOptions, outputs: &BenchOutputs) -> anyhow::Result<Vec<BenchRow>> {
    println!(
        "adapter: {} ({}); {} timed frames after 2 warm-up ones, medians",
        gpu.adapter_name(),
        gpu.backend_name(),
        options.frames
    );
    for variant in VARIANTS {
        println!("  {:<16} {}", variant.name, variant.description);
    }
    println!(
        "\n{:>9}  {:<16} {:>9} {:>7} {:>9} {:>10} {:>10} {:>7}   level rel RMS (1, 2, 3)",
        "size", "variant", "GPU ms", "copies", "ms/Mpx", "rel RMS", "max abs", "PSNR"
    );
    let rows = run(gpu, options, print_row)?;
    if let (true, Some(&size)) = (outputs.sigma_sweep, options.sizes.first()) {
        println!("\nσ sweep at {}x{} (all three levels at σ), post chain GPU ms:", size.0, size.1);
        for row in sigma_sweep(gpu, options, size, &[2.0, 4.0, 8.0, 16.0, 32.0, 64.0])? {
            println!("  {:<16} σ = {:>4} px  {:>9.2} ms", row.variant, row.sigma, row.ms);
        }
    }
    if let Some(path) = &outputs.csv {
        write_csv(path, &rows)?;
        println!("\nwrote {}", path.display());
    }
    if let Some(path) = &outputs.plot {
        write_plot(path, &rows).map_err(anyhow::Error::msg)?;
        println!("wrote {}", path.display());
    }
    Ok(rows)
}
