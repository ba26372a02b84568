//! A corpus of invalid shaders (tests/invalid_shaders/), in WGSL, GLSL 4.50
//! and GLSL 1.10: syntax errors, type errors, unknown functions, bindings
//! that do not fit the pass, missing or misnamed entry points, wrong output
//! types, unsupported `Params` members, what the legacy dialect has and
//! shaderlab does not. Each file says in
//! its first lines which pass it is written for, the line the error must be
//! reported at, and a part of the message. Every error names a line and a
//! column; nothing may panic.

use std::path::Path;

use shaderlab::shader::{Diagnostic, PassInterface, ShaderSource, check_shader};

struct Expectation {
    interface: PassInterface,
    line: Option<u32>,
    message: String,
}

fn expectation(text: &str, path: &Path) -> Expectation {
    let field = |name: &str| {
        text.lines()
            .find_map(|line| line.strip_prefix(&format!("// {name}: ")))
            .unwrap_or_else(|| panic!("{}: no `// {name}:` line", path.display()))
            .trim()
            .to_string()
    };
    let pass = field("pass");
    let interface = match pass.split_whitespace().collect::<Vec<_>>()[..] {
        ["scene"] => PassInterface::Scene,
        ["filter", inputs] => PassInterface::Filter { inputs: inputs.parse().expect("input count") },
        ["compute", inputs] => PassInterface::Compute {
            inputs: inputs.parse().expect("input count"),
            output: naga::StorageFormat::Rgba16Float,
        },
        _ => panic!("{}: unknown pass {pass:?}", path.display()),
    };
    let line = field("expect-line");
    let line = if line == "none" { None } else { Some(line.parse().expect("a line number")) };
    Expectation { interface, line, message: field("expect-message") }
}

/// The first problem the engine finds in a shader, in the order it checks.
fn first_problem(path: &str, text: &str, interface: PassInterface) -> Option<Diagnostic> {
    let source = ShaderSource::new(path, text);
    check_shader(&source, interface).err()
}

#[test]
fn every_invalid_shader_is_reported_at_its_line() {
    let folder = Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/invalid_shaders");
    let mut files: Vec<_> = std::fs::read_dir(&folder).expect("the corpus").map(|e| e.expect("entry").path()).collect();
    files.sort();
    assert!(files.len() >= 30, "the corpus has {} shaders", files.len());
    let mut failures = Vec::new();
    for file in &files {
        let text = std::fs::read_to_string(file).expect("reads");
        let expected = expectation(&text, file);
        let name = file.file_name().expect("name").to_string_lossy().into_owned();
        match first_problem(&name, &text, expected.interface) {
            None => failures.push(format!("{name}: accepted")),
            Some(diagnostic) => {
                let rendered = diagnostic.render();
                if diagnostic.line != expected.line || !rendered.contains(&expected.message) {
                    failures.push(format!(
                        "{name}: expected line {:?} with {:?}, got line {:?}: {rendered}",
                        expected.line, expected.message, diagnostic.line
                    ));
                }
                assert!(rendered.starts_with(&name), "{rendered}");
                assert!(diagnostic.line.is_some() && diagnostic.column.is_some(), "every error is located: {rendered}");
            }
        }
    }
    assert!(failures.is_empty(), "{} of {} shaders:\n{}", failures.len(), files.len(), failures.join("\n"));
}
