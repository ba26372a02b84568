//! Debug this pixel: an interpreter of naga's IR that runs a filter pass's
//! `fs_main` on the CPU at one pixel, from the inputs the GPU had (its
//! `Frame` and `Params` bytes, its input textures read back), twice at once:
//! in exact arithmetic (f64, the reference) and as the GPU computes it (f32).
//! It returns the path taken as a trace of named values (arguments, `let`s,
//! each store to a `var`, call results) with their lines, the colour both
//! ways, and the first fault: a NaN or ∞, a division by zero, a built-in
//! called outside its domain. Control flow follows the f32 evaluation, the
//! path the GPU takes. What it does not interpret it refuses, naming the
//! construct and its place: never a wrong answer.

mod compiled;
mod expressions;
mod machine;
mod math;
mod memory;
#[cfg(test)]
mod naga_inputs;
mod operators;
mod scene;
mod texture;
mod uniforms;
mod value;
mod whole_pass;
mod workgroup;

pub use machine::BoundTexture;
pub use scene::SceneGeometry;
pub use value::{Lanes, Num, Scalar, Value};
pub use whole_pass::{PassReference, reference_pass, reference_texels};

use std::borrow::Cow;

use crate::shader::{ComposedShader, Diagnostic, ShaderSource, on_deep_stack, validate};
use machine::Machine;
use uniforms::decode;

/// A place in the author's files.
#[derive(Clone, Debug, Default, PartialEq, Eq, serde::Serialize)]
pub struct Location {
    pub file: String,
    pub line: u32,
    pub column: u32,
}

/// One named value on the path taken.
#[derive(Clone, Debug, PartialEq)]
pub struct TraceEntry {
    pub at: Location,
    pub name: String,
    pub value: Value,
}

/// The first thing that went wrong in the evaluation.
#[derive(Clone, Debug, PartialEq)]
pub struct Fault {
    pub at: Location,
    /// `nan`, `infinity`, `division by zero`, `domain`, `index out of bounds`, `texture load out of bounds`.
    pub kind: &'static str,
    pub message: String,
}

/// Why a pixel could not be evaluated.
#[derive(Clone, Debug, thiserror::Error)]
pub enum DebugError {
    #[error("not supported by the debugger: {what} at {}:{}:{}", at.file, at.line, at.column)]
    Unsupported { what: String, at: Location },
    #[error("the evaluation ran two million statements without ending (an endless loop?), at {}:{}:{}", at.file, at.line, at.column)]
    TooLong { at: Location },
    #[error("the fragment was discarded")]
    Discarded,
    #[error("{}", .0.render())]
    Shader(Diagnostic),
    #[error("not supported by the debugger: {0}")]
    Pass(String),
    /// An invocation of a compute workgroup waits at a barrier that another,
    /// which failed, never reaches: the failure to report is that other's.
    #[error("not supported by the debugger: another invocation of the workgroup failed before a barrier")]
    BarrierBroken,
}

impl From<Diagnostic> for DebugError {
    fn from(diagnostic: Diagnostic) -> Self {
        DebugError::Shader(diagnostic)
    }
}

/// What a filter or compute pass read on the GPU.
#[derive(Clone, Debug)]
pub struct PassInputs {
    /// A compute pass (`cs_main`, writing `@group(3)`'s storage texture),
    /// else a filter (`fs_main`).
    pub compute: bool,
    /// The `Frame` uniform's bytes (`@group(0) @binding(0)`).
    pub frame: Vec<u8>,
    /// The `Params` uniform's bytes (`@group(1) @binding(0)`), empty where it has none.
    pub params: Vec<u8>,
    /// The inputs in binding order (`@group(2)`, a texture and its sampler each).
    pub textures: Vec<BoundTexture>,
    /// The pass's own size in texels.
    pub size: (u32, u32),
    /// For a scene pass, the mesh it drew and which triangle covers each texel.
    pub scene: Option<SceneGeometry>,
    /// The pass's texture is the site's canvas (`srgb_colour`): the colour
    /// written is stored as each channel's nearest 8-bit sRGB code and read
    /// decoded, so a whole pass's reference is the colour so stored.
    pub canvas: bool,
}

