//! Hot reload: notify watches the folders of the shaders in use and reports,
//! debounced, which files changed; the reloader rebuilds only their passes
//! (and the next frame reruns what lies downstream).

mod reloader;
mod watcher;

pub use reloader::{DEBOUNCE, ReloadEvent, Reloader};
pub use watcher::{FileChange, ShaderWatcher, WatchError, canonical};
