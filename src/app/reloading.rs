//! What hot reload does to the workbench: shaders saved on disk (or all of
//! them, F5) rebuilt through the one `Reloader`, each outcome logged with its
//! location and kept in the pass's error row until the pass reloads.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use super::workbench::Workbench;
use crate::graph::GraphError;
use crate::reload::{ReloadEvent, Reloader};

impl Workbench {
    /// Rebuilds every pass from its shader as it is on disk now (F5), as a
    /// save of each would; the passes that fail keep their last good pipeline.
    pub(crate) fn reload_all(&mut self) {
        let (Some(reloader), Some(renderer)) = (&mut self.reloader, self.renderer.as_deref_mut()) else { return };
        match reloader.reload_all(&self.gpu, (&mut self.document, renderer)) {
            Ok(events) => {
                let count = events.len();
                let failed = events.iter().filter(|event| matches!(event, ReloadEvent::Failed { .. })).count();
                events.into_iter().for_each(|event| self.report(event));
                self.info(format!("reloaded {} of {count} passes from disk", count - failed));
            }
            Err(error) => self.error(error.to_string(), None),
        }
    }

    pub(super) fn poll_reload(&mut self) {
        let (Some(reloader), Some(renderer)) = (&mut self.reloader, self.renderer.as_deref_mut()) else { return };
        let events = match reloader.poll(&self.gpu, (&mut self.document, renderer), Duration::ZERO) {
            Ok(events) => events,
            Err(error) => return self.error(error.to_string(), None),
        };
        events.into_iter().for_each(|event| self.report(event));
    }

    /// When a save's failure, held in case the file was read half-written,
    /// is to be tried again: the UI repaints then, even if nothing else moves.
    pub(crate) fn reload_retry_due(&self) -> Option<Instant> {
        self.reloader.as_ref().and_then(Reloader::retry_due)
    }

    /// Logs what a reload did to a pass, and keeps the pass's error row in step.
    fn report(&mut self, event: ReloadEvent) {
        match event {
            ReloadEvent::Reloaded { pass, path, warnings, .. } => {
                self.pass_errors.remove(&pass);
                for warning in warnings {
                    self.warning(warning);
                }
                self.info(format!("reloaded {pass} from {}", path.display()));
            }
            ReloadEvent::Deleted { pass, path } => {
                let message =
                    format!("{} was deleted; the last good pipeline is kept until it is back", path.display());
                self.pass_errors.insert(pass, message.clone());
                self.error(message, None);
            }
            ReloadEvent::Failed { pass, error, .. } => {
                let (text, location) = match &error {
                    GraphError::Shader { pass, diagnostic } => (
                        format!("pass {pass}: {}", diagnostic.render()),
                        diagnostic
                            .line
                            .map(|line| (PathBuf::from(&diagnostic.path), line, diagnostic.column.unwrap_or(1))),
                    ),
                    other => (other.to_string(), None),
                };
                self.pass_errors.insert(pass, text.clone());
                self.error(text, location);
            }
        }
    }
}
