//! The pictures the bloom is measured on: what a bloom is sensitive to, one
//! picture each, generated here (deterministic, at any size) — single-texel
//! highlights, small disks with hard edges, soft highlights, thin bright
//! lines and an edge, a wide bright area, noise — besides the rendered Phong
//! torus. Features are sized in pixels at 1080p and scaled with the
//! picture's height, so a picture is the same picture at every size (the
//! single texels and the noise's grain aside: those are per texel by
//! intent). None of them is what the pyramids' weights are fitted on
//! (`effect::pyramid` fits on scattered small Gaussians of its own).

use super::BenchError;
use crate::gpu::TextureData;

/// The pictures `names` name, in order; the whole set where there are none.
pub fn pictures_named(names: &[String]) -> Result<Vec<Picture>, BenchError> {
    if names.is_empty() {
        return Ok(Picture::ALL.to_vec());
    }
    names
        .iter()
        .map(|name| {
            Picture::from_name(name).ok_or_else(|| BenchError::UnknownPicture {
                name: name.clone(),
                known: Picture::ALL.map(Picture::name).join(", "),
            })
        })
        .collect()
}

/// One picture of the set.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Picture {
    /// The bloom presets' Phong torus, rendered (the bench renders it).
    Scene,
    /// Single texels of 1–8 over a dim ground.
    Texels,
    /// Hard-edged disks of radius 6–48 px at 1080p, values 0.8–4.
    Disks,
    /// Gaussian blobs of σ 4–40 px at 1080p, peaks 1–4.
    Soft,
    /// One-texel bright lines across, down and diagonal, and a bright half-plane's edge.
    Lines,
    /// A bright rectangle over a third of the picture on a ramp.
    Wide,
    /// Every texel its own value in 0–2.
    Noise,
}

impl Picture {
    pub const ALL: [Picture; 7] =
        [Picture::Scene, Picture::Texels, Picture::Disks, Picture::Soft, Picture::Lines, Picture::Wide, Picture::Noise];

    pub fn name(self) -> &'static str {
        match self {
            Picture::Scene => "scene",
            Picture::Texels => "texels",
            Picture::Disks => "disks",
            Picture::Soft => "soft",
            Picture::Lines => "lines",
            Picture::Wide => "wide",
            Picture::Noise => "noise",
        }
    }

    pub fn from_name(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|picture| picture.name() == name)
    }

    /// The picture at `size`; `None` for the scene, which is rendered.
    pub fn generate(self, (width, height): (u32, u32)) -> Option<TextureData> {
        let scale = f64::from(height) / 1080.0;
        let mut random = Random(0x5eed_0000 + self as u64);
        let mut picture = Canvas::new(width, height);
        match self {
            Picture::Scene => return None,
            Picture::Texels => {
                picture.fill(|_, _| 0.05);
                for _ in 0..48 {
                    let (x, y) = (random.below(width), random.below(height));
                    picture.add(x, y, random.colour(1.0, 8.0));
                }
            }
            Picture::Disks => {
                picture.fill(|_, _| 0.1);
                for _ in 0..40 {
                    let (cx, cy) = (random.unit() * f64::from(width), random.unit() * f64::from(height));
                    let radius = (6.0 + 42.0 * random.unit()) * scale;
                    let colour = random.colour(0.8, 4.0);
                    picture.stamp(cx, cy, radius, |distance| if distance <= radius { 1.0 } else { 0.0 }, colour);
                }
            }
            Picture::Soft => {
                picture.fill(|_, _| 0.05);
                for _ in 0..30 {
                    let (cx, cy) = (random.unit() * f64::from(width), random.unit() * f64::from(height));
                    let sigma = (4.0 + 36.0 * random.unit()) * scale;
                    let colour = random.colour(1.0, 4.0);
                    picture.stamp(cx, cy, 4.0 * sigma, |d| (-(d * d) / (2.0 * sigma * sigma)).exp(), colour);
                }
            }
            Picture::Lines => {
                picture.fill(|x, _| if x >= width * 2 / 3 { 1.2 } else { 0.05 });
                for k in 1..=4 {
                    let (row, column) = (height * k / 5, width * k / 8);
                    let value = 1.5 + 0.4 * f64::from(k);
                    (0..width).for_each(|x| picture.set(x, row, [value, value * 0.9, value * 0.7]));
                    (0..height).for_each(|y| picture.set(column, y, [value * 0.7, value, value * 0.9]));
                }
                for x in 0..width.min(height) {
                    picture.set(x, x, [2.5, 2.5, 2.5]);
                }
            }
            Picture::Wide => {
                picture.fill(|x, _| 0.9 * f64::from(x) / f64::from(width.max(1)));
                let (x0, x1, y0, y1) = (width / 5, width * 4 / 5, height / 4, height * 3 / 4);
                for y in y0..y1 {
                    for x in x0..x1 {
                        picture.set(x, y, [2.0, 1.6, 1.2]);
                    }
                }
            }
            Picture::Noise => {
                for y in 0..height {
                    for x in 0..width {
                        picture.set(x, y, [2.0 * random.unit(), 2.0 * random.unit(), 2.0 * random.unit()]);
                    }
                }
            }
        }
        Some(picture.into_texture())
    }
}

