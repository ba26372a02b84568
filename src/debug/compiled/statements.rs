//! Statements compiled: each a few operations, control flow as jumps to
//! places patched once known (an `if`'s end, a loop's `continuing` and
//! exit, a switch's cases).

use super::Op;
use super::compile::{FunctionCompiler, Refusal, Slot, Target};
use naga::{Expression as E, Handle, Statement as S};

impl<'m> FunctionCompiler<'_, '_, 'm> {
    pub(super) fn block(&mut self, block: &'m naga::Block) -> Result<(), Refusal> {
        if !block.is_empty() {
            self.push(Op::Steps(block.len() as u32));
        }
        for statement in block.iter() {
            self.statement(statement)?;
        }
        Ok(())
    }

    fn condition(&self, handle: Handle<E>) -> Result<u32, Refusal> {
        let reg = self.value(handle)?;
        if reg.lanes == 1 { Ok(reg.at) } else { Err("a condition that is not a bool".into()) }
    }

    fn statement(&mut self, statement: &'m S) -> Result<(), Refusal> {
        match statement {
            S::Emit(range) => {
                for handle in range.clone() {
                    let slot = self.expression(handle)?;
                    if let Slot::Unsupported(why) = slot {
                        return Err(why.into());
                    }
                    self.slots[handle.index()] = Some(slot);
                }
            }
            S::Block(block) => self.block(block)?,
            S::If { condition, accept, reject } => {
                let condition = self.condition(*condition)?;
                let to_reject = self.push(Op::JumpUnless { condition, to: 0 });
                self.block(accept)?;
                let to_end = self.push(Op::Jump(0));
                self.patch(to_reject, self.here());
                self.block(reject)?;
                self.patch(to_end, self.here());
            }
            S::Switch { selector, cases } => self.switch(*selector, cases)?,
            S::Loop { body, continuing, break_if } => {
                let top = self.here();
                // Each iteration is a step of its own, as it is to the interpreter.
                self.push(Op::Steps(1));
                self.targets.push(Target { breaks: Vec::new(), continues: Some(Vec::new()) });
                self.block(body)?;
                let continuing_at = self.here();
                self.block(continuing)?;
                if let Some(condition) = break_if {
                    let condition = self.condition(*condition)?;
                    let exit = self.push(Op::JumpIf { condition, to: 0 });
                    if let Some(target) = self.targets.last_mut() {
                        target.breaks.push(exit);
                    }
                }
                self.push(Op::Jump(top));
                let target = self.targets.pop().ok_or("a loop")?;
                let end = self.here();
                target.breaks.into_iter().for_each(|at| self.patch(at, end));
                target.continues.into_iter().flatten().for_each(|at| self.patch(at, continuing_at));
            }
            S::Break => {
                let at = self.push(Op::Jump(0));
                self.targets.last_mut().ok_or("a break outside a loop or switch")?.breaks.push(at);
            }
            S::Continue => {
                let at = self.push(Op::Jump(0));
                let target = self.targets.iter_mut().rev().find_map(|target| target.continues.as_mut());
                target.ok_or("a continue outside a loop")?.push(at);
            }
            S::Return { value } => {
                let value = value.map(|value| self.value(value)).transpose()?;
                self.push(Op::Return(value));
            }
            S::Kill => {
                self.push(Op::Kill);
            }
            S::Store { pointer, value } => {
                let from = self.value(*value)?;
                let to = match self.slot(*pointer)? {
                    Slot::Local(reg) if reg.lanes == from.lanes => reg.at,
                    Slot::LocalLane(at) if from.lanes == 1 => at,
                    _ => return Err("a store through this pointer".into()),
                };
                self.push(Op::Copy { to, from });
            }
            S::Call { function, arguments, result } => {
                let index = self.compiler.function(*function)?;
                let places = self.compiler.functions[index].arguments.clone();
                let mut passed = Vec::with_capacity(arguments.len());
                for (place, &argument) in places.iter().zip(arguments) {
                    match (place, self.slot(argument)?) {
                        (Some(place), Slot::Value(reg) | Slot::Texture(reg)) => passed.push((place.at, reg)),
                        (None, Slot::Sampler) => {}
                        _ => return Err("an argument of this kind".into()),
                    }
                }
                let result = result.map(|result| self.value(result)).transpose()?;
                self.push(Op::Call { function: index, arguments: passed, result });
            }
            S::ImageStore { image, coordinate, array_index: None, value } => {
                if !matches!(self.slot(*image)?, Slot::Output) {
                    return Err("textureStore to a texture other than the pass's output".into());
                }
                let (coordinate, value) = (self.value(*coordinate)?, self.value(*value)?);
                self.push(Op::Store { coordinate, value });
            }
            _ => return Err("this statement".into()),
        }
        Ok(())
    }

    /// A switch: a test for each case's value, the default's jump, the bodies in order.
    fn switch(&mut self, selector: Handle<E>, cases: &'m [naga::SwitchCase]) -> Result<(), Refusal> {
        let selector = self.condition(selector)?;
        let tests: Vec<(usize, usize)> = cases
            .iter()
            .enumerate()
            .filter(|(_, case)| case.value != naga::SwitchValue::Default)
            .map(|(index, case)| (index, self.push(Op::JumpIfCase { selector, value: case.value, to: 0 })))
            .collect();
        let to_default = self.push(Op::Jump(0));
        self.targets.push(Target { breaks: Vec::new(), continues: None });
        let mut starts = Vec::with_capacity(cases.len());
        for case in cases {
            starts.push(self.here());
            self.block(&case.body)?;
            if !case.fall_through {
                let at = self.push(Op::Jump(0));
                if let Some(target) = self.targets.last_mut() {
                    target.breaks.push(at);
                }
            }
        }
        let end = self.here();
        for (index, at) in tests {
            self.patch(at, starts[index]);
        }
        let default = cases.iter().position(|case| case.value == naga::SwitchValue::Default);
        self.patch(to_default, default.map_or(end, |index| starts[index]));
        let target = self.targets.pop().ok_or("a switch")?;
        target.breaks.into_iter().for_each(|at| self.patch(at, end));
        Ok(())
    }
}

/// Marks every expression an `Emit` in `block` (or inside it) computes.
pub(super) fn mark_emitted(block: &naga::Block, emitted: &mut [bool]) {
    for statement in block.iter() {
        match statement {
            S::Emit(range) => range.clone().for_each(|handle| emitted[handle.index()] = true),
            S::Block(inner) => mark_emitted(inner, emitted),
            S::If { accept, reject, .. } => {
                mark_emitted(accept, emitted);
                mark_emitted(reject, emitted);
            }
            S::Switch { cases, .. } => cases.iter().for_each(|case| mark_emitted(&case.body, emitted)),
            S::Loop { body, continuing, .. } => {
                mark_emitted(body, emitted);
                mark_emitted(continuing, emitted);
            }
            _ => {}
        }
    }
}
