//! The bloom node's settings: how it looks (three Gaussian levels of the
//! bright pass, each σ a fraction of the output's height, each with its
//! weight, over a threshold, at an intensity) and which method makes it.
//! What passes a method generates is `bloom_passes.rs`.

use std::collections::BTreeMap;

use crate::shader::ParamValue;

/// The bloom effect's name in a preset (`effect: "bloom"`).
pub const BLOOM: &str = "bloom";

/// The three σ by default, as fractions of the output's height: 4, 12 and
/// 36 px at 1080p.
pub const DEFAULT_SIGMA: [f64; 3] = [4.0 / 1080.0, 12.0 / 1080.0, 36.0 / 1080.0];

/// How a bloom node makes its levels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum BloomMethod {
    /// The seed's 13-tap box, each level blurring the one before (a box, not
    /// a Gaussian: its sample distances are the ones whose cascade has the
    /// σ asked for, vertically).
    Seed,
    /// Separable Gaussians, one tap per texel to 4σ.
    Gaussian,
    /// The same weights with neighbouring taps merged into bilinear ones (Rákos).
    GaussianLinear,
    /// The same Gaussian as compute passes, each row in workgroup memory.
    GaussianCompute,
    /// Each level's Gaussian on a copy halved by tents to where σ spans two
    /// texels (three from a quarter size down), a narrow half-size level
    /// upsampled by the cubic B-spline: the default, the fastest within its
    /// bound on every picture.
    GaussianMip,
    /// The Call of Duty: AW pyramid (13-tap downsamples, 3×3 tent
    /// upsamples), its level weights fitted to the three Gaussians.
    Pyramid,
    /// Bjørge's dual filter in the same fitted chain.
    Dual,
}

impl BloomMethod {
    /// Every method, in the order the method picker and `bench` list them.
    pub const ALL: [BloomMethod; 7] = [
        BloomMethod::Seed,
        BloomMethod::Gaussian,
        BloomMethod::GaussianLinear,
        BloomMethod::GaussianCompute,
        BloomMethod::GaussianMip,
        BloomMethod::Pyramid,
        BloomMethod::Dual,
    ];

    /// The name presets, `--set bloom.method=` and `bench --variant` use.
    pub fn name(self) -> &'static str {
        match self {
            BloomMethod::Seed => "seed",
            BloomMethod::Gaussian => "gaussian",
            BloomMethod::GaussianLinear => "gaussian-linear",
            BloomMethod::GaussianCompute => "gaussian-compute",
            BloomMethod::GaussianMip => "gaussian-mip",
            BloomMethod::Pyramid => "pyramid",
            BloomMethod::Dual => "dual",
        }
    }

    /// The method called `name`.
    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|method| method.name() == name)
    }

    /// What it does, in a line.
    pub(crate) fn description(self) -> &'static str {
        match self {
            BloomMethod::Seed => "the seed's 13-tap box cascade at full resolution (a box, not a Gaussian)",
            BloomMethod::Gaussian => "separable Gaussian, one tap per texel to 4σ",
            BloomMethod::GaussianLinear => "the same weights, bilinear taps merged in pairs (Rákos)",
            BloomMethod::GaussianCompute => {
                "the same Gaussian as compute passes, each workgroup's row and reach in workgroup memory"
            }
            BloomMethod::GaussianMip => {
                "each level blurred on a copy halved by tents to where σ spans two texels (three from a quarter down), upsampled bilinearly"
            }
            BloomMethod::Pyramid => {
                "CoD: AW 13-tap downsamples (Karis average first), 3×3 tent upsamples, fitted level weights"
            }
            BloomMethod::Dual => "Bjørge's dual filter (5-tap down, 8-tap up) in the same fitted chain",
        }
    }

    /// The relative RMS of the bloom term against the exact Gaussians it is
    /// built to stay within (`docs/bloom.md`, "The bounds"; `accuracy` says where it
    /// does not): none for the seed's box, which is not a Gaussian.
    pub fn bound(self) -> Option<f64> {
        match self {
            BloomMethod::Seed => None,
            BloomMethod::Gaussian | BloomMethod::GaussianLinear | BloomMethod::GaussianCompute => Some(1e-3),
            BloomMethod::GaussianMip => Some(5e-3),
            BloomMethod::Pyramid | BloomMethod::Dual => Some(2e-2),
        }
    }

    /// How close it comes to the exact Gaussians, in a line: the worst over
    /// the benchmark's pictures (`bench::Picture`), as measured and listed in
    /// the book (`docs/bloom.md`).
    pub fn accuracy(self) -> &'static str {
        match self {
            BloomMethod::Seed => "a box, not the Gaussians: 11 % off on the scene, more on lone texels",
            BloomMethod::Gaussian | BloomMethod::GaussianLinear | BloomMethod::GaussianCompute => {
                "within 0.1 % of the exact Gaussians on every picture at every size"
            }
            BloomMethod::GaussianMip => {
                "within 0.5 % of the exact Gaussians on every picture, 320×180 to 4K, with the default σ and with 2, 8, 64 px (the worst: lone texels at 1080p, 0.36 %)"
            }
            BloomMethod::Pyramid => {
                "within 2 % on smooth pictures; not on lone bright texels, which its Karis average holds back by design (10–30 % from 640×360 up)"
            }
            BloomMethod::Dual => {
                "within 2 % on smooth pictures and at 320×180; not on lone bright texels (2.2 % at 640×360, 19 % at 1080p, 34 % at 4K)"
            }
        }
    }

    /// Whether its levels are Gaussians of their own (passes `blur1`…`blur3`)
    /// rather than folded into one pyramid chain.
    pub(crate) fn has_separate_levels(self) -> bool {
        !matches!(self, BloomMethod::Pyramid | BloomMethod::Dual)
    }
}

