//! Checking a shader against what its pass provides, before it replaces the
//! running one: the entry points and their stages, the vertex inputs, the
//! bind groups of the binding convention (`docs/languages/wgsl.md`), and the
//! fragment output. A mismatch names what was expected and what was found.

use naga::{AddressSpace, Binding, ImageClass, ImageDimension, ScalarKind, ShaderStage, TypeInner};

use super::diagnostic::find_word;
use super::frame_check::check_frame;
use super::{ChannelDimension, ComposedShader, Diagnostic};

/// What a pass offers its shader.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PassInterface {
    /// Draws the mesh: vertex inputs, `vs_main`/`fs_main`, optionally an
    /// outline from `vs_outline`/`fs_outline` and a ramp at group 2.
    Scene,
    /// A full-screen pass over `inputs` textures, each at group 2 as a
    /// texture (binding 2k) and a sampler (binding 2k + 1).
    Filter { inputs: usize },
    /// `cs_main` run once per texel in 2D workgroups, reading `inputs` as a
    /// filter does and writing `@group(3) @binding(0)`, a storage texture of
    /// format `output`.
    Compute { inputs: usize, output: naga::StorageFormat },
}

impl PassInterface {
    /// The textures the pass binds at group 2 (a scene pass: none, its ramp aside).
    fn inputs(self) -> Option<usize> {
        match self {
            PassInterface::Scene => None,
            PassInterface::Filter { inputs } | PassInterface::Compute { inputs, .. } => Some(inputs),
        }
    }

    /// The entry point that reads the inputs.
    fn main(self) -> &'static str {
        if matches!(self, PassInterface::Compute { .. }) { "cs_main" } else { "fs_main" }
    }
}

/// A storage format as WGSL spells it.
fn storage_name(format: naga::StorageFormat) -> String {
    format!("{format:?}").to_lowercase()
}

/// The shape a group-2 binding of type `inner` is sampled as, where it is
/// a texture (`wants_texture`: an even binding) or a sampler its pass
/// takes: a scene pass's ramp is 2D, an input a 2D texture, a cube or a
/// volume (a sampler says 2D).
fn binding_shape(inner: &TypeInner, wants_texture: bool, interface: PassInterface) -> Option<ChannelDimension> {
    match inner {
        TypeInner::Image {
            dim,
            arrayed: false,
            class: ImageClass::Sampled { kind: ScalarKind::Float, multi: false },
        } if wants_texture => match dim {
            ImageDimension::D2 => Some(ChannelDimension::D2),
            ImageDimension::Cube if interface != PassInterface::Scene => Some(ChannelDimension::Cube),
            ImageDimension::D3 if interface != PassInterface::Scene => Some(ChannelDimension::D3),
            _ => None,
        },
        TypeInner::Sampler { comparison: false } if !wants_texture => Some(ChannelDimension::D2),
        _ => None,
    }
}

/// What the check found that the engine needs to know.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct InterfaceInfo {
    /// The shader has `vs_outline` and `fs_outline`.
    pub has_outline: bool,
    /// The shader reads a ramp at `@group(2) @binding(0)` and a sampler at 1.
    pub has_ramp: bool,
    /// A compute shader's `@workgroup_size`.
    pub workgroup_size: Option<[u32; 3]>,
    /// How the shader samples each input (`texture_2d`, `texture_cube`,
    /// `texture_3d` at binding 2k), in input order, where it declares it:
    /// the renderer binds a texture of that shape or says why it cannot.
    pub input_dimensions: [Option<ChannelDimension>; MAX_INPUT_SHAPES],
}

/// The inputs whose shape `InterfaceInfo` keeps; one past them is bound as
/// its texture is, and wgpu's validation is the check.
pub const MAX_INPUT_SHAPES: usize = 16;

impl InterfaceInfo {
    /// How input `k` is sampled, where the shader declares it and it is among the kept.
    pub fn input_dimension(&self, k: usize) -> Option<ChannelDimension> {
        self.input_dimensions.get(k).copied().flatten()
    }
}

/// The vertex inputs a scene pass supplies, by location.
const VERTEX_INPUTS: [(&str, u32); 3] = [("position: vec3<f32>", 3), ("normal: vec3<f32>", 3), ("uv: vec2<f32>", 2)];

