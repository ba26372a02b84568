//! The last naga stage before the driver: the writer wgpu's backend runs on a
//! module when it builds a pipeline (SPIR-V for Vulkan, GLSL for OpenGL).
//! A writer can panic on a module naga's validator accepted (naga 30.0.2's
//! SPIR-V writer on a call argument it never emitted, `block.rs:3847`), and
//! inside wgpu that panic ends the process — in the editor, the whole
//! session. So before wgpu sees a module, the writer its adapter uses runs
//! here on every entry point, with the options wgpu gives it, inside the
//! panic boundary and on the deep stack; a panic is an error of the pass.
//!
//! Metal's and DirectX's writers are not run: shaderlab is built and tested
//! where wgpu picks Vulkan or OpenGL; export runs them (`writers/`), each
//! inside the same boundary.

use super::caught::catch_panic;
use super::worker::on_deep_stack;

/// The shading language a wgpu backend hands the driver.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DriverLanguage {
    /// Vulkan's: naga's SPIR-V writer.
    SpirV,
    /// OpenGL's and OpenGL ES's: naga's GLSL writer.
    Glsl,
    /// A backend whose writer is not run here (Metal, DirectX, WebGPU).
    NotChecked,
}

impl DriverLanguage {
    fn writer(self) -> &'static str {
        match self {
            DriverLanguage::SpirV => "SPIR-V",
            DriverLanguage::Glsl => "GLSL",
            DriverLanguage::NotChecked => "",
        }
    }
}

/// Runs the writer of `language` on every entry point of `module`. A writer
/// that panics is an error naming the writer and the panic; a writer's
/// ordinary error is left to wgpu, which reports it as the pipeline's.
pub fn check_driver_writer(
    module: &naga::Module,
    info: &naga::valid::ModuleInfo,
    language: DriverLanguage,
) -> Result<(), String> {
    if language == DriverLanguage::NotChecked {
        return Ok(());
    }
    let outcome = on_deep_stack(|| {
        for entry in &module.entry_points {
            let entry_point = Some((entry.stage, entry.name.as_str()));
            // What wgpu does first: override constants without a value are the pipeline's to give.
            let Ok((module, info)) =
                naga::back::pipeline_constants::process_overrides(module, info, entry_point, &Default::default())
            else {
                continue;
            };
            catch_panic(|| write(&module, &info, language, entry))?;
        }
        Ok(())
    });
    outcome
        .and_then(|written| written)
        .map_err(|panic| format!("naga's {} writer failed on this shader ({panic})", language.writer()))
}

/// The writer's output is not kept: only whether it could be written.
fn write(module: &naga::Module, info: &naga::valid::ModuleInfo, language: DriverLanguage, entry: &naga::EntryPoint) {
    match language {
        DriverLanguage::SpirV => {
            let options = super::writers::spirv_options();
            let pipeline =
                naga::back::spv::PipelineOptions { shader_stage: entry.stage, entry_point: entry.name.clone() };
            let _ = naga::back::spv::write_vec(module, info, &options, Some(&pipeline));
        }
        DriverLanguage::Glsl => {
            // OpenGL ES 3.1, the default: what wgpu's GL backend needs for compute.
            let options = naga::back::glsl::Options::default();
            let pipeline = naga::back::glsl::PipelineOptions {
                shader_stage: entry.stage,
                entry_point: entry.name.clone(),
                multiview: None,
            };
            let mut text = String::new();
            if let Ok(mut writer) = naga::back::glsl::Writer::new(
                &mut text,
                module,
                info,
                &options,
                &pipeline,
                naga::proc::BoundsCheckPolicies::default(),
            ) {
                let _ = writer.write();
            }
        }
        DriverLanguage::NotChecked => {}
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// An array's element passed to an `inout` parameter, parsed by naga's
    /// GLSL frontend alone (without `glsl/inout_copies.rs`): naga 30.0.2's SPIR-V
    /// writer panics on it.
    const INOUT_ELEMENT: &str = "#version 450
layout(location = 0) out vec4 colour;
void grow(inout vec3 v) { v = v * 2.0 + 1.0; }
void main() {
    vec3 points[2] = vec3[2](vec3(1.0), vec3(2.0));
    grow(points[1]);
    colour = vec4(points[1], 1.0);
}
";

    fn parsed(mend: bool) -> (naga::Module, naga::valid::ModuleInfo) {
        let options = naga::front::glsl::Options::from(naga::ShaderStage::Fragment);
        let mut module = naga::front::glsl::Frontend::default().parse(&options, INOUT_ELEMENT).expect("parses");
        if mend {
            crate::shader::glsl::inout_copies::copy_inout_parts(&mut module);
        }
        let info = naga::valid::Validator::new(naga::valid::ValidationFlags::all(), naga::valid::Capabilities::all())
            .validate(&module)
            .expect("valid");
        (module, info)
    }

    #[test]
    fn a_writer_that_panics_is_an_error_and_the_mended_module_is_written() {
        let (module, info) = parsed(false);
        let error = check_driver_writer(&module, &info, DriverLanguage::SpirV).expect_err("the writer panics");
        assert!(error.starts_with("naga's SPIR-V writer failed on this shader ("), "{error}");
        let (module, info) = parsed(true);
        assert_eq!(check_driver_writer(&module, &info, DriverLanguage::SpirV), Ok(()));
        assert_eq!(check_driver_writer(&module, &info, DriverLanguage::Glsl), Ok(()));
    }
}
