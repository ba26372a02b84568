//! The watcher. It watches folders, not files: editors save by writing a new
//! file and renaming it over the old one, which ends an inotify watch on the
//! file itself but not on its folder. Events are collected until the folder
//! has been quiet for the debounce time, so a save that touches a file
//! several times (truncate, write, rename) is one change.

use std::collections::{BTreeMap, BTreeSet};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError, channel};
use std::time::{Duration, Instant};

use notify::{RecursiveMode, Watcher};

/// What happened to a watched file by the end of a burst of events.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum FileChange {
    /// It exists, with new content.
    Modified,
    /// It no longer exists.
    Deleted,
}

/// Why watching failed.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum WatchError {
    #[error("cannot start watching files: {0}")]
    Start(String),
    #[error("{}: cannot watch the folder: {reason}", folder.display())]
    Folder { folder: PathBuf, reason: String },
    #[error("file watching failed: {0}")]
    Failed(String),
    #[error("the file watcher stopped")]
    Stopped,
}

/// Watches a set of files through their folders.
pub struct ShaderWatcher {
    _watcher: notify::RecommendedWatcher,
    events: Receiver<notify::Result<notify::Event>>,
    files: BTreeSet<PathBuf>,
    debounce: Duration,
}

/// `path` with its folder made canonical, as the watcher reports paths.
pub fn canonical(path: &Path) -> PathBuf {
    // A deleted file cannot be canonicalised; its folder still can.
    match (path.parent().and_then(|parent| parent.canonicalize().ok()), path.file_name()) {
        (Some(folder), Some(name)) => folder.join(name),
        _ => path.to_path_buf(),
    }
}

impl ShaderWatcher {
    /// Watches `files` (through their folders), reporting changes after
    /// `debounce` of quiet.
    pub fn new(files: impl IntoIterator<Item = PathBuf>, debounce: Duration) -> Result<Self, WatchError> {
        Self::with_wakeup(files, debounce, || {})
    }

    /// As `new`, calling `wake` from the watcher's thread on every event, so
    /// that a reactive UI can repaint and call `wait` only then.
    pub(crate) fn with_wakeup(
        files: impl IntoIterator<Item = PathBuf>,
        debounce: Duration,
        wake: impl Fn() + Send + 'static,
    ) -> Result<Self, WatchError> {
        let (sender, events) = channel();
        let files: BTreeSet<PathBuf> = files.into_iter().map(|file| canonical(&file)).collect();
        let watched = files.clone();
        let mut watcher = notify::recommended_watcher(move |event: notify::Result<notify::Event>| {
            // The folders also see reads and other files: those wake nobody.
            if event.as_ref().is_ok_and(|event| !concerns(event, &watched)) {
                return;
            }
            // The receiver lives as long as the watcher; a failed send means it is being dropped.
            let _ = sender.send(event);
            wake();
        })
        .map_err(|e| WatchError::Start(e.to_string()))?;
        let folders: BTreeSet<PathBuf> = files.iter().filter_map(|file| file.parent().map(Path::to_path_buf)).collect();
        for folder in &folders {
            watcher
                .watch(folder, RecursiveMode::NonRecursive)
                .map_err(|e| WatchError::Folder { folder: folder.clone(), reason: e.to_string() })?;
        }
        Ok(Self { _watcher: watcher, events, files, debounce })
    }

    /// The files being watched.
    pub fn files(&self) -> &BTreeSet<PathBuf> {
        &self.files
    }

