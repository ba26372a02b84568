//! Turning a model name from a preset or `--model` into a mesh: a built-in
//! name, or a path to an OBJ file (relative paths against a base folder).

use std::path::{Path, PathBuf};

use super::{Mesh, builtin_mesh, load_obj};

/// Why a model could not be loaded; every variant names the model.
#[derive(Debug, thiserror::Error)]
pub enum ModelError {
    #[error("{}{}: {reason}", path.display(), line.map(|l| format!(":{l}")).unwrap_or_default())]
    Obj { path: PathBuf, line: Option<usize>, reason: String },
    #[error("model {name:?}: {reason}")]
    Builtin { name: String, reason: String },
    #[error("model {name:?} is neither a built-in ({}) nor a file: {} does not exist", super::BUILTIN_MODELS.join(", "), path.display())]
    NotFound { name: String, path: PathBuf },
}

/// Loads the model `name`, resolving a relative path against `base_dir`.
pub fn load_model(name: &str, base_dir: &Path) -> Result<Mesh, ModelError> {
    if let Some(result) = builtin_mesh(name) {
        return result;
    }
    let path = base_dir.join(name);
    if !path.exists() {
        return Err(ModelError::NotFound { name: name.to_string(), path });
    }
    load_obj(&path)
}