/// One pixel evaluated.
#[derive(Clone, Debug, PartialEq)]
pub struct PixelDebug {
    pub trace: Vec<TraceEntry>,
    /// The colour `fs_main` returned, or a compute pass stored at the texel;
    /// `None` where the fragment was discarded or nothing was stored there.
    pub result: Option<Value>,
    pub fault: Option<Fault>,
}

/// A filter or compute shader ready to run at any texel: composed,
/// validated, its override constants at their defaults, its globals bound
/// to `inputs`.
pub struct PassProgram<'a> {
    composed: ComposedShader,
    module: naga::Module,
    globals: Vec<Option<Value>>,
    literals: std::collections::HashMap<Option<(usize, usize)>, f64>,
    pub(crate) inputs: &'a PassInputs,
    /// A filter's entry point compiled for the whole-pass reference, or why not.
    compiled: Result<compiled::Compiled, String>,
}

impl<'a> PassProgram<'a> {
    fn stage(inputs: &PassInputs) -> (naga::ShaderStage, &'static str) {
        if inputs.compute { (naga::ShaderStage::Compute, "cs_main") } else { (naga::ShaderStage::Fragment, "fs_main") }
    }

    pub fn new(source: &ShaderSource, inputs: &'a PassInputs) -> Result<Self, DebugError> {
        let composed = ComposedShader::compose(source)?;
        let (module, info) = validate(&composed)?;
        let stage = Self::stage(inputs);
        let (module, info) =
            naga::back::pipeline_constants::process_overrides(&module, &info, None, &Default::default())
                .map_err(|error| DebugError::Pass(format!("the shader's override constants: {error}")))?;
        let (module, info): (naga::Module, _) = (Cow::into_owned(module), Cow::into_owned(info));
        entry_point(&module, stage)?;
        let globals = bind_globals(&module, inputs);
        let literals = machine::written_literals(&module, &composed.text);
        let mut program =
            Self { composed, module, globals, literals, inputs, compiled: Err("not compiled yet".into()) };
        program.compiled = program.compile(&info);
        Ok(program)
    }

    /// The entry point compiled (`compiled`), or why it is left to the interpreter.
    fn compile(&self, info: &naga::valid::ModuleInfo) -> Result<compiled::Compiled, String> {
        if self.inputs.scene.is_some() || self.shares_workgroup_memory() {
            return Err("a scene pass, or a compute pass sharing workgroup memory".into());
        }
        let (stage, name) = Self::stage(self.inputs);
        let entry = self.module.entry_points.iter().position(|entry| entry.name == name && entry.stage == stage);
        compiled::compile_entry(&self.machine(false), info, entry.ok_or("no entry point")?)
    }

    /// Whether the whole-pass reference runs compiled code, or why it does not.
    pub fn compiled(&self) -> Result<(), &str> {
        self.compiled.as_ref().map(|_| ()).map_err(String::as_str)
    }

    /// A runner of the compiled code for one thread, where there is compiled code.
    fn runner(&self) -> Option<compiled::Runner<'_>> {
        self.compiled.as_ref().ok().map(|code| compiled::Runner::new(code, self.machine(false)))
    }

    /// The compiled code run at texel `pixel`.
    fn run_compiled(&self, runner: &mut compiled::Runner, pixel: (u32, u32)) -> compiled::Outcome {
        let entry = &self.module.entry_points[runner.entry()];
        match entry_arguments(runner.machine(), entry, self.inputs.size, pixel, Default::default()) {
            Ok(arguments) => runner.run(pixel, &arguments),
            Err(_) => compiled::Outcome::Retry,
        }
    }

    /// Runs the entry point at texel `pixel` (y down): a filter's fragment
    /// there, or the compute invocation whose global id it is (its result
    /// is what it stores at that texel); `trace` records the named values.
    pub fn run(&self, pixel: (u32, u32), trace: bool) -> Result<PixelDebug, DebugError> {
        if self.shares_workgroup_memory() {
            return self.run_in_workgroup(pixel, trace);
        }
        // Where a scene pass's outline shows, its colour is `fs_outline`'s.
        let outlined = self.inputs.scene.as_ref().is_some_and(|geometry| {
            geometry.outlined.get((pixel.1 * self.inputs.size.0 + pixel.0) as usize) == Some(&true)
        });
        let stage = if outlined { (naga::ShaderStage::Fragment, "fs_outline") } else { Self::stage(self.inputs) };
        let entry = entry_point(&self.module, stage)?;
        let span = entry.function.body.span_iter().next().map(|(_, span)| *span).unwrap_or_default();
        let mut machine = self.machine(trace);
        let arguments = match &self.inputs.scene {
            Some(_) if outlined && entry.function.arguments.is_empty() => Vec::new(),
            Some(_) if outlined => return Err(machine.unsupported("fs_outline with inputs", span)),
            Some(geometry) => self.interpolated_arguments(entry, geometry, pixel, span)?,
            None => entry_arguments(&machine, entry, self.inputs.size, pixel, span)?,
        };
        let returned = match machine.call(&entry.function, arguments, span) {
            Ok(value) => Some(value),
            Err(DebugError::Discarded) => None,
            Err(error) => return Err(error),
        };
        let result = if self.inputs.compute {
            let at = (i64::from(pixel.0), i64::from(pixel.1));
            machine.stores.iter().rev().find(|(texel, _)| *texel == at).map(|(_, value)| value.clone())
        } else {
            returned
        };
        Ok(PixelDebug { trace: machine.trace, result, fault: machine.fault })
    }
}

