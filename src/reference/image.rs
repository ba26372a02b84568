//! An f64 RGBA image with the ways a shader reads a texture: an exact
//! texel load and bilinear filtering with clamp-to-edge, as samplers do,
//! both also mirrored past the edge, and the B-spline lib/bspline.wgsl takes.

use crate::gpu::TextureData;

/// Linear RGBA in f64, rows top to bottom.
#[derive(Clone, Debug, PartialEq)]
pub struct Image64 {
    pub width: u32,
    pub height: u32,
    pub texels: Vec<[f64; 4]>,
}

impl From<&TextureData> for Image64 {
    fn from(data: &TextureData) -> Self {
        Self { width: data.width, height: data.height, texels: data.texels.iter().map(|t| t.map(f64::from)).collect() }
    }
}

impl Image64 {
    /// A black, transparent image.
    pub fn new(width: u32, height: u32) -> Self {
        Self { width, height, texels: vec![[0.0; 4]; width as usize * height as usize] }
    }

    /// The texel at (x, y), clamped to the edge.
    pub fn load(&self, x: i64, y: i64) -> [f64; 4] {
        let x = x.clamp(0, i64::from(self.width) - 1) as usize;
        let y = y.clamp(0, i64::from(self.height) - 1) as usize;
        self.texels[y * self.width as usize + x]
    }

    /// The texel at (x, y), the image mirrored past its edges (half-sample
    /// symmetric, any distance out): lib/edges.wgsl's `mirrored_texel`.
    pub(crate) fn load_mirrored(&self, x: i64, y: i64) -> [f64; 4] {
        self.load(mirrored_index(x, self.width), mirrored_index(y, self.height))
    }

    /// `sample_bilinear` at (u, v) mirrored into 0…1, as lib/edges.wgsl's
    /// `mirrored_uv` taps: what a mirrored-repeat sampler reads.
    pub(crate) fn sample_bilinear_mirrored(&self, u: f64, v: f64) -> [f64; 4] {
        let mirrored = |t: f64| {
            let folded = t - 2.0 * (t * 0.5).floor();
            if folded > 1.0 { 2.0 - folded } else { folded }
        };
        self.sample_bilinear(mirrored(u), mirrored(v))
    }

    /// The cubic B-spline of the 4 × 4 texels around (u, v), the image
    /// mirrored past its edges: lib/bspline.wgsl's `sample_bspline`.
    pub(crate) fn sample_bspline_mirrored(&self, u: f64, v: f64) -> [f64; 4] {
        let weights = |t: f64| {
            let s = 1.0 - t;
            [s * s * s, 4.0 - 6.0 * t * t + 3.0 * t * t * t, 4.0 - 6.0 * s * s + 3.0 * s * s * s, t * t * t]
                .map(|w| w / 6.0)
        };
        let (x, y) = (u * f64::from(self.width) - 0.5, v * f64::from(self.height) - 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        self.weighted_4x4_mirrored((x0 as i64 - 1, y0 as i64 - 1), weights(x - x0), weights(y - y0))
    }

    /// The 4 × 4 texels from `first` (column, row), mirrored past the edges,
    /// each weighted by its column's and its row's weight: the separable
    /// filters of four taps an axis (the tent halving, the B-spline).
    pub(crate) fn weighted_4x4_mirrored(
        &self,
        first: (i64, i64),
        weights_x: [f64; 4],
        weights_y: [f64; 4],
    ) -> [f64; 4] {
        let mut sum = [0.0; 4];
        for (row, weight_y) in (first.1..).zip(weights_y) {
            for (column, weight_x) in (first.0..).zip(weights_x) {
                for (total, value) in sum.iter_mut().zip(self.load_mirrored(column, row)) {
                    *total += weight_x * weight_y * value;
                }
            }
        }
        sum
    }

    /// Bilinear filtering at texture coordinates (u, v), clamp-to-edge,
    /// with texel centres at (i + 0.5) / size — what a linear sampler does.
    pub(crate) fn sample_bilinear(&self, u: f64, v: f64) -> [f64; 4] {
        let x = u * f64::from(self.width) - 0.5;
        let y = v * f64::from(self.height) - 0.5;
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let [a, b, c, d] = [self.load(x0, y0), self.load(x0 + 1, y0), self.load(x0, y0 + 1), self.load(x0 + 1, y0 + 1)];
        std::array::from_fn(|i| (a[i] * (1.0 - fx) + b[i] * fx) * (1.0 - fy) + (c[i] * (1.0 - fx) + d[i] * fx) * fy)
    }

    /// Applies `f` to each texel, with its coordinates.
    pub fn map(&self, f: impl Fn(u32, u32, [f64; 4]) -> [f64; 4]) -> Self {
        let texels = self
            .texels
            .iter()
            .enumerate()
            .map(|(i, &texel)| f(i as u32 % self.width, i as u32 / self.width, texel))
            .collect();
        Self { width: self.width, height: self.height, texels }
    }

    /// `map` with the rows shared out among the machine's cores: the same
    /// texels, sooner, where each takes long (a wide kernel's sum).
    pub fn map_parallel(&self, f: impl Fn(u32, u32, [f64; 4]) -> [f64; 4] + Sync) -> Self {
        let width = self.width as usize;
        if width == 0 || self.texels.is_empty() {
            return self.clone();
        }
        let threads = std::thread::available_parallelism().map_or(1, std::num::NonZeroUsize::get);
        let rows_each = (self.height as usize).div_ceil(threads).max(1);
        let mut texels = vec![[0.0; 4]; self.texels.len()];
        std::thread::scope(|scope| {
            for (part, chunk) in texels.chunks_mut(rows_each * width).enumerate() {
                let (f, source) = (&f, &self.texels);
                scope.spawn(move || {
                    let first = part * rows_each * width;
                    for (offset, out) in chunk.iter_mut().enumerate() {
                        let i = first + offset;
                        *out = f((i % width) as u32, (i / width) as u32, source[i]);
                    }
                });
            }
        });
        Self { width: self.width, height: self.height, texels }
    }
}

/// Index `i` of a line `length` texels long, mirrored into it half-sample
/// symmetric (SciPy's "reflect"), any distance out: lib/edges.wgsl's
/// `mirrored_index`, which the suite holds to this.
pub fn mirrored_index(i: i64, length: u32) -> i64 {
    let period = 2 * i64::from(length);
    let folded = i.rem_euclid(period);
    if folded >= i64::from(length) { period - 1 - folded } else { folded }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_parallel_map_gives_the_texels_a_map_gives() {
        for (width, height) in [(1, 1), (7, 5), (64, 3), (3, 64), (0, 0)] {
            let image = Image64 {
                width,
                height,
                texels: (0..width * height).map(|i| [f64::from(i), 0.5, -1.0, 1.0]).collect(),
            };
            let f = |x: u32, y: u32, texel: [f64; 4]| [texel[0] * 2.0 + f64::from(x), f64::from(y), texel[2], 1.0];
            assert_eq!(image.map_parallel(f), image.map(f), "{width}×{height}");
        }
    }
}
