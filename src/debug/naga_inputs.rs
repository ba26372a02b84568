//! The interpreter against WGSL it was not written for: naga's own test
//! inputs as its crate ships them (the programs in the string literals of
//! its sources, `src/front/wgsl/tests.rs` among them, and its `.wgsl`
//! files), and the shaders of the wgpu and egui crates this build uses. Every
//! function of every program naga accepts is called with zero arguments: it
//! is evaluated, or refused with its place, and never panics.
//!
//! The crates are the versions `Cargo.lock` names, where cargo unpacked
//! them to build this test. naga's repository keeps more inputs
//! (`naga/tests/in`), which its published crate leaves out.

use super::machine::Machine;
use super::{DebugError, PassInputs, bind_globals};
use crate::shader::{ComposedShader, ShaderSource, validate};
use std::path::{Path, PathBuf};

/// The crates whose sources are read, by name.
const CRATES: [&str; 5] = ["naga", "wgpu", "wgpu-core", "wgpu-hal", "egui-wgpu"];

/// Each crate of `CRATES` in this build: its name and source folder, the
/// version `Cargo.lock` names as cargo unpacked it to build this test.
fn crate_folders() -> Vec<(String, PathBuf)> {
    let manifest = Path::new(env!("CARGO_MANIFEST_DIR"));
    let lock = std::fs::read_to_string(manifest.join("Cargo.lock")).expect("Cargo.lock");
    let cargo_home = std::env::var_os("CARGO_HOME")
        .map(PathBuf::from)
        .or_else(|| std::env::var_os("HOME").map(|home| Path::new(&home).join(".cargo")))
        .expect("CARGO_HOME or HOME");
    let registries: Vec<PathBuf> = std::fs::read_dir(cargo_home.join("registry/src"))
        .expect("cargo's unpacked sources")
        .flatten()
        .map(|entry| entry.path())
        .collect();
    CRATES
        .iter()
        .map(|name| {
            let version = lock
                .split("[[package]]")
                .find_map(|package| {
                    let mut lines = package.lines().map(str::trim);
                    lines.find(|line| *line == format!("name = \"{name}\""))?;
                    lines.find_map(|line| line.strip_prefix("version = \"")?.strip_suffix('"'))
                })
                .unwrap_or_else(|| panic!("{name} is in Cargo.lock"));
            let folder = registries
                .iter()
                .map(|registry| registry.join(format!("{name}-{version}")))
                .find(|folder| folder.is_dir())
                .unwrap_or_else(|| panic!("{name} {version} is unpacked under {}", cargo_home.display()));
            (name.to_string(), folder)
        })
        .collect()
}

/// Every file under `folder` whose name ends in `extension`.
fn files(folder: &Path, extension: &str, found: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(folder) else { return };
    for path in entries.flatten().map(|entry| entry.path()) {
        if path.is_dir() {
            files(&path, extension, found);
        } else if path.extension().is_some_and(|ext| ext == extension) {
            found.push(path);
        }
    }
}