/// SplitMix64, seeded per picture.
struct Random(u64);

impl Random {
    fn next(&mut self) -> u64 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^ (z >> 31)
    }

    /// In 0…1.
    fn unit(&mut self) -> f64 {
        (self.next() >> 11) as f64 / (1u64 << 53) as f64
    }

    fn below(&mut self, limit: u32) -> u32 {
        (self.next() % u64::from(limit.max(1))) as u32
    }

    /// A colour of brightness `low`–`high`, its channels apart.
    fn colour(&mut self, low: f64, high: f64) -> [f64; 3] {
        let value = low + (high - low) * self.unit();
        [value, value * (0.6 + 0.4 * self.unit()), value * (0.6 + 0.4 * self.unit())]
    }
}

/// An RGB picture in f64 being drawn.
struct Canvas {
    width: u32,
    height: u32,
    texels: Vec<[f64; 3]>,
}

impl Canvas {
    fn new(width: u32, height: u32) -> Self {
        Self { width, height, texels: vec![[0.0; 3]; width as usize * height as usize] }
    }

    fn fill(&mut self, grey: impl Fn(u32, u32) -> f64) {
        for y in 0..self.height {
            for x in 0..self.width {
                let value = grey(x, y);
                self.set(x, y, [value; 3]);
            }
        }
    }

    fn set(&mut self, x: u32, y: u32, colour: [f64; 3]) {
        if x < self.width && y < self.height {
            self.texels[(y * self.width + x) as usize] = colour;
        }
    }

    fn add(&mut self, x: u32, y: u32, colour: [f64; 3]) {
        if x < self.width && y < self.height {
            let texel = &mut self.texels[(y * self.width + x) as usize];
            (0..3).for_each(|c| texel[c] += colour[c]);
        }
    }

    /// Adds `colour` × `profile(distance from the centre)` within `reach`
    /// of (`cx`, `cy`), distances from texel centres.
    fn stamp(&mut self, cx: f64, cy: f64, reach: f64, profile: impl Fn(f64) -> f64, colour: [f64; 3]) {
        let (x0, x1) = ((cx - reach).floor().max(0.0) as u32, (cx + reach).ceil().max(0.0) as u32);
        let (y0, y1) = ((cy - reach).floor().max(0.0) as u32, (cy + reach).ceil().max(0.0) as u32);
        for y in y0..=y1.min(self.height.saturating_sub(1)) {
            for x in x0..=x1.min(self.width.saturating_sub(1)) {
                let weight = profile((f64::from(x) + 0.5 - cx).hypot(f64::from(y) + 0.5 - cy));
                self.add(x, y, colour.map(|c| c * weight));
            }
        }
    }

    fn into_texture(self) -> TextureData {
        let texels = self.texels.into_iter().map(|[r, g, b]| [r as f32, g as f32, b as f32, 1.0]).collect();
        TextureData { width: self.width, height: self.height, texels }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_picture_is_the_same_at_any_size_and_has_something_to_bloom() {
        for picture in Picture::ALL.into_iter().filter(|&p| p != Picture::Scene) {
            let small = picture.generate((64, 36)).expect("generated");
            assert_eq!((small.width, small.height), (64, 36));
            assert_eq!(picture.generate((64, 36)), Some(small.clone()), "{} is deterministic", picture.name());
            let bright = small.texels.iter().filter(|t| t[0].max(t[1]).max(t[2]) > 1.0).count();
            assert!(bright > 0, "{} has texels above the threshold", picture.name());
            assert_eq!(Picture::from_name(picture.name()), Some(picture));
        }
        assert_eq!(Picture::Scene.generate((64, 36)), None);
    }
}
