//! `shaderlab check`: validates what a preset uses, or the named WGSL files,
//! with naga — no GPU needed — and reports every problem found.

use std::path::Path;

use crate::graph::{FRAME_UNIFORM_SIZE, compile_plan};
use crate::preset::{PassKind, load_preset};
use crate::shader::{PassInterface, check_interface, load_shader, reflect_params, validate_wgsl};

/// Checks each of `paths` (presets or `.wgsl` files); returns one message per problem.
pub fn run(paths: &[impl AsRef<Path>]) -> Vec<String> {
    let mut problems = Vec::new();
    for path in paths {
        let path = path.as_ref();
        if path.extension().is_some_and(|extension| extension == "wgsl") {
            match std::fs::read_to_string(path) {
                Ok(text) => {
                    if let Err(diagnostic) = validate_wgsl(&path.display().to_string(), &text) {
                        problems.push(diagnostic.render());
                    }
                }
                Err(error) => problems.push(format!("{}: cannot read it: {error}", path.display())),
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
            Err(reason) => {
                problems.push(format!("{}: {reason}", path.display()));
                continue;
            }
        };
        let source = match load_shader(shader, base_dir) {
            Ok(source) => source,
            Err(reason) => {
                problems.push(format!("pass {}: {reason}", pass.name));
                continue;
            }
        };
        let checked = validate_wgsl(&source.display_name, &source.text).and_then(|(module, _)| {
            check_interface(&module, &source.text, &source.display_name, interface, FRAME_UNIFORM_SIZE)?;
            reflect_params(&module, &source.text, &source.display_name)
        });
        match checked {
            Ok(layout) => {
                if let Err(reason) = layout.pack(&pass.name, &pass.params) {
                    problems.push(format!("{}: {reason}", path.display()));
                }
            }
            Err(diagnostic) => problems.push(format!("pass {}: {}", pass.name, diagnostic.render())),
        }
    }
    problems
}
