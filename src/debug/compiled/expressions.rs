//! Expressions compiled: a place known while compiling (a local or one of
//! its components, a uniform's value, a texture), or registers an
//! operation fills: copies for composing, swizzling and loading,
//! `Binary` for the operators, and the interpreter's arithmetic for the
//! rest.

use super::compile::{FunctionCompiler, Refusal, Slot, lanes};
use super::{Op, Reg, ValueOp};
use crate::debug::memory::element;
use crate::debug::value::{Lanes, Scalar, Value};
use naga::{Expression as E, Handle};

impl FunctionCompiler<'_, '_, '_> {
    /// An operation through the interpreter's values, its result in new registers.
    fn through_values(
        &mut self,
        op: ValueOp,
        handle: Handle<E>,
        operands: &[Option<Handle<E>>],
    ) -> Result<Slot, Refusal> {
        let module = self.compiler.machine.module;
        let lanes = lanes(self.info[handle].ty.inner_with(&module.types)).ok_or("a result of this type")?;
        let mut list = Lanes::default();
        for operand in operands.iter().flatten() {
            list.push(self.operand(*operand)?);
        }
        let to = self.allocate(lanes);
        let span = self.function.expressions.get_span(handle);
        self.push(Op::Values { op, to, operands: list, span });
        Ok(Slot::Value(to))
    }

    /// Compiles expression `handle`: where its value will be.
    pub(super) fn expression(&mut self, handle: Handle<E>) -> Result<Slot, Refusal> {
        let machine = self.compiler.machine;
        let module = machine.module;
        let span = self.function.expressions.get_span(handle);
        let known = |result: Result<Value, crate::debug::DebugError>| result.map_err(|error| error.to_string());
        let result_lanes = lanes(self.info[handle].ty.inner_with(&module.types));
        Ok(match &self.function.expressions[handle] {
            E::Literal(literal) => Slot::Value(self.constant(&known(machine.literal(literal, span))?)?),
            E::Constant(constant) => match known(machine.constant(module.constants[*constant].init, span))? {
                value @ Value::Vector(_) => Slot::Value(self.constant(&value)?),
                _ => Slot::Unsupported("a constant matrix, struct or array"),
            },
            E::ZeroValue(ty) => match known(machine.zero(*ty, span))? {
                value @ Value::Vector(_) => Slot::Value(self.constant(&value)?),
                _ => Slot::Unsupported("a zero matrix, struct or array"),
            },
            E::AccessIndex { base, index } => match self.slot(*base)? {
                Slot::Value(reg) if *index < u32::from(reg.lanes) => Slot::Value(Reg { at: reg.at + index, lanes: 1 }),
                Slot::Local(reg) if reg.lanes > 1 && *index < u32::from(reg.lanes) => Slot::LocalLane(reg.at + index),
                Slot::Uniform(value) => {
                    Slot::Uniform(element(&value, *index as usize).ok_or("an access past a uniform's end")?)
                }
                _ => return Err("an access into this value".into()),
            },
            E::Access { base, index } => match self.slot(*base)? {
                Slot::Value(vector) if vector.lanes > 1 => {
                    let index = self.value(*index)?;
                    let to = self.allocate(1);
                    self.push(Op::Element { to: to.at, vector, index: index.at });
                    Slot::Value(to)
                }
                _ => return Err("an index computed into a pointer, matrix, struct or array".into()),
            },
            E::FunctionArgument(index) => self.arguments[*index as usize].clone(),
            E::GlobalVariable(global) => {
                match (module.global_variables[*global].space, &machine.globals[global.index()]) {
                    (naga::AddressSpace::Handle, Some(Value::Texture(index))) => {
                        Slot::Texture(self.constant(&Value::scalar(Scalar::Uint(*index as u32)))?)
                    }
                    (naga::AddressSpace::Handle, Some(Value::Sampler(_))) => Slot::Sampler,
                    (naga::AddressSpace::Handle, Some(Value::Output)) => Slot::Output,
                    (naga::AddressSpace::Uniform, Some(value)) => Slot::Uniform(value.clone()),
                    _ => Slot::Unsupported("private, workgroup, storage or unbound memory"),
                }
            }
            E::LocalVariable(local) => match self.locals[local.index()] {
                Some(reg) => Slot::Local(reg),
                None => Slot::Unsupported("a local matrix, struct or array"),
            },
            E::Load { pointer } => match self.slot(*pointer)? {
                Slot::Local(from) => {
                    let to = self.allocate(from.lanes);
                    self.push(Op::Copy { to: to.at, from });
                    Slot::Value(to)
                }
                Slot::LocalLane(at) => {
                    let to = self.allocate(1);
                    self.push(Op::Copy { to: to.at, from: Reg { at, lanes: 1 } });
                    Slot::Value(to)
                }
                Slot::Uniform(value) => Slot::Value(self.constant(&value)?),
                _ => return Err("a load through this pointer".into()),
            },
            E::CallResult(_) => match result_lanes {
                Some(lanes) => Slot::Value(self.allocate(lanes)),
                None => Slot::Unsupported("a call returning a matrix, struct or array"),
            },
            _ => return self.computed(handle, result_lanes, span),
        })
    }

    /// An expression whose value an operation computes: composing,
    /// swizzling, the operators, the built-ins, the texture reads.
    fn computed(&mut self, handle: Handle<E>, result_lanes: Option<u8>, span: naga::Span) -> Result<Slot, Refusal> {
        Ok(match &self.function.expressions[handle] {
            E::Compose { components, .. } => {
                let Some(lanes) = result_lanes else { return Ok(Slot::Unsupported("a matrix, struct or array")) };
                let to = self.allocate(lanes);
                let mut at = to.at;
                for &component in components {
                    let from = self.value(component)?;
                    self.push(Op::Copy { to: at, from });
                    at += u32::from(from.lanes);
                }
                if at != to.at + u32::from(lanes) {
                    return Err("a vector built from parts of another size".into());
                }
                Slot::Value(to)
            }
            E::Splat { size, value } => {
                let from = self.value(*value)?;
                let to = self.allocate(*size as u8);
                self.push(Op::Splat { to, from: from.at });
                Slot::Value(to)
            }
            E::Swizzle { size, vector, pattern } => {
                let from = self.value(*vector)?;
                let to = self.allocate(*size as u8);
                let pattern = pattern.map(|component| component as u8);
                self.push(Op::Swizzle { to: to.at, from: from.at, pattern, lanes: *size as u8 });
                Slot::Value(to)
            }
            E::ImageSample {
                image,
                coordinate,
                gather: None,
                array_index: None,
                offset: None,
                depth_ref: None,
                level,
                ..
            } => {
                let level = match level {
                    naga::SampleLevel::Auto | naga::SampleLevel::Zero => None,
                    naga::SampleLevel::Exact(level) => Some(*level),
                    _ => return Err("textureSampleBias and textureSampleGrad".into()),
                };
                self.through_values(ValueOp::Sample, handle, &[Some(*image), Some(*coordinate), level])?
            }
            E::ImageLoad { image, coordinate, array_index: None, sample: None, level } => {
                self.through_values(ValueOp::Load, handle, &[Some(*image), Some(*coordinate), *level])?
            }
            E::ImageQuery { image, query: naga::ImageQuery::Size { level } } => {
                self.through_values(ValueOp::Size, handle, &[Some(*image), *level])?
            }
            E::ImageQuery { image, query: naga::ImageQuery::NumLevels } => {
                self.through_values(ValueOp::Levels, handle, &[Some(*image)])?
            }
            E::Unary { op, expr } => self.through_values(ValueOp::Unary(*op), handle, &[Some(*expr)])?,
            E::Binary { op, left, right } => {
                let (left, right) = (self.value(*left)?, self.value(*right)?);
                let lanes = result_lanes.ok_or("an operator on matrices")?;
                if lanes != left.lanes.max(right.lanes) {
                    return Err("an operator whose result has another size".into());
                }
                let to = self.allocate(lanes);
                self.push(Op::Binary { op: *op, to: to.at, left, right, span });
                Slot::Value(to)
            }
            E::Select { condition, accept, reject } => {
                self.through_values(ValueOp::Select, handle, &[Some(*condition), Some(*accept), Some(*reject)])?
            }
            E::Relational { fun, argument } => {
                self.through_values(ValueOp::Relational(*fun), handle, &[Some(*argument)])?
            }
            E::Math { fun, arg, arg1, arg2, arg3 } => {
                self.through_values(ValueOp::Math(*fun), handle, &[Some(*arg), *arg1, *arg2, *arg3])?
            }
            E::As { expr, kind, convert } => {
                self.through_values(ValueOp::Cast { kind: *kind, convert: *convert }, handle, &[Some(*expr)])?
            }
            _ => Slot::Unsupported("this expression"),
        })
    }
}
