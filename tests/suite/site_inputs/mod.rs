//! The site's inputs besides buffers and textures, and its sound out, each
//! a pass of the engine like any other: the keyboard, a Sound pass.

pub mod keyboard;
pub mod sound;
