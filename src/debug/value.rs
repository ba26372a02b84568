//! The values the interpreter computes. Every float is carried twice: in
//! exact arithmetic (f64, the reference) and as the GPU computes it (f32,
//! rounded after each operation), so a trace shows where precision goes.
//! Integers and booleans are exact in both.

use serde_json::Value as Json;

/// A float evaluated both ways.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Num {
    pub exact: f64,
    pub gpu: f32,
}

impl Num {
    /// A value both evaluations agree on (a texel, a uniform, a literal).
    pub fn both(value: f32) -> Self {
        Self { exact: f64::from(value), gpu: value }
    }

    /// A literal written in the source: exact as written, rounded for the GPU.
    pub fn literal(value: f64) -> Self {
        Self { exact: value, gpu: value as f32 }
    }

    /// `f` applied to each evaluation.
    pub fn map(self, exact: impl Fn(f64) -> f64, gpu: impl Fn(f32) -> f32) -> Self {
        Self { exact: exact(self.exact), gpu: gpu(self.gpu) }
    }

    /// `f` applied to the pairs of two.
    pub fn zip(self, other: Num, exact: impl Fn(f64, f64) -> f64, gpu: impl Fn(f32, f32) -> f32) -> Self {
        Self { exact: exact(self.exact, other.exact), gpu: gpu(self.gpu, other.gpu) }
    }
}

impl Default for Num {
    fn default() -> Self {
        Self::both(0.0)
    }
}

/// One component of a scalar or vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scalar {
    Float(Num),
    Sint(i32),
    Uint(u32),
    Bool(bool),
}

impl Default for Scalar {
    /// What fills a vector's unused lanes (never read).
    fn default() -> Self {
        Scalar::Float(Num::default())
    }
}

impl Scalar {
    /// The component as a float of both evaluations (a conversion, as `f32(x)` does).
    pub(crate) fn to_num(self) -> Num {
        match self {
            Scalar::Float(num) => num,
            Scalar::Sint(value) => Num { exact: f64::from(value), gpu: value as f32 },
            Scalar::Uint(value) => Num { exact: f64::from(value), gpu: value as f32 },
            Scalar::Bool(value) => Num::both(f32::from(u8::from(value))),
        }
    }

    fn json(self, exact: bool) -> Json {
        match self {
            Scalar::Float(num) if exact => json_float(num.exact),
            Scalar::Float(num) => json_float(f64::from(num.gpu)),
            Scalar::Sint(value) => Json::from(value),
            Scalar::Uint(value) => Json::from(value),
            Scalar::Bool(value) => Json::from(value),
        }
    }
}

/// Up to `N` values held in place, with no allocation: a vector's
/// components or a matrix's column (four at most: WGSL has no longer
/// vector, and naga's validation sees that a module makes none), a
/// pointer's path. `push` says whether there was room; `collect` keeps the
/// first `N`.
#[derive(Clone, Copy)]
pub struct Lanes<T: Copy + Default, const N: usize = 4> {
    len: u8,
    items: [T; N],
}

impl<T: Copy + Default, const N: usize> Lanes<T, N> {
    pub fn new(values: &[T]) -> Self {
        values.iter().copied().collect()
    }

    /// `value` in each of `len` lanes (`vec3(x)`).
    pub(crate) fn splat(value: T, len: usize) -> Self {
        Self { len: len.min(N) as u8, items: [value; N] }
    }

    /// Appends `value`; false, and nothing appended, when the lanes are full.
    pub fn push(&mut self, value: T) -> bool {
        let Some(slot) = self.items.get_mut(usize::from(self.len)) else { return false };
        *slot = value;
        self.len += 1;
        true
    }
}

impl<T: Copy + Default, const N: usize> Default for Lanes<T, N> {
    fn default() -> Self {
        Self { len: 0, items: [T::default(); N] }
    }
}

impl<T: Copy + Default, const N: usize> std::ops::Deref for Lanes<T, N> {
    type Target = [T];
    fn deref(&self) -> &[T] {
        &self.items[..usize::from(self.len)]
    }
}

impl<T: Copy + Default, const N: usize> std::ops::DerefMut for Lanes<T, N> {
    fn deref_mut(&mut self) -> &mut [T] {
        &mut self.items[..usize::from(self.len)]
    }
}

impl<T: Copy + Default, const N: usize> FromIterator<T> for Lanes<T, N> {
    fn from_iter<I: IntoIterator<Item = T>>(values: I) -> Self {
        let mut lanes = Self::default();
        values.into_iter().take(N).for_each(|value| {
            lanes.push(value);
        });
        lanes
    }
}

impl<'a, T: Copy + Default, const N: usize> IntoIterator for &'a Lanes<T, N> {
    type Item = &'a T;
    type IntoIter = std::slice::Iter<'a, T>;
    fn into_iter(self) -> Self::IntoIter {
        self.iter()
    }
}

impl<T: Copy + Default + PartialEq, const N: usize> PartialEq for Lanes<T, N> {
    fn eq(&self, other: &Self) -> bool {
        **self == **other
    }
}

