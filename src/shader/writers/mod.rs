//! A pass's module in the languages engines take: naga's writers for WGSL,
//! GLSL, SPIR-V, MSL and HLSL, run with the options a wgpu adapter gives
//! them (the SPIR-V options are the very ones the driver check runs,
//! `backend_check.rs`), each resource at its slot (`slots.rs`), inside the
//! panic boundary on the deep stack: a writer that refuses a module, or
//! panics on it, is an error of that language alone.
//!
//! WGSL, SPIR-V, MSL and HLSL hold every entry point of a pass in one file;
//! GLSL has one entry point (`main`) to a file, so it is one file per entry point.

mod compiled;
mod slots;
mod wgsl_stand_ins;

pub use compiled::as_compiled;
pub use slots::{Resource, ResourceRole, Slot, resources_of, slot};

use super::worker::on_deep_stack;

/// A language naga writes.
#[derive(Clone, Copy, Debug, PartialEq, Eq, PartialOrd, Ord, Hash)]
pub enum TargetLanguage {
    Wgsl,
    /// Desktop GLSL 4.50, as OpenGL 4.5 takes it.
    Glsl,
    /// SPIR-V 1.3, as Vulkan takes it.
    SpirV,
    /// Metal Shading Language 2.4.
    Msl,
    /// HLSL for shader model 5.1.
    Hlsl,
}

impl TargetLanguage {
    pub const ALL: [TargetLanguage; 5] =
        [TargetLanguage::Wgsl, TargetLanguage::Glsl, TargetLanguage::SpirV, TargetLanguage::Msl, TargetLanguage::Hlsl];

    /// The name `export --as` takes, which is also the export's folder for it.
    pub fn name(self) -> &'static str {
        match self {
            TargetLanguage::Wgsl => "wgsl",
            TargetLanguage::Glsl => "glsl",
            TargetLanguage::SpirV => "spirv",
            TargetLanguage::Msl => "msl",
            TargetLanguage::Hlsl => "hlsl",
        }
    }

    /// The language as people write its name.
    pub fn title(self) -> &'static str {
        match self {
            TargetLanguage::Wgsl => "WGSL",
            TargetLanguage::Glsl => "GLSL 4.50",
            TargetLanguage::SpirV => "SPIR-V 1.3",
            TargetLanguage::Msl => "MSL 2.4",
            TargetLanguage::Hlsl => "HLSL (shader model 5.1)",
        }
    }

    /// The language called `name` (as `name` gives it).
    pub fn named(name: &str) -> Option<Self> {
        Self::ALL.into_iter().find(|language| language.name() == name)
    }
}

/// What a writer wrote.
#[derive(Clone, Debug, PartialEq)]
pub enum WrittenCode {
    Text(String),
    /// SPIR-V's words.
    Words(Vec<u32>),
}

impl WrittenCode {
    /// The file's bytes (SPIR-V little-endian, as `.spv` files are).
    pub fn bytes(&self) -> Vec<u8> {
        match self {
            WrittenCode::Text(text) => text.as_bytes().to_vec(),
            WrittenCode::Words(words) => words.iter().flat_map(|word| word.to_le_bytes()).collect(),
        }
    }
}

/// One file a writer made.
#[derive(Clone, Debug, PartialEq)]
pub struct WrittenFile {
    /// What follows the pass's name in the file's name: `.wgsl`, `.fs_main.frag`, `.spv`…
    pub suffix: String,
    /// The entry points it holds, with their stages.
    pub entry_points: Vec<(naga::ShaderStage, String)>,
    pub code: WrittenCode,
    /// What the language needs said beyond the slots: GLSL's combined
    /// samplers by name, for one.
    pub notes: Vec<String>,
}

/// `module` (validated as `info`) in `language`. `switched_off` names the
/// override constants the pass's parameters set to false: WGSL keeps its
/// `override`s, the other languages have them resolved, the rest at their defaults.
pub fn write_module(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    language: TargetLanguage,
    switched_off: &[String],
) -> Result<Vec<WrittenFile>, String> {
    let outcome = on_deep_stack(|| {
        if language == TargetLanguage::Wgsl {
            return write_wgsl(module, info);
        }
        let constants: naga::back::PipelineConstants = switched_off.iter().map(|name| (name.clone(), 0.0)).collect();
        let (module, info) = naga::back::pipeline_constants::process_overrides(module, info, None, &constants)
            .map_err(|error| format!("its override constants: {error}"))?;
        let resources = resources_of(&module);
        match language {
            TargetLanguage::Wgsl => unreachable!("written above"),
            TargetLanguage::Glsl => write_glsl(&module, &info, &resources),
            TargetLanguage::SpirV => write_spirv(&module, &info),
            TargetLanguage::Msl | TargetLanguage::Hlsl if inverts_a_matrix(&module) => {
                let (module, info) = through_wgsl(&module, &info)?;
                match language {
                    TargetLanguage::Msl => write_msl(&module, &info, &resources),
                    _ => write_hlsl(&module, &info, &resources),
                }
            }
            TargetLanguage::Msl => write_msl(&module, &info, &resources),
            TargetLanguage::Hlsl => write_hlsl(&module, &info, &resources),
        }
    });
    outcome.map_err(|panic| format!("naga's {} writer failed ({panic})", language.title())).and_then(|written| {
        written.map_err(|reason| format!("naga's {} writer refused it: {reason}", language.title()))
    })
}

