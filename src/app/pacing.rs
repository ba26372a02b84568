//! How much of a frame's GPU work one UI frame records. The UI's own
//! drawing waits for the GPU work queued before it, so a heavy chain
//! recorded whole would freeze the UI for as long as it takes; spread over
//! UI frames, each UI frame waits only for its share. The share is at least
//! `FRAME_BUDGET_MS`, and at least as long as the UI's own part of a frame
//! (layout, drawing, presenting) last took: where drawing the UI is itself
//! slow (a software adapter), a smaller share would only multiply the UI
//! frames a picture needs, and with them the time to see it.

use std::time::Instant;

/// The least GPU milliseconds a UI frame records while a frame is under
/// way: about 20 UI frames a second where the UI draws quickly.
pub const FRAME_BUDGET_MS: f64 = 25.0;

/// The most a UI frame's own part is taken to be (a longer gap between UI
/// frames is the app waiting for input, not drawing).
const LONGEST_UI_PART_MS: f64 = 500.0;

/// The share of GPU work each UI frame records.
pub struct FramePacing {
    /// The least share in milliseconds; `None` records every frame whole.
    pub floor_ms: Option<f64>,
    /// When the last recording ended, if a frame was under way after it.
    last_end: Option<Instant>,
    /// The UI's own part of a frame, smoothed over recent UI frames.
    ui_ms: f64,
}

impl Default for FramePacing {
    fn default() -> Self {
        Self { floor_ms: Some(FRAME_BUDGET_MS), last_end: None, ui_ms: 0.0 }
    }
}

impl FramePacing {
    /// The budget for this UI frame's recording, which starts now.
    pub(crate) fn budget_ms(&mut self) -> Option<f64> {
        let floor = self.floor_ms?;
        if let Some(end) = self.last_end.take() {
            let gap = (end.elapsed().as_secs_f64() * 1e3).min(LONGEST_UI_PART_MS);
            self.ui_ms = if self.ui_ms == 0.0 { gap } else { 0.5 * (self.ui_ms + gap) };
        }
        Some(floor.max(self.ui_ms))
    }

    /// The recording has ended; `under_way` when the frame goes on in the
    /// next UI frame (which then follows at once, so the gap is the UI's own).
    pub fn recorded(&mut self, under_way: bool) {
        self.last_end = under_way.then(Instant::now);
    }
}

#[cfg(test)]
mod tests {
    use super::{FRAME_BUDGET_MS, FramePacing};

    #[test]
    fn the_budget_is_the_floor_until_the_ui_takes_longer() {
        let mut pacing = FramePacing::default();
        assert_eq!(pacing.budget_ms(), Some(FRAME_BUDGET_MS));
        pacing.recorded(true);
        std::thread::sleep(std::time::Duration::from_millis(60));
        let budget = pacing.budget_ms().expect("a budget");
        assert!((60.0..400.0).contains(&budget), "{budget}");
        // A frame that ended leaves no gap to measure: the next one starts from what was learnt.
        pacing.recorded(false);
        std::thread::sleep(std::time::Duration::from_millis(30));
        assert_eq!(pacing.budget_ms(), Some(budget));
        assert_eq!(FramePacing { floor_ms: None, ..FramePacing::default() }.budget_ms(), None);
    }
}
