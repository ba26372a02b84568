//! The live tiles of a pass drawn on them (`live_tiles`), outlined over its
//! texture in the inspector: which 16×16 tiles its mask drew in the last
//! frame, as the census of the pass it reads found them. Switched on per
//! pass in its view menu; the map is read once per frame rendered.

use std::collections::{BTreeMap, BTreeSet};

use crate::app::workbench::Workbench;
use crate::graph::LiveTileMap;

/// The outline of a live tile.
const LIVE: egui::Color32 = egui::Color32::from_rgb(255, 200, 0);

/// Which passes show their live tiles, and each one's map with the frame it was read at.
#[derive(Default)]
pub struct TileOverlay {
    pub shown: BTreeSet<String>,
    maps: BTreeMap<String, (u64, Option<LiveTileMap>)>,
}

impl TileOverlay {
    /// The view menu's switch, for a pass the last frame drew on live tiles.
    pub fn controls(&mut self, ui: &mut egui::Ui, workbench: &Workbench, pass: &str) {
        let report = workbench.last_report.as_ref().and_then(|report| report.passes.iter().find(|p| p.name == pass));
        let Some([drawn, of]) = report.and_then(|report| report.tiles) else { return };
        let mut on = self.shown.contains(pass);
        if ui.checkbox(&mut on, format!("live tiles ({drawn} of {of})")).changed() {
            if on {
                self.shown.insert(pass.to_string());
            } else {
                self.shown.remove(pass);
            }
        }
    }

    /// Outlines `pass`'s live tiles over its image, drawn at `rect` showing
    /// the texture's `uv` part, where its overlay is on.
    pub fn paint(&mut self, ui: &egui::Ui, workbench: &Workbench, pass: &str, (rect, uv): (egui::Rect, egui::Rect)) {
        if !self.shown.contains(pass) {
            return;
        }
        let stale = self.maps.get(pass).is_none_or(|(generation, _)| *generation != workbench.generation);
        if stale {
            let map =
                workbench.renderer().and_then(|renderer| renderer.live_tiles(&workbench.gpu, pass).ok().flatten());
            self.maps.insert(pass.to_string(), (workbench.generation, map));
        }
        let Some((_, Some(map))) = self.maps.get(pass) else { return };
        let painter = ui.painter_at(rect);
        let (across, _) = map.tiles();
        let to_screen = |texel: (u32, u32)| {
            let u = texel.0 as f32 / map.size.0 as f32;
            let v = texel.1 as f32 / map.size.1 as f32;
            rect.min
                + egui::vec2((u - uv.min.x) / uv.width() * rect.width(), (v - uv.min.y) / uv.height() * rect.height())
        };
        let stroke = egui::Stroke::new(1.0, if map.drawn_whole { LIVE.gamma_multiply(0.5) } else { LIVE });
        for (index, _) in map.live.iter().enumerate().filter(|(_, live)| **live) {
            let (x, y) = (index as u32 % across, index as u32 / across);
            let min = to_screen((x * map.tile, y * map.tile));
            let max = to_screen((((x + 1) * map.tile).min(map.size.0), ((y + 1) * map.tile).min(map.size.1)));
            painter.rect_stroke(egui::Rect::from_min_max(min, max), 0.0, stroke, egui::StrokeKind::Inside);
        }
    }
}
