//! The blur variants, each a preset of its own whose pass names follow the
//! bloom contract (`bright`, `blur1`…`blur3`, `combine`), so every one is
//! measured and compared the same way.

/// One variant of the bloom's blur levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Variant {
    /// The name `--variant` takes.
    pub name: &'static str,
    /// Its preset, in the project's `presets/` folder.
    pub preset: &'static str,
    /// Whether its levels take `sigma` (in full-resolution pixels), set per size.
    pub takes_sigma: bool,
    pub description: &'static str,
}

/// The variants this build has. `pyramid` (a CoD: AW downsample chain with a
/// Karis average and a tent upsample) and `dual` (Bjørge's dual filter) are
/// not built yet.
pub const VARIANTS: [Variant; 4] = [
    Variant {
        name: "seed",
        preset: "bloom-seed.ron",
        takes_sigma: false,
        description: "the seed's 13-tap box cascade at full resolution (a box, not a Gaussian)",
    },
    Variant {
        name: "gaussian",
        preset: "bloom.ron",
        takes_sigma: true,
        description: "separable Gaussian, one tap per texel to 4σ",
    },
    Variant {
        name: "gaussian-linear",
        preset: "bloom-linear.ron",
        takes_sigma: true,
        description: "the same weights, bilinear taps merged in pairs (Rákos)",
    },
    Variant {
        name: "gaussian-mip",
        preset: "bloom-mip.ron",
        takes_sigma: true,
        description: "each level blurred on a box-downsampled level (1/2, 1/4, 1/16), upsampled bilinearly",
    },
];

/// The variant called `name`.
pub fn variant(name: &str) -> Option<Variant> {
    VARIANTS.iter().copied().find(|variant| variant.name == name)
}
