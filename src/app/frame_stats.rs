//! `--frame-stats FILE.json`: the editor repaints every frame and, once the
//! first pictures are on screen, records a number of UI frames (300 unless
//! asked otherwise) through the frame probe while a scripted interaction runs
//! — nothing, a camera drag of the real pointer over the viewport, camera
//! steps, or a parameter swept as its slider would —, then writes them as
//! JSON and closes. The same recorder times egui's own demo in the
//! benchmark beside it, so the two are measured alike.

use std::path::{Path, PathBuf};

use serde_json::json;

use super::editor::EditorError;
use super::frame_probe::{FrameRecord, median};
use super::workbench::Workbench;
use crate::shader::ParamValue;

/// What happens while the frames are recorded.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum Scenario {
    /// Nothing changes.
    Idle,
    /// The primary button held over the viewport, the pointer moving 6
    /// points a frame, back and forth: egui's own input path, as a user's drag.
    CameraDrag,
    /// Every tenth frame the camera turns by 5°; how long each change takes
    /// to reach the screen is reported.
    CameraSteps,
    /// The selected pass's first numeric parameter set every frame along its
    /// range, as dragging its slider does (through `Workbench::set_param`).
    SliderDrag,
}

/// Which tab is in front of the viewport's dock node while recording.
#[derive(Clone, Copy, Debug, PartialEq, Eq, clap::ValueEnum)]
pub enum FrontTab {
    Viewport,
    Inspector,
}

/// What to record and where to write it.
#[derive(Clone, Debug)]
pub struct FrameStatsRequest {
    pub path: PathBuf,
    pub frames: usize,
    pub scenario: Scenario,
    pub tab: FrontTab,
}

/// Frames between camera steps.
pub(crate) const STEP_EVERY: usize = 10;

/// A recording under way.
pub struct FrameStatsRun {
    pub request: FrameStatsRequest,
    /// True once the first pictures were on screen.
    pub recording: bool,
    /// Recorded frames so far.
    pub frames: Vec<FrameRecord>,
    /// Indices into `frames` of the frames that made a change (camera steps).
    pub changes: Vec<usize>,
    /// Set once the file is written (or failed to be).
    pub written: bool,
    /// Whether the frame under way is one to record.
    open_recorded: bool,
    /// Frames the scripted drag has moved.
    drag_steps: usize,
}

/// Points the scripted drag moves a frame, and how far it goes each way.
const DRAG_STEP: f32 = 6.0;
const DRAG_REACH: f32 = 120.0;

impl FrameStatsRun {
    pub fn new(request: FrameStatsRequest) -> Self {
        Self {
            request,
            recording: false,
            frames: Vec::new(),
            changes: Vec::new(),
            written: false,
            open_recorded: false,
            drag_steps: 0,
        }
    }

    /// At the start of a frame: keeps the frame the probe just finished if
    /// it was one to record, and says whether the one starting now is.
    pub(crate) fn frame_started(&mut self, finished: Option<FrameRecord>) {
        if self.open_recorded
            && let Some(record) = finished
        {
            self.frames.push(record);
        }
        self.open_recorded = self.recording && !self.done();
    }

    /// This frame's scripted change to the preset: a camera step or the
    /// swept parameter. A camera step's index is kept for its latency.
    pub fn change(&mut self, workbench: &mut Workbench) {
        if !self.open_recorded {
            return;
        }
        let index = self.frames.len();
        match self.request.scenario {
            Scenario::CameraSteps if index.is_multiple_of(STEP_EVERY) => {
                let mut scene = workbench.preset().scene.clone();
                scene.camera.yaw += 5.0;
                workbench.set_scene(scene);
                self.changes.push(index);
            }
            Scenario::SliderDrag => {
                let Some((pass, name, (low, high))) = swept_parameter(workbench) else { return };
                // A triangle wave over the range, 40 frames each way.
                let phase = (index % 80) as f64 / 40.0;
                let along = if phase <= 1.0 { phase } else { 2.0 - phase };
                workbench.set_param(&pass, &name, ParamValue::Number(low + (high - low) * along));
            }
            _ => {}
        }
    }

