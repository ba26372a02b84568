//! The interpreter's expressions: literals, constants, composites and their
//! access, swizzles, variables and loads, conversions, `select`, the
//! relational built-ins; arithmetic is `operators.rs`, the math built-ins
//! `math.rs`, textures `texture.rs`. Each value is checked as it is made:
//! the first NaN or ∞ is the fault the trace reports.

use super::DebugError;
use super::machine::{CallFrame, Machine};
use super::value::{Lanes, MAX_ACCESS_DEPTH, Num, Place, Root, Scalar, Value};
use naga::{Expression as E, Handle, ScalarKind, TypeInner};

/// The longest array the interpreter makes: WGSL keeps a function's
/// variables within 8 KiB, and a longer one is a mistake to refuse rather
/// than memory to exhaust.
const MAX_ARRAY_LENGTH: u32 = 1 << 16;

/// What `CallFrame::value` gives for an expression not yet computed; never
/// read, since each caller computes the expression first.
static NOT_COMPUTED: Value = Value::Unit;

impl CallFrame<'_> {
    /// The value of `handle`, which `Machine::ensure` has computed.
    pub(super) fn value(&self, handle: Handle<E>) -> &Value {
        self.values[handle.index()].as_ref().unwrap_or(&NOT_COMPUTED)
    }
}

impl<'m> Machine<'m> {
    /// Computes `handle` in `frame` unless it has been this emission; its
    /// value is then `frame.value(handle)`.
    pub(super) fn ensure(&mut self, frame: &mut CallFrame<'m>, handle: Handle<E>) -> Result<(), DebugError> {
        if frame.values[handle.index()].is_some() {
            return Ok(());
        }
        let span = frame.function.expressions.get_span(handle);
        let value = self.compute(frame, &frame.function.expressions[handle], span)?;
        self.check_finite(&value, span);
        frame.values[handle.index()] = Some(value);
        Ok(())
    }

    /// The value of `handle` in `frame`, computed once per emission.
    pub(super) fn eval(&mut self, frame: &mut CallFrame<'m>, handle: Handle<E>) -> Result<Value, DebugError> {
        self.ensure(frame, handle)?;
        Ok(frame.value(handle).clone())
    }

    /// Notes the first NaN or ∞ either evaluation makes.
    pub(super) fn check_finite(&mut self, value: &Value, span: naga::Span) {
        if self.fault.is_some() {
            return;
        }
        if let Some(num) = value.first_non_finite() {
            let (exact, gpu) = (num.exact, f64::from(num.gpu));
            let (bad, how) = if exact.is_finite() { (gpu, "in f32") } else { (exact, "exactly") };
            let kind = if bad.is_nan() { "nan" } else { "infinity" };
            self.fault(kind, format!("the value is {bad} {how} (exactly {exact}, in f32 {gpu})"), span);
        }
    }

