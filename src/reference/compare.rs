//! Error figures between a GPU image and its f64 reference.

use super::Image64;

/// How far `measured` is from `reference`, over the RGB channels of the
/// texels a mask keeps.
#[derive(Clone, Copy, Debug, Default, PartialEq, serde::Serialize)]
pub struct ErrorStats {
    /// Largest absolute difference of any channel.
    pub max_abs: f64,
    /// Root mean square of the differences.
    pub rms: f64,
    /// `rms` over the root mean square of the reference (0 where the reference is 0).
    pub rel_rms: f64,
    /// Peak signal-to-noise ratio in dB, the peak being the reference's largest value.
    pub psnr: f64,
    /// Texels compared.
    pub count: usize,
}

/// Compares the RGB channels of the texels where `keep(x, y)` holds.
pub fn compare(measured: &Image64, reference: &Image64, keep: impl Fn(u32, u32) -> bool) -> ErrorStats {
    assert_eq!(
        (measured.width, measured.height),
        (reference.width, reference.height),
        "compared images differ in size"
    );
    let (mut max_abs, mut squared, mut reference_squared, mut peak, mut count) = (0.0f64, 0.0, 0.0, 0.0f64, 0usize);
    for (i, (m, r)) in measured.texels.iter().zip(&reference.texels).enumerate() {
        let (x, y) = (i as u32 % measured.width, i as u32 / measured.width);
        if !keep(x, y) {
            continue;
        }
        count += 1;
        for c in 0..3 {
            let difference = m[c] - r[c];
            // A NaN must count as the largest error, not vanish in max().
            max_abs = if difference.is_nan() { f64::INFINITY } else { max_abs.max(difference.abs()) };
            squared += difference * difference;
            reference_squared += r[c] * r[c];
            peak = peak.max(r[c].abs());
        }
    }
    let samples = (count * 3).max(1) as f64;
    let rms = (squared / samples).sqrt();
    let reference_rms = (reference_squared / samples).sqrt();
    ErrorStats {
        max_abs,
        rms,
        rel_rms: if reference_rms > 0.0 { rms / reference_rms } else { 0.0 },
        psnr: if rms > 0.0 { 20.0 * (peak.max(f64::MIN_POSITIVE) / rms).log10() } else { f64::INFINITY },
        count,
    }
}