/// Whether `module` calls `inverse` on a matrix: naga 30's MSL and HLSL
/// writers have no inverse ("not implemented yet"), its WGSL writer writes
/// one as a function of its own (WGSL has none either).
fn inverts_a_matrix(module: &naga::Module) -> bool {
    let inverts = |function: &naga::Function| {
        function.expressions.iter().any(|(_, expression)| {
            matches!(expression, naga::Expression::Math { fun: naga::MathFunction::Inverse, .. })
        })
    };
    module.functions.iter().any(|(_, function)| inverts(function))
        || module.entry_points.iter().any(|entry| inverts(&entry.function))
}

/// `module` written as WGSL and read back: the same module with each
/// matrix inverse a function of its own, for the writers that have none.
fn through_wgsl(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
) -> Result<(naga::Module, naga::valid::ModuleInfo), String> {
    let text = wgsl_text(module, info).map_err(|error| format!("writing it as WGSL first: {error}"))?;
    let module = naga::front::wgsl::parse_str(&text).map_err(|error| format!("reading its WGSL back: {error}"))?;
    let info = validated(&module).map_err(|error| format!("validating its WGSL: {error}"))?;
    Ok((module, info))
}

fn entry_points(module: &naga::Module) -> Vec<(naga::ShaderStage, String)> {
    module.entry_points.iter().map(|entry| (entry.stage, entry.name.clone())).collect()
}

/// `module` as WGSL text, what WGSL cannot say said as it can (`wgsl_stand_ins.rs`).
fn wgsl_text(module: &naga::Module, info: &naga::valid::ModuleInfo) -> Result<String, String> {
    let write = |module, info| {
        naga::back::wgsl::write_string(module, info, naga::back::wgsl::WriterFlags::empty())
            .map_err(|error| error.to_string())
    };
    match wgsl_stand_ins::said_in_wgsl(module) {
        Some(said) => {
            let info =
                validated(&said).map_err(|error| format!("said as WGSL can say it, it does not validate: {error}"))?;
            write(&said, &info)
        }
        None => write(module, info),
    }
}

fn write_wgsl(module: &naga::Module, info: &naga::valid::ModuleInfo) -> Result<Vec<WrittenFile>, String> {
    let text = wgsl_text(module, info)?;
    Ok(vec![WrittenFile {
        suffix: ".wgsl".to_string(),
        entry_points: entry_points(module),
        code: WrittenCode::Text(text),
        notes: Vec::new(),
    }])
}

/// wgpu-hal 30's Vulkan options (`vulkan/adapter.rs`) where they change
/// what is written: the driver check and the export write the same SPIR-V.
pub(super) fn spirv_options() -> naga::back::spv::Options<'static> {
    naga::back::spv::Options {
        lang_version: (1, 3),
        flags: naga::back::spv::WriterFlags::LABEL_VARYINGS | naga::back::spv::WriterFlags::FORCE_POINT_SIZE,
        bounds_check_policies: restricted(),
        force_loop_bounding: true,
        ..naga::back::spv::Options::default()
    }
}

/// Out-of-bounds reads and writes clamped, as wgpu's backends have them by default.
fn restricted() -> naga::proc::BoundsCheckPolicies {
    naga::proc::BoundsCheckPolicies {
        index: naga::proc::BoundsCheckPolicy::Restrict,
        buffer: naga::proc::BoundsCheckPolicy::Restrict,
        image_load: naga::proc::BoundsCheckPolicy::Restrict,
        binding_array: naga::proc::BoundsCheckPolicy::Unchecked,
    }
}

fn write_spirv(module: &naga::Module, info: &naga::valid::ModuleInfo) -> Result<Vec<WrittenFile>, String> {
    let mut words =
        naga::back::spv::write_vec(module, info, &spirv_options(), None).map_err(|error| error.to_string())?;
    super::driver_spirv::mark_short_loops(&mut words, module);
    Ok(vec![WrittenFile {
        suffix: ".spv".to_string(),
        entry_points: entry_points(module),
        code: WrittenCode::Words(words),
        notes: Vec::new(),
    }])
}

