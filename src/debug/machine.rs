//! The interpreter's statements and calls: a function's body run statement
//! by statement over its own expressions, locals and arguments, the path it
//! takes (`if`, `switch`, `loop`, `break`, `continue`, `return`,
//! `discard`), and a trace entry for each named value on that path: every
//! argument, `let`, `var` store and call result, with its line.

use super::value::{Lanes, Place, Root, Scalar, Value};
use super::workgroup::Workgroup;
use super::{DebugError, Fault, Location, TraceEntry};
use crate::shader::{ChannelDimension, ComposedShader};

/// The decimal each float literal of `module` was written as, by its span
/// in `text`: what exact arithmetic takes for `0.1`, which the GPU rounds.
pub(crate) fn written_literals(
    module: &naga::Module,
    text: &str,
) -> std::collections::HashMap<Option<(usize, usize)>, f64> {
    let functions = module.functions.iter().map(|(_, f)| f).chain(module.entry_points.iter().map(|e| &e.function));
    let mut written = std::collections::HashMap::new();
    for function in functions {
        for (handle, expression) in function.expressions.iter() {
            if let naga::Expression::Literal(naga::Literal::F32(_)) = expression {
                let range = function.expressions.get_span(handle).to_range();
                let digits = range.clone().and_then(|r| text.get(r)).unwrap_or_default().trim().trim_end_matches('f');
                if let Ok(value) = digits.parse::<f64>() {
                    written.insert(range.map(|r| (r.start, r.end)), value);
                }
            }
        }
    }
    written
}

/// The most statements one evaluation runs before it is taken to loop forever.
pub(super) const MAX_STEPS: usize = 2_000_000;

/// What a bound texture holds and how the pass samples it.
#[derive(Clone, Debug)]
pub struct BoundTexture {
    pub width: u32,
    /// A row's count of texels down (a volume's slice's).
    pub height: u32,
    /// A volume's slices (1 for a 2D texture or a cube).
    pub depth: u32,
    /// Row-major RGBA, y down, as read back.
    pub texels: Vec<[f32; 4]>,
    /// Sampled with the engine's linear sampler (else nearest).
    pub linear: bool,
    /// Sampled repeating outside 0…1 (else clamped to the edge).
    pub repeat: bool,
    /// The texture's mip levels on the GPU (`texels` are level 0's).
    pub levels: u32,
    /// Sampled with the mipmap filter: where the GPU picks the level from
    /// the neighbouring pixels' coordinates, which one pixel's run lacks.
    pub mipmap: bool,
    /// How the pass samples it: a 2D texture; a cube, whose `texels` are
    /// the cross of its faces (`shader::cube_faces`); a volume, whose
    /// `texels` are its `depth` slices one after another.
    pub shape: ChannelDimension,
}

/// How a block ended.
pub(super) enum Flow {
    Next,
    Break,
    Continue,
    Return(Value),
    Kill,
}

/// One call's state.
pub(super) struct CallFrame<'m> {
    pub function: &'m naga::Function,
    pub arguments: Vec<Value>,
    /// Where its local variables are in `Machine::locals`.
    pub depth: usize,
    /// By expression handle: its value where evaluated.
    pub values: Vec<Option<Value>>,
}

/// The interpreter over one module.
pub(crate) struct Machine<'m> {
    pub(super) module: &'m naga::Module,
    pub(super) source: &'m ComposedShader,
    /// By global handle index: uniforms decoded, textures and samplers bound.
    pub(super) globals: &'m [Option<Value>],
    pub(super) textures: &'m [BoundTexture],
    /// The decimal each float literal was written as, by its span (`literals`).
    pub(super) literals: &'m std::collections::HashMap<Option<(usize, usize)>, f64>,
    /// Whether named values are recorded (a whole-pass reference needs only the colours).
    tracing: bool,
    pub trace: Vec<TraceEntry>,
    pub fault: Option<Fault>,
    /// What a compute pass stored, by texel.
    pub stores: Vec<((i64, i64), Value)>,
    /// The workgroup whose memory and barriers this invocation shares, if it shares any.
    pub(super) workgroup: Option<&'m Workgroup>,
    /// Each active call's local variables, the outermost first: a pointer
    /// to a local names the call by its place here, so a callee writes
    /// through a pointer into its caller's variable.
    pub(super) locals: Vec<Locals<'m>>,
    /// This invocation's `var<private>` globals by global handle index,
    /// made at their first use; empty where the module declares none.
    pub(super) private: Vec<Option<Value>>,
    steps: usize,
}

