//! From naga's IR to the flat code: a program's functions, their
//! registers and constants, what a function's body starts with (its
//! arguments, its locals, what is never emitted). Expressions are
//! `expressions.rs`, statements `statements.rs`. A function the compiler
//! cannot take whole is refused with the reason, and its program left to
//! the interpreter.

use super::statements::mark_emitted;
use super::{Compiled, Function, Op, Operand, Reg};
use crate::debug::machine::Machine;
use crate::debug::value::Value;
use naga::{Expression as E, Handle, TypeInner};
use std::collections::HashMap;

/// Why a program is left to the interpreter.
pub(super) type Refusal = String;

/// Where an expression's value is, as far as the compiler knows.
#[derive(Clone, Debug)]
pub(super) enum Slot {
    Value(Reg),
    /// A texture: the register holds its index.
    Texture(Reg),
    Sampler,
    /// A compute pass's storage texture.
    Output,
    /// A pointer to a whole local.
    Local(Reg),
    /// A pointer to one component of a local vector.
    LocalLane(u32),
    /// A pointer into the uniforms, which hold the same value at every texel.
    Uniform(Value),
    /// Not compiled, and why: refused where it is emitted or used.
    Unsupported(&'static str),
}

/// The lanes of a scalar or vector type the registers hold.
pub(super) fn lanes(inner: &TypeInner) -> Option<u8> {
    let supported = |scalar: &naga::Scalar| scalar.width == 4 || scalar.kind == naga::ScalarKind::Bool;
    match inner {
        TypeInner::Scalar(scalar) if supported(scalar) => Some(1),
        TypeInner::Vector { size, scalar } if supported(scalar) => Some(*size as u8),
        _ => None,
    }
}

/// Compiles entry point `entry` (a filter's `fs_main` or a compute pass's
/// `cs_main`) and what it calls.
pub(in crate::debug) fn compile_entry(
    machine: &Machine,
    info: &naga::valid::ModuleInfo,
    entry: usize,
) -> Result<Compiled, Refusal> {
    let module = machine.module;
    let mut compiler = Compiler { machine, info, functions: vec![Function::default()], compiled: HashMap::new() };
    let function = &module.entry_points[entry].function;
    let compiled = FunctionCompiler::new(&mut compiler, function, info.get_entry_point(entry)).compile()?;
    compiler.functions[0] = compiled;
    let compute = module.entry_points[entry].stage == naga::ShaderStage::Compute;
    Ok(Compiled { functions: compiler.functions, entry, compute })
}

/// The program being compiled: the module's functions as they are reached.
pub(super) struct Compiler<'c, 'm> {
    pub machine: &'c Machine<'m>,
    info: &'c naga::valid::ModuleInfo,
    pub functions: Vec<Function>,
    /// Where each module function compiled so far is in `functions`.
    compiled: HashMap<Handle<naga::Function>, usize>,
}

impl Compiler<'_, '_> {
    /// The index of `handle` compiled, compiling it the first time.
    pub(super) fn function(&mut self, handle: Handle<naga::Function>) -> Result<usize, Refusal> {
        if let Some(&index) = self.compiled.get(&handle) {
            return Ok(index);
        }
        let index = self.functions.len();
        self.functions.push(Function::default());
        self.compiled.insert(handle, index);
        let module = self.machine.module;
        let info = self.info;
        let compiled = FunctionCompiler::new(self, &module.functions[handle], &info[handle]).compile()?;
        self.functions[index] = compiled;
        Ok(index)
    }
}

/// A loop's or switch's jumps waiting for their target.
pub(super) struct Target {
    pub breaks: Vec<usize>,
    /// A loop's `continue`s; `None` for a switch.
    pub continues: Option<Vec<usize>>,
}

/// One function being compiled: where each expression's value is, its
/// arguments and locals, the loops and switches it is inside.
pub(super) struct FunctionCompiler<'f, 'c, 'm> {
    pub compiler: &'f mut Compiler<'c, 'm>,
    pub function: &'m naga::Function,
    pub info: &'c naga::valid::FunctionInfo,
    pub out: Function,
    pub slots: Vec<Option<Slot>>,
    pub arguments: Vec<Slot>,
    pub locals: Vec<Option<Reg>>,
    pub targets: Vec<Target>,
}

impl<'f, 'c, 'm> FunctionCompiler<'f, 'c, 'm> {
    fn new(
        compiler: &'f mut Compiler<'c, 'm>,
        function: &'m naga::Function,
        info: &'c naga::valid::FunctionInfo,
    ) -> Self {
        Self {
            compiler,
            function,
            info,
            out: Function::default(),
            slots: vec![None; function.expressions.len()],
            arguments: Vec::new(),
            locals: Vec::new(),
            targets: Vec::new(),
        }
    }

