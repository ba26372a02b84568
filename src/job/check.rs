//! Checking without a GPU what presets use, or WGSL files on their own: the
//! graph compiled, every shader composed, validated, checked against its
//! pass and its parameter values packed — every problem found, not only the
//! first, each naming its file and line.

use std::path::Path;

use crate::document::Document;
use crate::graph::compile_plan;
use crate::preset::{PassKind, load_preset};
use crate::shader::{ComposedShader, Language, ShaderSource, check_shader, load_pass_shader, validate};

/// What a check looked at and what it found.
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct CheckReport {
    /// One message per problem.
    pub problems: Vec<String>,
    /// Presets read.
    pub presets: usize,
    /// Shaders checked: those the presets use and the WGSL files named.
    pub shaders: usize,
}

/// Checks each of `paths`: a `.wgsl` file is validated on its own (imports
/// resolved), anything else is read as a preset.
pub fn check_paths(paths: &[impl AsRef<Path>]) -> CheckReport {
    let mut report = CheckReport::default();
    for path in paths {
        let path = path.as_ref();
        let is_glsl = path.to_str().and_then(crate::shader::glsl_stage).is_some();
        if is_glsl || path.extension().is_some_and(|extension| extension == "wgsl") {
            report.shaders += 1;
            match ShaderSource::read(path) {
                Ok(mut source) => {
                    source.language = Language::of_lone_file(&source.display_name, &source.text);
                    if let Err(diagnostic) = ComposedShader::compose(&source).and_then(|composed| validate(&composed)) {
                        report.problems.push(diagnostic.render());
                    }
                }
                Err(error) => report.problems.push(error.to_string()),
            }
        } else {
            check_preset(path, &mut report);
        }
    }
    report
}

fn check_preset(path: &Path, report: &mut CheckReport) {
    let preset = match load_preset(path) {
        Ok(preset) => preset,
        Err(error) => return report.problems.push(error.to_string()),
    };
    report.presets += 1;
    let problems = &mut report.problems;
    // Effect nodes are checked as the passes they make at the preset's size.
    let document = Document::new(preset);
    let preset = match document.built() {
        Ok(built) => built,
        Err(error) => return problems.push(format!("{}: {error}", path.display())),
    };
    if let Err(error) = compile_plan(preset, &[], &Default::default()) {
        problems.push(format!("{}: {error}", path.display()));
    }
    let base_dir = path.parent().unwrap_or(Path::new("."));
    for pass in &preset.passes {
        let shader = match pass.kind() {
            Ok(
                PassKind::Scene(_)
                | PassKind::Filter(_)
                | PassKind::Compute(_)
                | PassKind::Shadertoy(_)
                | PassKind::Sound(_)
                | PassKind::Cubemap(_)
                | PassKind::Effect(_),
            ) => match pass.shader() {
                Ok(Some(shader)) => shader,
                _ => continue,
            },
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
            Ok(PassKind::Audio(audio)) => {
                if let Err(error) = crate::audio_file::read_audio(&base_dir.join(audio)) {
                    problems.push(format!("{}: pass {}: {error}", path.display(), pass.name));
                }
                continue;
            }
            Ok(PassKind::CubeImage(faces)) => {
                if let Err(error) = crate::graph::CubeFaces::read(&base_dir.join(faces), pass.as_stored) {
                    problems.push(format!("{}: pass {}: {error}", path.display(), pass.name));
                }
                continue;
            }
            Ok(PassKind::Volume(volume)) => {
                if let Err(error) = crate::volume_file::read_volume(&base_dir.join(volume)) {
                    problems.push(format!("{}: pass {}: {error}", path.display(), pass.name));
                }
                continue;
            }
            Ok(PassKind::Keyboard) => continue,
            Err(error) => {
                problems.push(format!("{}: {error}", path.display()));
                continue;
            }
        };
        report.shaders += 1;
        let source = match load_pass_shader(
            (shader.file, shader.language),
            pass.vertex.as_deref(),
            preset.common_of(pass),
            base_dir,
        ) {
            Ok(source) => source,
            Err(error) => {
                problems.push(format!("pass {}: {error}", pass.name));
                continue;
            }
        };
        match check_shader(&source, shader.interface) {
            Ok(checked) => {
                if let Err(error) = checked.layout.pack(&pass.params) {
                    problems.push(format!("{}: pass {}: {error}", path.display(), pass.name));
                }
            }
            Err(diagnostic) => problems.push(format!("pass {}: {}", pass.name, diagnostic.render())),
        }
    }
}