    /// Waits up to `timeout` for a change to a watched file, then for the
    /// debounce time of quiet, and returns each changed file's final state.
    /// An empty map means nothing changed in time.
    pub fn wait(&self, timeout: Duration) -> Result<BTreeMap<PathBuf, FileChange>, WatchError> {
        let mut touched = BTreeSet::new();
        let deadline = Instant::now() + timeout;
        // The first relevant event: wait as long as the caller allows.
        while touched.is_empty() {
            let left = deadline.saturating_duration_since(Instant::now());
            match self.events.recv_timeout(left) {
                Ok(event) => self.collect(event, &mut touched)?,
                Err(RecvTimeoutError::Timeout) => return Ok(BTreeMap::new()),
                Err(RecvTimeoutError::Disconnected) => return Err(WatchError::Stopped),
            }
        }
        // Then until the burst is over.
        loop {
            match self.events.recv_timeout(self.debounce) {
                Ok(event) => self.collect(event, &mut touched)?,
                Err(RecvTimeoutError::Timeout) => break,
                Err(RecvTimeoutError::Disconnected) => return Err(WatchError::Stopped),
            }
        }
        Ok(touched
            .into_iter()
            .map(|file: PathBuf| {
                let change = if file.is_file() { FileChange::Modified } else { FileChange::Deleted };
                (file, change)
            })
            .collect())
    }

    fn collect(&self, event: notify::Result<notify::Event>, touched: &mut BTreeSet<PathBuf>) -> Result<(), WatchError> {
        let event = event.map_err(|e| WatchError::Failed(e.to_string()))?;
        if concerns(&event, &self.files) {
            touched.extend(event.paths.iter().map(|path| canonical(path)).filter(|path| self.files.contains(path)));
        }
        Ok(())
    }
}

/// Whether `event` may have changed one of `files`: not a read, and about one of them.
fn concerns(event: &notify::Event, files: &BTreeSet<PathBuf>) -> bool {
    !matches!(event.kind, notify::EventKind::Access(_))
        && event.paths.iter().any(|path| files.contains(&canonical(path)))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_rename_over_the_file_is_seen_and_a_burst_is_one_change() {
        let dir = tempfile::tempdir().expect("temp dir");
        let file = dir.path().join("a.wgsl");
        std::fs::write(&file, "one").expect("write");
        let watcher = ShaderWatcher::new([file.clone()], Duration::from_millis(30)).expect("watches");
        let temporary = dir.path().join(".a.wgsl.swp");
        std::fs::write(&temporary, "two").expect("write");
        std::fs::rename(&temporary, &file).expect("rename");
        let changes = watcher.wait(Duration::from_secs(5)).expect("waits");
        assert_eq!(changes.get(&canonical(&file)), Some(&FileChange::Modified), "{changes:?}");
        for round in 0..20 {
            std::fs::write(&file, format!("burst {round}")).expect("write");
        }
        let changes = watcher.wait(Duration::from_secs(5)).expect("waits");
        assert_eq!(changes.len(), 1);
        assert!(watcher.wait(Duration::from_millis(100)).expect("waits").is_empty(), "the burst was one change");
        std::fs::remove_file(&file).expect("delete");
        let changes = watcher.wait(Duration::from_secs(5)).expect("waits");
        assert_eq!(changes.get(&canonical(&file)), Some(&FileChange::Deleted));
        std::fs::write(dir.path().join("other.txt"), "x").expect("write");
        assert!(watcher.wait(Duration::from_millis(200)).expect("waits").is_empty(), "other files are not reported");
    }

    #[test]
    fn reads_and_other_files_wake_nobody() {
        let dir = tempfile::tempdir().expect("temp dir");
        let file = dir.path().join("a.wgsl");
        std::fs::write(&file, "one").expect("write");
        let wakes = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let counter = std::sync::Arc::clone(&wakes);
        let _watcher = ShaderWatcher::with_wakeup([file.clone()], Duration::from_millis(30), move || {
            counter.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
        })
        .expect("watches");
        for _ in 0..5 {
            std::fs::read_to_string(&file).expect("reads");
        }
        std::fs::write(dir.path().join("other.txt"), "x").expect("write");
        std::thread::sleep(Duration::from_millis(200));
        assert_eq!(
            wakes.load(std::sync::atomic::Ordering::SeqCst),
            0,
            "a read or another file is no reason to repaint"
        );
        std::fs::write(&file, "two").expect("write");
        std::thread::sleep(Duration::from_millis(200));
        assert!(wakes.load(std::sync::atomic::Ordering::SeqCst) > 0, "a save wakes");
    }
}