/// The string literals of Rust source `text`, escapes resolved: plain,
/// byte and raw (`r#"…"#`), with comments and character literals skipped.
fn string_literals(text: &str) -> Vec<String> {
    let chars: Vec<char> = text.chars().collect();
    let mut literals = Vec::new();
    let mut at = 0;
    while at < chars.len() {
        let rest = |from: usize, pattern: &str| chars[from..].iter().take(pattern.len()).copied().eq(pattern.chars());
        if rest(at, "//") {
            while at < chars.len() && chars[at] != '\n' {
                at += 1;
            }
        } else if rest(at, "/*") {
            let mut depth = 0;
            while at < chars.len() {
                if rest(at, "/*") {
                    depth += 1;
                    at += 2;
                } else if rest(at, "*/") {
                    depth -= 1;
                    at += 2;
                    if depth == 0 {
                        break;
                    }
                } else {
                    at += 1;
                }
            }
        } else if chars[at] == '\'' {
            // A character literal ('"', '\'', '\u{22}') is skipped whole; a lifetime is just its quote.
            let end = if chars.get(at + 1) == Some(&'\\') {
                chars[at + 2..].iter().position(|&c| c == '\'').map(|offset| at + 2 + offset)
            } else {
                (chars.get(at + 2) == Some(&'\'')).then_some(at + 2)
            };
            at = end.map_or(at + 1, |end| end + 1);
        } else if chars[at] == 'r' && matches!(chars.get(at + 1), Some('"' | '#')) && !identifier_before(&chars, at) {
            let hashes = chars[at + 1..].iter().take_while(|&&c| c == '#').count();
            let open = at + 1 + hashes;
            if chars.get(open) != Some(&'"') {
                at += 1;
                continue;
            }
            let close: String = std::iter::once('"').chain(std::iter::repeat_n('#', hashes)).collect();
            let mut end = open + 1;
            while end < chars.len() && !rest(end, &close) {
                end += 1;
            }
            literals.push(chars[open + 1..end.min(chars.len())].iter().collect());
            at = end + close.len();
        } else if chars[at] == '"' {
            let (literal, end) = escaped_literal(&chars, at + 1);
            literals.push(literal);
            at = end;
        } else {
            at += 1;
        }
    }
    literals
}

/// Whether the character before `at` continues an identifier (`for"` is not a raw string's `r"`).
fn identifier_before(chars: &[char], at: usize) -> bool {
    at > 0 && (chars[at - 1].is_alphanumeric() || chars[at - 1] == '_')
}

/// The plain string literal whose text starts at `start`, its escapes
/// resolved, and where the text after its closing quote starts.
fn escaped_literal(chars: &[char], start: usize) -> (String, usize) {
    let mut literal = String::new();
    let mut at = start;
    while at < chars.len() && chars[at] != '"' {
        if chars[at] != '\\' {
            literal.push(chars[at]);
            at += 1;
            continue;
        }
        at += 1;
        match chars.get(at) {
            Some('n') => literal.push('\n'),
            Some('t') => literal.push('\t'),
            Some('r') => literal.push('\r'),
            Some('0') => literal.push('\0'),
            Some('\n') => {
                // A line continuation: the newline and the next line's indentation go.
                while chars.get(at + 1).is_some_and(|c| c.is_whitespace()) {
                    at += 1;
                }
            }
            Some(&other) => literal.push(other),
            None => {}
        }
        at += 1;
    }
    (literal, at + 1)
}

/// A program naga accepted, where it came from.
struct Program {
    origin: String,
    composed: ComposedShader,
    module: naga::Module,
    info: naga::valid::ModuleInfo,
}

/// The WGSL the crates ship, sorted by what this build's naga makes of it.
struct Candidates {
    /// The programs naga parses and validates.
    accepted: Vec<Program>,
    /// How many texts were tried.
    tried: usize,
    /// What naga rejected without naming a line, each with its message.
    unplaced: Vec<String>,
}

/// Every WGSL text the crates ship, tried as a shader the way a pass's is.
fn programs() -> Candidates {
    let mut candidates = Vec::new();
    for (name, folder) in crate_folders() {
        let mut wgsl = Vec::new();
        files(&folder, "wgsl", &mut wgsl);
        for path in wgsl {
            let text = std::fs::read_to_string(&path).unwrap_or_default();
            candidates.push((path.display().to_string(), path, text));
        }
        if name == "naga" {
            let mut rust = Vec::new();
            files(&folder.join("src"), "rs", &mut rust);
            for path in rust {
                let text = std::fs::read_to_string(&path).unwrap_or_default();
                for (index, literal) in string_literals(&text).into_iter().enumerate() {
                    if literal.contains("fn ") {
                        candidates.push((format!("{} literal {index}", path.display()), path.clone(), literal));
                    }
                }
            }
        }
    }
    let tried = candidates.len();
    let (mut accepted, mut unplaced) = (Vec::new(), Vec::new());
    for (origin, path, text) in candidates {
        let source = ShaderSource { path: Some(path), ..ShaderSource::new(origin.clone(), text) };
        let validated = ComposedShader::compose(&source)
            .and_then(|composed| validate(&composed).map(|(module, info)| (composed, module, info)));
        match validated {
            Ok((composed, module, info)) => accepted.push(Program { origin, composed, module, info }),
            Err(diagnostic) if diagnostic.line.is_none() => unplaced.push(format!("{origin}: {}", diagnostic.render())),
            Err(_) => {}
        }
    }
    Candidates { accepted, tried, unplaced }
}