/// One active call's local variables.
pub(super) struct Locals<'m> {
    pub function: &'m naga::Function,
    pub values: Vec<Value>,
}

impl<'m> Machine<'m> {
    pub fn new(
        module: &'m naga::Module,
        source: &'m ComposedShader,
        globals: &'m [Option<Value>],
        textures: &'m [BoundTexture],
        literals: &'m std::collections::HashMap<Option<(usize, usize)>, f64>,
        tracing: bool,
    ) -> Self {
        Self {
            module,
            source,
            globals,
            textures,
            literals,
            tracing,
            trace: Vec::new(),
            fault: None,
            stores: Vec::new(),
            workgroup: None,
            locals: Vec::new(),
            private: Vec::new(),
            steps: 0,
        }
    }

    /// The same, one invocation of `workgroup`, sharing its memory and barriers.
    pub(crate) fn in_workgroup(self, workgroup: &'m Workgroup) -> Self {
        Self { workgroup: Some(workgroup), ..self }
    }

    /// Waits at a barrier for the rest of the workgroup; alone, there is nothing to wait for.
    fn barrier(&self) -> Result<(), DebugError> {
        match self.workgroup {
            Some(workgroup) => workgroup.barrier().map_err(|_| DebugError::BarrierBroken),
            None => Ok(()),
        }
    }

    /// Where `span` is in the author's files.
    pub(super) fn location(&self, span: naga::Span) -> Location {
        let diagnostic = self.source.diagnostic(Some(span), String::new());
        Location { file: diagnostic.path, line: diagnostic.line.unwrap_or(0), column: diagnostic.column.unwrap_or(0) }
    }

    pub(super) fn unsupported(&self, what: impl Into<String>, span: naga::Span) -> DebugError {
        DebugError::Unsupported { what: what.into(), at: self.location(span) }
    }

    /// Records the first fault: later ones follow from it.
    pub(super) fn fault(&mut self, kind: &'static str, message: String, span: naga::Span) {
        if self.fault.is_none() {
            self.fault = Some(Fault { at: self.location(span), kind, message });
        }
    }

    fn record(&mut self, name: &str, value: &Value, span: naga::Span) {
        if !self.tracing {
            return;
        }
        if matches!(value, Value::Pointer(_) | Value::Texture(_) | Value::Sampler(_) | Value::Output | Value::Unit) {
            return;
        }
        let at = self.location(span);
        self.trace.push(TraceEntry { at, name: name.to_string(), value: value.clone() });
    }

    /// Calls `function` with `arguments`, tracing each argument by its name.
    pub fn call(
        &mut self,
        function: &'m naga::Function,
        arguments: Vec<Value>,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        for (argument, value) in function.arguments.iter().zip(&arguments) {
            if let Some(name) = &argument.name {
                self.record(name, value, span);
            }
        }
        let depth = self.locals.len();
        self.locals.push(Locals { function, values: Vec::with_capacity(function.local_variables.len()) });
        let mut frame = CallFrame { function, arguments, depth, values: vec![None; function.expressions.len()] };
        let flow = self.run_body(&mut frame);
        self.locals.truncate(depth);
        match flow? {
            Flow::Return(value) => Ok(value),
            Flow::Kill => Err(DebugError::Discarded),
            _ => Ok(Value::Unit),
        }
    }

    /// A call's local variables initialised, then its body run.
    fn run_body(&mut self, frame: &mut CallFrame<'m>) -> Result<Flow, DebugError> {
        for (handle, local) in frame.function.local_variables.iter() {
            let span = frame.function.local_variables.get_span(handle);
            let value = match local.init {
                Some(init) => self.eval(frame, init)?,
                None => self.zero(local.ty, span)?,
            };
            // `var x = 0.25;`: an initialiser naga keeps with the variable is a named value too.
            if let (Some(name), Some(_)) = (&local.name, local.init) {
                self.record(name, &value, span);
            }
            self.locals[frame.depth].values.push(value);
        }
        self.block(frame, &frame.function.body)
    }

