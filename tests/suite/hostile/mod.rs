//! Hostile input: shader text built to abort or hang a parser (deep nesting,
//! a macro bomb), generated mutants of it, and the same pasted into the editor.

pub mod editor;
pub mod fuzz;
pub mod text;