/// What calling every function of `program` with zero arguments gave:
/// the counts evaluated and refused, or the first refusal without a place.
fn call_every_function(program: &Program) -> Result<(usize, usize), String> {
    let composed = &program.composed;
    let overridden =
        naga::back::pipeline_constants::process_overrides(&program.module, &program.info, None, &Default::default());
    let Ok((module, _)) = overridden else {
        return Ok((0, 0));
    };
    let inputs = PassInputs {
        compute: false,
        frame: Vec::new(),
        params: Vec::new(),
        textures: Vec::new(),
        size: (4, 4),
        scene: None,
        canvas: false,
    };
    let globals = bind_globals(&module, &inputs);
    let literals = super::machine::written_literals(&module, &composed.text);
    let functions = module.functions.iter().map(|(_, f)| f).chain(module.entry_points.iter().map(|e| &e.function));
    let (mut evaluated, mut refused) = (0, 0);
    for function in functions {
        let span = function.body.span_iter().next().map(|(_, span)| *span).unwrap_or_default();
        let mut machine = Machine::new(&module, composed, &globals, &inputs.textures, &literals, true);
        let arguments: Result<Vec<_>, _> = function.arguments.iter().map(|a| machine.zero(a.ty, span)).collect();
        match arguments.and_then(|arguments| machine.call(function, arguments, span)) {
            Ok(_) | Err(DebugError::Discarded) => evaluated += 1,
            Err(DebugError::Unsupported { at, .. } | DebugError::TooLong { at }) if at.line > 0 => refused += 1,
            Err(DebugError::Pass(_)) => refused += 1,
            Err(error) => return Err(format!("{}: refused without its place: {error}", program.origin)),
        }
    }
    Ok((evaluated, refused))
}

#[test]
fn string_literals_are_read_as_rust_writes_them() {
    let text = r##"let a = "x\"y\n"; // "not this"
        let c = '"'; let l: &'static str = r#"raw "quoted""#; /* "nor /* this */" */ f("a\
           b")"##;
    assert_eq!(string_literals(text), ["x\"y\n", "raw \"quoted\"", "ab"]);
}

#[test]
fn nagas_own_test_inputs_and_the_wgpu_shaders_never_panic_the_interpreter() {
    let Candidates { accepted: programs, tried, unplaced: rejected_unplaced } = programs();
    assert!(rejected_unplaced.is_empty(), "naga rejected these without a line: {rejected_unplaced:#?}");
    let (mut evaluated, mut refused, mut panicked, mut unplaced) = (0, 0, Vec::new(), Vec::new());
    for program in &programs {
        match std::panic::catch_unwind(|| call_every_function(program)) {
            Ok(Ok((e, r))) => {
                evaluated += e;
                refused += r;
            }
            Ok(Err(message)) => unplaced.push(message),
            Err(_) => panicked.push(program.origin.clone()),
        }
    }
    println!(
        "{} of {tried} candidate programs accepted by naga; {evaluated} functions evaluated, {refused} refused",
        programs.len()
    );
    assert!(panicked.is_empty(), "the interpreter panicked on {} programs: {panicked:#?}", panicked.len());
    assert!(unplaced.is_empty(), "{unplaced:#?}");
    assert!(programs.len() >= 30, "only {} programs found: are the crates' sources where cargo says?", programs.len());
}
