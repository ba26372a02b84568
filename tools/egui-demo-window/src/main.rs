//! egui's own demo (`egui_demo_lib`'s windows and side panel) in a real
//! eframe window of the editor's size, repainting every frame; a number of
//! UI frames after the first few are timed by shaderlab's frame probe and
//! written as `--frame-stats` JSON, so that the editor's idle frame can be
//! set beside the cost of painting a full egui UI on the same adapter.
//!
//! Run (under Xvfb here): `cargo run --release -p egui-demo-window -- OUT.json [FRAMES]`.

use std::path::PathBuf;
use std::time::Instant;

use shaderlab::app::{FrameProbe, FrameRecord, RecordingContext, WINDOW_SIZE, wgpu_configuration, write_frames};

/// UI frames let pass before recording: fonts and textures are uploaded first.
const WARM_UP: u64 = 10;

struct DemoWindow {
    demo: egui_demo_lib::DemoWindows,
    probe: FrameProbe,
    frames: Vec<FrameRecord>,
    wanted: usize,
    out: PathBuf,
    adapter: String,
    written: bool,
}

impl eframe::App for DemoWindow {
    fn ui(&mut self, ui: &mut egui::Ui, frame: &mut eframe::Frame) {
        let finished = self.probe.begin(Instant::now(), frame.info().cpu_usage);
        let ctx = ui.ctx().clone();
        if ctx.cumulative_frame_nr() > WARM_UP + 1
            && let Some(record) = finished
            && self.frames.len() < self.wanted
        {
            self.frames.push(record);
        }
        let started = Instant::now();
        self.demo.ui(ui);
        self.probe.add("demo", started);
        self.probe.end_update(0);
        ctx.request_repaint();
        if self.frames.len() >= self.wanted && !self.written {
            self.written = true;
            let about = RecordingContext {
                subject: "egui_demo_lib 0.37 demo".to_string(),
                adapter: self.adapter.clone(),
                scenario: "Idle".to_string(),
                tab: "-".to_string(),
                window: ctx.content_rect().size().into(),
            };
            if let Err(error) = write_frames(&self.out, &about, &self.frames, &[]) {
                eprintln!("error: {}: {error}", self.out.display());
                std::process::exit(1);
            }
            ctx.send_viewport_cmd(egui::ViewportCommand::Close);
        }
    }
}

fn main() -> Result<(), eframe::Error> {
    let mut args = std::env::args().skip(1);
    let Some(out) = args.next().map(PathBuf::from) else {
        eprintln!("usage: egui-demo-window OUT.json [FRAMES]");
        std::process::exit(2);
    };
    let wanted = args.next().and_then(|frames| frames.parse().ok()).unwrap_or(300);
    let options = eframe::NativeOptions {
        viewport: egui::ViewportBuilder::default().with_title("egui demo").with_inner_size(WINDOW_SIZE),
        renderer: eframe::Renderer::Wgpu,
        wgpu_options: wgpu_configuration(),
        ..Default::default()
    };
    eframe::run_native(
        "egui demo",
        options,
        Box::new(move |cc| {
            let adapter = cc.wgpu_render_state.as_ref().map_or_else(String::new, |state| state.adapter.get_info().name);
            Ok(Box::new(DemoWindow {
                demo: egui_demo_lib::DemoWindows::default(),
                probe: FrameProbe::default(),
                frames: Vec::new(),
                wanted,
                out,
                adapter,
                written: false,
            }))
        }),
    )
}