fn write_glsl(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    resources: &[Resource],
) -> Result<Vec<WrittenFile>, String> {
    let options = naga::back::glsl::Options {
        version: naga::back::glsl::Version::Desktop(450),
        // As wgpu's OpenGL backend writes it: clip space turned to OpenGL's.
        writer_flags: naga::back::glsl::WriterFlags::ADJUST_COORDINATE_SPACE,
        binding_map: slots::glsl_binding_map(resources),
        zero_initialize_workgroup_memory: true,
    };
    let mut files = Vec::new();
    for entry in &module.entry_points {
        let pipeline = naga::back::glsl::PipelineOptions {
            shader_stage: entry.stage,
            entry_point: entry.name.clone(),
            multiview: None,
        };
        let mut text = String::new();
        let mut writer = naga::back::glsl::Writer::new(&mut text, module, info, &options, &pipeline, restricted())
            .map_err(|error| format!("entry point {}: {error}", entry.name))?;
        let reflection = writer.write().map_err(|error| format!("entry point {}: {error}", entry.name))?;
        let binding_of = |handle: naga::Handle<naga::GlobalVariable>| {
            module.global_variables[handle]
                .binding
                .map(|binding| format!("@group({}) @binding({})", binding.group, binding.binding))
                .unwrap_or_default()
        };
        let mut notes: Vec<String> = reflection
            .texture_mapping
            .iter()
            .map(|(name, mapping)| match mapping.sampler {
                Some(sampler) => format!(
                    "`{name}`: the texture at {} with the sampler at {}",
                    binding_of(mapping.texture),
                    binding_of(sampler)
                ),
                None => format!("`{name}`: the texture at {}", binding_of(mapping.texture)),
            })
            .collect();
        notes.sort();
        if entry.stage == naga::ShaderStage::Fragment {
            // A position marked @invariant is an output of the vertex stage;
            // naga 30 repeats the qualifier on the fragment stage's input,
            // which GLSL forbids (glslangValidator: "can only apply to an output").
            let before = text.len();
            text = text.replace("invariant gl_FragCoord;\n", "");
            if text.len() != before {
                notes.push(
                    "(`invariant gl_FragCoord;`, which naga writes and GLSL forbids on an input, is left out.)"
                        .to_string(),
                );
            }
        }
        let extension = match entry.stage {
            naga::ShaderStage::Vertex => "vert",
            naga::ShaderStage::Compute => "comp",
            _ => "frag",
        };
        files.push(WrittenFile {
            suffix: format!(".{}.{extension}", entry.name),
            entry_points: vec![(entry.stage, entry.name.clone())],
            code: WrittenCode::Text(text),
            notes,
        });
    }
    Ok(files)
}

fn write_msl(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    resources: &[Resource],
) -> Result<Vec<WrittenFile>, String> {
    let per_entry = slots::msl_resources(resources);
    let options = naga::back::msl::Options {
        lang_version: (2, 4),
        per_entry_point_map: module.entry_points.iter().map(|entry| (entry.name.clone(), per_entry.clone())).collect(),
        bounds_check_policies: restricted(),
        zero_initialize_workgroup_memory: true,
        force_loop_bounding: true,
        ..naga::back::msl::Options::default()
    };
    let (text, _) = naga::back::msl::write_string(module, info, &options, &naga::back::msl::PipelineOptions::default())
        .map_err(|error| error.to_string())?;
    Ok(vec![WrittenFile {
        suffix: ".metal".to_string(),
        entry_points: entry_points(module),
        code: WrittenCode::Text(text),
        notes: Vec::new(),
    }])
}

fn write_hlsl(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    resources: &[Resource],
) -> Result<Vec<WrittenFile>, String> {
    let options = naga::back::hlsl::Options {
        shader_model: naga::back::hlsl::ShaderModel::V5_1,
        binding_map: slots::hlsl_binding_map(resources),
        restrict_indexing: true,
        force_loop_bounding: true,
        zero_initialize_workgroup_memory: true,
        ..naga::back::hlsl::Options::default()
    };
    let pipeline = naga::back::hlsl::PipelineOptions::default();
    let mut text = String::new();
    naga::back::hlsl::Writer::new(&mut text, &options, &pipeline)
        .write(module, info, None)
        .map_err(|error| error.to_string())?;
    Ok(vec![WrittenFile {
        suffix: ".hlsl".to_string(),
        entry_points: entry_points(module),
        code: WrittenCode::Text(text),
        notes: vec![
            "Samplers are read through naga's sampler heap (`SamplerState nagaSamplerHeap[2048]`, register s0, space 0), \
             each group's sampler indices a `StructuredBuffer<uint>` at register t<group>, space 255"
                .to_string(),
        ],
    }])
}

