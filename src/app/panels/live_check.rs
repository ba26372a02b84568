//! The code panel's validation as you type, off the UI thread. A shader
//! typed or pasted can be anything (nesting thousands deep, a macro that
//! doubles itself): naga and shaderlab's own checks are bounded
//! (`shader::limits`), but the UI must answer whatever they cost, so each
//! validation runs on a thread of its own. One runs at a time; a newer
//! buffer waits in its place (only the newest), and one that takes longer
//! than `BUDGET` is abandoned: the panel says so and keeps the last
//! result, and its thread is left to finish (the limits see that it does).

use std::sync::mpsc::{Receiver, TryRecvError, channel};
use std::time::{Duration, Instant};

use crate::shader::{Diagnostic, PassInterface, ShaderSource, check_shader};

/// The longest a validation may take before the panel stops waiting.
pub(crate) const BUDGET: Duration = Duration::from_secs(2);

/// At most this many abandoned validations may still be running before a
/// new one waits for them: each holds a core.
const MAX_ABANDONED: usize = 1;

/// A buffer to validate, as the pass using it compiles it.
pub(crate) struct CheckRequest {
    pub source: ShaderSource,
    pub interface: PassInterface,
    /// The pass whose shader it is.
    pub pass: String,
}

/// What came of a validation.
#[derive(Debug)]
pub(crate) enum CheckOutcome {
    /// It finished: the buffer's first error, or none.
    Checked(Option<Diagnostic>),
    /// It ran past `BUDGET` and was abandoned.
    Abandoned,
}

struct Running {
    started: Instant,
    result: Receiver<Option<Diagnostic>>,
}

/// The validation in flight, the one waiting, and those abandoned.
#[derive(Default)]
pub(crate) struct LiveCheck {
    running: Option<Running>,
    waiting: Option<CheckRequest>,
    abandoned: Vec<Receiver<Option<Diagnostic>>>,
}

impl LiveCheck {
    /// Validates `request` as soon as the one in flight is done (replacing any that waits).
    pub fn request(&mut self, request: CheckRequest) {
        self.waiting = Some(request);
        self.start_waiting();
    }

    /// Whether a validation is running or waiting.
    pub(crate) fn is_busy(&self) -> bool {
        self.running.is_some() || self.waiting.is_some()
    }

    /// What finished, or was abandoned, since the last call.
    pub fn poll(&mut self) -> Option<CheckOutcome> {
        self.abandoned.retain(|result| matches!(result.try_recv(), Err(TryRecvError::Empty)));
        // A buffer that waited for an abandoned validation to end starts now.
        self.start_waiting();
        let running = self.running.as_ref()?;
        let outcome = match running.result.try_recv() {
            Ok(diagnostic) => Some(CheckOutcome::Checked(diagnostic)),
            Err(TryRecvError::Disconnected) => Some(CheckOutcome::Checked(None)),
            Err(TryRecvError::Empty) if running.started.elapsed() > BUDGET => {
                if let Some(running) = self.running.take() {
                    self.abandoned.push(running.result);
                }
                Some(CheckOutcome::Abandoned)
            }
            Err(TryRecvError::Empty) => None,
        };
        if outcome.is_some() {
            self.running = None;
            self.start_waiting();
        }
        outcome
    }

    fn start_waiting(&mut self) {
        if self.running.is_some() || self.abandoned.len() >= MAX_ABANDONED {
            return;
        }
        let Some(request) = self.waiting.take() else { return };
        let (sender, result) = channel();
        let started = std::thread::Builder::new().name("live validation".to_string()).spawn(move || {
            let diagnostic = check_shader(&request.source, request.interface).err();
            let _ = sender.send(diagnostic);
        });
        match started {
            Ok(_) => self.running = Some(Running { started: Instant::now(), result }),
            // No thread to be had: the buffer is left unvalidated until the next change.
            Err(_) => self.waiting = None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn request(text: &str) -> CheckRequest {
        CheckRequest {
            source: ShaderSource::new("live.wgsl", text),
            interface: PassInterface::Filter { inputs: 0 },
            pass: "live".to_string(),
        }
    }

    fn settle(live: &mut LiveCheck) -> CheckOutcome {
        let deadline = Instant::now() + Duration::from_secs(60);
        loop {
            if let Some(outcome) = live.poll() {
                return outcome;
            }
            assert!(Instant::now() < deadline, "no outcome");
            std::thread::sleep(Duration::from_millis(5));
        }
    }

    #[test]
    fn only_the_newest_waiting_buffer_is_validated() {
        let mut live = LiveCheck::default();
        live.request(request("fn broken( {"));
        live.request(request("fn also_broken( {"));
        live.request(request("fn newest( {"));
        let first = settle(&mut live);
        assert!(matches!(first, CheckOutcome::Checked(Some(_))), "{first:?}");
        let CheckOutcome::Checked(Some(newest)) = settle(&mut live) else { panic!("the newest is validated") };
        assert!(newest.source_line.as_deref().is_some_and(|line| line.contains("newest")), "{newest:?}");
        assert!(!live.is_busy(), "the one between was dropped");
    }
}
