//! The whole-pass reference's fast path: a filter's `fs_main` (or a compute
//! pass's `cs_main` that shares no workgroup memory) and the functions it
//! calls compiled once into flat code over registers of
//! scalars, so that evaluating a texel runs no tree of expressions and
//! moves no values bigger than a component. The arithmetic is the
//! interpreter's own (`scalar_binary`, `math`, `cast`, the texture reads):
//! only where values live and how control moves differ. It traces nothing;
//! a texel where anything faults, or anything goes beyond what it compiled,
//! is run again by the interpreter, which says what happened there.
//!
//! What compiles: scalars and vectors of f32, i32, u32 and bool in
//! registers, locals of those types, the uniforms read as constants,
//! textures, every statement a filter's control flow uses, and calls.
//! Anything else (matrices, structs and arrays as values, pointers as
//! arguments, private and workgroup memory) leaves the program to the
//! interpreter.

mod compile;
mod expressions;
mod run;
mod statements;

pub(super) use compile::compile_entry;
pub(super) use run::{Outcome, Runner};

use super::value::{Lanes, Scalar};

/// A run of registers in a function's file: a scalar's or vector's lanes.
#[derive(Clone, Copy, Debug, Default)]
pub(super) struct Reg {
    pub at: u32,
    pub lanes: u8,
}

impl Reg {
    pub(super) fn range(self) -> std::ops::Range<usize> {
        self.at as usize..self.at as usize + usize::from(self.lanes)
    }
}

/// An operand of an operation done through the interpreter's values.
#[derive(Clone, Copy, Debug, Default)]
pub(super) enum Operand {
    #[default]
    None,
    Value(Reg),
    /// A texture: its register holds its index among the pass's inputs.
    Texture(Reg),
}

/// What an operation done through the interpreter's values computes.
#[derive(Clone, Copy, Debug)]
pub(super) enum ValueOp {
    Unary(naga::UnaryOperator),
    Select,
    Relational(naga::RelationalFunction),
    Math(naga::MathFunction),
    Cast {
        kind: naga::ScalarKind,
        convert: Option<u8>,
    },
    /// `textureSample*`: texture, coordinate, and a level that must be 0 if given.
    Sample,
    /// `textureLoad`: texture, coordinate, and a level if given.
    Load,
    /// `textureDimensions`: texture, and a level if given.
    Size,
    /// `textureNumLevels`.
    Levels,
}

/// One step of a compiled function.
#[derive(Clone, Debug)]
pub(super) enum Op {
    Copy {
        to: u32,
        from: Reg,
    },
    Swizzle {
        to: u32,
        from: u32,
        pattern: [u8; 4],
        lanes: u8,
    },
    Splat {
        to: Reg,
        from: u32,
    },
    /// A vector's component at a computed index (out of bounds a fault, and the last one).
    Element {
        to: u32,
        vector: Reg,
        index: u32,
    },
    Binary {
        op: naga::BinaryOperator,
        to: u32,
        left: Reg,
        right: Reg,
        span: naga::Span,
    },
    Values {
        op: ValueOp,
        to: Reg,
        operands: Lanes<Operand>,
        span: naga::Span,
    },
    Jump(u32),
    JumpUnless {
        condition: u32,
        to: u32,
    },
    JumpIf {
        condition: u32,
        to: u32,
    },
    JumpIfCase {
        selector: u32,
        value: naga::SwitchValue,
        to: u32,
    },
    /// Statements about to run, counted as the interpreter counts them (a
    /// block's all at its start, so never fewer): past its limit the
    /// interpreter runs the texel and says whether it ends.
    Steps(u32),
    Call {
        function: usize,
        /// Each argument: where the callee takes it, and the caller's register.
        arguments: Vec<(u32, Reg)>,
        /// The caller's register for the result.
        result: Option<Reg>,
    },
    Return(Option<Reg>),
    Kill,
    /// `textureStore` to the pass's output.
    Store {
        coordinate: Reg,
        value: Reg,
    },
}

/// One function compiled.
#[derive(Debug, Default)]
pub(super) struct Function {
    /// How many registers its file has.
    pub registers: u32,
    /// The registers that hold constants: literals, uniforms, zeros, texture indices.
    pub constants: Vec<(u32, Scalar)>,
    /// Where each argument lands (none for a sampler).
    pub arguments: Vec<Option<Reg>>,
    pub code: Vec<Op>,
}

/// A pass's entry point and every function it calls, the entry first.
#[derive(Debug)]
pub(super) struct Compiled {
    pub functions: Vec<Function>,
    /// The entry point's place among the module's.
    pub entry: usize,
    /// A compute pass: its result is what it stores at its texel.
    pub compute: bool,
}
