//! What the command-line subcommands do; `main.rs` only parses arguments and
//! turns the errors returned here into one `error:` line and an exit status.

pub mod bench;
pub mod check;
pub mod debug;
pub mod diff;
pub mod export;
pub mod import;
pub mod record;
pub mod reference;
pub mod render;
pub mod render_sound;
pub mod stress;
pub mod watch;
