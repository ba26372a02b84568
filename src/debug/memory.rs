//! Where the interpreter's variables live and how a pointer reaches them:
//! each active call's locals (a callee writes through a pointer into its
//! caller's), the invocation's `var<private>` globals, the workgroup's
//! shared memory and the bound uniforms. An index out of bounds through a
//! pointer is a fault and, as WGSL's robust access allows, reaches the last
//! element instead.

use super::DebugError;
use super::machine::Machine;
use super::value::{Place, Root, Scalar, Value};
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

/// Member, element, component or column `index` of `value`; `None` past its end.
pub(super) fn element(value: &Value, index: usize) -> Option<Value> {
    let mut clamped = None;
    read_at(value, &[index], &mut clamped).ok().filter(|_| clamped.is_none())
}

/// The value at `path` inside `value`, copying only what is read (an
/// element of a large array is read without copying the array): members
/// and elements, then a vector's component, a matrix's column or one of its
/// elements (`m[c][r]`).
fn read_at(value: &Value, path: &[usize], clamped: &mut Option<OutOfBounds>) -> Result<Value, &'static str> {
    let (mut value, mut rest) = (value, path);
    while let (Value::Composite(members), Some((&index, tail))) = (value, rest.split_first()) {
        value = &members[within(index, members.len(), clamped)?];
        rest = tail;
    }
    match (value, rest) {
        (value, []) => Ok(value.clone()),
        (Value::Vector(components), &[index]) => {
            Ok(Value::scalar(components[within(index, components.len(), clamped)?]))
        }
        (Value::Matrix(columns), &[column, ref row @ ..]) if row.len() <= 1 => {
            let column = &columns[within(column, columns.len(), clamped)?];
            match row {
                &[row] => Ok(Value::float(column[within(row, column.len(), clamped)?])),
                _ => Ok(Value::Vector(column.iter().map(|&num| Scalar::Float(num)).collect())),
            }
        }
        _ => Err("an access into this value"),
    }
}

/// Writes `new` at `path` inside `value`: a member, an element, a
/// vector's component, a matrix's column or one of its elements.
fn assign(
    value: &mut Value,
    path: &[usize],
    new: Value,
    clamped: &mut Option<OutOfBounds>,
) -> Result<(), &'static str> {
    let (mut value, mut rest) = (value, path);
    loop {
        match (value, rest.split_first()) {
            (Value::Composite(members), Some((&index, tail))) => {
                let at = within(index, members.len(), clamped)?;
                value = &mut members[at];
                rest = tail;
            }
            (inner, _) => {
                value = inner;
                break;
            }
        }
    }
    let scalar = |new: &Value| match new {
        Value::Vector(new) if new.len() == 1 => Ok(new[0]),
        _ => Err("a store of a vector into one component"),
    };
    match (value, rest) {
        (value, []) => *value = new,
        (Value::Vector(components), &[index]) => {
            let at = within(index, components.len(), clamped)?;
            components[at] = scalar(&new)?;
        }
        (Value::Matrix(columns), &[column, ref row @ ..]) if row.len() <= 1 => {
            let at = within(column, columns.len(), clamped)?;
            let column = &mut columns[at];
            match (row, new) {
                (&[row], new) => {
                    let at = within(row, column.len(), clamped)?;
                    column[at] = scalar(&new)?.to_num();
                }
                (_, Value::Vector(new)) => *column = new.iter().map(|scalar| scalar.to_num()).collect(),
                _ => return Err("a store of something other than a column into a matrix's column"),
            }
        }
        _ => return Err("this store"),
    }
    Ok(())
}
