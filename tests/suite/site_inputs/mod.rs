//! The site's inputs besides buffers and textures, and its sound out, each
//! a pass of the engine like any other: the keyboard, music from a file, a
//! Sound pass.

pub mod audio;
pub mod keyboard;
pub mod sound;