    fn compute(&mut self, frame: &mut CallFrame<'m>, expression: &'m E, span: naga::Span) -> Result<Value, DebugError> {
        Ok(match expression {
            E::Literal(literal) => self.literal(literal, span)?,
            E::Constant(constant) => self.constant(self.module.constants[*constant].init, span)?,
            E::Override(_) => return Err(self.unsupported("an override constant", span)),
            E::ZeroValue(ty) => self.zero(*ty, span)?,
            E::Compose { ty, components } => {
                for &component in components {
                    self.ensure(frame, component)?;
                }
                self.compose(*ty, components.iter().map(|&c| frame.value(c)), span)?
            }
            E::Access { base, index } => {
                self.ensure(frame, *base)?;
                self.ensure(frame, *index)?;
                let index = match frame.value(*index).components() {
                    Some([Scalar::Sint(i)]) => i64::from(*i),
                    Some([Scalar::Uint(i)]) => i64::from(*i),
                    _ => return Err(self.unsupported("an index that is not an integer", span)),
                };
                self.access(frame.value(*base), index, span)?
            }
            E::AccessIndex { base, index } => {
                self.ensure(frame, *base)?;
                self.access(frame.value(*base), i64::from(*index), span)?
            }
            E::Splat { size, value } => {
                self.ensure(frame, *value)?;
                let component = self.single(frame.value(*value), span)?;
                Value::Vector(Lanes::splat(component, *size as usize))
            }
            E::Swizzle { size, vector, pattern } => {
                self.ensure(frame, *vector)?;
                self.swizzle(frame.value(*vector), &pattern[..*size as usize], span)?
            }
            E::FunctionArgument(index) => frame.arguments[*index as usize].clone(),
            E::GlobalVariable(global) => match self.module.global_variables[*global].space {
                naga::AddressSpace::Handle => self.globals[global.index()]
                    .clone()
                    .ok_or_else(|| self.unsupported("a texture or sampler the pass does not bind", span))?,
                _ => Value::Pointer(Place { root: Root::Global(*global), path: Lanes::default() }),
            },
            E::LocalVariable(local) => Value::Pointer(Place {
                root: Root::Local { depth: frame.depth, local: *local },
                path: Lanes::default(),
            }),
            E::Load { pointer } => {
                self.ensure(frame, *pointer)?;
                match frame.value(*pointer) {
                    Value::Pointer(place) => self.load(place, span)?,
                    _ => return Err(self.unsupported("a load through something that is not a pointer", span)),
                }
            }
            E::ImageSample { .. } | E::ImageLoad { .. } | E::ImageQuery { .. } => {
                self.image_expression(frame, expression, span)?
            }
            E::Unary { op, expr } => {
                self.ensure(frame, *expr)?;
                self.unary(*op, frame.value(*expr), span)?
            }
            E::Binary { op, left, right } => {
                self.ensure(frame, *left)?;
                self.ensure(frame, *right)?;
                self.binary(*op, frame.value(*left), frame.value(*right), span)?
            }
            E::Select { condition, accept, reject } => {
                for operand in [condition, accept, reject] {
                    self.ensure(frame, *operand)?;
                }
                self.select(frame.value(*condition), frame.value(*accept), frame.value(*reject), span)?
            }
            E::Derivative { .. } => {
                return Err(self.unsupported("dpdx, dpdy and fwidth (they need the neighbouring pixels)", span));
            }
            E::Relational { fun, argument } => {
                self.ensure(frame, *argument)?;
                self.relational(*fun, frame.value(*argument), span)?
            }
            E::Math { fun, arg, arg1, arg2, arg3 } => {
                self.math_call(frame, *fun, [Some(*arg), *arg1, *arg2, *arg3], span)?
            }
            E::As { expr, kind, convert } => {
                self.ensure(frame, *expr)?;
                self.cast(frame.value(*expr), *kind, *convert, span)?
            }
            E::CallResult(_) => return Err(self.unsupported("a call result before its call", span)),
            E::ArrayLength(_) => return Err(self.unsupported("arrayLength", span)),
            _ => return Err(self.unsupported("this expression (atomics, ray queries, subgroups)", span)),
        })
    }

    /// A math built-in's call on its one to four arguments.
    fn math_call(
        &mut self,
        frame: &mut CallFrame<'m>,
        fun: naga::MathFunction,
        given: [Option<Handle<E>>; 4],
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        for argument in given.iter().flatten() {
            self.ensure(frame, *argument)?;
        }
        let mut args = [&NOT_COMPUTED; 4];
        let mut count = 0;
        for argument in given.iter().flatten() {
            args[count] = frame.value(*argument);
            count += 1;
        }
        self.math(fun, &args[..count], span)
    }

