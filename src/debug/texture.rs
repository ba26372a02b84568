//! Textures as the pass read them: `textureLoad` exact, `textureSample*`
//! with the bound sampler's rules (linear or nearest, clamp to edge or repeat, texel
//! centres at half-integers, level 0) computed once in f64 from the exact
//! coordinate and once in f32 from the GPU's, and `textureDimensions`. A
//! cube is sampled by direction as the GPU picks its face and point (the
//! major axis, `shader::cube_faces`), then within the face as a 2D texture
//! clamped at the face's edges: where a bilinear footprint crosses an edge,
//! the GPU blends the neighbouring face's texels (seamless filtering) and
//! the debugger does not, so it says so. A volume is sampled trilinearly
//! (or nearest), each axis clamped or repeating, and loaded at a texel.

use super::DebugError;
use super::machine::{BoundTexture, CallFrame, Machine};
use super::value::{Lanes, Num, Scalar, Value};
use crate::shader::ChannelDimension;
use crate::shader::cube_faces::{CROSS_CELLS, FACE_CELLS, face_at};
use naga::Expression as E;

impl BoundTexture {
    /// The texel a sample reads at (x, y): the edge's where it clamps, the
    /// texture's again where it repeats.
    fn texel(&self, x: i64, y: i64) -> [f32; 4] {
        let (width, height) = (i64::from(self.width), i64::from(self.height));
        let (x, y) = if self.repeat {
            (x.rem_euclid(width), y.rem_euclid(height))
        } else {
            (x.clamp(0, width - 1), y.clamp(0, height - 1))
        };
        self.texels[y as usize * self.width as usize + x as usize]
    }
}

/// Texels to filter: a texture's size and its texel at (x, y), outside its
/// bounds as the texture's edge rule says.
type Texels<'a> = ((u32, u32), &'a dyn Fn(i64, i64) -> [f32; 4]);

impl BoundTexture {
    /// The filtered value of `texels` at texture coordinate (u, v) in f64.
    fn sample64(&self, ((width, height), texel): Texels<'_>, u: f64, v: f64) -> [f64; 4] {
        let (x, y) = (u * f64::from(width), v * f64::from(height));
        if !self.linear {
            return texel(x.floor() as i64, y.floor() as i64).map(f64::from);
        }
        let (x, y) = (x - 0.5, y - 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let mut out = [0.0; 4];
        for (dx, dy, weight) in
            [(0, 0, (1.0 - fx) * (1.0 - fy)), (1, 0, fx * (1.0 - fy)), (0, 1, (1.0 - fx) * fy), (1, 1, fx * fy)]
        {
            let texel = texel(x0.saturating_add(dx), y0.saturating_add(dy));
            for (sum, value) in out.iter_mut().zip(texel) {
                *sum += weight * f64::from(value);
            }
        }
        out
    }

    /// The same in f32, as the GPU computes it.
    fn sample32(&self, ((width, height), texel): Texels<'_>, u: f32, v: f32) -> [f32; 4] {
        let (x, y) = (u * width as f32, v * height as f32);
        if !self.linear {
            return texel(x.floor() as i64, y.floor() as i64);
        }
        let (x, y) = (x - 0.5, y - 0.5);
        let (x0, y0) = (x.floor(), y.floor());
        let (fx, fy) = (x - x0, y - y0);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let mut out = [0.0f32; 4];
        for (dx, dy, weight) in
            [(0, 0, (1.0 - fx) * (1.0 - fy)), (1, 0, fx * (1.0 - fy)), (0, 1, (1.0 - fx) * fy), (1, 1, fx * fy)]
        {
            let texel = texel(x0.saturating_add(dx), y0.saturating_add(dy));
            for (sum, value) in out.iter_mut().zip(texel) {
                *sum += weight * value;
            }
        }
        out
    }
}

impl BoundTexture {
    /// A cube's face size: a quarter of its cross's width.
    fn face_size(&self) -> u32 {
        (self.width / CROSS_CELLS.0).max(1)
    }

    /// Texel (x, y) of a cube's face `face`, clamped at the face's edges, read from the cross.
    fn face_texel(&self, face: usize, x: i64, y: i64) -> [f32; 4] {
        let size = self.face_size();
        let (column, row) = FACE_CELLS[face];
        let clamp = |c: i64| c.clamp(0, i64::from(size) - 1) as u32;
        let (x, y) = (column * size + clamp(x), row * size + clamp(y));
        self.texels.get((y * self.width + x) as usize).copied().unwrap_or_default()
    }

