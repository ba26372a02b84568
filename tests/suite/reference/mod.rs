//! The GPU's passes against their f64 references: the shading models from a
//! captured G-buffer, the bloom's post passes and its edge rule, and the
//! hand-written references against the interpreter's exact evaluation.

pub mod bloom;
pub mod cross_check;
pub mod edges;
pub mod shading;