    fn swizzle(
        &self,
        vector: &Value,
        pattern: &[naga::SwizzleComponent],
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        let components = vector.components().ok_or_else(|| self.unsupported("a swizzle of a non-vector", span))?;
        let picked = pattern.iter().map(|&c| components.get(c as usize).copied());
        Ok(Value::Vector(
            picked
                .collect::<Option<Lanes<_>>>()
                .ok_or_else(|| self.unsupported("a swizzle past the vector's end", span))?,
        ))
    }

    /// The one component of a scalar.
    pub(super) fn single(&self, value: &Value, span: naga::Span) -> Result<Scalar, DebugError> {
        match value.components() {
            Some([scalar]) => Ok(*scalar),
            _ => Err(self.unsupported("a vector where a scalar is expected", span)),
        }
    }

    pub(super) fn literal(&self, literal: &naga::Literal, span: naga::Span) -> Result<Value, DebugError> {
        use naga::Literal as L;
        Ok(Value::scalar(match *literal {
            L::F32(value) => Scalar::Float(Num { exact: self.as_written(value, span), gpu: value }),
            L::AbstractFloat(value) => Scalar::Float(Num::literal(value)),
            L::I32(value) => Scalar::Sint(value),
            L::U32(value) => Scalar::Uint(value),
            L::AbstractInt(value) => Scalar::Sint(value as i32),
            L::Bool(value) => Scalar::Bool(value),
            _ => return Err(self.unsupported("f16, f64 and 64-bit or 16-bit integers", span)),
        }))
    }

    /// A float literal's exact value: the decimal the author wrote (`0.1`),
    /// where the span holds one that rounds to the f32 the GPU uses; else
    /// that f32.
    fn as_written(&self, value: f32, span: naga::Span) -> f64 {
        match self.literals.get(&span.to_range().map(|range| (range.start, range.end))) {
            Some(&written) if written as f32 == value => written,
            _ => f64::from(value),
        }
    }

    /// A constant's value, from the module's constant expressions.
    pub(super) fn constant(&self, init: Handle<E>, span: naga::Span) -> Result<Value, DebugError> {
        match &self.module.global_expressions[init] {
            E::Literal(literal) => self.literal(literal, span),
            E::Constant(constant) => self.constant(self.module.constants[*constant].init, span),
            E::ZeroValue(ty) => self.zero(*ty, span),
            E::Compose { ty, components } => {
                let parts = components.iter().map(|&c| self.constant(c, span)).collect::<Result<Vec<_>, _>>()?;
                self.compose(*ty, parts.iter(), span)
            }
            E::Splat { size, value } => {
                let value = self.constant(*value, span)?;
                Ok(Value::Vector(Lanes::splat(self.single(&value, span)?, *size as usize)))
            }
            _ => Err(self.unsupported("a constant of this form", span)),
        }
    }

    fn scalar_zero(&self, scalar: naga::Scalar, span: naga::Span) -> Result<Scalar, DebugError> {
        Ok(match (scalar.kind, scalar.width) {
            (ScalarKind::Float, 4) | (ScalarKind::AbstractFloat, _) => Scalar::Float(Num::both(0.0)),
            (ScalarKind::Sint, 4) | (ScalarKind::AbstractInt, _) => Scalar::Sint(0),
            (ScalarKind::Uint, 4) => Scalar::Uint(0),
            (ScalarKind::Bool, _) => Scalar::Bool(false),
            _ => return Err(self.unsupported("f16, f64 and 64-bit or 16-bit integers", span)),
        })
    }

