//! Hot reload: notify watches the folders of the shaders in use and reports,
//! debounced, which files changed, so that only their passes (and what lies
//! downstream) are rebuilt and rerun.

mod watcher;

pub use watcher::{FileChange, ShaderWatcher, canonical};
