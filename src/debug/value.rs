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

/// One component of a scalar or vector.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Scalar {
    Float(Num),
    Sint(i32),
    Uint(u32),
    Bool(bool),
}

impl Scalar {
    /// The component as a float of both evaluations (a conversion, as `f32(x)` does).
    pub fn to_num(self) -> Num {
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

/// A float as JSON; NaN and ±∞, which JSON has no numbers for, as strings.
fn json_float(value: f64) -> Json {
    if value.is_finite() { Json::from(value) } else { Json::from(format!("{value}")) }
}

/// Where a pointer points: a variable, then member and element indices.
#[derive(Clone, Debug, PartialEq)]
pub struct Place {
    pub root: Root,
    pub path: Vec<usize>,
}

/// The variable a pointer starts at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum Root {
    Local(naga::Handle<naga::LocalVariable>),
    Global(naga::Handle<naga::GlobalVariable>),
}

/// A value of any type the interpreter handles.
#[derive(Clone, Debug, PartialEq)]
pub enum Value {
    /// A scalar (one component) or a vector.
    Vector(Vec<Scalar>),
    /// A matrix: its columns, each a vector of floats.
    Matrix(Vec<Vec<Num>>),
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
    pub fn scalar(scalar: Scalar) -> Self {
        Value::Vector(vec![scalar])
    }

    pub fn float(num: Num) -> Self {
        Value::Vector(vec![Scalar::Float(num)])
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
    pub fn first_non_finite(&self) -> Option<Num> {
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
