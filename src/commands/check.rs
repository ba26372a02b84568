//! `shaderlab check`: every problem on its own `error:` line, or one line
//! saying what was checked.

use std::path::Path;

use crate::job::check_paths;

/// Checks `paths` and prints the outcome; true when nothing was wrong.
pub fn run(paths: &[impl AsRef<Path>]) -> bool {
    let report = check_paths(paths);
    for problem in &report.problems {
        eprintln!("error: {problem}");
    }
    if report.problems.is_empty() {
        let plural = |n: usize, word: &str| format!("{n} {word}{}", if n == 1 { "" } else { "s" });
        println!("checked {} and {}: no problems", plural(report.presets, "preset"), plural(report.shaders, "shader"));
    }
    report.problems.is_empty()
}