/// WGSL as written, parsed back by naga and validated: what the export
/// promises of its `.wgsl` files before a host reads one.
pub fn parse_back_wgsl(text: &str) -> Result<(), String> {
    on_deep_stack(|| {
        let module = naga::front::wgsl::parse_str(text).map_err(|error| error.emit_to_string(text))?;
        validated(&module).map(|_| ()).map_err(|error| error.emit_to_string(text))
    })
    .and_then(|checked| checked)
}

/// naga's validation as the engine runs it (`diagnostic::validate`): every
/// check, the capabilities of a device without extra features.
pub(super) fn validated(
    module: &naga::Module,
) -> Result<naga::valid::ModuleInfo, Box<naga::WithSpan<naga::valid::ValidationError>>> {
    naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::default())
        .validate(module)
        .map_err(Box::new)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A fragment shader that inverts a matrix, which naga's MSL and HLSL
    /// writers cannot say as GLSL does.
    const INVERTS_AND_ASKS: &str = "#version 450
layout(location = 0) out vec4 colour;
layout(set = 1, binding = 0) uniform Params { float gain; } params;
void main() {
    mat3 m = mat3(2.0, 0.0, 0.0, 0.0, 4.0, 0.0, 1.0, 0.0, 1.0) * params.gain;
    vec3 v = inverse(m) * vec3(1.0);
    colour = vec4(v, 1.0);
}
";

    fn parsed() -> (naga::Module, naga::valid::ModuleInfo) {
        let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
        let module = naga::front::glsl::Frontend::default().parse(&options, INVERTS_AND_ASKS).expect("parses");
        let info = validated(&module).expect("valid");
        (module, info)
    }

    fn text_of(files: &[WrittenFile]) -> String {
        match &files[0].code {
            WrittenCode::Text(text) => text.clone(),
            WrittenCode::Words(words) => format!("{} words", words.len()),
        }
    }

    #[test]
    fn every_language_is_written_and_an_inverse_reaches_msl_and_hlsl_through_wgsl() {
        let (module, info) = parsed();
        for language in TargetLanguage::ALL {
            let files = write_module(&module, &info, language, &[]).unwrap_or_else(|error| panic!("{error}"));
            assert!(!files.is_empty(), "{language:?}");
        }
        let wgsl = text_of(&write_module(&module, &info, TargetLanguage::Wgsl, &[]).expect("written"));
        assert!(wgsl.contains("_naga_inverse_3x3"), "{wgsl}");
        parse_back_wgsl(&wgsl).expect("parses back");
        // The writers without an inverse get the module through WGSL, with naga's function for it.
        for language in [TargetLanguage::Msl, TargetLanguage::Hlsl] {
            let text = text_of(&write_module(&module, &info, language, &[]).expect("written"));
            assert!(text.contains("_naga_inverse_3x3"), "{language:?}: {text}");
        }
        let glsl = write_module(&module, &info, TargetLanguage::Glsl, &[]).expect("written");
        assert_eq!(glsl[0].suffix, ".main.frag", "one file per entry point, named by it");
    }

    /// Cases that fall into one another, which WGSL cannot say, a run
    /// ending in `default` among them; one where `default` falls into a
    /// later case, which shaderlab does not say another way.
    #[test]
    fn falling_cases_are_merged_for_wgsl_and_a_run_into_default_is_refused() {
        let shader = |cases: &str| {
            format!(
                "#version 450\nlayout(location = 0) out vec4 colour;\n\
                 layout(set = 1, binding = 0) uniform Params {{ int k; }} params;\n\
                 void main() {{ float v = 0.0; switch (params.k) {{ {cases} }} colour = vec4(v); }}\n"
            )
        };
        let written = |text: &str| {
            let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
            let module = naga::front::glsl::Frontend::default().parse(&options, text).expect("parses");
            let info = validated(&module).expect("valid");
            write_module(&module, &info, TargetLanguage::Wgsl, &[])
        };
        let merged = written(&shader("case 0: v += 1.0; case 1: v += 2.0; break; default: v = 9.0;")).expect("written");
        let text = text_of(&merged);
        parse_back_wgsl(&text).expect("parses back");
        assert!(text.contains("case 0, 1: {") && text.contains("if (_e6.k == 0i) {"), "{text}");
        let into_default = written(&shader("case 0: v = 1.0; break; case 1: v += 1.0; default: v += 2.0;"));
        parse_back_wgsl(&text_of(&into_default.expect("a run may end in default"))).expect("parses back");
        let refused = written(&shader("case 0: v = 1.0; break; default: v += 1.0; case 2: v += 2.0;"));
        assert!(refused.expect_err("refused").contains("fall-through"));
    }
}
