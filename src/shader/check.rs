//! Everything the engine checks before a shader replaces the running one,
//! in one place for the renderer, `shaderlab check` and the tests: imports
//! resolved, naga's parse and validation, the pass's interface, the
//! reflected `Params`, and what the shader says about itself.

use std::path::PathBuf;

use super::{
    ComposedShader, Diagnostic, InterfaceInfo, ParamLayout, PassInterface, ShaderSource, ShaderTraits, check_interface,
    reflect_params, shader_traits, validate,
};
use crate::shader::glsl::glsl_refusal;

/// A shader that passed every check, with what the engine needs of it.
#[derive(Clone, Debug)]
pub struct CheckedShader {
    pub module: naga::Module,
    /// What naga's validator found of `module`, as its writers take it.
    pub module_info: naga::valid::ModuleInfo,
    pub info: InterfaceInfo,
    pub layout: ParamLayout,
    pub traits: ShaderTraits,
    /// The files on disk it was composed from, the root first.
    pub files: Vec<PathBuf>,
    /// The name of its root file as messages show it.
    pub name: String,
}

/// Composes `source` with its imports and checks it for `interface`.
pub fn check_shader(source: &ShaderSource, interface: PassInterface) -> Result<CheckedShader, Diagnostic> {
    if let Some(reason) = glsl_refusal(source, interface) {
        let top = (!source.text.is_empty()).then(|| naga::Span::new(0, 1));
        return Err(Diagnostic::at(&source.display_name, &source.text, top, reason));
    }
    let composed = ComposedShader::compose(source)?;
    let (module, module_info) = validate(&composed)?;
    let info = check_interface(&module, &composed, interface)?;
    let layout = reflect_params(&module, &composed)?;
    if info.has_ramp && !layout.params.iter().any(|param| param.ramp_levels) {
        let ramp = module.global_variables.iter().find(|(_, global)| {
            global.binding.as_ref().is_some_and(|binding| binding.group == 2 && binding.binding == 0)
        });
        return Err(composed.diagnostic(
            ramp.map(|(handle, _)| module.global_variables.get_span(handle)),
            "the shader reads a ramp at @group(2) @binding(0), so one of its parameters must be marked `@ramp_levels` (the number of levels the engine generates)".to_string(),
        ));
    }
    Ok(CheckedShader {
        traits: shader_traits(composed.root_text()),
        files: composed.files(),
        name: composed.root_name().to_string(),
        module,
        module_info,
        info,
        layout,
    })
}

/// The text of a built-in engine shader (display, G-buffer capture) with
/// its imports resolved, for wgpu to compile as it is.
pub fn composed_builtin(name: &str) -> Result<String, Diagnostic> {
    let text = super::embedded_shader(name).unwrap_or_default();
    let source = ShaderSource::new(format!("embedded:{name}"), text);
    Ok(ComposedShader::compose(&source)?.text)
}