    fn compile(mut self) -> Result<Function, Refusal> {
        let module = self.compiler.machine.module;
        for argument in &self.function.arguments {
            let (slot, place) = match &module.types[argument.ty].inner {
                TypeInner::Image { .. } => {
                    let reg = self.allocate(1);
                    (Slot::Texture(reg), Some(reg))
                }
                TypeInner::Sampler { .. } => (Slot::Sampler, None),
                inner => {
                    let reg = self.allocate(lanes(inner).ok_or("an argument of this type")?);
                    (Slot::Value(reg), Some(reg))
                }
            };
            self.arguments.push(slot);
            self.out.arguments.push(place);
        }
        if let Some(result) = &self.function.result
            && lanes(&module.types[result.ty].inner).is_none()
        {
            return Err("a function returning a matrix, struct or array".into());
        }
        self.locals = self
            .function
            .local_variables
            .iter()
            .map(|(_, local)| lanes(&module.types[local.ty].inner))
            .map(|l| l.map(|l| self.allocate(l)))
            .collect();
        // What is never emitted (literals, constants, globals, locals, call results) is placed first.
        let mut emitted = vec![false; self.function.expressions.len()];
        mark_emitted(&self.function.body, &mut emitted);
        for (handle, _) in self.function.expressions.iter() {
            if !emitted[handle.index()] {
                let slot = self.expression(handle)?;
                self.slots[handle.index()] = Some(slot);
            }
        }
        for (handle, local) in self.function.local_variables.iter() {
            let Some(reg) = self.locals[handle.index()] else { continue };
            let from = match local.init {
                Some(init) => {
                    self.early(init)?;
                    self.value(init)?
                }
                None => {
                    let zero = self.compiler.machine.zero(local.ty, Default::default()).map_err(|e| e.to_string())?;
                    self.constant(&zero)?
                }
            };
            self.push(Op::Copy { to: reg.at, from });
        }
        self.block(&self.function.body)?;
        Ok(self.out)
    }

    /// Compiles `handle`, a variable's initialiser, before the body runs:
    /// naga emits one like `vec4(0.0)` in the body too, where it is
    /// compiled again.
    fn early(&mut self, handle: Handle<E>) -> Result<(), Refusal> {
        if self.slots[handle.index()].is_some() {
            return Ok(());
        }
        match &self.function.expressions[handle] {
            E::Splat { value, .. } => self.early(*value)?,
            E::Compose { components, .. } => components.iter().try_for_each(|&component| self.early(component))?,
            _ => return Err("a variable initialised with this expression".into()),
        }
        let slot = self.expression(handle)?;
        self.slots[handle.index()] = Some(slot);
        Ok(())
    }

    pub(super) fn allocate(&mut self, lanes: u8) -> Reg {
        let reg = Reg { at: self.out.registers, lanes };
        self.out.registers += u32::from(lanes);
        reg
    }

    pub(super) fn push(&mut self, op: Op) -> usize {
        self.out.code.push(op);
        self.out.code.len() - 1
    }

    pub(super) fn here(&self) -> u32 {
        self.out.code.len() as u32
    }

    /// Points the jump at `at` to `to`.
    pub(super) fn patch(&mut self, at: usize, to: u32) {
        match &mut self.out.code[at] {
            Op::Jump(target) | Op::JumpUnless { to: target, .. } | Op::JumpIf { to: target, .. } => *target = to,
            Op::JumpIfCase { to: target, .. } => *target = to,
            _ => {}
        }
    }

    /// Registers holding `value`, a scalar or vector, set once.
    pub(super) fn constant(&mut self, value: &Value) -> Result<Reg, Refusal> {
        let components = value.components().ok_or("a constant matrix, struct or array")?;
        if value.first_non_finite().is_some() {
            return Err("a constant that is not finite".into());
        }
        let reg = self.allocate(components.len() as u8);
        for (offset, &scalar) in components.iter().enumerate() {
            self.out.constants.push((reg.at + offset as u32, scalar));
        }
        Ok(reg)
    }

    pub(super) fn slot(&self, handle: Handle<E>) -> Result<Slot, Refusal> {
        match self.slots[handle.index()].clone() {
            Some(Slot::Unsupported(why)) => Err(why.into()),
            Some(slot) => Ok(slot),
            None => Err("an expression used before it is emitted".into()),
        }
    }

    pub(super) fn value(&self, handle: Handle<E>) -> Result<Reg, Refusal> {
        match self.slot(handle)? {
            Slot::Value(reg) => Ok(reg),
            _ => Err("a pointer, texture or sampler where a value is expected".into()),
        }
    }

    pub(super) fn operand(&self, handle: Handle<E>) -> Result<Operand, Refusal> {
        match self.slot(handle)? {
            Slot::Value(reg) => Ok(Operand::Value(reg)),
            Slot::Texture(reg) => Ok(Operand::Texture(reg)),
            _ => Err("a pointer or sampler as an operand".into()),
        }
    }
}