/// Checks `module`, parsed from `shader`, against `interface`.
pub fn check_interface(
    module: &naga::Module,
    shader: &ComposedShader,
    interface: PassInterface,
) -> Result<InterfaceInfo, Diagnostic> {
    let fail = |span: Option<naga::Span>, message: String| shader.diagnostic(span, message);
    let entry = |name: &str| module.entry_points.iter().find(|entry| entry.name == name);
    // Where `fn NAME` is declared: naga keeps no span for an entry point itself.
    let declared = |name: &str| find_word(&shader.text, &format!("fn {name}"));
    let mut info = InterfaceInfo::default();

    let expect_stage = |name: &str, stage: ShaderStage| -> Result<&naga::EntryPoint, Diagnostic> {
        let found = entry(name).ok_or_else(|| {
            let present: Vec<&str> = module.entry_points.iter().map(|entry| entry.name.as_str()).collect();
            fail(
                present.first().and_then(|other| declared(other)),
                format!(
                    "expected a {} entry point `{name}`, found {}",
                    stage_name(stage),
                    if present.is_empty() { "none".to_string() } else { present.join(", ") }
                ),
            )
        })?;
        if found.stage != stage {
            return Err(fail(
                entry_span(found),
                format!(
                    "`{name}` must be a {} entry point, found a {} one",
                    stage_name(stage),
                    stage_name(found.stage)
                ),
            ));
        }
        Ok(found)
    };

    if let PassInterface::Compute { .. } = interface {
        let compute = expect_stage("cs_main", ShaderStage::Compute)?;
        check_compute_entry(module, compute, declared("cs_main"), &fail)?;
        info.workgroup_size = Some(compute.workgroup_size);
        check_bindings(module, shader, interface, &fail, &mut info)?;
        return Ok(info);
    }
    let fragment = expect_stage("fs_main", ShaderStage::Fragment)?;
    check_fragment_output(module, fragment, &fail)?;
    if interface == PassInterface::Scene {
        let vertex = expect_stage("vs_main", ShaderStage::Vertex)?;
        check_vertex_inputs(module, vertex, &fail)?;
        match (entry("vs_outline"), entry("fs_outline")) {
            (None, None) => {}
            (Some(_), Some(_)) => {
                let outline_vertex = expect_stage("vs_outline", ShaderStage::Vertex)?;
                check_vertex_inputs(module, outline_vertex, &fail)?;
                let outline_fragment = expect_stage("fs_outline", ShaderStage::Fragment)?;
                check_fragment_output(module, outline_fragment, &fail)?;
                info.has_outline = true;
            }
            _ => {
                let half = declared("vs_outline").or_else(|| declared("fs_outline"));
                return Err(fail(half, "an outline needs both `vs_outline` and `fs_outline`".to_string()));
            }
        }
    } else {
        for argument in &fragment.function.arguments {
            check_filter_argument(module, argument, declared("fs_main"), &fail)?;
        }
    }

    check_bindings(module, shader, interface, &fail, &mut info)?;
    Ok(info)
}

/// The bind groups of the binding convention: frame, params, and the pass's
/// textures and samplers (or a scene pass's ramp, which `info` records).
fn check_bindings(
    module: &naga::Module,
    shader: &ComposedShader,
    interface: PassInterface,
    fail: &impl Fn(Option<naga::Span>, String) -> Diagnostic,
    info: &mut InterfaceInfo,
) -> Result<(), Diagnostic> {
    let mut filter_bindings_seen = 0u32;
    let mut output_seen = false;
    for (handle, global) in module.global_variables.iter() {
        let Some(binding) = &global.binding else { continue };
        let span = Some(module.global_variables.get_span(handle));
        let name = global.name.as_deref().unwrap_or("?");
        let inner = &module.types[global.ty].inner;
        let at = format!("@group({}) @binding({}) var {name}", binding.group, binding.binding);
        match (binding.group, binding.binding) {
            (0, 0) => {
                if global.space != AddressSpace::Uniform || !matches!(inner, TypeInner::Struct { .. }) {
                    return Err(fail(span, format!("{at}: expected `var<uniform> frame: Frame`")));
                }
                check_frame(module, shader, global.ty, span)?;
            }
            (1, 0) => {
                if global.space != AddressSpace::Uniform {
                    return Err(fail(span, format!("{at}: expected `var<uniform> params: Params`")));
                }
            }
            (2, slot) => {
                let wants_texture = slot % 2 == 0;
                let allowed = match interface.inputs() {
                    None => slot < 2,
                    Some(inputs) => (slot as usize) < 2 * inputs,
                };
                if !allowed {
                    let expected = match interface.inputs() {
                        None => "a scene pass has only its ramp at bindings 0 and 1".to_string(),
                        Some(inputs) => {
                            format!(
                                "the pass lists {inputs} input(s), at bindings 0 to {}",
                                (2 * inputs).saturating_sub(1)
                            )
                        }
                    };
                    return Err(fail(span, format!("{at}: no such resource: {expected}")));
                }
                let shape = binding_shape(inner, wants_texture, interface);
                if let (true, Some(dimension)) = (wants_texture, shape)
                    && let Some(kept) = info.input_dimensions.get_mut(slot as usize / 2)
                {
                    *kept = Some(dimension);
                }
                if shape.is_none() {
                    let wanted = match (wants_texture, interface) {
                        (true, PassInterface::Scene) => "texture_2d<f32>",
                        (true, _) => "texture_2d<f32>, texture_cube<f32> or texture_3d<f32>",
                        (false, _) => "sampler",
                    };
                    return Err(fail(span, format!("{at}: expected a {wanted} here")));
                }
                filter_bindings_seen |= 1 << slot.min(31);
                if interface == PassInterface::Scene {
                    info.has_ramp = true;
                }
            }
            (3, 0) if matches!(interface, PassInterface::Compute { .. }) => {
                check_output(interface, inner, span, &at, fail)?;
                output_seen = true;
            }
            (group, _) => {
                return Err(fail(
                    span,
                    format!(
                        "{at}: group {group} is not in the binding convention (0 frame, 1 params, 2 textures, 3 a compute pass's output at binding 0)"
                    ),
                ));
            }
        }
    }
    let main = find_word(&shader.text, &format!("fn {}", interface.main()));
    if let Some(inputs) = interface.inputs() {
        let textures_read = (0..inputs).filter(|k| filter_bindings_seen & (1 << (2 * k).min(31)) != 0).count();
        if textures_read < inputs {
            return Err(fail(
                main,
                format!(
                    "the pass lists {inputs} input(s) but the shader declares {textures_read} texture(s); input k is `@group(2) @binding(2k)`"
                ),
            ));
        }
    }
    if let PassInterface::Compute { output, .. } = interface
        && !output_seen
    {
        return Err(fail(
            main,
            format!(
                "a compute pass writes its texture through `@group(3) @binding(0) var output: texture_storage_2d<{}, write>`, which the shader does not declare",
                storage_name(output)
            ),
        ));
    }
    Ok(())
}

