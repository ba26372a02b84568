//! The interpreter over WGSL as authors write it: each program of
//! `tests/wgsl_corpus` (pointers into a caller's variables, private
//! globals, integer arithmetic, every kind of control flow, matrices,
//! arrays of structs, the math built-ins, overrides, sampling) evaluated
//! as the GPU ran it, or refused with its place, as its first line says;
//! and mutants of every program and bundled shader (literals and
//! operators changed) evaluated or refused, never a panic.

use crate::common;

use shaderlab::debug::{PassInputs, PassProgram};
use shaderlab::document::Document;
use shaderlab::shader::ShaderSource;

/// What a corpus program's first line says it does.
#[derive(Debug, PartialEq)]
enum Expect {
    /// Evaluates to the GPU's texel at every pixel tried, with no fault.
    Evaluates,
    /// Evaluates to the GPU's texel, with this fault first.
    Fault(String),
    /// Refused with a message containing this, at a line of the file.
    Refused(String),
}

fn expectation(text: &str) -> Expect {
    let first = text.lines().next().unwrap_or_default();
    let said = first.strip_prefix("// expect: ").expect("each corpus program says what it expects");
    match said.split_once(' ') {
        Some(("fault", kind)) => Expect::Fault(kind.to_string()),
        Some(("refused", what)) => Expect::Refused(what.to_string()),
        _ if said == "evaluates" => Expect::Evaluates,
        _ => panic!("unknown expectation {said:?}"),
    }
}

fn corpus() -> Vec<std::path::PathBuf> {
    let mut files: Vec<_> = std::fs::read_dir(common::project("tests/wgsl_corpus"))
        .expect("the corpus")
        .map(|entry| entry.expect("entry").path())
        .collect();
    files.sort();
    files
}

#[test]
fn every_program_of_the_corpus_evaluates_as_the_gpu_ran_it_or_is_refused_with_its_place() {
    use shaderlab::graph::RenderRequest;
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("temp dir");
    let (mut evaluated, mut compiled) = (0, 0);
    for path in corpus() {
        let name = path.file_name().expect("a name").to_string_lossy().to_string();
        let expect = expectation(&std::fs::read_to_string(&path).expect("reads"));
        let preset = dir.path().join("corpus.ron");
        let preset_text = format!(
            r#"Preset(version: 1, name: "corpus", size: (16, 8), passes: [
                (name: "original", scene: "phong.wgsl"),
                (name: "program", filter: "{}", inputs: ["original"]),
            ], output: "program")"#,
            path.display()
        );
        std::fs::write(&preset, preset_text).expect("writes");
        let job = shaderlab::job::Job::prepare(&preset, &Default::default()).expect("loads");
        let request = RenderRequest { outputs: job.enabled_passes().expect("expands"), ..Default::default() };
        let mut renderer = Document::new(job.preset.clone()).build(&gpu, &job.base_dir, &request).expect(&name);
        renderer.render(&gpu).expect("renders");
        let texture = renderer.read(&gpu, "program").expect("reads");
        let (inputs, source) =
            shaderlab::job::fragment_inputs(&gpu, &renderer, "program", &job.base_dir).expect("captures");
        let program = PassProgram::new(&source, &inputs);
        let outcome = program.as_ref().map_err(Clone::clone).and_then(|program| {
            [(0, 0), (7, 3), (15, 7)]
                .map(|pixel| program.run(pixel, true).map(|run| (pixel, run)))
                .into_iter()
                .collect::<Result<Vec<_>, _>>()
        });
        // Where the program compiles, its whole-pass reference is the interpreter's, bit for bit.
        if let (Ok(program), Ok(_)) = (&program, &outcome)
            && program.compiled().is_ok()
        {
            let reference = shaderlab::debug::reference_pass(program).expect("evaluates");
            let interpreted = crate::compiled::interpreted(program, inputs.size).expect("interprets");
            crate::compiled::assert_same_bits(&name, &reference.image.texels, &interpreted);
            compiled += 1;
        }
        match (&expect, outcome) {
            (Expect::Refused(what), Err(error)) => {
                let message = error.to_string();
                let place = format!("{name}:");
                assert!(message.contains(what) && message.contains(&place), "{name}: {message}");
            }
            (Expect::Refused(_), Ok(_)) => panic!("{name} evaluated where it should be refused"),
            (_, Err(error)) => panic!("{name}: {error}"),
            (_, Ok(runs)) => {
                for (pixel, run) in runs {
                    let nums = run.result.as_ref().expect("a colour").nums();
                    let gpu_path: Vec<f64> = nums.iter().map(|n| f64::from(n.gpu)).collect();
                    let texel = texture.texel(pixel.0, pixel.1);
                    let steps = common::f16_steps(&gpu_path, texel);
                    assert!(steps <= 1.0, "{name} at {pixel:?}: f32 {gpu_path:?} against the GPU's {texel:?}");
                    assert!(!run.trace.is_empty(), "{name}: a trace");
                    let fault = run.fault.as_ref().map(|fault| fault.kind.to_string());
                    match &expect {
                        Expect::Fault(kind) => assert_eq!(fault.as_ref(), Some(kind), "{name} at {pixel:?}"),
                        _ => assert_eq!(fault, None, "{name} at {pixel:?}"),
                    }
                }
                evaluated += 1;
            }
        }
    }
    println!("{evaluated} programs evaluated, {compiled} of them compiled");
    assert!(evaluated >= 12, "{evaluated} programs evaluated");
    assert!(compiled >= 6, "{compiled} programs compiled");
}