    pub(super) fn block(&mut self, frame: &mut CallFrame<'m>, block: &'m naga::Block) -> Result<Flow, DebugError> {
        for (statement, span) in block.span_iter() {
            self.steps += 1;
            if self.steps > MAX_STEPS {
                return Err(DebugError::TooLong { at: self.location(*span) });
            }
            let flow = self.statement(frame, statement, *span)?;
            if !matches!(flow, Flow::Next) {
                return Ok(flow);
            }
        }
        Ok(Flow::Next)
    }

    fn statement(
        &mut self,
        frame: &mut CallFrame<'m>,
        statement: &'m naga::Statement,
        span: naga::Span,
    ) -> Result<Flow, DebugError> {
        use naga::Statement as S;
        match statement {
            S::Emit(range) => {
                for handle in range.clone() {
                    // Emitted again each time round a loop: recompute.
                    frame.values[handle.index()] = None;
                    self.ensure(frame, handle)?;
                    if self.tracing
                        && let Some(name) = frame.function.named_expressions.get(&handle)
                    {
                        self.record(name, frame.value(handle), frame.function.expressions.get_span(handle));
                    }
                }
                Ok(Flow::Next)
            }
            S::Block(block) => self.block(frame, block),
            S::If { condition, accept, reject } => {
                let taken = self.condition(frame, *condition, span)?;
                self.block(frame, if taken { accept } else { reject })
            }
            S::Switch { selector, cases } => self.switch(frame, *selector, cases, span),
            S::Loop { body, continuing, break_if } => loop {
                // An iteration is a step, so that an empty `loop {}` ends too.
                self.steps += 1;
                if self.steps > MAX_STEPS {
                    return Err(DebugError::TooLong { at: self.location(span) });
                }
                match self.block(frame, body)? {
                    Flow::Break => return Ok(Flow::Next),
                    Flow::Return(value) => return Ok(Flow::Return(value)),
                    Flow::Kill => return Ok(Flow::Kill),
                    Flow::Next | Flow::Continue => {}
                }
                match self.block(frame, continuing)? {
                    Flow::Return(value) => return Ok(Flow::Return(value)),
                    Flow::Kill => return Ok(Flow::Kill),
                    Flow::Break => return Ok(Flow::Next),
                    Flow::Next | Flow::Continue => {}
                }
                if let Some(condition) = break_if
                    && self.condition(frame, *condition, span)?
                {
                    return Ok(Flow::Next);
                }
            },
            S::Break => Ok(Flow::Break),
            S::Continue => Ok(Flow::Continue),
            S::Return { value } => {
                let value = match value {
                    Some(value) => self.eval(frame, *value)?,
                    None => Value::Unit,
                };
                Ok(Flow::Return(value))
            }
            S::Kill => Ok(Flow::Kill),
            S::Store { pointer, value } => {
                let Value::Pointer(place) = self.eval(frame, *pointer)? else {
                    return Err(self.unsupported("a store through something that is not a pointer", span));
                };
                let value = self.eval(frame, *value)?;
                self.store(&place, value, span)?;
                let name = match place.root {
                    Root::Local { depth, local } => {
                        self.locals.get(depth).and_then(|call| call.function.local_variables[local].name.as_ref())
                    }
                    Root::Global(global) => self.module.global_variables[global].name.as_ref(),
                };
                if let (Some(name), true) = (name, self.tracing) {
                    // The whole variable after the store, as a person reads `v.x = 1.0`.
                    let whole = self.load(&Place { root: place.root, path: Lanes::default() }, span)?;
                    self.record(name, &whole, span);
                }
                Ok(Flow::Next)
            }
            S::Call { function, arguments, result } => {
                let values =
                    arguments.iter().map(|&argument| self.eval(frame, argument)).collect::<Result<Vec<_>, _>>()?;
                let callee = &self.module.functions[*function];
                let returned = self.call(callee, values, span)?;
                if let Some(result) = result {
                    if let Some(name) = &callee.name {
                        self.record(&format!("{name}()"), &returned, span);
                    }
                    frame.values[result.index()] = Some(returned);
                }
                Ok(Flow::Next)
            }
            S::ControlBarrier(_) | S::MemoryBarrier(_) => {
                self.barrier()?;
                Ok(Flow::Next)
            }
            S::ImageStore { image, coordinate, array_index: None, value } => {
                self.image_store(frame, *image, *coordinate, *value, span)
            }
            S::ImageStore { .. } => Err(self.unsupported("textureStore to a texture array", span)),
            S::Atomic { .. } | S::ImageAtomic { .. } => Err(self.unsupported("an atomic operation", span)),
            S::WorkGroupUniformLoad { pointer, result } => {
                let value = self.workgroup_uniform_load(frame, *pointer, span)?;
                frame.values[result.index()] = Some(value);
                Ok(Flow::Next)
            }
            _ => Err(self.unsupported("this statement (ray queries, subgroups, cooperative matrices)", span)),
        }
    }