    /// The pointer events of this frame's scripted drag over `viewport` (the
    /// rect the viewport's picture had last frame): pressed on its centre,
    /// then moved back and forth; released once every frame is recorded.
    pub(crate) fn pointer_events(&mut self, viewport: Option<egui::Rect>) -> Vec<egui::Event> {
        let (Scenario::CameraDrag, Some(rect)) = (self.request.scenario, viewport) else { return Vec::new() };
        let button = |pos, pressed| egui::Event::PointerButton {
            pos,
            button: egui::PointerButton::Primary,
            pressed,
            modifiers: egui::Modifiers::NONE,
        };
        let centre = rect.center();
        if !self.recording || self.drag_steps == usize::MAX {
            return Vec::new();
        }
        if self.done() {
            self.drag_steps = usize::MAX;
            return vec![button(centre, false)];
        }
        self.drag_steps += 1;
        if self.drag_steps == 1 {
            return vec![egui::Event::PointerMoved(centre), button(centre, true)];
        }
        let period = 4.0 * DRAG_REACH / DRAG_STEP;
        let phase = (self.drag_steps as f32 % period) / period;
        let offset = DRAG_REACH
            * if phase < 0.25 {
                4.0 * phase
            } else if phase < 0.75 {
                2.0 - 4.0 * phase
            } else {
                4.0 * phase - 4.0
            };
        vec![egui::Event::PointerMoved(centre + egui::vec2(offset, 0.0))]
    }

    /// True when every frame asked for is recorded.
    pub fn done(&self) -> bool {
        self.frames.len() >= self.request.frames
    }

    /// Each change's time to the screen: from the start of the frame that made
    /// it to the end of the first frame whose passes finished after it (the
    /// views draw the new textures in that frame's update).
    pub(crate) fn changes_on_screen_ms(&self) -> Vec<f64> {
        let mut latencies = Vec::new();
        for &change in &self.changes {
            let before = change.checked_sub(1).map_or(0, |previous| self.frames[previous].generation);
            let Some(offset) = self.frames[change..].iter().position(|frame| frame.generation > before) else {
                continue;
            };
            latencies.push(self.frames[change..=change + offset].iter().map(|frame| frame.total_ms).sum());
        }
        latencies
    }

    /// The recording's work at the end of each frame: it starts once the
    /// first pictures are on screen; when every frame is in, the file is
    /// written. Returns how the run ended, once it has (the window closes then).
    pub(crate) fn end_of_frame(
        &mut self,
        workbench: &Workbench,
        ctx: &egui::Context,
    ) -> Option<Result<(), EditorError>> {
        if self.written {
            return None;
        }
        if !self.recording {
            match first_pictures_shown(workbench, ctx) {
                Ok(ready) => self.recording = ready,
                Err(error) => {
                    self.written = true;
                    return Some(Err(error));
                }
            }
            return None;
        }
        if !self.done() {
            return None;
        }
        self.written = true;
        let about = RecordingContext {
            subject: workbench.preset_path.as_ref().map(|p| p.display().to_string()).unwrap_or_default(),
            adapter: workbench.gpu.adapter_name(),
            scenario: format!("{:?}", self.request.scenario),
            tab: format!("{:?}", self.request.tab),
            window: ctx.content_rect().size().into(),
        };
        let path = self.request.path.clone();
        Some(self.write(&about).map_err(|error| EditorError::FrameStats { path, reason: error.to_string() }))
    }

    /// Writes the recording to the requested file.
    pub fn write(&self, about: &RecordingContext) -> std::io::Result<()> {
        write_frames(&self.request.path, about, &self.frames, &self.changes_on_screen_ms())
    }
}

