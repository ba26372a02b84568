//! `shaderlab diff A B`: the figures and FLIP of B against A, as text or
//! one JSON object, an optional FLIP heat map, and limits that fail the
//! command (exit 1) for CI.

use std::io::Write;
use std::path::{Path, PathBuf};

use crate::compare::{Comparison, compare_files};

/// What `diff` was asked.
pub struct DiffArgs {
    pub a: PathBuf,
    pub b: PathBuf,
    pub json: bool,
    pub heatmap: Option<PathBuf>,
    pub max_flip: Option<f64>,
    pub max_rel_rms: Option<f64>,
}

/// The limits `comparison` exceeds, one line each.
fn exceeded(comparison: &Comparison, args: &DiffArgs) -> Vec<String> {
    let mut over = Vec::new();
    if let Some(limit) = args.max_flip.filter(|&limit| comparison.flip.is_nan() || comparison.flip > limit) {
        over.push(format!("FLIP {:.6} is above --max-flip {limit}", comparison.flip));
    }
    if let Some(limit) =
        args.max_rel_rms.filter(|&limit| comparison.figures.rel_rms.is_nan() || comparison.figures.rel_rms > limit)
    {
        over.push(format!("rel RMS {:.6} is above --max-rel-rms {limit}", comparison.figures.rel_rms));
    }
    over
}

fn text(comparison: &Comparison, a: &Path, b: &Path) -> String {
    let figures = &comparison.figures;
    let psnr = if figures.psnr.is_finite() { format!("{:.2} dB", figures.psnr) } else { "∞ (identical)".to_string() };
    format!(
        "{} against {}: {}×{}, {} values\nmax abs   {:.6}\nmean abs  {:.6}\nrel RMS   {:.6}\nPSNR      {psnr}\nFLIP      {:.6}\n",
        b.display(),
        a.display(),
        comparison.width,
        comparison.height,
        comparison.values,
        figures.max_abs,
        figures.mean_abs,
        figures.rel_rms,
        comparison.flip,
    )
}

/// Compares, prints, writes the heat map; returns whether every limit holds.
pub fn run(args: &DiffArgs, out: &mut impl Write) -> anyhow::Result<bool> {
    let (comparison, map) = compare_files(&args.a, &args.b)?;
    if let Some(path) = &args.heatmap {
        map.write_heatmap(path)?;
    }
    let over = exceeded(&comparison, args);
    if args.json {
        let mut object = serde_json::to_value(&comparison)?;
        object["a"] = args.a.display().to_string().into();
        object["b"] = args.b.display().to_string().into();
        object["within_limits"] = over.is_empty().into();
        writeln!(out, "{object}")?;
    } else {
        write!(out, "{}", text(&comparison, &args.a, &args.b))?;
    }
    for line in &over {
        eprintln!("over the limit: {line}");
    }
    Ok(over.is_empty())
}