    /// The zero value of type `ty` (a `var` without an initialiser).
    pub(super) fn zero(&self, ty: Handle<naga::Type>, span: naga::Span) -> Result<Value, DebugError> {
        Ok(match &self.module.types[ty].inner {
            // An atomic holds its scalar: `atomicLoad` and `atomicStore` are a load and a store.
            TypeInner::Scalar(scalar) | TypeInner::Atomic(scalar) => Value::scalar(self.scalar_zero(*scalar, span)?),
            TypeInner::Vector { size, scalar } => {
                Value::Vector(Lanes::splat(self.scalar_zero(*scalar, span)?, *size as usize))
            }
            TypeInner::Matrix { columns, rows, .. } => {
                Value::Matrix(vec![Lanes::splat(Num::both(0.0), *rows as usize); *columns as usize])
            }
            TypeInner::Struct { members, .. } => {
                Value::Composite(members.iter().map(|m| self.zero(m.ty, span)).collect::<Result<_, _>>()?)
            }
            TypeInner::Array { base, size: naga::ArraySize::Constant(count), .. }
                if count.get() <= MAX_ARRAY_LENGTH =>
            {
                Value::Composite(vec![self.zero(*base, span)?; count.get() as usize])
            }
            TypeInner::Array { .. } => {
                return Err(self.unsupported(format!("an array of more than {MAX_ARRAY_LENGTH} elements"), span));
            }
            _ => return Err(self.unsupported("a variable of this type", span)),
        })
    }

    fn compose<'v>(
        &self,
        ty: Handle<naga::Type>,
        parts: impl Iterator<Item = &'v Value>,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        Ok(match &self.module.types[ty].inner {
            TypeInner::Vector { .. } => {
                let mut components = Lanes::default();
                for part in parts {
                    let part =
                        part.components().ok_or_else(|| self.unsupported("a vector built from non-vectors", span))?;
                    if !part.iter().all(|&scalar| components.push(scalar)) {
                        return Err(self.unsupported("a vector of more than four components", span));
                    }
                }
                Value::Vector(components)
            }
            TypeInner::Matrix { .. } => Value::Matrix(
                parts
                    .map(|column| column.components().map(|c| c.iter().map(|s| s.to_num()).collect()))
                    .collect::<Option<Vec<Lanes<Num>>>>()
                    .ok_or_else(|| self.unsupported("a matrix built from non-vectors", span))?,
            ),
            TypeInner::Struct { .. } | TypeInner::Array { .. } => Value::Composite(parts.cloned().collect()),
            _ => return Err(self.unsupported("a composite of this type", span)),
        })
    }

    fn access(&mut self, base: &Value, index: i64, span: naga::Span) -> Result<Value, DebugError> {
        let out_of_bounds = |this: &mut Self, length: usize| {
            let fits = usize::try_from(index).ok().filter(|&i| i < length);
            if fits.is_none() {
                this.fault("index out of bounds", format!("index {index} of a value with {length} elements"), span);
            }
            // WGSL's robust access: an index out of bounds reads some element; the last one here.
            fits.unwrap_or(length.saturating_sub(1))
        };
        Ok(match base {
            Value::Pointer(place) => {
                let mut place = *place;
                if !place.path.push(usize::try_from(index).unwrap_or(usize::MAX)) {
                    return Err(self.unsupported(
                        format!("a pointer through more than {MAX_ACCESS_DEPTH} members and elements"),
                        span,
                    ));
                }
                Value::Pointer(place)
            }
            Value::Vector(components) => {
                let at = out_of_bounds(self, components.len());
                Value::scalar(components[at])
            }
            Value::Matrix(columns) => {
                let at = out_of_bounds(self, columns.len());
                Value::Vector(columns[at].iter().map(|&num| Scalar::Float(num)).collect())
            }
            Value::Composite(members) => {
                let at = out_of_bounds(self, members.len());
                members[at].clone()
            }
            _ => return Err(self.unsupported("an access into this value", span)),
        })
    }

    pub(super) fn select(
        &self,
        condition: &Value,
        accept: &Value,
        reject: &Value,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        match (condition.components(), accept, reject) {
            (Some([Scalar::Bool(taken)]), _, _) => Ok(if *taken { accept } else { reject }.clone()),
            (Some(conditions), Value::Vector(yes), Value::Vector(no)) if conditions.len() == yes.len() => {
                Ok(Value::Vector(
                    conditions
                        .iter()
                        .zip(yes.iter().zip(no))
                        .map(|(c, (y, n))| if *c == Scalar::Bool(true) { *y } else { *n })
                        .collect(),
                ))
            }
            _ => Err(self.unsupported("this select", span)),
        }
    }

    pub(super) fn relational(
        &self,
        fun: naga::RelationalFunction,
        value: &Value,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        use naga::RelationalFunction as R;
        let components = value.components().ok_or_else(|| self.unsupported("this relational function", span))?;
        let bools = || components.iter().map(|c| *c == Scalar::Bool(true));
        Ok(match fun {
            R::All => Value::scalar(Scalar::Bool(bools().all(|b| b))),
            R::Any => Value::scalar(Scalar::Bool(bools().any(|b| b))),
            R::IsNan | R::IsInf => Value::Vector(
                components
                    .iter()
                    .map(|c| {
                        let value = c.to_num().gpu;
                        Scalar::Bool(if fun == R::IsNan { value.is_nan() } else { value.is_infinite() })
                    })
                    .collect(),
            ),
        })
    }

    /// `T(x)` (a conversion) or `bitcast<T>(x)`.
    fn cast(
        &self,
        value: &Value,
        kind: ScalarKind,
        convert: Option<u8>,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        let components = value.components().ok_or_else(|| self.unsupported("a conversion of a non-vector", span))?;
        let converted = components
            .iter()
            .map(|&scalar| {
                cast_scalar(scalar, kind, convert)
                    .ok_or_else(|| self.unsupported("a conversion to f16, f64 or a 64-bit integer", span))
            })
            .collect::<Result<Lanes<_>, _>>()?;
        Ok(Value::Vector(converted))
    }
}

