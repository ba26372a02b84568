//! `shaderlab debug` and `shaderlab reference`'s work: a preset rendered as
//! `render` would, the chosen filter pass's inputs captured from the GPU,
//! and its fragment interpreted (`crate::debug`) at one texel in f64 and
//! f32 beside the texel the GPU wrote there, or at every texel in f64
//! against the GPU's whole texture.

use std::path::Path;

use serde_json::{Value as Json, json};

use std::time::Instant;

use super::{Job, JobError, JobOptions};
use crate::debug::{
    BoundTexture, DebugError, Fault, PassInputs, PassProgram, PixelDebug, SceneGeometry, debug_filter_pixel,
    reference_pass,
};
use crate::gpu::{GpuContext, TextureData};
use crate::graph::{CapturedInput, GraphError, Renderer, capture_gbuffer};
use crate::preset::{SamplerFilter, SamplerWrap};
use crate::reference::{ErrorStats, Image64, compare};
use crate::scene::load_model;
use crate::shader::{ShaderSource, load_pass_shader, on_deep_stack};

/// One pixel of one pass, debugged.
#[derive(Clone, Debug)]
pub struct PixelReport {
    pub pass: String,
    pub pixel: (u32, u32),
    pub debug: PixelDebug,
    /// The texel the GPU wrote there, as the shader wrote it: on the site's
    /// canvas (`srgb_colour`) its 8-bit codes over 255, before they are
    /// decoded for readers.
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

/// What filter pass `pass` of a rendered `renderer` read, as the
/// interpreter takes it, and its shader's source (found from `base_dir`).
pub fn fragment_inputs(
    gpu: &GpuContext,
    renderer: &Renderer,
    pass: &str,
    base_dir: &Path,
) -> Result<(PassInputs, ShaderSource), JobError> {
    let capture = renderer.capture(gpu, pass)?;
    let source = load_pass_shader(
        (&capture.shader, capture.language),
        capture.vertex.as_deref(),
        capture.common.as_deref(),
        base_dir,
    )
    .map_err(|error| GraphError::Source { pass: pass.to_string(), error })?;
    let scene = match capture.scene {
        true => Some(SceneGeometry {
            background: capture.background,
            outlined: capture.shown.iter().flatten().map(|&shown| shown == 1).collect(),
            ..scene_geometry(gpu, renderer, base_dir, capture.size)?
        }),
        false => None,
    };
    let inputs = PassInputs {
        scene,
        compute: capture.compute,
        frame: bytemuck::bytes_of(&capture.frame).to_vec(),
        params: capture.params,
        textures: capture
            .inputs
            .into_iter()
            .map(|CapturedInput { data, sampler, levels, shape, depth }| BoundTexture {
                width: data.width,
                height: data.height / depth.max(1),
                depth,
                texels: data.texels,
                linear: sampler.filter != SamplerFilter::Nearest,
                repeat: sampler.wrap == SamplerWrap::Repeat,
                levels,
                mipmap: sampler.filter == SamplerFilter::Mipmap && levels > 1,
                shape,
            })
            .collect(),
        size: capture.size,
        canvas: capture.canvas,
    };
    Ok((inputs, source))
}

/// The preset's model as the scene passes drew it at `size`, and the
/// triangle covering each texel (the G-buffer the f64 references use).
fn scene_geometry(
    gpu: &GpuContext,
    renderer: &Renderer,
    base_dir: &Path,
    size: (u32, u32),
) -> Result<SceneGeometry, JobError> {
    let scene = &renderer.built().scene;
    let mesh = load_model(&scene.model, base_dir).map_err(GraphError::from)?;
    let gbuffer = capture_gbuffer(gpu, scene, &mesh, size)?;
    let coverage =
        (0..size.1).flat_map(|y| (0..size.0).map(move |x| (x, y))).map(|(x, y)| gbuffer.triangle_at(x, y)).collect();
    Ok(SceneGeometry {
        positions: mesh.positions.iter().map(|v| v.to_array()).collect(),
        normals: mesh.normals.iter().map(|v| v.to_array()).collect(),
        uvs: mesh.uvs.iter().map(|v| v.to_array()).collect(),
        indices: mesh.indices.clone(),
        coverage,
        ..SceneGeometry::default()
    })
}

/// A pass rendered, and what it read.
fn captured(
    gpu: &GpuContext,
    preset_path: &Path,
    options: &JobOptions,
    pass: &str,
) -> Result<(Renderer, PassInputs, ShaderSource), JobError> {
    let job = Job::prepare(preset_path, options)?;
    let mut request = job.request(options)?;
    request.outputs = vec![pass.to_string()];
    let mut renderer = job.build(gpu, &request, preset_path)?;
    super::render_frames(gpu, &mut renderer, options)?;
    let (inputs, source) = fragment_inputs(gpu, &renderer, pass, &job.base_dir)?;
    Ok((renderer, inputs, source))
}

/// A debugger's error as the job's, naming the pass.
pub fn debug_error(pass: &str) -> impl Fn(DebugError) -> JobError + '_ {
    move |error| JobError::Debug { pass: pass.to_string(), error: Box::new(error) }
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
    let (renderer, inputs, source) = captured(gpu, preset_path, options, pass)?;
    let (width, height) = inputs.size;
    if pixel.0 >= width || pixel.1 >= height {
        return Err(GraphError::pass(
            pass,
            format!("pixel {},{} is outside its {width}×{height} texels", pixel.0, pixel.1),
        )
        .into());
    }
    let debug = debug_filter_pixel(&source, &inputs, pixel).map_err(debug_error(pass))?;
    let mut gpu_texel = renderer.read(gpu, pass)?.texel(pixel.0, pixel.1);
    if inputs.canvas {
        for channel in &mut gpu_texel[..3] {
            *channel = (crate::srgb::linear_to_srgb(*channel) * 255.0).round() / 255.0;
        }
    }
    Ok(PixelReport { pass: pass.to_string(), pixel, debug, gpu: gpu_texel })
}

