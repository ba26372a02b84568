//! `shaderlab check`: validates what a preset uses, or the named WGSL files,
//! with naga — no GPU needed — and reports every problem found.

use std::path::Path;

use crate::graph::compile_plan;
use crate::preset::{PassKind, load_preset};
use crate::shader::{ComposedShader, PassInterface, ShaderSource, check_shader, load_shader, validate};

/// Checks each of `paths` (presets or `.wgsl` files); returns one message per problem.
pub fn run(paths: &[impl AsRef<Path>]) -> Vec<String> {
    let mut problems = Vec::new();
    for path in paths {
        let path = path.as_ref();
        if path.extension().is_some_and(|extension| extension == "wgsl") {
            match ShaderSource::read(path) {
                Ok(source) => {
                    if let Err(diagnostic) = ComposedShader::compose(&source).and_then(|composed| validate(&composed)) {
                        problems.push(diagnostic.render());
                    }
                }
                Err(error) => problems.push(error.to_string()),
            }
        } else {
            problems.extend(check_preset(path));
        }
    }
    problems
}

fn check_preset(path: &Path) -> Vec<String> {
    let preset = match load_preset(path) {
        Ok(preset) => preset,
        Err(error) => return vec![error.to_string()],
    };
    let mut problems = Vec::new();
    if let Err(error) = compile_plan(&preset, &[], &Default::default()) {
        problems.push(format!("{}: {error}", path.display()));
    }
    let base_dir = path.parent().unwrap_or(Path::new("."));
    for pass in &preset.passes {
        let (shader, interface) = match pass.kind() {
            Ok(PassKind::Scene(shader)) => (shader, PassInterface::Scene),
            Ok(PassKind::Filter(shader)) => (shader, PassInterface::Filter { inputs: pass.inputs.len() }),
            Ok(PassKind::Image(image)) => {
                if !base_dir.join(image).is_file() {
                    problems.push(format!(
                        "{}: pass {}: image {} does not exist",
                        path.display(),
                        pass.name,
                        base_dir.join(image).display()
                    ));
                }
                continue;
            }
            Err(error) => {
                problems.push(format!("{}: {error}", path.display()));
                continue;
            }
        };
        let source = match load_shader(shader, base_dir) {
            Ok(source) => source,
            Err(error) => {
                problems.push(format!("pass {}: {error}", pass.name));
                continue;
            }
        };
        match check_shader(&source, interface) {
            Ok(checked) => {
                if let Err(error) = checked.layout.pack(&pass.params) {
                    problems.push(format!("{}: pass {}: {error}", path.display(), pass.name));
                }
            }
            Err(diagnostic) => problems.push(format!("pass {}: {}", pass.name, diagnostic.render())),
        }
    }
    problems
}