/// Four small textures of varied texels to interpret a filter on.
fn synthetic_inputs() -> PassInputs {
    common::cpu_filter_inputs((4, 4), |i| [i as f32 / 15.0, 1.0 - i as f32 / 30.0, (i % 3) as f32 * 0.4, 1.0])
}

/// Each program with one float literal, integer literal or operator
/// changed: `per_program` mutants at most, spread over the text.
fn mutants(text: &str, per_program: usize) -> Vec<(String, String)> {
    let bytes = text.as_bytes();
    let mut sites: Vec<(usize, usize, &[&str])> = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        let rest = &text[at..];
        if rest.starts_with("//") {
            at += rest.find('\n').unwrap_or(rest.len());
            continue;
        }
        let word_start = at == 0 || !(bytes[at - 1].is_ascii_alphanumeric() || bytes[at - 1] == b'_');
        if word_start && bytes[at].is_ascii_digit() {
            let length = rest.find(|c: char| !(c.is_ascii_alphanumeric() || c == '.')).unwrap_or(rest.len());
            let literal = &rest[..length];
            let replacements: &[&str] = if literal.contains('.') {
                &["0.0", "-1.0", "1e30", "0.5"]
            } else if literal.ends_with('u') {
                &["0u", "4294967295u", "31u"]
            } else {
                &["0", "-1", "2147483647"]
            };
            sites.push((at, length, replacements));
            at += length;
            continue;
        }
        if let Some(op) = [" + ", " - ", " * ", " / ", " < ", " > "].iter().find(|op| rest.starts_with(**op)) {
            sites.push((at, op.len(), &[" / ", " * ", " - ", " % "]));
            at += op.len();
            continue;
        }
        at += rest.chars().next().map_or(1, char::len_utf8);
    }
    let all: Vec<(String, String)> = sites
        .iter()
        .flat_map(|&(start, length, replacements)| {
            replacements.iter().map(move |replacement| {
                let mutant = format!("{}{replacement}{}", &text[..start], &text[start + length..]);
                (format!("byte {start}: {:?} → {replacement:?}", &text[start..start + length]), mutant)
            })
        })
        .collect();
    let stride = all.len().div_ceil(per_program).max(1);
    all.into_iter().step_by(stride).collect()
}

