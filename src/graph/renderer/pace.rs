//! How much of a frame one chunk records: the passes and bands of rows
//! estimated to fit a budget of GPU time, each pass's cost per row taken
//! from its last timed run (a pass not yet timed is guessed from its size).
//! A chunk always records something, so a frame always moves on.

use crate::graph::Rows;

/// GPU milliseconds per pixel guessed for a pass not yet timed: about a
/// dozen texture fetches a pixel on the software adapter.
const GUESSED_MS_PER_PIXEL: f64 = 5e-5;

/// The fewest rows a band has where the budget would give it fewer.
const MIN_BAND_ROWS: u32 = 16;

/// One band a chunk recorded: pass `index`'s `rows`, whether its
/// timestamps were written, and whether its zero probe followed it.
pub(super) struct Band {
    pub index: usize,
    pub rows: Rows,
    pub timed: bool,
    pub probed: bool,
    /// It counted its live tiles (its first band, on live tiles).
    pub counted: bool,
    /// Not a band: the census of the pass's tiles after its last band.
    pub census: bool,
}

/// The next band of a pass whose target is `size` and which has drawn the
/// rows above `row`, and its estimated milliseconds. `budget` is the time
/// left in the chunk and whether the chunk is still empty; without one the
/// rest of the pass is taken. A pass that cannot be banded (a compute
/// dispatch) is taken whole. `None` when the band does not fit: the chunk ends.
pub(super) fn next_band(
    size: (u32, u32),
    row: u32,
    bandable: bool,
    ms_per_row: Option<f64>,
    budget: Option<(f64, bool)>,
) -> Option<(Rows, f64)> {
    let left = size.1.saturating_sub(row);
    let per_row = ms_per_row.unwrap_or(GUESSED_MS_PER_PIXEL * f64::from(size.0));
    let band = |rows: u32| Some((Rows(row..row + rows), per_row * f64::from(rows)));
    let Some((room_ms, chunk_empty)) = budget else { return band(left) };
    let fitting = if per_row > 0.0 { (room_ms / per_row).floor().clamp(0.0, f64::from(left)) as u32 } else { left };
    if fitting >= left {
        return band(left);
    }
    match (bandable, chunk_empty) {
        (false, true) => band(left),
        (false, false) => None,
        (true, true) => band(fitting.max(MIN_BAND_ROWS).min(left)),
        (true, false) => (fitting >= MIN_BAND_ROWS).then(|| band(fitting)).flatten(),
    }
}

#[cfg(test)]
mod tests {
    use super::{MIN_BAND_ROWS, next_band};
    use crate::graph::Rows;

    #[test]
    fn without_a_budget_the_rest_of_the_pass_is_one_band() {
        assert_eq!(next_band((64, 48), 16, true, Some(1.0), None).map(|(rows, _)| rows), Some(Rows(16..48)));
    }

    #[test]
    fn a_pass_that_fits_is_taken_whole_and_one_that_does_not_is_cut_to_the_budget() {
        // 0.1 ms a row: 48 rows are 4.8 ms.
        assert_eq!(
            next_band((64, 48), 0, true, Some(0.1), Some((5.0, false))).map(|(rows, _)| rows),
            Some(Rows(0..48))
        );
        let (rows, cost) = next_band((64, 480), 0, true, Some(0.1), Some((5.0, true))).expect("a band");
        assert_eq!(rows, Rows(0..50));
        assert!((cost - 5.0).abs() < 1e-9);
    }

    #[test]
    fn an_empty_chunk_always_takes_something_and_a_full_one_stops() {
        let (rows, _) = next_band((64, 480), 0, true, Some(10.0), Some((5.0, true))).expect("a band");
        assert_eq!(rows.len(), MIN_BAND_ROWS, "at least the smallest band");
        assert!(next_band((64, 480), 0, true, Some(10.0), Some((5.0, false))).is_none());
        // A dispatch is never cut: whole in an empty chunk, else left for the next.
        assert_eq!(next_band((64, 480), 0, false, Some(10.0), Some((5.0, true))).map(|(r, _)| r), Some(Rows(0..480)));
        assert!(next_band((64, 480), 0, false, Some(10.0), Some((5.0, false))).is_none());
    }

    #[test]
    fn a_pass_never_timed_is_guessed_from_its_width() {
        let (rows, cost) = next_band((1000, 1000), 0, true, None, Some((25.0, true))).expect("a band");
        assert_eq!(rows, Rows(0..500));
        assert!((cost - 25.0).abs() < 1e-9);
    }
}
