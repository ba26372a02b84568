//! The blur variants, each a preset of its own whose pass names follow the
//! bloom contract (`bright`, then the levels, then `combine`), so every one
//! is measured and compared the same way.

use crate::reference::PyramidKernel;

/// How a variant makes its blur levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Levels {
    /// The seed's fixed box cascade, `blur1`…`blur3`: no σ to set.
    Fixed,
    /// `blur1`…`blur3`, each from a pair `blur<k>_h`, `blur<k>` taking `sigma`
    /// (full-resolution pixels), set per size.
    Gaussian,
    /// A weighted downsample/upsample chain (`down<N>`, `up<N>`) whose one
    /// output holds all three levels; refitted for every size and σ.
    Pyramid(PyramidKernel),
}

/// One variant of the bloom's blur levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    /// The name `--variant` takes.
    pub name: &'static str,
    /// Its preset, in the project's `presets/` folder.
    pub preset: &'static str,
    pub levels: Levels,
    pub description: &'static str,
}

impl Variant {
    /// Whether its levels follow the σ it is given.
    pub fn takes_sigma(&self) -> bool {
        self.levels != Levels::Fixed
    }

    /// Whether it has the three levels as passes of their own.
    pub fn has_separate_levels(&self) -> bool {
        !matches!(self.levels, Levels::Pyramid(_))
    }
}

/// Every variant.
pub const VARIANTS: [Variant; 7] = [
    Variant {
        name: "seed",
        preset: "bloom-seed.ron",
        levels: Levels::Fixed,
        description: "the seed's 13-tap box cascade at full resolution (a box, not a Gaussian)",
    },
    Variant {
        name: "gaussian",
        preset: "bloom-gaussian.ron",
        levels: Levels::Gaussian,
        description: "separable Gaussian, one tap per texel to 4σ",
    },
    Variant {
        name: "gaussian-compute",
        preset: "bloom-compute.ron",
        levels: Levels::Gaussian,
        description: "the same Gaussian as compute passes, each workgroup's row and reach in workgroup memory",
    },
    Variant {
        name: "gaussian-linear",
        preset: "bloom-linear.ron",
        levels: Levels::Gaussian,
        description: "the same weights, bilinear taps merged in pairs (Rákos)",
    },
    Variant {
        name: "gaussian-mip",
        preset: "bloom-mip.ron",
        levels: Levels::Gaussian,
        description: "each level blurred on a box-downsampled level (1/2, 1/4, 1/16), upsampled bilinearly",
    },
    Variant {
        name: "pyramid",
        preset: "bloom-pyramid.ron",
        levels: Levels::Pyramid(PyramidKernel::CallOfDuty),
        description: "CoD: AW 13-tap downsamples (Karis average first), 3×3 tent upsamples, fitted level weights",
    },
    Variant {
        name: "dual",
        preset: "bloom.ron",
        levels: Levels::Pyramid(PyramidKernel::Dual),
        description: "Bjørge's dual filter (5-tap down, 8-tap up) in the same weighted chain",
    },
];

/// The variant bloom.ron runs: the fastest within 2 % of the target at 1080p.
pub const DEFAULT_VARIANT: &str = "dual";

/// The variant called `name`.
pub fn variant(name: &str) -> Option<Variant> {
    VARIANTS.iter().copied().find(|variant| variant.name == name)
}
