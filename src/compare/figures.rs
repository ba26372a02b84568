//! The figures of a difference on the values themselves, over the RGB
//! channels (alpha is not compared), accumulated in f64.

use crate::gpu::TextureData;

/// How far B is from A, the reference.
#[derive(Clone, Copy, Debug, PartialEq, serde::Serialize)]
pub struct Figures {
    /// The largest |B − A| of any channel.
    pub max_abs: f64,
    /// The mean |B − A| over every channel.
    pub mean_abs: f64,
    /// sqrt(Σ (B − A)² / Σ A²); 0 where both are zero, ∞ where only A is.
    pub rel_rms: f64,
    /// 10 log10(1 / mean (B − A)²), in dB, with 1 as the peak value; ∞
    /// for identical images (`null` in JSON).
    pub psnr: f64,
}

impl Figures {
    /// The figures of `b` against `a`; both have the same size.
    pub fn of(a: &TextureData, b: &TextureData) -> Self {
        let (mut max_abs, mut sum_abs, mut sum_squared, mut sum_reference) = (0.0f64, 0.0, 0.0, 0.0);
        for (a, b) in a.texels.iter().zip(&b.texels) {
            for (&a, &b) in a[..3].iter().zip(&b[..3]) {
                let (a, b) = (f64::from(a), f64::from(b));
                let difference = (b - a).abs();
                max_abs = max_abs.max(difference);
                sum_abs += difference;
                sum_squared += difference * difference;
                sum_reference += a * a;
            }
        }
        let count = (a.texels.len() * 3).max(1) as f64;
        let rel_rms = if sum_squared == 0.0 { 0.0 } else { (sum_squared / sum_reference).sqrt() };
        let mse = sum_squared / count;
        Self { max_abs, mean_abs: sum_abs / count, rel_rms, psnr: 10.0 * (1.0 / mse).log10() }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn figures_of_a_known_difference() {
        let a = TextureData { width: 2, height: 1, texels: vec![[1.0, 0.0, 0.0, 1.0], [0.0, 0.0, 1.0, 1.0]] };
        let b = TextureData { width: 2, height: 1, texels: vec![[0.5, 0.0, 0.0, 0.0], [0.0, 0.0, 1.0, 1.0]] };
        let figures = Figures::of(&a, &b);
        assert_eq!(figures.max_abs, 0.5);
        assert_eq!(figures.mean_abs, 0.5 / 6.0);
        assert_eq!(figures.rel_rms, (0.25f64 / 2.0).sqrt());
        assert!((figures.psnr - 10.0 * 24.0f64.log10()).abs() < 1e-12);
        let same = Figures::of(&a, &a);
        assert_eq!((same.max_abs, same.rel_rms), (0.0, 0.0));
        assert!(same.psnr.is_infinite());
    }
}
