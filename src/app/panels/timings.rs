//! Where the UI frames go (the frame probe's medians: the editor's update
//! by part, egui's work, the drawing), and GPU time per pass over the recent
//! frames that ran something, from timestamp queries, as a plot; and the
//! last frame's figures as numbers.

use std::collections::BTreeMap;

use crate::app::frame_probe::FrameProbe;
use crate::app::workbench::Workbench;

pub fn ui(ui: &mut egui::Ui, workbench: &Workbench, probe: &FrameProbe) {
    if let Some(medians) = probe.medians() {
        ui.label(format!(
            "UI frame: {:.1} ms median over the last {} (the editor's update {:.1} ms)",
            medians.total_ms, medians.frames, medians.update_ms
        ));
        let parts: Vec<String> =
            medians.parts.iter().filter(|(_, ms)| *ms >= 0.05).map(|(name, ms)| format!("{name} {ms:.1}")).collect();
        ui.label(parts.join(" · ")).on_hover_text(
            "medians, ms: the update's parts (passes: recording and waiting for this frame's share of them); \
             egui: its work after the update (tessellation, encoding); drawing: presenting the window",
        );
        ui.separator();
    }
    if let Some(report) = &workbench.last_report {
        let total: f64 = report.passes.iter().filter_map(|p| p.ms).sum();
        ui.label(format!("last frame: {total:.2} ms of GPU time, {:.2} ms wall", report.wall_ms));
    } else {
        ui.label("no frame yet");
    }
    let mut series: BTreeMap<&str, Vec<[f64; 2]>> = BTreeMap::new();
    for (frame, passes) in workbench.timings.iter().enumerate() {
        for (name, ms) in passes {
            series.entry(name.as_str()).or_default().push([frame as f64, *ms]);
        }
    }
    egui_plot::Plot::new("timings")
        .legend(egui_plot::Legend::default())
        .x_axis_label("frame")
        .y_axis_label("GPU ms")
        .show(ui, |plot| {
            for (name, points) in series {
                plot.line(egui_plot::Line::new(name, points));
            }
        });
}
