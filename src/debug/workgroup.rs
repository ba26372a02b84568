//! A compute workgroup interpreted whole, where its invocations share
//! `var<workgroup>` memory: each invocation runs on a thread of its own,
//! the memory is shared between them, and a barrier holds each until all
//! that still run have reached it, as the GPU does. An invocation that
//! fails or ends leaves the barrier, so the others never wait for it.

use std::sync::{Condvar, Mutex, PoisonError};

use super::value::Value;
use super::{DebugError, Fault, PassProgram, TraceEntry, entry_arguments, entry_point};

/// What one invocation of a workgroup did.
pub(crate) struct Invocation {
    /// Its global invocation id (x, y).
    pub global: (u32, u32),
    pub trace: Vec<TraceEntry>,
    pub fault: Option<Fault>,
    /// What it stored, by texel.
    pub stores: Vec<((i64, i64), Value)>,
}

impl PassProgram<'_> {
    /// True where the compute shader shares `var<workgroup>` memory between
    /// invocations: one is then run with its whole workgroup.
    pub(super) fn shares_workgroup_memory(&self) -> bool {
        self.inputs.compute
            && self.module.global_variables.iter().any(|(_, global)| global.space == naga::AddressSpace::WorkGroup)
    }

    /// The workgroup size of the compute entry point (x, y).
    pub(super) fn workgroup_size(&self) -> Result<(u32, u32), DebugError> {
        let [x, y, _] = entry_point(&self.module, Self::stage(self.inputs))?.workgroup_size;
        Ok((x.max(1), y.max(1)))
    }

    /// Runs every invocation of workgroup `group` (x, y), each on its own
    /// thread, sharing the workgroup's memory and barriers; the invocation
    /// at global id `traced` records its trace. Invocations come back in
    /// row order of their local ids.
    pub(super) fn run_workgroup(
        &self,
        group: (u32, u32),
        traced: Option<(u32, u32)>,
    ) -> Result<Vec<Invocation>, DebugError> {
        let entry = entry_point(&self.module, Self::stage(self.inputs))?;
        let span = entry.function.body.span_iter().next().map(|(_, span)| *span).unwrap_or_default();
        let (width, height) = self.workgroup_size()?;
        let zeroing = self.machine(false);
        let memory = self
            .module
            .global_variables
            .iter()
            .map(|(_, global)| {
                (global.space == naga::AddressSpace::WorkGroup).then(|| zeroing.zero(global.ty, span)).transpose()
            })
            .collect::<Result<Vec<_>, _>>()?;
        let workgroup = Workgroup::new((width * height) as usize, memory);
        let ids: Vec<(u32, u32)> =
            (0..height).flat_map(|y| (0..width).map(move |x| (group.0 * width + x, group.1 * height + y))).collect();
        let outcomes: Vec<Result<Invocation, DebugError>> = std::thread::scope(|scope| {
            let workers: Vec<_> = ids
                .iter()
                .map(|&global| {
                    let workgroup = &workgroup;
                    scope.spawn(move || {
                        let mut machine = self.machine(traced == Some(global)).in_workgroup(workgroup);
                        let ran = entry_arguments(&machine, entry, self.inputs.size, global, span)
                            .and_then(|arguments| machine.call(&entry.function, arguments, span));
                        workgroup.leave(ran.is_err());
                        ran.map(|_| Invocation {
                            global,
                            trace: std::mem::take(&mut machine.trace),
                            fault: machine.fault.take(),
                            stores: std::mem::take(&mut machine.stores),
                        })
                    })
                })
                .collect();
            workers
                .into_iter()
                .map(|worker| worker.join().unwrap_or_else(|_| Err(DebugError::Pass("an invocation panicked".into()))))
                .collect()
        });
        // The failure that broke the workgroup, not those it made at the barriers after.
        let broken = |error: &&DebugError| matches!(error, DebugError::BarrierBroken);
        if let Some(error) = outcomes.iter().filter_map(|o| o.as_ref().err()).find(|e| !broken(e)) {
            return Err(error.clone());
        }
        outcomes.into_iter().collect()
    }
}

/// The workgroup's shared state.
pub(crate) struct Workgroup {
    /// By global handle index: the value of each `var<workgroup>` variable.
    memory: Mutex<Vec<Option<Value>>>,
    rendezvous: Mutex<Rendezvous>,
    released: Condvar,
}

struct Rendezvous {
    /// Invocations still running.
    running: usize,
    /// Invocations waiting at the barrier.
    arrived: usize,
    /// Counts the barriers passed, so a waiter knows when its barrier is.
    generation: u64,
    /// An invocation failed: nobody waits any more.
    broken: bool,
}

/// Why an invocation could not pass a barrier.
#[derive(Debug)]
pub(crate) struct BrokenWorkgroup;

impl Workgroup {
    /// A workgroup of `invocations`, its memory `memory` (zeroed, as WGSL has it).
    pub fn new(invocations: usize, memory: Vec<Option<Value>>) -> Self {
        Self {
            memory: Mutex::new(memory),
            rendezvous: Mutex::new(Rendezvous { running: invocations, arrived: 0, generation: 0, broken: false }),
            released: Condvar::new(),
        }
    }

    /// Runs `change` on the shared memory.
    pub(crate) fn with_memory<T>(&self, change: impl FnOnce(&mut Vec<Option<Value>>) -> T) -> T {
        change(&mut self.memory.lock().unwrap_or_else(PoisonError::into_inner))
    }

    /// Waits until every invocation still running has reached the barrier.
    pub fn barrier(&self) -> Result<(), BrokenWorkgroup> {
        let mut state = self.rendezvous.lock().unwrap_or_else(PoisonError::into_inner);
        if state.broken {
            return Err(BrokenWorkgroup);
        }
        state.arrived += 1;
        if state.arrived >= state.running {
            state.arrived = 0;
            state.generation += 1;
            self.released.notify_all();
            return Ok(());
        }
        let generation = state.generation;
        while state.generation == generation && !state.broken {
            state = self.released.wait(state).unwrap_or_else(PoisonError::into_inner);
        }
        if state.broken { Err(BrokenWorkgroup) } else { Ok(()) }
    }

    /// The invocation has ended: `failed` breaks the workgroup (the others
    /// stop at their next barrier); otherwise a barrier stops waiting for it.
    pub fn leave(&self, failed: bool) {
        let mut state = self.rendezvous.lock().unwrap_or_else(PoisonError::into_inner);
        state.running = state.running.saturating_sub(1);
        state.broken |= failed;
        if state.broken || (state.arrived > 0 && state.arrived >= state.running) {
            state.arrived = 0;
            state.generation += 1;
            self.released.notify_all();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::Workgroup;

    #[test]
    fn a_barrier_holds_every_invocation_until_the_last_and_a_failure_frees_them() {
        let group = Workgroup::new(4, vec![Some(super::Value::Unit)]);
        let passed = std::sync::atomic::AtomicUsize::new(0);
        std::thread::scope(|scope| {
            for _ in 0..4 {
                scope.spawn(|| {
                    group.barrier().expect("passes");
                    passed.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
                    group.leave(false);
                });
            }
        });
        assert_eq!(passed.into_inner(), 4);

        let group = Workgroup::new(3, Vec::new());
        std::thread::scope(|scope| {
            let waiters: Vec<_> = (0..2).map(|_| scope.spawn(|| group.barrier().is_err())).collect();
            scope.spawn(|| group.leave(true));
            assert!(waiters.into_iter().all(|waiter| waiter.join().expect("joins")), "freed by the failure");
        });
    }
}