/// A bloom node's parameters, each defaulted where the preset leaves it out.
#[derive(Clone, Debug, PartialEq)]
pub struct BloomSettings {
    pub method: BloomMethod,
    /// σ of the three levels as fractions of the output's height.
    pub sigma: [f64; 3],
    /// Each level's weight in the bloom term.
    pub weights: [f64; 3],
    /// Where the bright pass's ramp to full brightness starts.
    pub threshold: f64,
    /// Scale of the whole bloom term: output = input + intensity × Σ weight × level.
    pub intensity: f64,
    /// The levels are drawn only on the tiles their kernels can reach from
    /// the bright pass's colour (gaussian-mip's, and the full-size pairs of
    /// seed, gaussian and gaussian-linear; `live_tiles: 0` draws every
    /// texel, to compare): the same colour either way.
    pub live_tiles: bool,
}

impl Default for BloomSettings {
    fn default() -> Self {
        Self {
            method: BloomMethod::GaussianMip,
            sigma: DEFAULT_SIGMA,
            weights: [1.0; 3],
            threshold: 0.8,
            intensity: 1.0,
            live_tiles: true,
        }
    }
}

/// The largest σ a level may have, as a fraction of the height: wider than
/// the image, a Gaussian is a flat average, and its taps would run to thousands.
const MAX_SIGMA: f64 = 1.0;

