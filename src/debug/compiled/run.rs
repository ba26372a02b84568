//! Running the flat code at one texel: each function's registers kept from
//! texel to texel (WGSL has no recursion, so a function is active once at
//! most), its constants written once, and the interpreter's arithmetic for
//! every operation that computes.

use super::{Compiled, Op, Operand, Reg, ValueOp};
use crate::debug::expressions::cast_scalar;
use crate::debug::machine::{MAX_STEPS, Machine};
use crate::debug::value::{Lanes, Num, Scalar, Value};

/// What a texel's evaluation came to.
pub(in crate::debug) enum Outcome {
    /// What the entry point returned.
    Returned(Value),
    Discarded,
    /// Something faulted or went beyond the compiled code: the interpreter
    /// runs the texel again and says what.
    Retry,
}

/// Why a function stopped before returning.
enum Stop {
    Kill,
    Retry,
}

/// A compiled program ready to run texel after texel on one thread.
pub(in crate::debug) struct Runner<'p> {
    compiled: &'p Compiled,
    /// The interpreter whose arithmetic the operations use, and which notes their faults.
    machine: Machine<'p>,
    /// Each function's registers.
    files: Vec<Vec<Scalar>>,
    /// Statements run so far, as the interpreter counts them.
    steps: usize,
    /// Set when a value came out NaN or infinite.
    not_finite: bool,
    /// The texel being evaluated, and what a compute pass stored there.
    pixel: (i64, i64),
    stored: Option<Lanes<Scalar>>,
    /// How many texels it left to the interpreter.
    pub retried: usize,
}

impl<'p> Runner<'p> {
    pub fn new(compiled: &'p Compiled, machine: Machine<'p>) -> Self {
        let files = compiled
            .functions
            .iter()
            .map(|function| {
                let mut file = vec![Scalar::default(); function.registers as usize];
                for &(at, scalar) in &function.constants {
                    file[at as usize] = scalar;
                }
                file
            })
            .collect();
        Self { compiled, machine, files, steps: 0, not_finite: false, pixel: (0, 0), stored: None, retried: 0 }
    }

    /// The entry point it runs, by its place among the module's.
    pub fn entry(&self) -> usize {
        self.compiled.entry
    }

