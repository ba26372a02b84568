//! Where the interpreter's variables live and how a pointer reaches them:
//! each active call's locals (a callee writes through a pointer into its
//! caller's), the invocation's `var<private>` globals, the workgroup's
//! shared memory and the bound uniforms. An index out of bounds through a
//! pointer is a fault and, as WGSL's robust access allows, reaches the last
//! element instead.

use super::DebugError;
use super::machine::Machine;
use super::value::{Place, Root, Value};
use naga::AddressSpace;

/// An index through a pointer past its array's or vector's end, and the length it had.
struct OutOfBounds {
    index: usize,
    length: usize,
}

impl<'m> Machine<'m> {
    /// The workgroup whose memory holds `global`, where it is a `var<workgroup>` this invocation shares.
    fn shared_memory(&self, global: naga::Handle<naga::GlobalVariable>) -> Option<&'m super::workgroup::Workgroup> {
        self.workgroup.filter(|_| self.module.global_variables[global].space == AddressSpace::WorkGroup)
    }

    /// Makes the invocation's `var<private>` globals on first use: each its
    /// initialiser, or zero.
    fn private_memory(&mut self) -> &mut Vec<Option<Value>> {
        if self.private.is_empty() {
            let module = self.module;
            let private: Vec<Option<Value>> = module
                .global_variables
                .iter()
                .map(|(handle, global)| {
                    if global.space != AddressSpace::Private {
                        return None;
                    }
                    let span = module.global_variables.get_span(handle);
                    match global.init {
                        Some(init) => self.constant(init, span).ok(),
                        None => self.zero(global.ty, span).ok(),
                    }
                })
                .collect();
            self.private = private;
        }
        &mut self.private
    }

    /// The value at `place`.
    pub(super) fn load(&mut self, place: &Place, span: naga::Span) -> Result<Value, DebugError> {
        let mut clamped = None;
        let read = match place.root {
            Root::Local { depth, local } => match self.locals.get(depth).and_then(|l| l.values.get(local.index())) {
                Some(value) => read_at(value, &place.path, &mut clamped),
                None => Err("a pointer to a variable of a call that has returned"),
            },
            Root::Global(global) if let Some(workgroup) = self.shared_memory(global) => {
                workgroup.with_memory(|memory| match memory.get(global.index()) {
                    Some(Some(value)) => read_at(value, &place.path, &mut clamped),
                    _ => Err("workgroup memory of this type"),
                })
            }
            Root::Global(global) if self.module.global_variables[global].space == AddressSpace::Private => {
                match self.private_memory().get(global.index()) {
                    Some(Some(value)) => read_at(value, &place.path, &mut clamped),
                    _ => Err("a private variable of this type"),
                }
            }
            Root::Global(global) => match &self.globals[global.index()] {
                Some(value) => read_at(value, &place.path, &mut clamped),
                None if self.module.global_variables[global].space == AddressSpace::WorkGroup => {
                    Err("workgroup memory (var<workgroup>)")
                }
                None => Err("a global variable the pass does not bind"),
            },
        };
        self.out_of_bounds(clamped, span);
        read.map_err(|what| self.unsupported(what, span))
    }

    /// Writes `new` at `place`.
    pub(super) fn store(&mut self, place: &Place, new: Value, span: naga::Span) -> Result<(), DebugError> {
        let mut clamped = None;
        let stored = match place.root {
            Root::Local { depth, local } => {
                match self.locals.get_mut(depth).and_then(|l| l.values.get_mut(local.index())) {
                    Some(value) => assign(value, &place.path, new, &mut clamped),
                    None => Err("a pointer to a variable of a call that has returned"),
                }
            }
            Root::Global(global) if let Some(workgroup) = self.shared_memory(global) => {
                workgroup.with_memory(|memory| match memory.get_mut(global.index()) {
                    Some(Some(value)) => assign(value, &place.path, new, &mut clamped),
                    _ => Err("a store to workgroup memory of this type"),
                })
            }
            Root::Global(global) if self.module.global_variables[global].space == AddressSpace::Private => {
                match self.private_memory().get_mut(global.index()) {
                    Some(Some(value)) => assign(value, &place.path, new, &mut clamped),
                    _ => Err("a store to a private variable of this type"),
                }
            }
            Root::Global(_) => Err("a store to a uniform, texture or storage buffer"),
        };
        self.out_of_bounds(clamped, span);
        stored.map_err(|what| self.unsupported(what, span))
    }

    fn out_of_bounds(&mut self, clamped: Option<OutOfBounds>, span: naga::Span) {
        if let Some(OutOfBounds { index, length }) = clamped {
            let message = format!("index {index} through a pointer to a value with {length} elements");
            self.fault("index out of bounds", message, span);
        }
    }
}

/// `index` where it is inside `length`, else the last element, noted in `clamped`.
fn within(index: usize, length: usize, clamped: &mut Option<OutOfBounds>) -> Result<usize, &'static str> {
    if index < length {
        return Ok(index);
    }
    if clamped.is_none() {
        *clamped = Some(OutOfBounds { index, length });
    }
    length.checked_sub(1).ok_or("an access into an empty value")
}

/// The value at `path` inside `value`, copying only what is read (an
/// element of a large array is read without copying the array).
fn read_at(value: &Value, path: &[usize], clamped: &mut Option<OutOfBounds>) -> Result<Value, &'static str> {
    let Some((&last, inner)) = path.split_last() else { return Ok(value.clone()) };
    let mut value = value;
    for &index in inner {
        value = match value {
            Value::Composite(members) => &members[within(index, members.len(), clamped)?],
            _ => return Err("a nested access into a vector or matrix"),
        };
    }
    match value {
        Value::Composite(members) => Ok(members[within(last, members.len(), clamped)?].clone()),
        Value::Vector(components) => Ok(Value::scalar(components[within(last, components.len(), clamped)?])),
        Value::Matrix(columns) => {
            let column = &columns[within(last, columns.len(), clamped)?];
            Ok(Value::Vector(column.iter().map(|&num| super::value::Scalar::Float(num)).collect()))
        }
        _ => Err("an access into this value"),
    }
}

/// Writes `new` at `path` inside `value`: a member, an element or a
/// vector's component.
fn assign(
    value: &mut Value,
    path: &[usize],
    new: Value,
    clamped: &mut Option<OutOfBounds>,
) -> Result<(), &'static str> {
    let Some((&last, inner)) = path.split_last() else {
        *value = new;
        return Ok(());
    };
    let mut value = value;
    for &index in inner {
        value = match value {
            Value::Composite(members) => {
                let at = within(index, members.len(), clamped)?;
                &mut members[at]
            }
            _ => return Err("a nested store into a vector or matrix"),
        };
    }
    match (value, new) {
        (Value::Composite(members), new) => {
            let at = within(last, members.len(), clamped)?;
            members[at] = new;
        }
        (Value::Vector(components), Value::Vector(new)) if new.len() == 1 => {
            let at = within(last, components.len(), clamped)?;
            components[at] = new[0];
        }
        (Value::Matrix(columns), Value::Vector(new)) => {
            let at = within(last, columns.len(), clamped)?;
            columns[at] = new.iter().map(|scalar| scalar.to_num()).collect();
        }
        _ => return Err("this store"),
    }
    Ok(())
}