impl BloomSettings {
    /// The parameter names a bloom node takes.
    pub(crate) const PARAMS: [&'static str; 6] = ["method", "sigma", "weights", "threshold", "intensity", "live_tiles"];

    /// The settings `params` give, or why they give none.
    pub fn from_params(params: &BTreeMap<String, ParamValue>) -> Result<Self, String> {
        let mut settings = Self::default();
        for (name, value) in params {
            match name.as_str() {
                "method" => settings.method = method(value)?,
                "sigma" => {
                    settings.sigma = triple(name, value)?;
                    if let Some(bad) = settings.sigma.iter().find(|s| !(0.0..=MAX_SIGMA).contains(*s)) {
                        return Err(format!("sigma {bad} is outside 0…{MAX_SIGMA} (fractions of the height)"));
                    }
                }
                "weights" => {
                    settings.weights = triple(name, value)?;
                    if let Some(bad) = settings.weights.iter().find(|w| **w < 0.0) {
                        return Err(format!("weights: {bad} is negative; a level's weight is 0 or more"));
                    }
                }
                "threshold" => settings.threshold = number(name, value)?,
                "intensity" => settings.intensity = number(name, value)?,
                "live_tiles" => {
                    settings.live_tiles = match number(name, value)? {
                        0.0 => false,
                        1.0 => true,
                        other => {
                            return Err(format!("live_tiles is 1 (on live tiles) or 0 (every texel), not {other}"));
                        }
                    }
                }
                other => {
                    return Err(format!(
                        "the bloom effect has no parameter {other:?} (its parameters: {})",
                        Self::PARAMS.join(", ")
                    ));
                }
            }
        }
        Ok(settings)
    }

    /// The parameters as a preset stores them (the round trip's test).
    #[cfg(test)]
    fn to_params(&self) -> BTreeMap<String, ParamValue> {
        BTreeMap::from([
            ("method".to_string(), ParamValue::Name(self.method.name().to_string())),
            ("sigma".to_string(), ParamValue::Vector(self.sigma.to_vec())),
            ("weights".to_string(), ParamValue::Vector(self.weights.to_vec())),
            ("threshold".to_string(), ParamValue::Number(self.threshold)),
            ("intensity".to_string(), ParamValue::Number(self.intensity)),
            ("live_tiles".to_string(), ParamValue::Number(f64::from(u8::from(self.live_tiles)))),
        ])
    }

    /// The three σ in pixels of an output `height` pixels tall.
    pub(crate) fn sigma_pixels(&self, height: u32) -> [f64; 3] {
        self.sigma.map(|fraction| fraction * f64::from(height))
    }
}

fn method(value: &ParamValue) -> Result<BloomMethod, String> {
    let names: Vec<&str> = BloomMethod::ALL.iter().map(|method| method.name()).collect();
    match value {
        ParamValue::Name(name) => {
            BloomMethod::from_name(name).ok_or_else(|| format!("method {name:?} is not one of {}", names.join(", ")))
        }
        other => Err(format!("method is a name (one of {}), not {other}", names.join(", "))),
    }
}

fn triple(name: &str, value: &ParamValue) -> Result<[f64; 3], String> {
    match value {
        ParamValue::Vector(values) if values.len() == 3 && values.iter().all(|v| v.is_finite()) => {
            Ok([values[0], values[1], values[2]])
        }
        other => Err(format!("{name} is three finite numbers (one per level, such as 1,1,1), not {other}")),
    }
}

fn number(name: &str, value: &ParamValue) -> Result<f64, String> {
    match value {
        ParamValue::Number(number) if number.is_finite() => Ok(*number),
        other => Err(format!("{name} is a finite number, not {other}")),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn settings_read_back_what_they_write() {
        let settings = BloomSettings {
            method: BloomMethod::GaussianMip,
            sigma: [0.01, 0.02, 0.05],
            weights: [1.0, 0.5, 0.0],
            threshold: 0.6,
            intensity: 2.0,
            live_tiles: false,
        };
        assert_eq!(BloomSettings::from_params(&settings.to_params()), Ok(settings));
        assert_eq!(BloomSettings::from_params(&BTreeMap::new()), Ok(BloomSettings::default()));
    }

    #[test]
    fn bad_settings_say_what_is_wrong() {
        let with = |name: &str, value: ParamValue| BloomSettings::from_params(&BTreeMap::from([(name.into(), value)]));
        let error = with("method", ParamValue::Name("box".into())).unwrap_err();
        assert!(error.contains("seed, gaussian") && error.contains("dual"), "{error}");
        assert!(with("sigma", ParamValue::Number(0.1)).unwrap_err().contains("three"));
        assert!(with("sigma", ParamValue::Vector(vec![0.1, 0.1, 2.0])).unwrap_err().contains("outside"));
        assert!(with("weights", ParamValue::Vector(vec![1.0, -1.0, 1.0])).unwrap_err().contains("negative"));
        assert!(with("radius", ParamValue::Number(1.0)).unwrap_err().contains("no parameter \"radius\""));
        for method in BloomMethod::ALL {
            assert_eq!(BloomMethod::from_name(method.name()), Some(method));
        }
    }
}