impl PassProgram<'_> {
    /// `run` for a compute shader whose invocations share workgroup memory:
    /// the invocation at `pixel` run with the rest of its workgroup, its
    /// result what any of them stored at that texel (its own store first).
    fn run_in_workgroup(&self, pixel: (u32, u32), trace: bool) -> Result<PixelDebug, DebugError> {
        let (width, height) = self.workgroup_size()?;
        let invocations = self.run_workgroup((pixel.0 / width, pixel.1 / height), trace.then_some(pixel))?;
        let at = (i64::from(pixel.0), i64::from(pixel.1));
        let stored_at = |invocation: &workgroup::Invocation| {
            invocation.stores.iter().rev().find(|(texel, _)| *texel == at).map(|(_, value)| value.clone())
        };
        let own = invocations.iter().find(|invocation| invocation.global == pixel);
        let result = own.and_then(stored_at).or_else(|| invocations.iter().find_map(stored_at));
        let (trace, fault) = match invocations.into_iter().find(|invocation| invocation.global == pixel) {
            Some(invocation) => (invocation.trace, invocation.fault),
            None => (Vec::new(), None),
        };
        Ok(PixelDebug { trace, result, fault })
    }

    /// A fresh interpreter over the program, `trace` recording named values.
    fn machine(&self, trace: bool) -> Machine<'_> {
        Machine::new(&self.module, &self.composed, &self.globals, &self.inputs.textures, &self.literals, trace)
    }

    /// A scene pass's `fs_main` arguments at `pixel`: `vs_main` run at the
    /// covering triangle's vertices, its outputs interpolated there.
    fn interpolated_arguments(
        &self,
        fragment: &naga::EntryPoint,
        geometry: &SceneGeometry,
        (x, y): (u32, u32),
        span: naga::Span,
    ) -> Result<Vec<Value>, DebugError> {
        let (width, _) = self.inputs.size;
        let Some(Some((triangle, barycentric))) = geometry.coverage.get((y * width + x) as usize).copied() else {
            return Err(DebugError::Pass(format!("no triangle covers texel {x},{y}: it holds the background colour")));
        };
        let vertex = entry_point(&self.module, (naga::ShaderStage::Vertex, "vs_main"))?;
        let mut outputs = Vec::with_capacity(3);
        for corner in 0..3 {
            // Each vertex an invocation of its own, with its own private variables.
            let mut machine = self.machine(false);
            let index = geometry.indices.get(3 * triangle + corner).copied().unwrap_or_default() as usize;
            let arguments = scene::vertex_arguments(&machine, vertex, geometry, index, span)?;
            outputs.push(machine.call(&vertex.function, arguments, span)?);
        }
        let outputs: [Value; 3] = outputs.try_into().map_err(|_| DebugError::Pass("three vertices".into()))?;
        let interpolated = scene::interpolate(&outputs, barycentric);
        scene::fragment_arguments(&self.module, vertex, interpolated, fragment).ok_or_else(|| {
            self.machine(false).unsupported("fs_main inputs that are not all outputs of vs_main (by location)", span)
        })
    }
}