    /// A volume's texel at (x, y, z), each axis clamped or repeating.
    fn voxel(&self, at: [i64; 3]) -> [f32; 4] {
        let sides = [self.width, self.height, self.depth].map(i64::from);
        let [x, y, z] =
            std::array::from_fn(
                |i| {
                    if self.repeat { at[i].rem_euclid(sides[i]) } else { at[i].clamp(0, sides[i] - 1) }
                },
            );
        self.texels[((z * sides[1] + y) * sides[0] + x) as usize]
    }

    /// A volume's filtered value at `uvw`, in the arithmetic `T` of one lane
    /// (f64 exact, f32 as the GPU): nearest, or the trilinear mix of the
    /// eight texels around, texel centres at half-integers.
    fn sample_volume<T: Into<f64> + Copy>(&self, uvw: [T; 3], lane: impl Fn(f64) -> f64) -> [f64; 4] {
        let sides = [self.width, self.height, self.depth].map(f64::from);
        let at: [f64; 3] = std::array::from_fn(|i| lane(lane(uvw[i].into()) * sides[i]));
        if !self.linear {
            return self.voxel(at.map(|c| c.floor() as i64)).map(f64::from);
        }
        let base = at.map(|c| (c - 0.5).floor());
        let fraction: [f64; 3] = std::array::from_fn(|i| lane(at[i] - 0.5 - base[i]));
        let mut out = [0.0; 4];
        for corner in 0..8 {
            let offset = [corner & 1, (corner >> 1) & 1, (corner >> 2) & 1];
            let weight =
                (0..3).fold(1.0, |w, i| lane(w * if offset[i] == 1 { fraction[i] } else { lane(1.0 - fraction[i]) }));
            let texel = self.voxel(std::array::from_fn(|i| (base[i] as i64).saturating_add(offset[i] as i64)));
            for (sum, value) in out.iter_mut().zip(texel) {
                *sum = lane(*sum + lane(weight * f64::from(value)));
            }
        }
        out
    }

    /// `textureSample*` of a volume at `uvw`, each evaluation from its own coordinate.
    pub(super) fn sample_3d(&self, uvw: [Num; 3]) -> [Num; 4] {
        let exact = self.sample_volume(uvw.map(|n| n.exact), |v| v);
        let gpu = self.sample_volume(uvw.map(|n| n.gpu), |v| f64::from(v as f32));
        std::array::from_fn(|c| Num { exact: exact[c], gpu: gpu[c] as f32 })
    }

    /// `textureSample*` of a cube along `direction`, each evaluation
    /// picking its own face and point; `None` for the zero direction, and
    /// whether a bilinear footprint crossed the face's edge.
    pub(super) fn sample_cube(&self, direction: [Num; 3]) -> Option<([Num; 4], bool)> {
        let (exact_face, s, t) = face_at(direction.map(|n| n.exact))?;
        let (gpu_face, gs, gt) = face_at(direction.map(|n| f64::from(n.gpu)))?;
        let size = self.face_size();
        let exact = self.sample64(((size, size), &|x, y| self.face_texel(exact_face, x, y)), s, t);
        let gpu = self.sample32(((size, size), &|x, y| self.face_texel(gpu_face, x, y)), gs as f32, gt as f32);
        let side = f64::from(size);
        let near_edge = |c: f64| self.linear && (c * side < 0.5 || c * side > side - 0.5);
        let crossed = [s, t, gs, gt].into_iter().any(near_edge);
        Some((std::array::from_fn(|c| Num { exact: exact[c], gpu: gpu[c] }), crossed))
    }

    /// `textureSample*` at (u, v), each evaluation from its own coordinate.
    pub(super) fn sample(&self, u: Num, v: Num) -> [Num; 4] {
        let texels: Texels<'_> = ((self.width, self.height), &|x, y| self.texel(x, y));
        let (exact, gpu) = (self.sample64(texels, u.exact, v.exact), self.sample32(texels, u.gpu, v.gpu));
        std::array::from_fn(|c| Num { exact: exact[c], gpu: gpu[c] })
    }

