//! The one reload loop, shared by the editor and `shaderlab watch`: it owns
//! the watcher, the map from each shader file (imports included) to the
//! passes built from it, and the debounce; each burst of saves rebuilds every
//! affected pass once, keeping its last good pipeline where the new shader
//! fails, and reports what happened pass by pass.

use std::collections::{BTreeMap, BTreeSet};
use std::path::PathBuf;
use std::sync::Arc;
use std::time::{Duration, Instant};

use super::{FileChange, ShaderWatcher, WatchError, canonical};
use crate::gpu::GpuContext;
use crate::graph::{GraphError, Renderer};

/// Quiet time that ends a burst of file events: editors touch a file several times per save.
pub const DEBOUNCE: Duration = Duration::from_millis(20);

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
}

impl Reloader {
    /// Watches every shader file `renderer` was built from. `wake` is called
    /// from the watcher's thread on every event (a UI repaints then).
    pub fn new(renderer: &Renderer, wake: Arc<dyn Fn() + Send + Sync>) -> Result<Self, WatchError> {
        let passes_of = files_of(renderer);
        let watcher = watch(&passes_of, &wake)?;
        Ok(Self { watcher, passes_of, wake })
    }

    /// Follows `renderer` after its passes changed (an effect node rebuilt):
    /// the files it reads now are the ones watched.
    pub fn follow(&mut self, renderer: &Renderer) -> Result<(), WatchError> {
        let passes_of = files_of(renderer);
        if passes_of.keys().ne(self.passes_of.keys()) {
            self.watcher = watch(&passes_of, &self.wake)?;
        }
        self.passes_of = passes_of;
        Ok(())
    }

    /// Waits up to `timeout` for saves, then reloads each affected pass
    /// once. Empty when nothing changed in time.
    pub fn poll(
        &mut self,
        gpu: &GpuContext,
        renderer: &mut Renderer,
        timeout: Duration,
    ) -> Result<Vec<ReloadEvent>, WatchError> {
        let changes = self.watcher.wait(timeout)?;
        let mut events = Vec::new();
        let mut deleted: BTreeSet<String> = BTreeSet::new();
        let mut modified: BTreeMap<String, PathBuf> = BTreeMap::new();
        for (path, change) in changes {
            for pass in self.passes_of.get(&path).into_iter().flatten() {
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
        events.extend(self.reload(gpu, renderer, modified.collect())?);
        Ok(events)
    }

    /// Reloads every pass built from a file on disk, as a save of each would (F5).
    pub fn reload_all(&mut self, gpu: &GpuContext, renderer: &mut Renderer) -> Result<Vec<ReloadEvent>, WatchError> {
        let mut passes: BTreeMap<String, PathBuf> = BTreeMap::new();
        for (path, names) in &self.passes_of {
            for pass in names {
                passes.entry(pass.clone()).or_insert_with(|| path.clone());
            }
        }
        self.reload(gpu, renderer, passes)
    }

    /// Rebuilds each pass from its shader (`path` the file that changed),
    /// then watches what the shaders read now.
    fn reload(
        &mut self,
        gpu: &GpuContext,
        renderer: &mut Renderer,
        passes: BTreeMap<String, PathBuf>,
    ) -> Result<Vec<ReloadEvent>, WatchError> {
        let mut events = Vec::new();
        for (pass, path) in passes {
            let started = Instant::now();
            events.push(match renderer.reload_pass(gpu, &pass) {
                Ok(warnings) => {
                    ReloadEvent::Reloaded { pass, path, warnings, ms: started.elapsed().as_secs_f64() * 1e3 }
                }
                Err(error) => ReloadEvent::Failed { pass, path, error },
            });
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