/// Runs shader `source`'s entry point at texel `pixel` (y down) of a pass
/// of `inputs.size`, with its trace.
pub fn debug_filter_pixel(
    source: &ShaderSource,
    inputs: &PassInputs,
    pixel: (u32, u32),
) -> Result<PixelDebug, DebugError> {
    // On a deep stack: the interpreter walks the shader's nesting as naga does.
    on_deep_stack(|| PassProgram::new(source, inputs)?.run(pixel, true))
        .unwrap_or_else(|reason| Err(DebugError::Pass(format!("evaluating the pixel failed: {reason}"))))
}

/// The entry point `name` of `stage`, or why the shader has none.
fn entry_point<'m>(
    module: &'m naga::Module,
    (stage, name): (naga::ShaderStage, &str),
) -> Result<&'m naga::EntryPoint, DebugError> {
    module.entry_points.iter().find(|entry| entry.name == name && entry.stage == stage).ok_or_else(|| {
        DebugError::Pass(format!("the shader has no @{} fn {name}", format!("{stage:?}").to_lowercase()))
    })
}

/// Each bound global's value: the uniforms decoded from their bytes, the
/// textures and samplers by their place among the inputs.
fn bind_globals(module: &naga::Module, inputs: &PassInputs) -> Vec<Option<Value>> {
    module
        .global_variables
        .iter()
        .map(|(_, global)| {
            let binding = global.binding.as_ref()?;
            match (binding.group, binding.binding) {
                (0, 0) => decode(module, global.ty, &inputs.frame, 0),
                (1, 0) => decode(module, global.ty, &inputs.params, 0),
                (2, slot) if slot % 2 == 0 => Some(Value::Texture(slot as usize / 2)),
                (2, slot) => Some(Value::Sampler(slot as usize / 2)),
                (3, 0) => Some(Value::Output),
                _ => None,
            }
        })
        .collect()
}

/// The entry point's inputs at `pixel`: a fragment's uv at the texel's
/// centre ((0, 0) at the top-left corner) and position in pixels; a compute
/// invocation's global id (x, y, 0), and its local and workgroup ids.
fn entry_arguments(
    machine: &Machine,
    entry: &naga::EntryPoint,
    (width, height): (u32, u32),
    (x, y): (u32, u32),
    span: naga::Span,
) -> Result<Vec<Value>, DebugError> {
    let centre = |texel: u32, size: u32| Num {
        exact: (f64::from(texel) + 0.5) / f64::from(size),
        gpu: (texel as f32 + 0.5) / size as f32,
    };
    let [wx, wy, _] = entry.workgroup_size.map(|size| size.max(1));
    let uints = |values: [u32; 3]| Value::Vector(Lanes::new(&values.map(Scalar::Uint)));
    entry
        .function
        .arguments
        .iter()
        .map(|argument| match &argument.binding {
            Some(naga::Binding::Location { location: 0, .. }) => {
                Ok(Value::Vector(Lanes::new(&[Scalar::Float(centre(x, width)), Scalar::Float(centre(y, height))])))
            }
            Some(naga::Binding::BuiltIn(naga::BuiltIn::Position { .. })) => Ok(Value::Vector(Lanes::new(
                &[x as f32 + 0.5, y as f32 + 0.5, 0.0, 1.0].map(|v| Scalar::Float(Num::both(v))),
            ))),
            Some(naga::Binding::BuiltIn(naga::BuiltIn::GlobalInvocationId)) => Ok(uints([x, y, 0])),
            Some(naga::Binding::BuiltIn(naga::BuiltIn::LocalInvocationId)) => Ok(uints([x % wx, y % wy, 0])),
            Some(naga::Binding::BuiltIn(naga::BuiltIn::LocalInvocationIndex)) => {
                Ok(Value::scalar(Scalar::Uint(y % wy * wx + x % wx)))
            }
            Some(naga::Binding::BuiltIn(naga::BuiltIn::WorkGroupId)) => Ok(uints([x / wx, y / wy, 0])),
            Some(naga::Binding::BuiltIn(naga::BuiltIn::NumWorkGroups)) => {
                Ok(uints([width.div_ceil(wx), height.div_ceil(wy), 1]))
            }
            _ => {
                Err(machine
                    .unsupported("an entry input other than uv, position and the compute invocation's ids", span))
            }
        })
        .collect()
}