/// `T(x)` (a conversion) or `bitcast<T>(x)` of one component; `None` for
/// a type the interpreter does not hold (f16, f64, 64-bit integers).
pub(super) fn cast_scalar(scalar: Scalar, kind: ScalarKind, convert: Option<u8>) -> Option<Scalar> {
    Some(match (convert, kind) {
        (Some(4), ScalarKind::Float) => Scalar::Float(match scalar {
            Scalar::Float(num) => num,
            other => other.to_num(),
        }),
        (Some(4), ScalarKind::Sint) => Scalar::Sint(match scalar {
            // WGSL saturates a float converted to an integer.
            Scalar::Float(num) => num.gpu as i32,
            Scalar::Uint(v) => v as i32,
            Scalar::Sint(v) => v,
            Scalar::Bool(v) => i32::from(v),
        }),
        (Some(4), ScalarKind::Uint) => Scalar::Uint(match scalar {
            Scalar::Float(num) => num.gpu as u32,
            Scalar::Sint(v) => v as u32,
            Scalar::Uint(v) => v,
            Scalar::Bool(v) => u32::from(v),
        }),
        (Some(1), ScalarKind::Bool) => Scalar::Bool(match scalar {
            Scalar::Float(num) => num.gpu != 0.0,
            Scalar::Sint(v) => v != 0,
            Scalar::Uint(v) => v != 0,
            Scalar::Bool(v) => v,
        }),
        (None, kind) => bitcast(scalar, kind),
        _ => return None,
    })
}

/// `bitcast<T>(x)` of one 32-bit component: the GPU's bits, the exact
/// value following them (a bitcast has no exact counterpart).
fn bitcast(scalar: Scalar, kind: ScalarKind) -> Scalar {
    let bits = match scalar {
        Scalar::Float(num) => num.gpu.to_bits(),
        Scalar::Sint(v) => v as u32,
        Scalar::Uint(v) => v,
        Scalar::Bool(v) => u32::from(v),
    };
    match kind {
        ScalarKind::Float => Scalar::Float(Num::both(f32::from_bits(bits))),
        ScalarKind::Sint => Scalar::Sint(bits as i32),
        _ => Scalar::Uint(bits),
    }
}
