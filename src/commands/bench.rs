//! `shaderlab bench`: prints the table of the blur variants (time against
//! error), the σ sweep, and writes the CSV and the plot; or, with `--soak`,
//! runs the soak and fails if anything grew.

use std::io::IsTerminal;
use std::path::PathBuf;

use crate::bench::{
    BenchOptions, BenchProgress, BenchRow, ScipyTiming, VARIANTS, run, sigma_sweep, soak, time_scipy, write_csv,
    write_plot,
};
use crate::effect::{BLOOM, level_sigmas, part_name};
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
        "{:>9}  {:<16} {:>9.2} {:>9.2} {:>7.2} {:>9.2} {:>10.3e} {:<7} {:>10.3e} {:>10.3e} {:>7.1}   {}",
        format!("{}x{}", row.size.0, row.size.1),
        row.variant,
        row.ms,
        row.wall_ms,
        row.copies,
        row.ms / megapixels,
        row.bloom.rel_rms,
        row.worst_picture,
        row.median_rel_rms,
        row.bloom.max_abs,
        row.bloom.psnr,
        levels,
    );
}

/// The size the speed goals are stated at.
const GOAL_SIZE: (u32, u32) = (1920, 1080);

/// The speed goals (`docs/bloom.md`, "The bounds") checked on the rows measured at `size`.
fn print_speed_goals(size: (u32, u32), rows: &[BenchRow]) {
    let row = |name: &str| rows.iter().find(|row| row.size == size && row.variant == name);
    let mark = |met: bool| if met { "met" } else { "NOT met" };
    println!("\ngoals at {}x{}:", size.0, size.1);
    if let Some(default) = row(crate::bench::DEFAULT_VARIANT) {
        println!(
            "  default ({}): {:.2} copies (≤ 3.3: {})",
            default.variant,
            default.copies,
            mark(default.copies <= 3.3)
        );
        if let Some(seed) = row("seed") {
            let speedup = seed.ms / default.ms;
            println!("  default: {speedup:.1}× the seed's chain (≥ 20×: {})", mark(speedup >= 20.0));
        }
        // The floor every bloom pays: its bright pass and its final pass, each reading and writing the full size.
        let pass = |name: &str| default.passes.iter().find(|(pass, _)| pass == name).map(|(_, ms)| *ms);
        if let (Some(bright), Some(last)) = (pass(&part_name(BLOOM, "bright")), pass(BLOOM)) {
            let ratio = default.ms / (bright + last);
            println!(
                "  default: {ratio:.2}× its own bright and final passes ({bright:.1} + {last:.1} ms; ≤ 1.15×: {})",
                mark(ratio <= 1.15)
            );
        }
    }
}

/// The accuracy bounds (`docs/bloom.md`, "The bounds") checked on every row: the bloom
/// term's relative RMS against the target.
fn print_accuracy_goals(rows: &[BenchRow]) {
    let bound =
        |variant: &str| crate::effect::BloomMethod::from_name(variant).and_then(crate::effect::BloomMethod::bound);
    let missed: Vec<String> = rows
        .iter()
        .filter_map(|row| {
            let bound = bound(&row.variant)?;
            (row.bloom.rel_rms.is_nan() || row.bloom.rel_rms > bound).then(|| {
                format!(
                    "{} at {}x{} on {}: {:.3} % (bound {} %)",
                    row.variant,
                    row.size.0,
                    row.size.1,
                    row.worst_picture,
                    100.0 * row.bloom.rel_rms,
                    100.0 * bound
                )
            })
        })
        .collect();
    if missed.is_empty() {
        println!(
            "\naccuracy: every variant within its bound at every size on every picture (gaussian 0.1 %, gaussian-mip 0.5 %, pyramid and dual 2 %)"
        );
    } else {
        println!("\naccuracy: NOT met by {}", missed.join("; "));
    }
}

/// A row whose frames took this many times their timestamps by the clock is
/// named under the table: other rows keep within a few % of theirs.
const TIMESTAMP_GAP: f64 = 2.0;

/// The least gap that counts, ms: a small frame's submit and read-back alone
/// can be twice its GPU time.
const TIMESTAMP_GAP_MS: f64 = 50.0;

/// The rows whose wall time is far past their timestamps, one line each:
/// there the adapter's timestamps miss work (llvmpipe's around a compute
/// dispatch), and their `GPU ms` and copies understate them.
fn timestamp_gaps(rows: &[BenchRow]) -> Vec<String> {
    rows.iter()
        .filter(|row| row.wall_ms > TIMESTAMP_GAP * row.ms && row.wall_ms - row.ms > TIMESTAMP_GAP_MS)
        .map(|row| {
            format!(
                "timestamps: {} at {}x{} took {:.1}× its GPU ms by the clock ({:.0} against {:.0} ms): \
                 this adapter's timestamps miss part of its work, so its GPU ms and copies understate it",
                row.variant,
                row.size.0,
                row.size.1,
                row.wall_ms / row.ms,
                row.wall_ms,
                row.ms
            )
        })
        .collect()
}

fn print_timestamp_gaps(rows: &[BenchRow]) {
    let gaps = timestamp_gaps(rows);
    if !gaps.is_empty() {
        println!("\n{}", gaps.join("\n"));
    }
}

/// SciPy's time for the three levels at `size`, against the default variant's.
fn print_scipy(size: (u32, u32), rows: &[BenchRow]) {
    let label = format!("SciPy gaussian_filter, the three levels at {}x{} (f32, CPU)", size.0, size.1);
    match time_scipy(size, level_sigmas(size.1)) {
        ScipyTiming::Measured(ms) => {
            let default = rows.iter().find(|row| row.size == size && row.variant == crate::bench::DEFAULT_VARIANT);
            let ratio = default.map(|row| format!(": {:.0}× the default's GPU time", ms / row.ms)).unwrap_or_default();
            println!("\n{label}: {ms:.1} ms{ratio}");
        }
        ScipyTiming::Skipped(reason) => println!("\n{label}: skipped ({reason})"),
    }
}

