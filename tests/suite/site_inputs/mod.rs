//! The site's inputs besides buffers and textures, each an input of the
//! engine like any pass: the keyboard.

pub mod keyboard;