    /// `textureStore` to the pass's output: kept by texel as the compute pass's result.
    fn image_store(
        &mut self,
        frame: &mut CallFrame<'m>,
        image: naga::Handle<naga::Expression>,
        coordinate: naga::Handle<naga::Expression>,
        value: naga::Handle<naga::Expression>,
        span: naga::Span,
    ) -> Result<Flow, DebugError> {
        if self.eval(frame, image)? != Value::Output {
            return Err(self.unsupported("textureStore to a texture other than the pass's output", span));
        }
        let at = match self.eval(frame, coordinate)?.components() {
            Some([Scalar::Uint(x), Scalar::Uint(y)]) => (i64::from(*x), i64::from(*y)),
            Some([Scalar::Sint(x), Scalar::Sint(y)]) => (i64::from(*x), i64::from(*y)),
            _ => return Err(self.unsupported("textureStore at a coordinate that is not a vec2 of integers", span)),
        };
        let value = self.eval(frame, value)?;
        self.record("textureStore", &value, span);
        self.stores.push((at, value));
        Ok(Flow::Next)
    }

    /// `workgroupUniformLoad`: a barrier, the load, and a barrier again.
    fn workgroup_uniform_load(
        &mut self,
        frame: &mut CallFrame<'m>,
        pointer: naga::Handle<naga::Expression>,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        self.barrier()?;
        let Value::Pointer(place) = self.eval(frame, pointer)? else {
            return Err(self.unsupported("workgroupUniformLoad of something that is not a pointer", span));
        };
        let value = self.load(&place, span)?;
        self.barrier()?;
        Ok(value)
    }

    fn condition(
        &mut self,
        frame: &mut CallFrame<'m>,
        handle: naga::Handle<naga::Expression>,
        span: naga::Span,
    ) -> Result<bool, DebugError> {
        match self.eval(frame, handle)?.components() {
            Some([super::value::Scalar::Bool(value)]) => Ok(*value),
            _ => Err(self.unsupported("a condition that is not a bool", span)),
        }
    }

    fn switch(
        &mut self,
        frame: &mut CallFrame<'m>,
        selector: naga::Handle<naga::Expression>,
        cases: &'m [naga::SwitchCase],
        span: naga::Span,
    ) -> Result<Flow, DebugError> {
        use super::value::Scalar;
        let selected = match self.eval(frame, selector)?.components() {
            Some([Scalar::Sint(value)]) => naga::SwitchValue::I32(*value),
            Some([Scalar::Uint(value)]) => naga::SwitchValue::U32(*value),
            _ => return Err(self.unsupported("a switch on something that is not an integer", span)),
        };
        let start = cases
            .iter()
            .position(|case| case.value == selected)
            .or_else(|| cases.iter().position(|case| case.value == naga::SwitchValue::Default));
        let Some(start) = start else { return Ok(Flow::Next) };
        for case in &cases[start..] {
            match self.block(frame, &case.body)? {
                Flow::Break => return Ok(Flow::Next),
                Flow::Next if case.fall_through => continue,
                Flow::Next => return Ok(Flow::Next),
                other => return Ok(other),
            }
        }
        Ok(Flow::Next)
    }
}