/// Whether every pass has rendered and the views have shown it (a frame
/// after the passes are done): when a scripted run (a screenshot, frame
/// statistics) starts. An error when nothing could be built.
pub(super) fn first_pictures_shown(workbench: &Workbench, ctx: &egui::Context) -> Result<bool, EditorError> {
    match workbench.renderer() {
        Some(renderer) => Ok(!renderer.needs_frame() && workbench.generation >= 1 && ctx.cumulative_frame_nr() >= 3),
        None => Err(EditorError::NotBuilt(workbench.log.last().map(|e| e.text.clone()).unwrap_or_default())),
    }
}

/// The parameter a slider drag sweeps: the first one with a range, of the
/// first pass that has one (phong's `ka` on the bloom presets).
fn swept_parameter(workbench: &Workbench) -> Option<(String, String, (f64, f64))> {
    let renderer = workbench.renderer()?;
    workbench.preset().passes.iter().find_map(|pass| {
        let (layout, _) = renderer.params(&pass.name)?;
        layout.params.iter().find_map(|param| match (&param.default, param.range) {
            (ParamValue::Number(_), Some(range)) => Some((pass.name.clone(), param.name.clone(), range)),
            _ => None,
        })
    })
}

/// What the file says about where the frames were recorded.
pub struct RecordingContext {
    pub subject: String,
    pub adapter: String,
    pub scenario: String,
    pub tab: String,
    pub window: [f32; 2],
}

/// Writes `frames` as the `--frame-stats` JSON: medians first, then each frame.
pub fn write_frames(
    path: &Path,
    about: &RecordingContext,
    frames: &[FrameRecord],
    changes_on_screen_ms: &[f64],
) -> std::io::Result<()> {
    let names: Vec<&str> = frames.last().map(|f| f.parts.iter().map(|(n, _)| n.as_str()).collect()).unwrap_or_default();
    let median_parts: serde_json::Map<String, serde_json::Value> = names
        .iter()
        .map(|name| (name.to_string(), json!(median(frames.iter().map(|f| f.part(name)).collect()))))
        .collect();
    let frames_json: Vec<serde_json::Value> = frames
        .iter()
        .map(|frame| {
            let parts: serde_json::Map<String, serde_json::Value> =
                frame.parts.iter().map(|(name, ms)| (name.clone(), json!(ms))).collect();
            json!({"total_ms": frame.total_ms, "update_ms": frame.update_ms, "parts": parts, "generation": frame.generation})
        })
        .collect();
    let report = json!({
        "subject": about.subject,
        "adapter": about.adapter,
        "scenario": about.scenario,
        "tab": about.tab,
        "window": about.window,
        "median_ms": median(frames.iter().map(|f| f.total_ms).collect()),
        "median_update_ms": median(frames.iter().map(|f| f.update_ms).collect()),
        "median_parts": median_parts,
        "changes_on_screen_ms": changes_on_screen_ms,
        "median_change_on_screen_ms": (!changes_on_screen_ms.is_empty()).then(|| median(changes_on_screen_ms.to_vec())),
        "frames": frames_json,
    });
    let text = serde_json::to_string_pretty(&report).map_err(std::io::Error::other)?;
    std::fs::write(path, text)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn frame(total_ms: f64, generation: u64) -> FrameRecord {
        FrameRecord { total_ms, update_ms: 1.0, parts: vec![("passes".into(), 1.0)], generation }
    }

    #[test]
    fn a_change_reaches_the_screen_with_the_first_frame_the_passes_finish() {
        let mut run = FrameStatsRun::new(FrameStatsRequest {
            path: PathBuf::new(),
            frames: 5,
            scenario: Scenario::CameraSteps,
            tab: FrontTab::Viewport,
        });
        run.frames = vec![frame(10.0, 1), frame(20.0, 1), frame(30.0, 1), frame(40.0, 2), frame(50.0, 2)];
        run.changes = vec![1, 4];
        // The change in frame 1 is drawn in frame 3; the one in frame 4 never is.
        assert_eq!(run.changes_on_screen_ms(), vec![90.0]);
        assert!(run.done());
    }
}
