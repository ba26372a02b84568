//! The editor's docked layout (egui_dock): which panels exist and where they
//! start; the user's arrangement is saved with eframe's persistence.

use std::time::Instant;

use egui_dock::{DockState, NodeIndex};

use super::frame_probe::FrameProbe;
use super::panels::Panels;
use super::views::{TextureCanvas, Views};
use super::workbench::Workbench;

/// The panels.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, serde::Serialize, serde::Deserialize)]
pub enum Tab {
    Passes,
    Viewport,
    Inspector,
    Parameters,
    Log,
    Timings,
    Code,
    Debug,
}

impl Tab {
    /// The tab's name as a part of the frame probe's frame.
    pub fn part_name(self) -> &'static str {
        match self {
            Tab::Passes => "passes panel",
            Tab::Viewport => "viewport",
            Tab::Inspector => "inspector",
            Tab::Parameters => "parameters",
            Tab::Log => "log",
            Tab::Timings => "timings",
            Tab::Code => "code",
            Tab::Debug => "debug",
        }
    }
}

/// Passes and parameters on the left, viewport, inspector, code and debug in
/// the middle, log and timings below.
pub(crate) fn default_layout() -> DockState<Tab> {
    let mut state = DockState::new(vec![Tab::Viewport, Tab::Inspector, Tab::Code, Tab::Debug]);
    let surface = state.main_surface_mut();
    let [centre, left] = surface.split_left(NodeIndex::root(), 0.3, vec![Tab::Passes]);
    surface.split_below(left, 0.45, vec![Tab::Parameters]);
    surface.split_below(centre, 0.75, vec![Tab::Log, Tab::Timings]);
    state
}

/// A layout saved before a panel existed gets it beside the viewport.
pub(crate) fn with_every_tab(mut state: DockState<Tab>) -> DockState<Tab> {
    for tab in [Tab::Code, Tab::Debug] {
        if state.find_tab(&tab).is_none() {
            match state.find_tab(&Tab::Viewport) {
                Some(path) => {
                    state.set_focused_node_and_surface(path.node_path());
                    state.push_to_focused_leaf(tab);
                }
                None => state.push_to_first_leaf(tab),
            }
        }
    }
    state
}

/// Everything a panel may touch while it draws.
pub(crate) struct DockedPanels<'a> {
    pub workbench: &'a mut Workbench,
    pub views: &'a mut Views,
    pub render_state: &'a egui_wgpu::RenderState,
    pub panels: &'a mut Panels,
    /// Each panel's drawing is timed as a part of the frame.
    pub probe: &'a mut FrameProbe,
}

impl egui_dock::TabViewer for DockedPanels<'_> {
    type Tab = Tab;

    fn id(&mut self, tab: &mut Tab) -> egui::Id {
        egui::Id::unique(*tab)
    }

    fn title(&mut self, tab: &mut Tab) -> egui::WidgetText {
        format!("{tab:?}").into()
    }

    fn ui(&mut self, ui: &mut egui::Ui, tab: &mut Tab) {
        let started = Instant::now();
        match tab {
            Tab::Passes => self.panels.pass_list.ui(ui, self.workbench),
            Tab::Viewport | Tab::Inspector => {
                let canvas =
                    TextureCanvas { workbench: self.workbench, views: self.views, render_state: self.render_state };
                if *tab == Tab::Viewport {
                    self.panels.viewport.ui(ui, canvas)
                } else {
                    self.panels.inspector.ui(ui, canvas)
                }
            }
            Tab::Parameters => super::panels::parameters::ui(ui, self.workbench),
            Tab::Log => super::panels::log_panel::ui(ui, self.workbench),
            Tab::Timings => super::panels::timings::ui(ui, self.workbench, self.probe),
            Tab::Code => self.panels.code.ui(ui, self.workbench),
            Tab::Debug => self.panels.debug.ui(ui, self.workbench),
        }
        self.probe.add(tab.part_name(), started);
    }

    fn is_closeable(&self, _tab: &Tab) -> bool {
        false
    }
}
