//! `shaderlab debug`'s work: a preset rendered as `render` would, the chosen
//! filter pass's inputs captured from the GPU, its fragment at one texel
//! interpreted in f64 and f32 (`crate::debug`), and the texel the GPU wrote
//! there beside it.

use std::path::Path;

use serde_json::{Value as Json, json};

use super::{Job, JobError, JobOptions};
use crate::debug::{BoundTexture, DebugError, FragmentInputs, PixelDebug, debug_filter_pixel};
use crate::gpu::GpuContext;
use crate::graph::GraphError;
use crate::shader::load_shader;

/// One pixel of one pass, debugged.
#[derive(Clone, Debug)]
pub struct PixelReport {
    pub pass: String,
    pub pixel: (u32, u32),
    pub debug: PixelDebug,
    /// The texel the GPU wrote there.
    pub gpu: [f32; 4],
}

impl PixelReport {
    /// The report as `debug --json` prints it.
    pub fn json(&self) -> Json {
        let trace: Vec<Json> = self
            .debug
            .trace
            .iter()
            .map(|entry| {
                json!({
                    "file": entry.at.file,
                    "line": entry.at.line,
                    "column": entry.at.column,
                    "name": entry.name,
                    "f32": entry.value.json(false),
                    "f64": entry.value.json(true),
                })
            })
            .collect();
        let result = match &self.debug.result {
            Some(value) => json!({ "f32": value.json(false), "f64": value.json(true) }),
            None => json!({ "discarded": true }),
        };
        let fault = self.debug.fault.as_ref().map(|fault| {
            json!({
                "file": fault.at.file,
                "line": fault.at.line,
                "column": fault.at.column,
                "kind": fault.kind,
                "message": fault.message,
            })
        });
        json!({
            "pass": self.pass,
            "pixel": [self.pixel.0, self.pixel.1],
            "trace": trace,
            "result": result,
            "gpu": self.gpu.map(|v| if v.is_finite() { json!(v) } else { json!(v.to_string()) }),
            "first_fault": fault,
        })
    }
}

/// Renders the preset at `preset_path` with `options`, then evaluates
/// filter pass `pass` at texel `pixel` (y down) on the CPU from what it read.
pub fn debug_pixel(
    gpu: &GpuContext,
    preset_path: &Path,
    options: &JobOptions,
    pass: &str,
    pixel: (u32, u32),
) -> Result<PixelReport, JobError> {
    let job = Job::prepare(preset_path, options)?;
    let mut request = job.request(options)?;
    request.outputs = vec![pass.to_string()];
    let mut renderer = job.build(gpu, &request, preset_path)?;
    renderer.render(gpu)?;
    let capture = renderer.capture(gpu, pass)?;
    let (width, height) = capture.size;
    if pixel.0 >= width || pixel.1 >= height {
        return Err(GraphError::pass(
            pass,
            format!("pixel {},{} is outside its {width}×{height} texels", pixel.0, pixel.1),
        )
        .into());
    }
    let source = load_shader(&capture.shader, &job.base_dir)
        .map_err(|error| GraphError::Source { pass: pass.to_string(), error })?;
    let inputs = FragmentInputs {
        frame: bytemuck::bytes_of(&capture.frame).to_vec(),
        params: capture.params,
        textures: capture
            .inputs
            .into_iter()
            .map(|(data, linear)| BoundTexture { width: data.width, height: data.height, texels: data.texels, linear })
            .collect(),
        size: capture.size,
    };
    let debug = debug_filter_pixel(&source, &inputs, pixel)
        .map_err(|error: DebugError| JobError::Debug { pass: pass.to_string(), error: Box::new(error) })?;
    let gpu_texel = renderer.read(gpu, pass)?.texel(pixel.0, pixel.1);
    Ok(PixelReport { pass: pass.to_string(), pixel, debug, gpu: gpu_texel })
}
