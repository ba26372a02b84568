//! Everything the renderer keeps of one pass between frames, in one place:
//! its texture, its built work, the files it was built from, whether it
//! changed, and what its zero probe last found.

use std::path::PathBuf;

use super::audio_input::AudioInput;
use super::live_tiles::TileCensus;
use super::target::Target;
use super::work::PassWork;
use super::zero_probe::ZeroProbe;
use crate::volume_file::Volume;

/// One pass of a built preset.
#[derive(Default)]
pub(super) struct PassSlot {
    /// Its texture; `None` where the plan does not need the pass. A bypassed
    /// pass holds its input's.
    pub target: Option<Target>,
    /// What it runs; `None` where the plan does not need it, or it is bypassed.
    pub work: Option<PassWork>,
    /// The shader files on disk it was built from (its imports too).
    pub files: Vec<PathBuf>,
    /// It changed since it last ran.
    pub dirty: bool,
    /// Its zero probe, where the renderer probes it.
    pub probe: Option<ZeroProbe>,
    /// The probe found its texture all zero the last time the pass ran.
    pub probed_zero: bool,
    /// The census of its tiles, where another pass is drawn on the live tiles of it.
    pub census: Option<TileCensus>,
    /// Its texture was cleared to zero since it last ran.
    pub cleared: bool,
    /// Its texture as the previous frame left it, where a pass reads it so (`NAME@prev`).
    pub history: Option<Target>,
    /// An audio pass's sound, and the time its texture shows.
    pub audio: Option<(AudioInput, f32)>,
    /// A volume pass's texels, which its picture shows a slice of.
    pub volume: Option<Volume>,
    /// The slice of the volume its picture shows (0 when built).
    pub shown_slice: std::sync::atomic::AtomicU32,
    /// GPU milliseconds per row of its target the last time it ran, where
    /// timed: how a frame spread over UI frames sizes its bands.
    pub ms_per_row: Option<f64>,
}
