//! The one reload loop, shared by the editor and `shaderlab watch`: it owns
//! the watcher, the map from each shader file (imports included) to the
//! passes built from it, and the debounce; each burst of saves rebuilds every
//! affected pass once, keeping its last good pipeline where the new shader
//! fails, and reports what happened pass by pass. A save caught half-way
//! (an editor that truncates, then writes) is never reported: a failure right
//! after a save is tried again once the file has been quiet for `SETTLE`,
//! and only a failure that survives that is an error.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::Arc;
use std::time::{Duration, Instant, SystemTime};

use super::{FileChange, ShaderWatcher, WatchError, canonical};
use crate::document::Document;
use crate::gpu::GpuContext;
use crate::graph::{GraphError, Renderer};

/// Quiet time that ends a burst of file events: editors touch a file several times per save.
pub const DEBOUNCE: Duration = Duration::from_millis(20);

/// How long a file must have been left alone before a failed build of it is
/// believed. Editors write a save in well under this; a failure that
/// follows a save is held this long (and the file read again) first.
pub(crate) const SETTLE: Duration = Duration::from_millis(250);

/// What a burst of saves did to one pass.
#[derive(Debug)]
pub enum ReloadEvent {
    /// The pass was rebuilt from `path`; `warnings` name parameter values the
    /// new `Params` dropped or reset.
    Reloaded { pass: String, path: PathBuf, warnings: Vec<String>, ms: f64 },
    /// The new shader did not build; the last good pipeline stays.
    Failed { pass: String, path: PathBuf, error: GraphError },
    /// A file of the pass's shader was deleted; the last good pipeline stays until it is back.
    Deleted { pass: String, path: PathBuf },
}

/// Watches the shaders a renderer was built from and reloads their passes.
pub struct Reloader {
    watcher: ShaderWatcher,
    /// By canonical file path: the passes built from it.
    passes_of: BTreeMap<PathBuf, BTreeSet<String>>,
    wake: Arc<dyn Fn() + Send + Sync>,
    /// By pass: a failure right after a save, not yet reported.
    unsettled: BTreeMap<String, Unsettled>,
}

/// A pass whose shader failed to build right after a save of `path`: it may
/// have been read half-written, so it is built again once the file has kept
/// its size and modification time for `SETTLE`.
struct Unsettled {
    path: PathBuf,
    stamp: Option<FileStamp>,
    quiet_since: Instant,
}

/// A file's size and modification time: what moves while it is written.
type FileStamp = (u64, Option<SystemTime>);

fn stamp(path: &Path) -> Option<FileStamp> {
    std::fs::metadata(path).ok().map(|meta| (meta.len(), meta.modified().ok()))
}

/// What a reload does with a failure: a failure just after a save is held
/// and tried again; one that was already held, or asked for (F5), is reported.
#[derive(Clone, Copy, PartialEq, Eq)]
enum OnFailure {
    Hold,
    Report,
}

impl Reloader {
    /// Watches every shader file `renderer` was built from. `wake` is called
    /// from the watcher's thread on every event (a UI repaints then).
    pub fn new(renderer: &Renderer, wake: Arc<dyn Fn() + Send + Sync>) -> Result<Self, WatchError> {
        let passes_of = files_of(renderer);
        let watcher = watch(&passes_of, &wake)?;
        Ok(Self { watcher, passes_of, wake, unsettled: BTreeMap::new() })
    }

    /// Follows `renderer` after its passes changed (an effect node rebuilt):
    /// the files it reads now are the ones watched.
    pub(crate) fn follow(&mut self, renderer: &Renderer) -> Result<(), WatchError> {
        let passes_of = files_of(renderer);
        if passes_of.keys().ne(self.passes_of.keys()) {
            self.watcher = watch(&passes_of, &self.wake)?;
        }
        self.passes_of = passes_of;
        let passes: BTreeSet<&String> = self.passes_of.values().flatten().collect();
        self.unsettled.retain(|pass, _| passes.contains(pass));
        Ok(())
    }

    /// Waits up to `timeout` for something to report: reloads each pass
    /// affected by a burst of saves once, and tries again a failure held
    /// since an earlier save once its file has settled. Empty when nothing
    /// was to report in time (a failure still held is not reported yet:
    /// `retry_due` says when it will be tried).
    pub fn poll(
        &mut self,
        gpu: &GpuContext,
        (document, renderer): (&mut Document, &mut Renderer),
        timeout: Duration,
    ) -> Result<Vec<ReloadEvent>, WatchError> {
        let deadline = Instant::now() + timeout;
        loop {
            let events =
                self.poll_once(gpu, (document, renderer), deadline.saturating_duration_since(Instant::now()))?;
            if !events.is_empty() || Instant::now() >= deadline {
                return Ok(events);
            }
        }
    }

