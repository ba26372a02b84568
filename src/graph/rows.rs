//! A band of a pass's rows. The editor spreads a heavy frame over several
//! UI frames, so that no UI frame waits on more than a budget of GPU work;
//! a render pass too heavy for one budget is then drawn a band of rows at a
//! time (a scissor), the first band clearing the target and the rest
//! loading it.

use std::ops::Range;

use super::target::Target;

/// Rows `start..end` of a target, y down.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Rows(pub Range<u32>);

impl Rows {
    /// Every row of a target `height` rows tall.
    pub fn whole(height: u32) -> Self {
        Self(0..height)
    }

    /// The band begins the pass: it clears the target.
    pub(crate) fn is_first(&self) -> bool {
        self.0.start == 0
    }

    /// How many rows the band covers.
    pub fn len(&self) -> u32 {
        self.0.end.saturating_sub(self.0.start)
    }

    /// True when the band covers no row.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// The scissor `[x, y, width, height]` of the band over a target
    /// `size`, or `None` where it covers the whole target.
    pub(crate) fn scissor(&self, size: (u32, u32)) -> Option<[u32; 4]> {
        let end = self.0.end.min(size.1);
        (self.0.start > 0 || end < size.1).then(|| [0, self.0.start, size.0, end.saturating_sub(self.0.start)])
    }
}

/// The rows of a target one recording draws.
#[derive(Clone, Copy)]
pub(super) struct TargetBand<'a> {
    pub target: &'a Target,
    pub rows: &'a Rows,
}

#[cfg(test)]
mod tests {
    use super::Rows;

    #[test]
    fn only_a_band_short_of_the_whole_target_is_scissored() {
        assert_eq!(Rows::whole(48).scissor((64, 48)), None);
        assert_eq!(Rows(0..16).scissor((64, 48)), Some([0, 0, 64, 16]));
        assert_eq!(Rows(16..48).scissor((64, 48)), Some([0, 16, 64, 32]));
        assert!(Rows(0..16).is_first() && !Rows(16..48).is_first());
        assert_eq!(Rows(16..48).len(), 32);
    }
}
