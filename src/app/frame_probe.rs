//! Where a UI frame's time goes, measured by the editor itself: its update
//! (the `ui` call) split by part — the passes recorded, each panel —, egui's
//! own work after the update (eframe's CPU time for the frame less the
//! update: the end of layout, tessellation, encoding egui's draw), and the
//! rest of the interval to the next frame, the drawing (acquiring,
//! submitting and presenting the window's picture, which waits for the
//! rasterizer). The Timings panel shows it; `--frame-stats` records it.

use std::collections::VecDeque;
use std::time::Instant;

/// How many finished frames the probe keeps for the Timings panel.
const KEPT: usize = 120;

/// The part of a frame egui spends after the update, as named in records.
pub const EGUI_PART: &str = "egui";

/// The rest of a frame: drawing and presenting the window.
pub const DRAWING_PART: &str = "drawing";

/// One finished UI frame, in milliseconds.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FrameRecord {
    /// From the start of this frame's update to the start of the next one's.
    pub total_ms: f64,
    /// The editor's own update.
    pub update_ms: f64,
    /// The update's parts, then `egui` and `drawing`; they add up to the total.
    pub parts: Vec<(String, f64)>,
    /// Frames the passes finished by the end of this one (`Workbench::generation`).
    pub generation: u64,
}

impl FrameRecord {
    /// The milliseconds of `part`, or 0.
    pub fn part(&self, part: &str) -> f64 {
        self.parts.iter().filter(|(name, _)| name == part).map(|(_, ms)| ms).sum()
    }
}

/// A frame whose update is over and whose end is the next frame's start.
struct Open {
    started: Instant,
    update_ms: f64,
    parts: Vec<(&'static str, f64)>,
    generation: u64,
}

/// The probe: call `begin` at the start of each update, `add` for each part
/// timed, `end_update` when the update returns.
#[derive(Default)]
pub struct FrameProbe {
    started: Option<Instant>,
    parts: Vec<(&'static str, f64)>,
    /// The last frame, finished by the next `begin`.
    open: Option<Open>,
    recent: VecDeque<FrameRecord>,
}

impl FrameProbe {
    /// Starts a frame's update at `now`; `cpu_seconds` is eframe's CPU time
    /// for the previous frame (`Frame::info().cpu_usage`), which this call
    /// finishes. Returns the frame it finished.
    pub fn begin(&mut self, now: Instant, cpu_seconds: Option<f32>) -> Option<FrameRecord> {
        self.started = Some(now);
        self.parts.clear();
        let open = self.open.take()?;
        let total_ms = (now - open.started).as_secs_f64() * 1e3;
        // eframe's CPU time covers the update and egui's work after it, not
        // the waits for the window's surface.
        let cpu_ms = cpu_seconds.map_or(open.update_ms, |seconds| f64::from(seconds) * 1e3).max(open.update_ms);
        let mut parts: Vec<(String, f64)> = open.parts.iter().map(|(name, ms)| (name.to_string(), *ms)).collect();
        let timed: f64 = open.parts.iter().map(|(_, ms)| ms).sum();
        parts.push(("other update".to_string(), (open.update_ms - timed).max(0.0)));
        parts.push((EGUI_PART.to_string(), cpu_ms - open.update_ms));
        parts.push((DRAWING_PART.to_string(), (total_ms - cpu_ms).max(0.0)));
        let record = FrameRecord { total_ms, update_ms: open.update_ms, parts, generation: open.generation };
        self.recent.push_back(record.clone());
        while self.recent.len() > KEPT {
            self.recent.pop_front();
        }
        Some(record)
    }

    /// Adds the time since `since` to `part` of this frame's update.
    pub fn add(&mut self, part: &'static str, since: Instant) {
        let ms = since.elapsed().as_secs_f64() * 1e3;
        match self.parts.iter_mut().find(|(name, _)| *name == part) {
            Some((_, total)) => *total += ms,
            None => self.parts.push((part, ms)),
        }
    }

    /// Ends this frame's update; `generation` is the passes' frame count now.
    pub fn end_update(&mut self, generation: u64) {
        let Some(started) = self.started.take() else { return };
        let update_ms = started.elapsed().as_secs_f64() * 1e3;
        self.open = Some(Open { started, update_ms, parts: std::mem::take(&mut self.parts), generation });
    }

    /// The frames finished lately, oldest first.
    pub fn recent(&self) -> &VecDeque<FrameRecord> {
        &self.recent
    }

    /// The median of each part over the recent frames, in the order the
    /// last frame had them, with the median total and update first.
    pub fn medians(&self) -> Option<FrameMedians> {
        let last = self.recent.back()?;
        let frames: Vec<&FrameRecord> = self.recent.iter().collect();
        Some(FrameMedians {
            total_ms: median(frames.iter().map(|f| f.total_ms).collect()),
            update_ms: median(frames.iter().map(|f| f.update_ms).collect()),
            parts: last
                .parts
                .iter()
                .map(|(name, _)| (name.clone(), median(frames.iter().map(|f| f.part(name)).collect())))
                .collect(),
            frames: frames.len(),
        })
    }
}

/// Medians over some frames.
#[derive(Clone, Debug, serde::Serialize)]
pub struct FrameMedians {
    pub total_ms: f64,
    pub update_ms: f64,
    pub parts: Vec<(String, f64)>,
    pub frames: usize,
}

/// The median of `values` (the upper one of an even count); 0 for none.
pub fn median(mut values: Vec<f64>) -> f64 {
    values.sort_by(f64::total_cmp);
    values.get(values.len() / 2).copied().unwrap_or(0.0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::time::Duration;

    #[test]
    fn a_frame_is_split_into_its_update_parts_egui_and_drawing() {
        let mut probe = FrameProbe::default();
        let start = Instant::now();
        assert!(probe.begin(start, None).is_none(), "no frame before the first");
        let part = Instant::now();
        std::thread::sleep(Duration::from_millis(4));
        probe.add("passes", part);
        probe.end_update(3);
        let record = probe.begin(start + Duration::from_millis(50), Some(0.020)).expect("the first frame ends");
        assert!((record.total_ms - 50.0).abs() < 1e-9);
        assert!(record.part("passes") >= 4.0);
        assert!((record.part(EGUI_PART) - (20.0 - record.update_ms)).abs() < 1e-4);
        assert!((record.part(DRAWING_PART) - 30.0).abs() < 1e-4);
        let sum: f64 = record.parts.iter().map(|(_, ms)| ms).sum();
        assert!((sum - record.total_ms).abs() < 1e-6, "the parts add up to the frame: {record:?}");
        assert_eq!(record.generation, 3);
        assert_eq!(probe.medians().map(|m| m.frames), Some(1));
    }
}
