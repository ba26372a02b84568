//! Where each resource of a pass lands in each language naga writes. The
//! binding convention (`docs/languages/wgsl.md`) places them by group and
//! binding; WGSL and SPIR-V keep those numbers, and the other three have no
//! groups, so each resource gets a slot of its kind here, once — the
//! writers' binding maps and the export's bindings header both read them.

use naga::{AddressSpace, ResourceBinding, TypeInner};

use super::TargetLanguage;

/// What a resource of the binding convention is, from its group and binding.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ResourceRole {
    /// `@group(0) @binding(0)`: the engine's `Frame` block.
    Frame,
    /// `@group(1) @binding(0)`: the pass's `Params` block.
    Params,
    /// `@group(2) @binding(2k)`: the k-th texture the pass reads.
    Texture(u32),
    /// `@group(2) @binding(2k + 1)`: the sampler of the k-th texture.
    Sampler(u32),
    /// `@group(3) @binding(0)`: a compute pass's output, a storage texture.
    Output,
}

/// One resource a module declares.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Resource {
    pub binding: ResourceBinding,
    /// The global's name in the module.
    pub name: String,
    pub role: ResourceRole,
}

/// The resources `module` declares, in the order of group and binding; a
/// binding outside the convention (the interface check refuses those) is left out.
pub fn resources_of(module: &naga::Module) -> Vec<Resource> {
    let mut resources: Vec<Resource> = module
        .global_variables
        .iter()
        .filter_map(|(_, global)| {
            let binding = global.binding?;
            let role = match (binding.group, binding.binding) {
                (0, 0) => ResourceRole::Frame,
                (1, 0) => ResourceRole::Params,
                (2, slot) if is_sampler(module, global) => ResourceRole::Sampler(slot / 2),
                (2, slot) if matches!(global.space, AddressSpace::Handle) => ResourceRole::Texture(slot / 2),
                (3, 0) => ResourceRole::Output,
                _ => return None,
            };
            Some(Resource { binding, name: global.name.clone().unwrap_or_default(), role })
        })
        .collect();
    resources.sort_by_key(|resource| (resource.binding.group, resource.binding.binding));
    resources
}

fn is_sampler(module: &naga::Module, global: &naga::GlobalVariable) -> bool {
    matches!(module.types[global.ty].inner, TypeInner::Sampler { .. })
}

/// A resource's place in one language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Slot {
    /// What the number counts in: `uniform block`, `texture unit`, `buffer`, HLSL's register type `b`…
    pub kind: &'static str,
    pub index: u32,
    /// HLSL's register space; `None` where the language has none.
    pub space: Option<u32>,
}

/// The slot every resource of the convention gets in `language` (WGSL and
/// SPIR-V: its group and binding, as written).
pub fn slot(language: TargetLanguage, resource: &Resource) -> Slot {
    let (group, binding) = (resource.binding.group, resource.binding.binding);
    let at = |kind, index| Slot { kind, index, space: None };
    match language {
        TargetLanguage::Wgsl | TargetLanguage::SpirV => Slot { kind: "binding", index: binding, space: Some(group) },
        // OpenGL counts uniform blocks, texture units and image units apart; a
        // texture and its sampler are one `sampler2D` on the texture's unit.
        TargetLanguage::Glsl => match resource.role {
            ResourceRole::Frame => at("uniform block", 0),
            ResourceRole::Params => at("uniform block", 1),
            ResourceRole::Texture(k) | ResourceRole::Sampler(k) => at("texture unit", k),
            ResourceRole::Output => at("image unit", 0),
        },
        // Metal counts buffers, textures and samplers apart; the output is the
        // texture past any input's (wgpu allows 16 sampled textures a stage).
        TargetLanguage::Msl => match resource.role {
            ResourceRole::Frame => at("buffer", 0),
            ResourceRole::Params => at("buffer", 1),
            ResourceRole::Texture(k) => at("texture", k),
            ResourceRole::Sampler(k) => at("sampler", k),
            ResourceRole::Output => at("texture", OUTPUT_TEXTURE_SLOT),
        },
        // DirectX: the register of the resource's type, its binding, in the
        // space of its group; a sampler is the entry of its binding in the
        // group's sampler index buffer (naga's sampler heap, as wgpu's DX12 backend has it).
        TargetLanguage::Hlsl => {
            let kind = match resource.role {
                ResourceRole::Frame | ResourceRole::Params => "b",
                ResourceRole::Texture(_) => "t",
                ResourceRole::Sampler(_) => "sampler index",
                ResourceRole::Output => "u",
            };
            Slot { kind, index: binding, space: Some(group) }
        }
    }
}

/// Metal's texture slot of a compute pass's output: past any input's
/// (`max_sampled_textures_per_shader_stage` is 16 in wgpu's default limits).
const OUTPUT_TEXTURE_SLOT: u32 = 16;

/// The GLSL writer's binding map: each resource at its slot.
pub(super) fn glsl_binding_map(resources: &[Resource]) -> naga::back::glsl::BindingMap {
    resources.iter().map(|resource| (resource.binding, slot(TargetLanguage::Glsl, resource).index as u8)).collect()
}

/// The MSL writer's resources for one entry point: each at its slot.
pub(super) fn msl_resources(resources: &[Resource]) -> naga::back::msl::EntryPointResources {
    use naga::back::msl::{BindSamplerTarget, BindTarget};
    let resources = resources
        .iter()
        .map(|resource| {
            let index = slot(TargetLanguage::Msl, resource).index as u8;
            let target = match resource.role {
                ResourceRole::Frame | ResourceRole::Params => BindTarget { buffer: Some(index), ..Default::default() },
                ResourceRole::Texture(_) => BindTarget { texture: Some(index), ..Default::default() },
                ResourceRole::Sampler(_) => {
                    BindTarget { sampler: Some(BindSamplerTarget::Resource(index)), ..Default::default() }
                }
                ResourceRole::Output => BindTarget { texture: Some(index), mutable: true, ..Default::default() },
            };
            (resource.binding, target)
        })
        .collect();
    naga::back::msl::EntryPointResources { resources, immediates_buffer: None, sizes_buffer: None }
}

/// The HLSL writer's binding map: each resource at its register and space.
pub(super) fn hlsl_binding_map(resources: &[Resource]) -> naga::back::hlsl::BindingMap {
    resources
        .iter()
        .map(|resource| {
            let at = slot(TargetLanguage::Hlsl, resource);
            let target = naga::back::hlsl::BindTarget {
                space: at.space.unwrap_or(0) as u8,
                register: at.index,
                binding_array_size: None,
                dynamic_storage_buffer_offsets_index: None,
                restrict_indexing: false,
            };
            (resource.binding, target)
        })
        .collect()
}
