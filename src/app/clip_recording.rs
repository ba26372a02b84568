//! The editor's Record button: a clip of what is on screen — the preset as
//! edited, saved or not, at its size — written as `shaderlab record` writes
//! one (`job::record`: numbered PNGs, a GIF, an MP4 through ffmpeg). It
//! renders on a thread of its own, on the editor's device, so the UI keeps
//! its frames; the toolbar shows how far it is and the log how it ended. A
//! preset with a Sound pass has its sound written beside the clip, as
//! `record --audio` writes it (`CLIP.wav`, and inside an MP4).

use std::path::PathBuf;
use std::sync::Arc;
use std::sync::atomic::{AtomicU32, Ordering};
use std::sync::mpsc::{Receiver, TryRecvError, channel};

use crate::gpu::GpuContext;
use crate::job::{Job, JobOptions, record};

/// A clip being written.
pub struct ClipRecording {
    pub output: PathBuf,
    pub frames: u32,
    /// Where its sound goes, where the preset has a Sound pass.
    pub audio: Option<PathBuf>,
    done_frames: Arc<AtomicU32>,
    finished: Receiver<Result<(), String>>,
}

/// How a recording stands when asked.
#[derive(Debug, PartialEq)]
pub enum ClipProgress {
    Rendering { done: u32, of: u32 },
    Written,
    Failed(String),
}

impl ClipRecording {
    /// Starts writing `frames` frames of `job` at `fps` to `output` (and
    /// its sound beside, `sound_beside`, where it has a Sound pass).
    pub fn start(gpu: &GpuContext, job: Job, output: PathBuf, frames: u32, fps: f32) -> Self {
        let done_frames = Arc::new(AtomicU32::new(0));
        let (send, finished) = channel();
        let (gpu, counter, path) = (gpu.clone(), done_frames.clone(), output.clone());
        let audio = sound_beside(&job, &output);
        let audio_path = audio.clone();
        std::thread::spawn(move || {
            let options = JobOptions::default();
            let result = record(&gpu, &job, &options, (&path, frames, fps), audio.as_deref(), |done, _| {
                counter.store(done, Ordering::Relaxed);
            });
            let _ = send.send(result.map_err(|error| error.to_string()));
        });
        Self { output, frames, audio: audio_path, done_frames, finished }
    }

    /// The frames rendered so far.
    pub(crate) fn done_frames(&self) -> u32 {
        self.done_frames.load(Ordering::Relaxed)
    }

    /// Where it is; `Written` or `Failed` once, when it ends.
    pub fn progress(&self) -> ClipProgress {
        match self.finished.try_recv() {
            Ok(Ok(())) => ClipProgress::Written,
            Ok(Err(error)) => ClipProgress::Failed(error),
            Err(TryRecvError::Disconnected) => ClipProgress::Failed("the recording stopped without a word".into()),
            Err(TryRecvError::Empty) => ClipProgress::Rendering { done: self.done_frames(), of: self.frames },
        }
    }
}

/// Where a clip at `output` of `job` has its sound: `output` with the
/// extension `.wav` (`clip.mp4` → `clip.wav`, the folder `frames` →
/// `frames.wav`), where the preset has a Sound pass.
pub fn sound_beside(job: &Job, output: &std::path::Path) -> Option<PathBuf> {
    job.preset.passes.iter().any(|pass| pass.sound.is_some()).then(|| output.with_extension("wav"))
}

/// The Record menu's settings and the recording under way, if any.
pub struct Clips {
    pub frames: u32,
    pub fps: f32,
    pub recording: Option<ClipRecording>,
}

impl Default for Clips {
    fn default() -> Self {
        Self { frames: 60, fps: 30.0, recording: None }
    }
}

impl Clips {
    /// The toolbar's Record menu; whether the user asked to record (the
    /// file or folder is asked for next).
    pub fn menu(&mut self, ui: &mut egui::Ui) -> bool {
        if let Some(recording) = &self.recording {
            ui.spinner();
            ui.label(format!("recording {} of {} frames", recording.done_frames(), recording.frames));
            return false;
        }
        let mut asked = false;
        ui.menu_button("Record", |ui| {
            ui.add(egui::DragValue::new(&mut self.frames).range(1..=100_000).suffix(" frames"));
            ui.add(egui::DragValue::new(&mut self.fps).range(1.0..=240.0).suffix(" fps"));
            let hint = "a clip of the output as on screen: a .gif, an .mp4 (through ffmpeg), or a name without an extension for a folder of PNGs";
            if ui.button("Record…").on_hover_text(hint).clicked() {
                asked = true;
                ui.close();
            }
        });
        asked
    }
}
