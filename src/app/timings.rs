//! GPU time per pass over the recent frames that ran something, from
//! timestamp queries, as a plot; and the last frame's figures as numbers.

use std::collections::BTreeMap;

use super::workbench::Workbench;

pub fn ui(ui: &mut egui::Ui, workbench: &Workbench) {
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
