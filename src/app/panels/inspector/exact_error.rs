//! A pass's error against exact arithmetic, on request, in the inspector:
//! the interpreter evaluates the pass in f64 on a thread (the UI does not
//! wait), at every texel of a small pass and on an even grid of
//! about `MAX_TEXELS` texels of a large one, and the GPU's texels there are
//! compared with it (max abs, rel RMS, PSNR, as `shaderlab reference` gives
//! them for the whole pass).

use std::thread::JoinHandle;

use crate::app::workbench::Workbench;
use crate::debug::{PassProgram, reference_texels};
use crate::job::fragment_inputs;
use crate::reference::{ErrorStats, Image64, compare};
use crate::shader::on_deep_stack;

/// The most texels evaluated for one measure: a few seconds on this machine.
const MAX_TEXELS: u32 = 4096;

/// A measure being made or made.
enum State {
    Running { pass: String, texels: Vec<(u32, u32)>, worker: JoinHandle<Result<Vec<[f64; 4]>, String>> },
    Done { pass: String, texels: usize, stride: u32, stats: ErrorStats },
    Failed { pass: String, message: String },
}

/// The measure's own state.
#[derive(Default)]
pub struct ExactError {
    state: Option<State>,
}

/// Every `stride`-th texel of a `width`×`height` pass, at the centre of its cell.
fn grid((width, height): (u32, u32)) -> (u32, Vec<(u32, u32)>) {
    let stride = ((f64::from(width) * f64::from(height) / f64::from(MAX_TEXELS)).sqrt().ceil() as u32).max(1);
    let texels = (0..height.div_ceil(stride))
        .flat_map(|row| (0..width.div_ceil(stride)).map(move |column| (column, row)))
        .map(|(column, row)| {
            ((column * stride + stride / 2).min(width - 1), (row * stride + stride / 2).min(height - 1))
        })
        .collect();
    (stride, texels)
}

impl ExactError {
    /// Starts measuring `pass` as it last rendered.
    pub fn start(&mut self, workbench: &Workbench, pass: &str) {
        let prepared = workbench.renderer().ok_or_else(|| "nothing is built".to_string()).and_then(|renderer| {
            fragment_inputs(&workbench.gpu, renderer, pass, &workbench.base_dir).map_err(|error| error.to_string())
        });
        self.state = Some(match prepared {
            Ok((inputs, source)) => {
                let (_, texels) = grid(inputs.size);
                let chosen = texels.clone();
                let worker = std::thread::spawn(move || {
                    // On a deep stack: the interpreter walks the shader's nesting as naga does.
                    on_deep_stack(|| {
                        let program = PassProgram::new(&source, &inputs).map_err(|error| error.to_string())?;
                        reference_texels(&program, &chosen).map_err(|error| error.to_string())
                    })
                    .unwrap_or_else(Err)
                });
                State::Running { pass: pass.to_string(), texels, worker }
            }
            Err(message) => State::Failed { pass: pass.to_string(), message },
        });
    }

    /// Takes a finished evaluation and compares it with the GPU's texels.
    fn poll(&mut self, workbench: &mut Workbench) {
        let finished = matches!(&self.state, Some(State::Running { worker, .. }) if worker.is_finished());
        if !finished {
            return;
        }
        let Some(State::Running { pass, texels, worker }) = self.state.take() else { return };
        let evaluated = worker.join().unwrap_or_else(|_| Err("the evaluation panicked".to_string()));
        self.state = Some(match (evaluated, workbench.texture_data(&pass)) {
            (Ok(exact), Some(data)) => {
                let count = texels.len() as u32;
                let gpu = Image64 {
                    width: count,
                    height: 1,
                    texels: texels.iter().map(|&(x, y)| data.texel(x, y).map(f64::from)).collect(),
                };
                let stats = compare(&gpu, &Image64 { width: count, height: 1, texels: exact }, |_, _| true);
                let (stride, _) = grid((data.width, data.height));
                State::Done { pass, texels: texels.len(), stride, stats }
            }
            (Ok(_), None) => State::Failed { pass, message: "its texture is gone".to_string() },
            (Err(message), _) => State::Failed { pass, message },
        });
    }

    pub fn ui(&mut self, ui: &mut egui::Ui, workbench: &mut Workbench) {
        self.poll(workbench);
        let selected = workbench.selected.clone().unwrap_or_else(|| workbench.preset().output.clone());
        ui.horizontal_wrapped(|ui| {
            let running = matches!(self.state, Some(State::Running { .. }));
            if ui
                .add_enabled(!running, egui::Button::new(format!("Measure {selected} against exact arithmetic")))
                .clicked()
            {
                self.start(workbench, &selected);
            }
            match &self.state {
                Some(State::Running { pass, texels, .. }) => {
                    ui.spinner();
                    ui.label(format!("evaluating {pass} at {} texels…", texels.len()));
                    ui.ctx().request_repaint_after(std::time::Duration::from_millis(100));
                }
                Some(State::Done { pass, texels, stride, stats }) => {
                    let sampled = if *stride > 1 {
                        format!("every {stride}th texel, {texels}")
                    } else {
                        format!("all {texels} texels")
                    };
                    ui.label(format!(
                        "{pass} ({sampled}): max abs {:.3e}, rel RMS {:.3e}, PSNR {:.1} dB",
                        stats.max_abs, stats.rel_rms, stats.psnr
                    ));
                }
                Some(State::Failed { pass, message }) => {
                    ui.colored_label(egui::Color32::from_rgb(230, 70, 60), format!("{pass}: {message}"));
                }
                None => {}
            }
        });
    }

    /// The figures of the last finished measure.
    pub fn stats(&self) -> Option<&ErrorStats> {
        match &self.state {
            Some(State::Done { stats, .. }) => Some(stats),
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_large_pass_is_measured_on_an_even_grid() {
        let (stride, texels) = grid((64, 48));
        assert_eq!((stride, texels.len()), (1, 64 * 48));
        let (stride, texels) = grid((1920, 1080));
        assert!(texels.len() as u32 <= MAX_TEXELS && texels.len() > 3000, "{}", texels.len());
        assert!(texels.iter().all(|&(x, y)| x < 1920 && y < 1080));
        assert_eq!(stride, 23);
    }
}