#[test]
fn mutants_of_every_program_and_bundled_shader_never_panic_the_interpreter() {
    let mut programs = corpus();
    programs.extend(
        std::fs::read_dir(common::project("shaders"))
            .expect("the shaders")
            .map(|entry| entry.expect("entry").path())
            .filter(|path| path.extension().is_some_and(|ext| ext == "wgsl")),
    );
    let inputs = synthetic_inputs();
    let (mut evaluated, mut refused, mut panicked) = (0, 0, Vec::new());
    for path in &programs {
        let text = std::fs::read_to_string(path).expect("reads");
        for (change, mutant) in mutants(&text, 40) {
            let source = ShaderSource { path: Some(path.clone()), ..ShaderSource::new("mutant.wgsl", mutant) };
            let outcome = std::panic::catch_unwind(|| {
                let program = PassProgram::new(&source, &inputs)?;
                for pixel in [(0, 0), (3, 2)] {
                    program.run(pixel, true)?;
                }
                // Compiled, its reference is the interpreter's, bit for bit.
                if program.compiled().is_ok() {
                    let reference = shaderlab::debug::reference_pass(&program)?;
                    let interpreted = crate::compiled::interpreted(&program, inputs.size)?;
                    crate::compiled::assert_same_bits(&change, &reference.image.texels, &interpreted);
                }
                Ok::<(), shaderlab::debug::DebugError>(())
            });
            match outcome {
                Ok(Ok(())) => evaluated += 1,
                Ok(Err(error)) => {
                    assert!(!error.to_string().is_empty());
                    refused += 1;
                }
                Err(_) => panicked.push(format!("{} at {change}", path.display())),
            }
        }
    }
    println!("{evaluated} mutants evaluated, {refused} refused");
    assert!(panicked.is_empty(), "the interpreter panicked on {} mutants: {panicked:#?}", panicked.len());
    assert!(evaluated >= 200, "only {evaluated} mutants evaluated ({refused} refused)");
}

/// A `var` whose initialiser naga keeps with the variable (a constant, not
/// a store) is in the trace at its line, before what the calls do to it.
#[test]
fn a_var_initialised_with_a_constant_is_in_the_trace() {
    let path = common::project("tests/wgsl_corpus/pointers.wgsl");
    let source = ShaderSource::read(&path).expect("reads");
    let run = shaderlab::debug::debug_filter_pixel(&source, &synthetic_inputs(), (1, 2)).expect("evaluates");
    let line = |name: &str| run.trace.iter().position(|entry| entry.name == name).map(|at| (at, run.trace[at].at.line));
    let (first, at_line) = line("acc").expect("acc is traced");
    assert_eq!(at_line, 30, "{:?}", run.trace);
    let total = line("total");
    assert!(total.is_none_or(|(at, _)| at > first), "{:?}", run.trace);
}

/// An endless `loop {}` with nothing in it ends as too long, at its line,
/// and so does a loop of a million iterations (each a few statements, over
/// two million together), in the interpreter and through the compiled
/// reference alike.
#[test]
fn an_endless_or_too_long_loop_is_refused_as_too_long_at_its_line() {
    let endless = "    loop {\n    }\n    return vec4<f32>(uv, 0.0, 1.0);";
    let long = r#"    var x = 0.0;
    for (var i = 0; i < 1000000; i++) {
        x += uv.x;
        x *= 0.5;
    }
    return vec4<f32>(x);"#;
    for body in [endless, long] {
        let text =
            format!("@fragment\nfn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {{\n{body}\n}}\n");
        let source = ShaderSource::new("endless.wgsl", text);
        let inputs = common::cpu_filter_inputs((1, 1), |_| [0.0; 4]);
        let program = PassProgram::new(&source, &inputs).expect("validates");
        assert!(program.compiled().is_ok());
        for error in [program.run((0, 0), true).map(|_| ()), shaderlab::debug::reference_pass(&program).map(|_| ())] {
            let message = error.expect_err("too long").to_string();
            assert!(message.contains("two million") && message.contains("endless.wgsl:"), "{message}");
        }
    }
}