/// A compute pass's output: a 2D storage texture of the pass's format, written.
fn check_output(
    interface: PassInterface,
    inner: &TypeInner,
    span: Option<naga::Span>,
    at: &str,
    fail: &impl Fn(Option<naga::Span>, String) -> Diagnostic,
) -> Result<(), Diagnostic> {
    let PassInterface::Compute { output, .. } = interface else { return Ok(()) };
    let found = match inner {
        TypeInner::Image { dim: ImageDimension::D2, arrayed: false, class: ImageClass::Storage { format, access } } => {
            Some((*format, access.contains(naga::StorageAccess::STORE)))
        }
        _ => None,
    };
    match found {
        Some((format, true)) if format == output => Ok(()),
        Some((format, _)) if format != output => Err(fail(
            span,
            format!(
                "{at}: the pass's texture is {}, the shader's {}: declare `texture_storage_2d<{}, write>` or set the pass's format",
                storage_name(output),
                storage_name(format),
                storage_name(output)
            ),
        )),
        _ => Err(fail(span, format!("{at}: expected `texture_storage_2d<{}, write>` here", storage_name(output)))),
    }
}

/// `cs_main`: 2D workgroups, and only built-in inputs, the global invocation id among them.
fn check_compute_entry(
    module: &naga::Module,
    entry: &naga::EntryPoint,
    cs_main: Option<naga::Span>,
    fail: &impl Fn(Option<naga::Span>, String) -> Diagnostic,
) -> Result<(), Diagnostic> {
    let [x, y, z] = entry.workgroup_size;
    if z != 1 {
        return Err(fail(
            cs_main,
            format!("`cs_main` has @workgroup_size({x}, {y}, {z}); a compute pass is 2D: the last size must be 1"),
        ));
    }
    let mut builtins = Vec::new();
    for argument in &entry.function.arguments {
        let members: Vec<Option<&Binding>> = match (&argument.binding, &module.types[argument.ty].inner) {
            (None, TypeInner::Struct { members, .. }) => members.iter().map(|member| member.binding.as_ref()).collect(),
            (binding, _) => vec![binding.as_ref()],
        };
        for binding in members {
            match binding {
                Some(Binding::BuiltIn(builtin)) => builtins.push(*builtin),
                _ => {
                    return Err(fail(
                        cs_main,
                        "`cs_main` takes only built-in inputs (`@builtin(global_invocation_id) id: vec3<u32>`)"
                            .to_string(),
                    ));
                }
            }
        }
    }
    if !builtins.contains(&naga::BuiltIn::GlobalInvocationId) {
        return Err(fail(
            cs_main,
            "`cs_main` needs `@builtin(global_invocation_id) id: vec3<u32>`: the texel it writes".to_string(),
        ));
    }
    Ok(())
}