    /// One wait for saves, ending early when a held failure falls due.
    fn poll_once(
        &mut self,
        gpu: &GpuContext,
        (document, renderer): (&mut Document, &mut Renderer),
        timeout: Duration,
    ) -> Result<Vec<ReloadEvent>, WatchError> {
        let timeout =
            self.retry_due().map_or(timeout, |due| timeout.min(due.saturating_duration_since(Instant::now())));
        let changes = self.watcher.wait(timeout)?;
        let mut events = Vec::new();
        let mut deleted: BTreeSet<String> = BTreeSet::new();
        let mut modified: BTreeMap<String, PathBuf> = BTreeMap::new();
        for (path, change) in changes {
            for pass in self.passes_of.get(&path).into_iter().flatten() {
                // A new save supersedes a failure held from an older one.
                self.unsettled.remove(pass);
                match change {
                    FileChange::Deleted => {
                        if deleted.insert(pass.clone()) {
                            events.push(ReloadEvent::Deleted { pass: pass.clone(), path: path.clone() });
                        }
                    }
                    FileChange::Modified => {
                        modified.entry(pass.clone()).or_insert_with(|| path.clone());
                    }
                }
            }
        }
        let modified = modified.into_iter().filter(|(pass, _)| !deleted.contains(pass));
        events.extend(self.reload(gpu, (&mut *document, &mut *renderer), modified.collect(), OnFailure::Hold)?);
        let settled = self.settled();
        events.extend(self.reload(gpu, (document, renderer), settled, OnFailure::Report)?);
        Ok(events)
    }

    /// When the next held failure is to be tried again: a caller that polls
    /// without waiting (the editor) wakes then.
    pub(crate) fn retry_due(&self) -> Option<Instant> {
        self.unsettled.values().map(|held| held.quiet_since + SETTLE).min()
    }

    /// The held failures whose files have kept still for `SETTLE`, taken out
    /// to be built again; a file that moved meanwhile starts its wait anew.
    fn settled(&mut self) -> BTreeMap<String, PathBuf> {
        let now = Instant::now();
        let mut settled = BTreeMap::new();
        for (pass, held) in &mut self.unsettled {
            let current = stamp(&held.path);
            if current != held.stamp {
                held.stamp = current;
                held.quiet_since = now;
            } else if now >= held.quiet_since + SETTLE {
                settled.insert(pass.clone(), held.path.clone());
            }
        }
        self.unsettled.retain(|pass, _| !settled.contains_key(pass));
        settled
    }

    /// Reloads every pass built from a file on disk, as a save of each would (F5).
    pub(crate) fn reload_all(
        &mut self,
        gpu: &GpuContext,
        built: (&mut Document, &mut Renderer),
    ) -> Result<Vec<ReloadEvent>, WatchError> {
        let mut passes: BTreeMap<String, PathBuf> = BTreeMap::new();
        for (path, names) in &self.passes_of {
            for pass in names {
                passes.entry(pass.clone()).or_insert_with(|| path.clone());
            }
        }
        self.unsettled.clear();
        self.reload(gpu, built, passes, OnFailure::Report)
    }

    /// Rebuilds each pass from its shader (`path` the file that changed),
    /// then watches what the shaders read now. A failure is held (not
    /// reported) with `OnFailure::Hold`.
    fn reload(
        &mut self,
        gpu: &GpuContext,
        (document, renderer): (&mut Document, &mut Renderer),
        passes: BTreeMap<String, PathBuf>,
        on_failure: OnFailure,
    ) -> Result<Vec<ReloadEvent>, WatchError> {
        let mut events = Vec::new();
        for (pass, path) in passes {
            let started = Instant::now();
            match document.reload_pass(renderer, gpu, &pass) {
                Ok(warnings) => events.push(ReloadEvent::Reloaded {
                    pass,
                    path,
                    warnings,
                    ms: started.elapsed().as_secs_f64() * 1e3,
                }),
                Err(_) if on_failure == OnFailure::Hold => {
                    let held = Unsettled { stamp: stamp(&path), path, quiet_since: Instant::now() };
                    self.unsettled.insert(pass, held);
                }
                Err(error) => events.push(ReloadEvent::Failed { pass, path, error }),
            }
        }
        // A reloaded shader may import other files now: watch what it reads.
        let passes_of = files_of(renderer);
        if passes_of != self.passes_of {
            self.watcher = watch(&passes_of, &self.wake)?;
            self.passes_of = passes_of;
        }
        Ok(events)
    }
}

fn files_of(renderer: &Renderer) -> BTreeMap<PathBuf, BTreeSet<String>> {
    renderer.shader_files().into_iter().map(|(file, passes)| (canonical(&file), passes)).collect()
}

fn watch(
    passes_of: &BTreeMap<PathBuf, BTreeSet<String>>,
    wake: &Arc<dyn Fn() + Send + Sync>,
) -> Result<ShaderWatcher, WatchError> {
    let wake = Arc::clone(wake);
    ShaderWatcher::with_wakeup(passes_of.keys().cloned(), DEBOUNCE, move || wake())
}
