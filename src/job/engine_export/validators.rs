//! The checkers of other toolchains, run on what the export wrote where they
//! are installed: Khronos's `spirv-val` on SPIR-V and `glslangValidator` on
//! GLSL (Debian's `spirv-tools` and `glslang-tools`). Metal's and DirectX's
//! compilers do not run on Linux: their files are written, not compiled.

use std::path::{Path, PathBuf};
use std::process::Command;

use crate::shader::TargetLanguage;

/// A checker found on `PATH`.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) enum Validator {
    SpirvVal(PathBuf),
    GlslangValidator(PathBuf),
}

impl Validator {
    /// The checkers installed here.
    pub(crate) fn installed() -> Vec<Validator> {
        let mut found = Vec::new();
        if let Some(path) = on_path("spirv-val") {
            found.push(Validator::SpirvVal(path));
        }
        if let Some(path) = on_path("glslangValidator") {
            found.push(Validator::GlslangValidator(path));
        }
        found
    }
}

fn on_path(program: &str) -> Option<PathBuf> {
    let paths = std::env::var_os("PATH")?;
    std::env::split_paths(&paths).map(|folder| folder.join(program)).find(|candidate| candidate.is_file())
}

/// How `path` (written in `language`) was checked, in a few words.
pub(super) fn check_file(validators: &[Validator], language: TargetLanguage, path: &Path) -> String {
    match language {
        TargetLanguage::SpirV => match validators.iter().find(|v| matches!(v, Validator::SpirvVal(_))) {
            // SPIR-V 1.3 is Vulkan 1.1's.
            Some(Validator::SpirvVal(tool)) => {
                run("spirv-val", Command::new(tool).arg("--target-env").arg("vulkan1.1").arg(path))
            }
            _ => "not checked: spirv-val is not installed".to_string(),
        },
        TargetLanguage::Glsl => match validators.iter().find(|v| matches!(v, Validator::GlslangValidator(_))) {
            // The stage comes from the file's extension (.vert, .frag, .comp).
            Some(Validator::GlslangValidator(tool)) => run("glslangValidator", Command::new(tool).arg(path)),
            _ => "not checked: glslangValidator is not installed".to_string(),
        },
        TargetLanguage::Msl => "not compiled here: Metal's compiler runs only on Apple's systems".to_string(),
        TargetLanguage::Hlsl => "not compiled here: no DirectX shader compiler on this machine".to_string(),
        TargetLanguage::Wgsl => "naga: valid".to_string(),
    }
}

/// `tool: valid`, or `tool: invalid: ` and the first lines it printed.
fn run(tool: &str, command: &mut Command) -> String {
    match command.output() {
        Ok(output) if output.status.success() => format!("{tool}: valid"),
        Ok(output) => {
            let printed =
                String::from_utf8_lossy(&output.stdout).to_string() + &String::from_utf8_lossy(&output.stderr);
            let lines: Vec<&str> = printed.lines().filter(|line| !line.trim().is_empty()).take(4).collect();
            format!("{tool}: invalid: {}", lines.join(" / "))
        }
        Err(error) => format!("not checked: {tool} did not run ({error})"),
    }
}
