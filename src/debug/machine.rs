//! The interpreter's statements and calls: a function's body run statement
//! by statement over its own expressions, locals and arguments, the path it
//! takes (`if`, `switch`, `loop`, `break`, `continue`, `return`,
//! `discard`), and a trace entry for each named value on that path: every
//! argument, `let`, `var` store and call result, with its line.

use super::value::{Place, Root, Scalar, Value};
use super::{DebugError, Fault, Location, TraceEntry};
use crate::shader::ComposedShader;

/// The decimal each float literal of `module` was written as, by its span
/// in `text`: what exact arithmetic takes for `0.1`, which the GPU rounds.
pub fn written_literals(module: &naga::Module, text: &str) -> std::collections::HashMap<Option<(usize, usize)>, f64> {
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
const MAX_STEPS: usize = 2_000_000;

/// What a bound texture holds and how the pass samples it.
#[derive(Clone, Debug)]
pub struct BoundTexture {
    pub width: u32,
    pub height: u32,
    /// Row-major RGBA, y down, as read back.
    pub texels: Vec<[f32; 4]>,
    /// Sampled with the engine's linear sampler (else nearest).
    pub linear: bool,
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
    pub locals: Vec<Value>,
    /// By expression handle: its value where evaluated.
    pub values: Vec<Option<Value>>,
}

/// The interpreter over one module.
pub struct Machine<'m> {
    pub(super) module: &'m naga::Module,
    pub(super) source: &'m ComposedShader,
    /// By global handle index: uniforms decoded, textures and samplers bound.
    pub(super) globals: Vec<Option<Value>>,
    pub(super) textures: &'m [BoundTexture],
    /// The decimal each float literal was written as, by its span (`literals`).
    pub(super) literals: &'m std::collections::HashMap<Option<(usize, usize)>, f64>,
    /// Whether named values are recorded (a whole-pass reference needs only the colours).
    tracing: bool,
    pub trace: Vec<TraceEntry>,
    pub fault: Option<Fault>,
    /// What a compute pass stored, by texel.
    pub stores: Vec<((i64, i64), Value)>,
    steps: usize,
}

impl<'m> Machine<'m> {
    pub fn new(
        module: &'m naga::Module,
        source: &'m ComposedShader,
        globals: Vec<Option<Value>>,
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
            steps: 0,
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
        let mut frame = CallFrame {
            function,
            arguments,
            locals: Vec::with_capacity(function.local_variables.len()),
            values: vec![None; function.expressions.len()],
        };
        for (handle, local) in function.local_variables.iter() {
            let value = match local.init {
                Some(init) => self.eval(&mut frame, init)?,
                None => self.zero(local.ty, function.local_variables.get_span(handle))?,
            };
            frame.locals.push(value);
        }
        match self.block(&mut frame, &function.body)? {
            Flow::Return(value) => Ok(value),
            Flow::Kill => Err(DebugError::Discarded),
            _ => Ok(Value::Unit),
        }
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
                    let value = self.eval(frame, handle)?;
                    if let Some(name) = frame.function.named_expressions.get(&handle) {
                        self.record(name, &value, frame.function.expressions.get_span(handle));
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
                let name = match place.root {
                    Root::Local(local) => frame.function.local_variables[local].name.clone(),
                    Root::Global(global) => self.module.global_variables[global].name.clone(),
                };
                self.store(frame, &place, value.clone(), span)?;
                if let Some(name) = name {
                    // The whole variable after the store, as a person reads `v.x = 1.0`.
                    let whole = self.load(frame, &Place { root: place.root, path: Vec::new() }, span)?;
                    self.record(&name, &whole, span);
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
            S::ControlBarrier(_) | S::MemoryBarrier(_) => Err(self.unsupported("a barrier", span)),
            S::ImageStore { image, coordinate, array_index: None, value } => {
                if self.eval(frame, *image)? != Value::Output {
                    return Err(self.unsupported("textureStore to a texture other than the pass's output", span));
                }
                let at = match self.eval(frame, *coordinate)?.components() {
                    Some([Scalar::Uint(x), Scalar::Uint(y)]) => (i64::from(*x), i64::from(*y)),
                    Some([Scalar::Sint(x), Scalar::Sint(y)]) => (i64::from(*x), i64::from(*y)),
                    _ => {
                        return Err(
                            self.unsupported("textureStore at a coordinate that is not a vec2 of integers", span)
                        );
                    }
                };
                let value = self.eval(frame, *value)?;
                self.record("textureStore", &value, span);
                self.stores.push((at, value));
                Ok(Flow::Next)
            }
            S::ImageStore { .. } => Err(self.unsupported("textureStore to a texture array", span)),
            S::Atomic { .. } | S::ImageAtomic { .. } => Err(self.unsupported("an atomic operation", span)),
            S::WorkGroupUniformLoad { .. } => Err(self.unsupported("workgroupUniformLoad", span)),
            _ => Err(self.unsupported("this statement (ray queries, subgroups, cooperative matrices)", span)),
        }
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

    /// The value at `place`.
    pub(super) fn load(&self, frame: &CallFrame<'m>, place: &Place, span: naga::Span) -> Result<Value, DebugError> {
        let mut value = match place.root {
            Root::Local(local) => frame.locals[local.index()].clone(),
            Root::Global(global) => match self.globals[global.index()].clone() {
                Some(value) => value,
                None if self.module.global_variables[global].space == naga::AddressSpace::WorkGroup => {
                    return Err(self.unsupported("workgroup memory (var<workgroup>)", span));
                }
                None => return Err(self.unsupported("a global variable the pass does not bind", span)),
            },
        };
        for &index in &place.path {
            value = match value {
                Value::Composite(mut members) if index < members.len() => members.swap_remove(index),
                Value::Vector(components) if index < components.len() => Value::scalar(components[index]),
                Value::Matrix(columns) if index < columns.len() => {
                    Value::Vector(columns[index].iter().map(|&num| super::value::Scalar::Float(num)).collect())
                }
                _ => return Err(self.unsupported("an access out of bounds", span)),
            };
        }
        Ok(value)
    }

    fn store(
        &mut self,
        frame: &mut CallFrame<'m>,
        place: &Place,
        new: Value,
        span: naga::Span,
    ) -> Result<(), DebugError> {
        let Root::Local(local) = place.root else {
            return Err(self.unsupported("a store to a global variable", span));
        };
        let (last, inner) = match place.path.split_last() {
            Some((last, inner)) => (Some(*last), inner),
            None => (None, &[][..]),
        };
        let mut value = &mut frame.locals[local.index()];
        for &index in inner {
            value = match value {
                Value::Composite(members) => members.get_mut(index),
                _ => None,
            }
            .ok_or_else(|| DebugError::Unsupported { what: "a nested store".into(), at: Location::default() })?;
        }
        match (last, value, new) {
            (None, slot, new) => *slot = new,
            (Some(index), Value::Composite(members), new) if index < members.len() => members[index] = new,
            (Some(index), Value::Vector(components), Value::Vector(new))
                if index < components.len() && new.len() == 1 =>
            {
                components[index] = new[0];
            }
            (Some(index), Value::Matrix(columns), Value::Vector(new)) if index < columns.len() => {
                columns[index] = new.iter().map(|scalar| scalar.to_num()).collect();
            }
            _ => return Err(self.unsupported("this store", span)),
        }
        Ok(())
    }
}