/// A filter pass against its exact evaluation.
#[derive(Clone, Debug)]
pub struct ReferenceReport {
    pub pass: String,
    pub size: (u32, u32),
    /// The GPU's texture against the f64 evaluation.
    pub stats: ErrorStats,
    /// The f64 evaluation, rounded to f32 for writing.
    pub reference: TextureData,
    /// Wall time of the evaluation.
    pub ms: f64,
    pub first_fault: Option<((u32, u32), Fault)>,
    pub discarded: usize,
    /// Texels evaluated by compiled code; the interpreter did the rest.
    pub compiled_texels: usize,
}

/// Renders the preset and evaluates filter pass `pass` exactly at every
/// texel from what it read, against what the GPU wrote.
pub fn reference_of_pass(
    gpu: &GpuContext,
    preset_path: &Path,
    options: &JobOptions,
    pass: &str,
) -> Result<ReferenceReport, JobError> {
    let (renderer, inputs, source) = captured(gpu, preset_path, options, pass)?;
    let started = Instant::now();
    // On a deep stack: the interpreter walks the shader's nesting as naga does.
    let evaluated = on_deep_stack(|| reference_pass(&PassProgram::new(&source, &inputs)?))
        .unwrap_or_else(|reason| Err(DebugError::Pass(format!("evaluating the pass failed: {reason}"))))
        .map_err(debug_error(pass))?;
    let ms = started.elapsed().as_secs_f64() * 1e3;
    let measured = Image64::from(&renderer.read(gpu, pass)?);
    let stats = compare(&measured, &evaluated.image, |_, _| true);
    let image = &evaluated.image;
    let reference = TextureData {
        width: image.width,
        height: image.height,
        texels: image.texels.iter().map(|texel| texel.map(|value| value as f32)).collect(),
    };
    Ok(ReferenceReport {
        pass: pass.to_string(),
        size: inputs.size,
        stats,
        reference,
        ms,
        first_fault: evaluated.first_fault,
        discarded: evaluated.discarded,
        compiled_texels: evaluated.compiled,
    })
}