impl<T: Copy + Default + std::fmt::Debug, const N: usize> std::fmt::Debug for Lanes<T, N> {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_list().entries(self.iter()).finish()
    }
}

/// A float as JSON; NaN and ±∞, which JSON has no numbers for, as strings.
fn json_float(value: f64) -> Json {
    if value.is_finite() { Json::from(value) } else { Json::from(format!("{value}")) }
}

/// Where a pointer points: a variable, then member and element indices.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Place {
    pub root: Root,
    pub path: Lanes<usize, MAX_ACCESS_DEPTH>,
}

/// The most member and element accesses one pointer goes through (`a.b[i].c[j].x` is five).
pub(crate) const MAX_ACCESS_DEPTH: usize = 8;

/// The variable a pointer starts at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Root {
    /// A local of the call at `depth` (0 the entry point) of the active calls.
    Local {
        depth: usize,
        local: naga::Handle<naga::LocalVariable>,
    },
    Global(naga::Handle<naga::GlobalVariable>),
}

/// A value of any type the interpreter handles.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A scalar (one component) or a vector.
    Vector(Lanes<Scalar>),
    /// A matrix: its columns, each a vector of floats.
    Matrix(Vec<Lanes<Num>>),
    /// A struct's members or an array's elements.
    Composite(Vec<Value>),
    Pointer(Place),
    /// A bound texture, by its place among the pass's inputs.
    Texture(usize),
    /// A bound sampler, by the texture binding it belongs to.
    Sampler(usize),
    /// A compute pass's storage texture (`@group(3) @binding(0)`), written by `textureStore`.
    Output,
    /// What a call with no result returns.
    Unit,
}

impl Value {
    pub(crate) fn scalar(scalar: Scalar) -> Self {
        Value::Vector(Lanes::new(&[scalar]))
    }

    pub fn float(num: Num) -> Self {
        Value::scalar(Scalar::Float(num))
    }

    /// The components of a scalar or vector.
    pub fn components(&self) -> Option<&[Scalar]> {
        match self {
            Value::Vector(components) => Some(components),
            _ => None,
        }
    }

    /// As JSON, one evaluation: a number for a scalar, a list for a vector,
    /// a list of columns for a matrix, a list of members for a struct.
    pub fn json(&self, exact: bool) -> Json {
        match self {
            Value::Vector(components) if components.len() == 1 => components[0].json(exact),
            Value::Vector(components) => Json::Array(components.iter().map(|c| c.json(exact)).collect()),
            Value::Matrix(columns) => Json::Array(
                columns
                    .iter()
                    .map(|column| {
                        Json::Array(
                            column
                                .iter()
                                .map(|num| json_float(if exact { num.exact } else { f64::from(num.gpu) }))
                                .collect(),
                        )
                    })
                    .collect(),
            ),
            Value::Composite(members) => Json::Array(members.iter().map(|m| m.json(exact)).collect()),
            Value::Pointer(_) | Value::Texture(_) | Value::Sampler(_) | Value::Output | Value::Unit => Json::Null,
        }
    }

    /// The value as a person reads it: `0.25`, `(1, 0.5, 0)`, `true`.
    pub fn display(&self, exact: bool) -> String {
        match self.json(exact) {
            Json::Array(items) => {
                let parts: Vec<String> = items.iter().map(Value::display_json).collect();
                format!("({})", parts.join(", "))
            }
            other => Value::display_json(&other),
        }
    }

    fn display_json(item: &Json) -> String {
        match item {
            Json::Number(number) => {
                let value = number.as_f64().unwrap_or(f64::NAN);
                if value.fract() == 0.0 && value.abs() < 1e15 { format!("{value}") } else { format!("{value:.9}") }
            }
            Json::String(text) => text.clone(),
            Json::Array(items) => {
                let parts: Vec<String> = items.iter().map(Value::display_json).collect();
                format!("({})", parts.join(", "))
            }
            other => other.to_string(),
        }
    }

    /// The first float in it that is not finite in either evaluation.
    pub(crate) fn first_non_finite(&self) -> Option<Num> {
        match self {
            Value::Vector(components) => components.iter().find_map(|c| match c {
                Scalar::Float(num) if !(num.exact.is_finite() && num.gpu.is_finite()) => Some(*num),
                _ => None,
            }),
            Value::Matrix(columns) => {
                columns.iter().flatten().find(|num| !(num.exact.is_finite() && num.gpu.is_finite())).copied()
            }
            Value::Composite(members) => members.iter().find_map(Value::first_non_finite),
            _ => None,
        }
    }

    /// Every float in it, for the fault checks.
    pub fn nums(&self) -> Vec<Num> {
        match self {
            Value::Vector(components) => components
                .iter()
                .filter_map(|c| match c {
                    Scalar::Float(num) => Some(*num),
                    _ => None,
                })
                .collect(),
            Value::Matrix(columns) => columns.iter().flatten().copied().collect(),
            Value::Composite(members) => members.iter().flat_map(Value::nums).collect(),
            _ => Vec::new(),
        }
    }
}
