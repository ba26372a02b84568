//! The offline alternative a user would reach for: SciPy's `gaussian_filter`
//! on the same three levels at the same size, timed by Python where Python
//! with SciPy is installed, so the benchmark can say how the GPU chain compares.

use std::process::Command;

/// The timing script: three Gaussian levels of an RGB float32 image, the
/// picture mirrored past its edge (`mode="reflect"`) and cut at 4σ like the
/// `gaussian` variant, median of five runs.
const SCRIPT: &str = r#"
import sys, time
import numpy as np
from scipy.ndimage import gaussian_filter
width, height = int(sys.argv[1]), int(sys.argv[2])
sigmas = [float(s) for s in sys.argv[3:6]]
image = np.random.default_rng(0).random((height, width, 3), dtype=np.float32)
times = []
for _ in range(5):
    start = time.perf_counter()
    bloom = sum(gaussian_filter(image, sigma=(s, s, 0), mode="reflect", truncate=4.0) for s in sigmas)
    times.append(time.perf_counter() - start)
print(sorted(times)[2] * 1000.0)
"#;

/// SciPy's time for the three levels, or why there is none.
#[derive(Clone, Debug, PartialEq)]
pub enum ScipyTiming {
    /// Median wall time, ms.
    Measured(f64),
    /// Why it was skipped (no Python, no SciPy, …).
    Skipped(String),
}

/// Times SciPy on an image of `size` with the three `sigmas` (pixels).
pub fn time_scipy((width, height): (u32, u32), sigmas: [f64; 3]) -> ScipyTiming {
    let mut command = Command::new("python3");
    command.arg("-c").arg(SCRIPT).arg(width.to_string()).arg(height.to_string());
    command.args(sigmas.map(|sigma| sigma.to_string()));
    let output = match command.output() {
        Ok(output) => output,
        Err(error) => return ScipyTiming::Skipped(format!("python3 cannot run: {error}")),
    };
    if !output.status.success() {
        let stderr = String::from_utf8_lossy(&output.stderr);
        let reason = stderr.lines().last().unwrap_or("python3 failed").to_string();
        return ScipyTiming::Skipped(reason);
    }
    match String::from_utf8_lossy(&output.stdout).trim().parse::<f64>() {
        Ok(ms) => ScipyTiming::Measured(ms),
        Err(_) => ScipyTiming::Skipped("the timing script printed no number".to_string()),
    }
}