    /// The interpreter whose arithmetic it uses.
    pub fn machine(&self) -> &Machine<'p> {
        &self.machine
    }

    /// Runs the entry point at texel `pixel` with `arguments` (scalars and vectors).
    pub fn run(&mut self, pixel: (u32, u32), arguments: &[Value]) -> Outcome {
        let entry = &self.compiled.functions[0];
        if arguments.len() != entry.arguments.len() {
            return Outcome::Retry;
        }
        for (place, argument) in entry.arguments.iter().zip(arguments) {
            match (place, argument.components()) {
                (Some(place), Some(components)) if components.len() == usize::from(place.lanes) => {
                    self.files[0][place.range()].copy_from_slice(components);
                }
                _ => return Outcome::Retry,
            }
        }
        (self.steps, self.not_finite, self.machine.fault) = (0, false, None);
        (self.pixel, self.stored) = ((i64::from(pixel.0), i64::from(pixel.1)), None);
        let ended = self.call(0);
        if self.not_finite || self.machine.fault.is_some() {
            return Outcome::Retry;
        }
        if self.compiled.compute {
            return match (ended, self.stored) {
                (Ok(_), Some(stored)) => Outcome::Returned(Value::Vector(stored)),
                (Ok(_), None) => Outcome::Discarded,
                (Err(_), _) => Outcome::Retry,
            };
        }
        match ended {
            Ok(Some(reg)) => Outcome::Returned(Value::Vector(Lanes::new(&self.files[0][reg.range()]))),
            Err(Stop::Kill) => Outcome::Discarded,
            Ok(None) | Err(Stop::Retry) => Outcome::Retry,
        }
    }

    /// Runs function `index` from its start; the register it returned, if any.
    fn call(&mut self, index: usize) -> Result<Option<Reg>, Stop> {
        let code = &self.compiled.functions[index].code;
        let mut pc = 0;
        while let Some(op) = code.get(pc) {
            pc += 1;
            let file = &mut self.files[index];
            match op {
                Op::Copy { to, from } => file.copy_within(from.range(), *to as usize),
                Op::Swizzle { to, from, pattern, lanes } => {
                    let picked: Lanes<Scalar> =
                        pattern[..usize::from(*lanes)].iter().map(|&c| file[(*from + u32::from(c)) as usize]).collect();
                    let to = *to as usize;
                    file[to..to + picked.len()].copy_from_slice(&picked);
                }
                Op::Splat { to, from } => {
                    let value = file[*from as usize];
                    file[to.range()].fill(value);
                }
                Op::Element { to, vector, index, .. } => {
                    let at = match file[*index as usize] {
                        Scalar::Sint(i) => usize::try_from(i).ok(),
                        Scalar::Uint(i) => usize::try_from(i).ok(),
                        _ => None,
                    };
                    // Out of bounds is a fault the interpreter names.
                    let at = at.filter(|&at| at < usize::from(vector.lanes)).ok_or(Stop::Retry)?;
                    file[*to as usize] = file[vector.at as usize + at];
                }
                Op::Binary { op, to, left, right, span } => self.binary(index, *op, *to, *left, *right, *span)?,
                Op::Values { op, to, operands, span } => {
                    let lanes = self.values(index, *op, operands, *span)?;
                    if lanes.len() != usize::from(to.lanes) {
                        return Err(Stop::Retry);
                    }
                    self.not_finite |= lanes.iter().any(|lane| match lane {
                        Scalar::Float(num) => !(num.exact.is_finite() && num.gpu.is_finite()),
                        _ => false,
                    });
                    self.files[index][to.range()].copy_from_slice(&lanes);
                }
                Op::Jump(to) => pc = *to as usize,
                Op::JumpUnless { condition, to } => {
                    if file[*condition as usize] != Scalar::Bool(true) {
                        pc = *to as usize;
                    }
                }
                Op::JumpIf { condition, to } => {
                    if file[*condition as usize] == Scalar::Bool(true) {
                        pc = *to as usize;
                    }
                }
                Op::JumpIfCase { selector, value, to } => {
                    let hit = match (file[*selector as usize], value) {
                        (Scalar::Sint(s), naga::SwitchValue::I32(v)) => s == *v,
                        (Scalar::Uint(s), naga::SwitchValue::U32(v)) => s == *v,
                        _ => false,
                    };
                    if hit {
                        pc = *to as usize;
                    }
                }
                Op::Steps(count) => {
                    self.steps += *count as usize;
                    if self.steps > MAX_STEPS {
                        return Err(Stop::Retry);
                    }
                }
                Op::Call { function, arguments, result } => self.call_from(index, *function, arguments, *result)?,
                Op::Return(value) => return Ok(*value),
                Op::Kill => return Err(Stop::Kill),
                Op::Store { coordinate, value } => {
                    let at = match file[coordinate.range()] {
                        [Scalar::Uint(x), Scalar::Uint(y)] => (i64::from(x), i64::from(y)),
                        [Scalar::Sint(x), Scalar::Sint(y)] => (i64::from(x), i64::from(y)),
                        _ => return Err(Stop::Retry),
                    };
                    if at == self.pixel {
                        self.stored = Some(Lanes::new(&file[value.range()]));
                    }
                }
            }
        }
        Ok(None)
    }

    /// An operator component by component, a scalar against a vector broadcast.
    fn binary(
        &mut self,
        index: usize,
        op: naga::BinaryOperator,
        to: u32,
        left: Reg,
        right: Reg,
        span: naga::Span,
    ) -> Result<(), Stop> {
        let file = &mut self.files[index];
        let pick = |reg: Reg, lane: u8| (reg.at + u32::from(if reg.lanes == 1 { 0 } else { lane })) as usize;
        for lane in 0..left.lanes.max(right.lanes) {
            let (a, b) = (file[pick(left, lane)], file[pick(right, lane)]);
            let out = self.machine.scalar_binary(op, a, b, span).map_err(|_| Stop::Retry)?;
            if let Scalar::Float(num) = out {
                self.not_finite |= !(num.exact.is_finite() && num.gpu.is_finite());
            }
            file[(to + u32::from(lane)) as usize] = out;
        }
        Ok(())
    }

    /// A call from function `caller`: the arguments copied into the
    /// callee's registers, the callee run, its result copied back.
    fn call_from(
        &mut self,
        caller: usize,
        callee: usize,
        arguments: &[(u32, Reg)],
        result: Option<Reg>,
    ) -> Result<(), Stop> {
        for &(at, from) in arguments {
            let passed = Lanes::<Scalar>::new(&self.files[caller][from.range()]);
            let at = at as usize;
            self.files[callee][at..at + passed.len()].copy_from_slice(&passed);
        }
        let returned = self.call(callee)?;
        if let (Some(to), Some(from)) = (result, returned) {
            let value = Lanes::<Scalar>::new(&self.files[callee][from.range()]);
            self.files[caller][to.range()].copy_from_slice(&value);
        }
        Ok(())
    }

    /// An operation that computes, on registers: the math built-ins,
    /// conversions and texture reads straight from them, the rest on the
    /// interpreter's values built from them.
    fn values(
        &mut self,
        index: usize,
        op: ValueOp,
        operands: &[Operand],
        span: naga::Span,
    ) -> Result<Lanes<Scalar>, Stop> {
        let file = &self.files[index];
        let components = |at: usize| match operands.get(at) {
            Some(Operand::Value(reg)) => Ok(&file[reg.range()]),
            _ => Err(Stop::Retry),
        };
        let texture = |machine: &Machine<'p>| match operands.first() {
            Some(Operand::Texture(reg)) => match file[reg.at as usize] {
                Scalar::Uint(texture) => machine.textures.get(texture as usize).ok_or(Stop::Retry),
                _ => Err(Stop::Retry),
            },
            _ => Err(Stop::Retry),
        };
        let level = |at: usize| match operands.get(at) {
            Some(Operand::Value(reg)) => Ok(file[reg.at as usize].to_num().exact),
            _ => Ok(0.0),
        };
        let machine = &mut self.machine;
        match op {
            ValueOp::Math(fun) => {
                let mut args: [&[Scalar]; 4] = [&[]; 4];
                for (at, arg) in args.iter_mut().enumerate().take(operands.len()) {
                    *arg = components(at)?;
                }
                machine.vector_math(fun, &args[..operands.len()], span).map_err(|_| Stop::Retry)
            }
            ValueOp::Cast { kind, convert } => {
                components(0)?.iter().map(|&scalar| cast_scalar(scalar, kind, convert).ok_or(Stop::Retry)).collect()
            }
            ValueOp::Load => {
                let coordinate = match components(1)? {
                    [Scalar::Sint(x), Scalar::Sint(y)] => (i64::from(*x), i64::from(*y)),
                    [Scalar::Uint(x), Scalar::Uint(y)] => (i64::from(*x), i64::from(*y)),
                    _ => return Err(Stop::Retry),
                };
                // Out of bounds is a fault the interpreter names.
                let texel = texture(machine)?.load(coordinate.0, coordinate.1, level(2)?).ok_or(Stop::Retry)?;
                Ok(texel.iter().map(|&value| Scalar::Float(Num::both(value))).collect())
            }
            ValueOp::Sample => {
                // Another level than 0, or a level the GPU picks, is refused by the interpreter.
                let ([Scalar::Float(u), Scalar::Float(v)], 0.0) = (components(1)?, level(2)?) else {
                    return Err(Stop::Retry);
                };
                let texture = texture(machine)?;
                if texture.mipmap && operands.get(2).is_none_or(|level| matches!(level, Operand::None)) {
                    return Err(Stop::Retry);
                }
                Ok(texture.sample(*u, *v).iter().map(|&num| Scalar::Float(num)).collect())
            }
            _ => {
                let value = |at: usize| -> Result<Value, Stop> {
                    match operands.get(at) {
                        Some(Operand::Value(reg)) => Ok(Value::Vector(Lanes::new(&file[reg.range()]))),
                        Some(Operand::Texture(reg)) => match file[reg.at as usize] {
                            Scalar::Uint(texture) => Ok(Value::Texture(texture as usize)),
                            _ => Err(Stop::Retry),
                        },
                        _ => Ok(Value::Unit),
                    }
                };
                let result = match op {
                    ValueOp::Unary(operator) => machine.unary(operator, &value(0)?, span),
                    ValueOp::Select => machine.select(&value(0)?, &value(1)?, &value(2)?, span),
                    ValueOp::Relational(fun) => machine.relational(fun, &value(0)?, span),
                    ValueOp::Size => {
                        let level = (operands.len() == 2).then(|| level(1)).transpose()?;
                        machine.image_query(&value(0)?, &naga::ImageQuery::Size { level: None }, level, span)
                    }
                    _ => machine.image_query(&value(0)?, &naga::ImageQuery::NumLevels, None, span),
                }
                .map_err(|_| Stop::Retry)?;
                result.components().map(Lanes::new).ok_or(Stop::Retry)
            }
        }
    }
}
