//! A bloom node's error on the picture on screen, on request: the exact
//! Gaussians of the node's input (the f64 target `shaderlab bench` measures
//! every method against) are made on a thread while the UI goes on, and the
//! bloom term the node added — its output less its input — is compared with
//! them, beside the method's bound. So a user sees whether their own scene
//! is within it, not only the benchmark's pictures.

use std::sync::{Arc, Mutex, PoisonError};
use std::time::Duration;

use crate::app::workbench::Workbench;
use crate::effect::BloomSettings;
use crate::effect::{BloomTarget, bloom_term_error};
use crate::preset::PassFormat;
use crate::reference::Image64;

/// Where one node's measure stands.
#[derive(Clone, Debug)]
enum Measure {
    Running,
    /// Made on the pictures of generation `generation`.
    Done {
        generation: u64,
        rel_rms: f64,
        bound: Option<f64>,
        /// The node's texture format: the bounds are for rgba32float, and
        /// half floats round each pass by up to 2⁻¹¹ of its values.
        format: PassFormat,
    },
    Failed(String),
}

/// The node's measure, shared with the thread making it; kept in egui's
/// memory under the node's name, so it lives as long as the panel does.
type Shared = Arc<Mutex<Option<Measure>>>;

fn shared(ui: &egui::Ui, node: &str) -> Shared {
    ui.data_mut(|data| data.get_temp_mut_or_default::<Shared>(egui::Id::unique(("bloom error", node))).clone())
}

/// The row under a bloom node's parameters: a button that measures, and what was measured.
pub(crate) fn bloom_error_ui(ui: &mut egui::Ui, workbench: &mut Workbench, node: &str, settings: &BloomSettings) {
    let measure = shared(ui, node);
    let current = measure.lock().unwrap_or_else(PoisonError::into_inner).clone();
    ui.horizontal(|ui| {
        let running = matches!(current, Some(Measure::Running));
        let button = ui
            .add_enabled(!running, egui::Button::new("Measure on this picture"))
            .on_hover_text("The node's bloom term against the exact Gaussians of its input, computed in f64 (a few seconds at 720p)");
        if button.clicked() {
            start(workbench, node, settings, &measure);
        }
        match &current {
            None => {}
            Some(Measure::Running) => {
                ui.spinner();
                ui.label("computing the exact Gaussians…");
                ui.ctx().request_repaint_after(Duration::from_millis(100));
            }
            Some(Measure::Done { generation, rel_rms, bound, format }) => {
                let verdict = match bound {
                    Some(bound) if *rel_rms <= *bound => format!("within its bound of {:.1} %", 100.0 * bound),
                    Some(bound) => format!("above its bound of {:.1} %", 100.0 * bound),
                    None => "no bound: the seed's box is not a Gaussian".to_string(),
                };
                let stale = if *generation == workbench.generation { "" } else { " (of an earlier picture)" };
                let rounded = match format {
                    PassFormat::Rgba32Float => String::new(),
                    other => format!(
                        " (its passes {other:?}, which round; the bounds are for Rgba32Float: set format on the node to measure the method alone)"
                    ),
                };
                ui.label(format!("{:.2} % off on this picture, {verdict}{rounded}{stale}", 100.0 * rel_rms))
                    .on_hover_text("relative RMS of the bloom term (output − input) against the exact Gaussians of the input");
            }
            Some(Measure::Failed(message)) => {
                ui.colored_label(ui.visuals().error_fg_color, message);
            }
        }
    });
}

/// Reads the node's input and output as they are on screen and starts the
/// target's computation on a thread.
fn start(workbench: &mut Workbench, node: &str, settings: &BloomSettings, measure: &Shared) {
    let generation = workbench.generation;
    let input = workbench.preset().pass(node).and_then(|pass| pass.inputs.first()).cloned();
    let original = input.as_deref().and_then(|input| workbench.texture_data(input).cloned());
    let output = workbench.texture_data(node).cloned();
    let format = workbench.preset().pass(node).map(|pass| pass.format).unwrap_or_default();
    let set = |state: Measure| *measure.lock().unwrap_or_else(PoisonError::into_inner) = Some(state);
    match (original, output) {
        (Some(original), Some(output)) if (original.width, original.height) == (output.width, output.height) => {
            set(Measure::Running);
            let (settings, measure) = (settings.clone(), Arc::clone(measure));
            std::thread::spawn(move || {
                let target = BloomTarget::new(&Image64::from(&original), &settings);
                let rel_rms = bloom_term_error(&original, &output, &target.bloom).rel_rms;
                let done = Measure::Done { generation, rel_rms, bound: settings.method.bound(), format };
                *measure.lock().unwrap_or_else(PoisonError::into_inner) = Some(done);
            });
        }
        (Some(_), Some(_)) => set(Measure::Failed("the node's input has another size than its output".to_string())),
        _ => set(Measure::Failed("the node and its input have no picture yet".to_string())),
    }
}