fn stage_name(stage: ShaderStage) -> &'static str {
    match stage {
        ShaderStage::Vertex => "vertex",
        ShaderStage::Fragment => "fragment",
        _ => "compute",
    }
}

/// Where an entry point's body starts: naga keeps spans per statement, not per function.
fn entry_span(entry: &naga::EntryPoint) -> Option<naga::Span> {
    entry.function.body.span_iter().next().map(|(_, span)| *span)
}

/// Every (location, type) an entry point's arguments or result bring, struct members included.
fn locations(
    module: &naga::Module,
    binding: Option<&Binding>,
    ty: naga::Handle<naga::Type>,
) -> Vec<(u32, naga::Handle<naga::Type>)> {
    match (binding, &module.types[ty].inner) {
        (Some(Binding::Location { location, .. }), _) => vec![(*location, ty)],
        (None, TypeInner::Struct { members, .. }) => {
            members.iter().flat_map(|member| locations(module, member.binding.as_ref(), member.ty)).collect()
        }
        _ => Vec::new(),
    }
}

fn float_vector(module: &naga::Module, ty: naga::Handle<naga::Type>) -> Option<u32> {
    match module.types[ty].inner {
        TypeInner::Vector { size, scalar } if scalar.kind == ScalarKind::Float && scalar.width == 4 => {
            Some(size as u32)
        }
        _ => None,
    }
}

fn check_fragment_output(
    module: &naga::Module,
    entry: &naga::EntryPoint,
    fail: &impl Fn(Option<naga::Span>, String) -> Diagnostic,
) -> Result<(), Diagnostic> {
    let span = entry_span(entry);
    let Some(result) = &entry.function.result else {
        return Err(fail(span, format!("`{}` must return `@location(0) vec4<f32>`, found no output", entry.name)));
    };
    let outputs = locations(module, result.binding.as_ref(), result.ty);
    match outputs[..] {
        [(0, ty)] if float_vector(module, ty) == Some(4) => Ok(()),
        _ => Err(fail(
            span,
            format!(
                "`{}` must return `@location(0) vec4<f32>` (the pass writes one float RGBA target), found {}",
                entry.name,
                describe(module, &outputs)
            ),
        )),
    }
}

fn check_vertex_inputs(
    module: &naga::Module,
    entry: &naga::EntryPoint,
    fail: &impl Fn(Option<naga::Span>, String) -> Diagnostic,
) -> Result<(), Diagnostic> {
    for argument in &entry.function.arguments {
        for (location, ty) in locations(module, argument.binding.as_ref(), argument.ty) {
            let fits =
                VERTEX_INPUTS.get(location as usize).is_some_and(|(_, size)| float_vector(module, ty) == Some(*size));
            if !fits {
                let expected: Vec<String> =
                    VERTEX_INPUTS.iter().enumerate().map(|(i, (what, _))| format!("@location({i}) {what}")).collect();
                return Err(fail(
                    entry_span(entry),
                    format!(
                        "`{}` reads vertex input @location({location}) as {}; the mesh provides {}",
                        entry.name,
                        module.types[ty].name.clone().unwrap_or_else(|| type_name(module, ty)),
                        expected.join(", ")
                    ),
                ));
            }
        }
    }
    Ok(())
}

fn check_filter_argument(
    module: &naga::Module,
    argument: &naga::FunctionArgument,
    fs_main: Option<naga::Span>,
    fail: &impl Fn(Option<naga::Span>, String) -> Diagnostic,
) -> Result<(), Diagnostic> {
    for (location, ty) in locations(module, argument.binding.as_ref(), argument.ty) {
        if location != 0 || float_vector(module, ty) != Some(2) {
            return Err(fail(
                fs_main,
                format!(
                    "`fs_main` reads @location({location}) as {}; a filter pass provides only `@location(0) uv: vec2<f32>`",
                    type_name(module, ty)
                ),
            ));
        }
    }
    Ok(())
}

fn type_name(module: &naga::Module, ty: naga::Handle<naga::Type>) -> String {
    match module.types[ty].inner {
        TypeInner::Scalar(scalar) => format!("{:?}{}", scalar.kind, scalar.width * 8).to_lowercase(),
        TypeInner::Vector { size, scalar } => {
            format!("vec{}<{:?}{}>", size as u32, scalar.kind, scalar.width * 8).to_lowercase()
        }
        _ => "another type".to_string(),
    }
}

fn describe(module: &naga::Module, outputs: &[(u32, naga::Handle<naga::Type>)]) -> String {
    if outputs.is_empty() {
        return "no @location output".to_string();
    }
    outputs
        .iter()
        .map(|(location, ty)| format!("@location({location}) {}", type_name(module, *ty)))
        .collect::<Vec<_>>()
        .join(", ")
}
