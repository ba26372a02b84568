//! The editor's panels, each a file (the inspector, which has parts, a
//! folder), and `Panels`, the one struct that holds their own state — a
//! buffer, a zoom, a pinned texel —, which the editor draws through the dock
//! (`layout.rs`) and moves whole across a device loss (`recovery.rs`). What
//! the panels edit lives in the `Workbench`; what they ask the editor to do
//! they send as commands (`command.rs`).

pub(super) mod bloom_error;
pub(super) mod code_panel;
pub(super) mod debug_panel;
pub(super) mod highlight;
pub(super) mod inspector;
pub(super) mod live_check;
pub(super) mod log_panel;
pub(super) mod node_parameters;
pub(super) mod parameters;
pub(super) mod pass_list;
pub(super) mod shown_as;
pub(super) mod timings;
pub(super) mod viewport;
pub(super) mod viewport_keys;

use code_panel::CodePanel;
use debug_panel::DebugPanel;
use inspector::Inspector;
use pass_list::PassList;
use viewport::Viewport;

/// The panels' own state.
#[derive(Default)]
pub struct Panels {
    pub pass_list: PassList,
    pub viewport: Viewport,
    pub inspector: Inspector,
    /// The code panel, its unsaved buffer included.
    pub code: CodePanel,
    pub debug: DebugPanel,
}

impl Panels {
    /// The panels without what lives on the device (the inspector's pinned
    /// snapshot), to be carried to a new one.
    pub(crate) fn without_gpu_objects(self) -> Self {
        Self { inspector: self.inspector.without_gpu_objects(), ..self }
    }
}