pub fn run_bench(gpu: &GpuContext, options: &BenchOptions, outputs: &BenchOutputs) -> anyhow::Result<Vec<BenchRow>> {
    println!(
        "adapter: {} ({}); {} timed frames after 2 warm-up ones, medians",
        gpu.adapter_name(),
        gpu.backend_name(),
        options.frames
    );
    for method in VARIANTS {
        println!("  {:<16} {}", method.name(), method.description());
    }
    println!(
        "\n{:>9}  {:<16} {:>9} {:>9} {:>7} {:>9} {:>10} {:<7} {:>10} {:>10} {:>7}   level rel RMS (1, 2, 3)",
        "size", "variant", "GPU ms", "wall ms", "copies", "ms/Mpx", "worst RMS", "on", "median", "max abs", "PSNR"
    );
    println!("  (the bloom term's relative RMS: the worst picture's, on it, and the median over the pictures)");
    // llvmpipe's timestamps around a compute dispatch miss most of its work:
    // the wall time of the same frames is the check.
    println!("  (GPU ms from timestamp queries; wall ms the same frames by the clock)");
    // A slow row takes tens of seconds: say which one is running, on a terminal only.
    let terminal = std::io::stderr().is_terminal();
    let rows = run(gpu, options, |progress| match progress {
        BenchProgress::Target { size, picture, cached } if terminal => {
            let how = if cached { "reading the cached exact target" } else { "computing the exact target (f64)" };
            eprint!("\r\x1b[2K  {how} at {}x{} of {picture}…", size.0, size.1);
        }
        BenchProgress::Target { .. } => {}
        BenchProgress::Measuring { size, variant, picture } if terminal => {
            eprint!("\r\x1b[2K  measuring {variant} at {}x{} on {picture}…", size.0, size.1);
        }
        BenchProgress::Measuring { .. } => {}
        BenchProgress::Measured(row) => {
            if terminal {
                eprint!("\r\x1b[2K");
            }
            print_row(row);
        }
    })?;
    print_timestamp_gaps(&rows);
    print_accuracy_goals(&rows);
    if options.sizes.contains(&GOAL_SIZE) {
        print_speed_goals(GOAL_SIZE, &rows);
    }
    if let Some(&size) = options.sizes.last() {
        print_scipy(size, &rows);
    }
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
        write_plot(path, &rows)?;
        println!("wrote {}", path.display());
    }
    Ok(rows)
}

/// The presets the soak runs: the default bloom, and the feedback example.
const SOAKED: [&str; 2] = ["presets/bloom.ron", "presets/accumulate.ron"];

/// `bench --soak FRAMES`: each of `SOAKED`, `frames` frames at `size`; fails if anything grew in either.
pub fn run_soak(gpu: &GpuContext, size: (u32, u32), frames: usize) -> anyhow::Result<()> {
    let mut grew = Vec::new();
    for preset in SOAKED {
        let preset = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join(preset);
        grew.extend(
            soak_one(gpu, &preset, size, frames)?.into_iter().map(|line| format!("{}: {line}", preset.display())),
        );
    }
    if grew.is_empty() {
        println!("nothing grew");
        Ok(())
    } else {
        anyhow::bail!("the soak grew: {}", grew.join("; "))
    }
}

/// One preset's soak, printed; returns what grew.
fn soak_one(
    gpu: &GpuContext,
    preset: &std::path::Path,
    size: (u32, u32),
    frames: usize,
) -> anyhow::Result<Vec<String>> {
    println!("soak: {} × {frames} frames at {}x{} on {}", preset.display(), size.0, size.1, gpu.adapter_name());
    let report = soak(gpu, preset, size, frames)?;
    println!("{:>18} {:>14} {:>14}", "", "after warm-up", "at the end");
    for ((name, start), (_, end)) in report.start.objects().into_iter().zip(report.end.objects()) {
        println!("{name:>18} {start:>14} {end:>14}");
    }
    let mib = |bytes: u64| bytes as f64 / 1048576.0;
    println!(
        "{:>18} {:>10.1} MiB {:>10.1} MiB",
        "resident memory",
        mib(report.start.resident_bytes),
        mib(report.end.resident_bytes)
    );
    println!("mean wall time per frame: {:.2} ms\n", report.mean_frame_ms);
    Ok(report.growth())
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(variant: &str, ms: f64, wall_ms: f64) -> BenchRow {
        BenchRow {
            size: (960, 540),
            variant: variant.to_string(),
            ms,
            wall_ms,
            copy_ms: 1.0,
            copies: ms,
            bloom: crate::reference::ErrorStats::default(),
            worst_picture: "noise".to_string(),
            median_rel_rms: 0.0,
            pictures: Vec::new(),
            level_rel_rms: None,
            passes: Vec::new(),
        }
    }

    #[test]
    fn only_rows_far_past_their_timestamps_are_named() {
        let rows = [
            row("gaussian", 700.0, 714.0),
            row("gaussian-compute", 1500.0, 4700.0),
            // Twice its timestamps, but by less than a frame's fixed costs.
            row("copy", 2.0, 9.0),
        ];
        let gaps = timestamp_gaps(&rows);
        assert_eq!(gaps.len(), 1, "{gaps:?}");
        assert!(gaps[0].starts_with("timestamps: gaussian-compute at 960x540 took 3.1× its GPU ms"), "{}", gaps[0]);
    }
}