    /// `textureLoad` of a volume at texel `at` of `level`, or the fault's
    /// words out of bounds (the debugger holds level 0 only).
    pub(super) fn load_3d(&self, [x, y, z]: [i64; 3], level: f64) -> Result<[f32; 4], String> {
        let inside = [(x, self.width), (y, self.height), (z, self.depth)]
            .iter()
            .all(|&(c, side)| (0..i64::from(side)).contains(&c));
        match inside && level == 0.0 {
            true => Ok(self.voxel([x, y, z])),
            false => Err(format!(
                "textureLoad at ({x}, {y}, {z}) level {level} of a {}×{}×{} volume",
                self.width, self.height, self.depth
            )),
        }
    }

    /// `textureLoad` at texel (x, y) of `level`; `None` out of bounds (the
    /// debugger holds level 0 only).
    pub(super) fn load(&self, x: i64, y: i64, level: f64) -> Option<[f32; 4]> {
        let inside =
            (0..i64::from(self.width)).contains(&x) && (0..i64::from(self.height)).contains(&y) && level == 0.0;
        inside.then(|| self.texel(x, y))
    }
}

impl<'m> Machine<'m> {
    /// `textureSample*`, `textureLoad` and `textureDimensions`.
    pub(super) fn image_expression(
        &mut self,
        frame: &mut CallFrame<'m>,
        expression: &'m E,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        Ok(match expression {
            E::ImageSample { image, sampler, gather, coordinate, array_index, offset, level, depth_ref, .. } => {
                if gather.is_some() || array_index.is_some() || offset.is_some() || depth_ref.is_some() {
                    return Err(
                        self.unsupported("textureGather, texture arrays, sample offsets and depth comparison", span)
                    );
                }
                if let naga::SampleLevel::Exact(level) = level
                    && self.eval(frame, *level)?.components().and_then(|c| c.first().map(|s| s.to_num().exact))
                        != Some(0.0)
                {
                    return Err(self.unsupported("sampling a mip level other than 0", span));
                }
                if matches!(level, naga::SampleLevel::Bias(_) | naga::SampleLevel::Gradient { .. }) {
                    return Err(self.unsupported("textureSampleBias and textureSampleGrad", span));
                }
                let image = self.eval(frame, *image)?;
                if matches!(level, naga::SampleLevel::Auto) && self.bound(&image, span)?.mipmap {
                    return Err(self.unsupported(
                        "sampling a mipmapped texture at the level the GPU picks from the neighbouring pixels (textureLod at level 0 is debugged)",
                        span,
                    ));
                }
                let _sampler = self.eval(frame, *sampler)?;
                let coordinate = self.eval(frame, *coordinate)?;
                self.sample(&image, &coordinate, span)?
            }
            E::ImageLoad { image, coordinate, array_index, sample, level } => {
                if array_index.is_some() || sample.is_some() {
                    return Err(self.unsupported("texture arrays and multisampled loads", span));
                }
                let image = self.eval(frame, *image)?;
                let coordinate = self.eval(frame, *coordinate)?;
                let level = match level {
                    Some(level) => {
                        let level = self.eval(frame, *level)?;
                        self.single(&level, span)?.to_num().exact
                    }
                    None => 0.0,
                };
                self.texel_load(&image, &coordinate, level, span)?
            }
            E::ImageQuery { image, query } => {
                let level = match query {
                    naga::ImageQuery::Size { level: Some(level) } => {
                        let level = self.eval(frame, *level)?;
                        Some(self.single(&level, span)?.to_num().exact)
                    }
                    _ => None,
                };
                let image = self.eval(frame, *image)?;
                self.image_query(&image, query, level, span)?
            }
            _ => return Err(self.unsupported("this texture expression", span)),
        })
    }

    fn bound(&self, image: &Value, span: naga::Span) -> Result<&BoundTexture, DebugError> {
        match image {
            Value::Texture(index) => {
                self.textures.get(*index).ok_or_else(|| self.unsupported("a texture the pass does not bind", span))
            }
            _ => Err(self.unsupported("a texture expression of this kind", span)),
        }
    }

    pub(super) fn sample(&self, image: &Value, coordinate: &Value, span: naga::Span) -> Result<Value, DebugError> {
        let texture = self.bound(image, span)?;
        if let (ChannelDimension::D3, Some([Scalar::Float(u), Scalar::Float(v), Scalar::Float(w)])) =
            (texture.shape, coordinate.components())
        {
            return Ok(Value::Vector(texture.sample_3d([*u, *v, *w]).iter().map(|&num| Scalar::Float(num)).collect()));
        }
        if let (ChannelDimension::Cube, Some([Scalar::Float(x), Scalar::Float(y), Scalar::Float(z)])) =
            (texture.shape, coordinate.components())
        {
            let Some((texel, crossed)) = texture.sample_cube([*x, *y, *z]) else {
                return Err(self.unsupported("sampling a cube along the zero direction", span));
            };
            if crossed {
                return Err(self.unsupported(
                    "a cube's bilinear sample across a face's edge (the GPU blends the faces that meet there)",
                    span,
                ));
            }
            return Ok(Value::Vector(texel.iter().map(|&num| Scalar::Float(num)).collect()));
        }
        let uv = match coordinate.components() {
            Some([Scalar::Float(u), Scalar::Float(v)]) if texture.shape == ChannelDimension::D2 => (*u, *v),
            _ => {
                return Err(self.unsupported(
                    "sampling other than a 2D texture at a vec2<f32>, or a cube or a volume at a vec3<f32>",
                    span,
                ));
            }
        };
        Ok(Value::Vector(texture.sample(uv.0, uv.1).iter().map(|&num| Scalar::Float(num)).collect()))
    }

    pub(super) fn texel_load(
        &mut self,
        image: &Value,
        coordinate: &Value,
        level: f64,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        let texture = self.bound(image, span)?;
        let integer = |scalar: &Scalar| match scalar {
            Scalar::Sint(v) => Some(i64::from(*v)),
            Scalar::Uint(v) => Some(i64::from(*v)),
            _ => None,
        };
        let at: Option<Vec<i64>> = coordinate.components().map(|c| c.iter().filter_map(integer).collect());
        let (x, y) = match (at.as_deref(), texture.shape) {
            (Some(&[x, y]), ChannelDimension::D2) => (x, y),
            (Some(&[x, y, z]), ChannelDimension::D3) => {
                let texel = texture.load_3d([x, y, z], level).unwrap_or_else(|message| {
                    self.fault("texture load out of bounds", message, span);
                    [0.0; 4]
                });
                return Ok(Value::Vector(texel.iter().map(|&v| Scalar::Float(Num::both(v))).collect()));
            }
            _ => {
                return Err(self.unsupported("textureLoad other than a 2D texture or a volume at integers", span));
            }
        };
        let texel = if let Some(texel) = texture.load(x, y, level) {
            texel
        } else {
            self.fault(
                "texture load out of bounds",
                format!("textureLoad at ({x}, {y}) level {level} of a {}×{} texture", texture.width, texture.height),
                span,
            );
            [0.0; 4]
        };
        Ok(Value::Vector(texel.iter().map(|&v| Scalar::Float(Num::both(v))).collect()))
    }

    pub(super) fn image_query(
        &self,
        image: &Value,
        query: &naga::ImageQuery,
        level: Option<f64>,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        let texture = self.bound(image, span)?;
        match query {
            // The debugger holds level 0 only.
            naga::ImageQuery::Size { .. } if level.is_some_and(|level| level != 0.0) => {
                Err(self.unsupported("textureDimensions of a mip level other than 0", span))
            }
            // A cube's size is a face's.
            naga::ImageQuery::Size { .. } if texture.shape == ChannelDimension::D3 => Ok(Value::Vector(Lanes::new(&[
                Scalar::Uint(texture.width),
                Scalar::Uint(texture.height),
                Scalar::Uint(texture.depth),
            ]))),
            naga::ImageQuery::Size { .. } if texture.shape == ChannelDimension::Cube => {
                let face = texture.width / CROSS_CELLS.0;
                Ok(Value::Vector(Lanes::new(&[Scalar::Uint(face), Scalar::Uint(face)])))
            }
            naga::ImageQuery::Size { .. } => {
                Ok(Value::Vector(Lanes::new(&[Scalar::Uint(texture.width), Scalar::Uint(texture.height)])))
            }
            naga::ImageQuery::NumLevels => Ok(Value::scalar(Scalar::Uint(texture.levels))),
            _ => Err(self.unsupported("this texture query", span)),
        }
    }
}
