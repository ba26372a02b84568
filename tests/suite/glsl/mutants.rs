//! Mutants of every bundled GLSL shader (4.50 and 1.10, filters, compute and
//! scene pairs — a character deleted, or replaced by one that breaks a
//! different rule) through the whole check: naga's GLSL frontend is known to
//! panic on some inputs, and a panic must come back as an error of the file,
//! at a line, never as a crash. The run prints how many mutants were
//! accepted, refused, and refused because naga panicked.

use crate::common;

use std::path::{Path, PathBuf};

use shaderlab::shader::{Companion, PassInterface, ShaderSource, check_shader};

/// Every bundled GLSL file with the interface it is checked as, and its vertex file for a scene pair.
fn bundled() -> Vec<(PathBuf, PassInterface, Option<PathBuf>)> {
    let mut files = Vec::new();
    for folder in ["shaders", "shaders/legacy"] {
        let mut paths: Vec<PathBuf> =
            std::fs::read_dir(common::project(folder)).expect("lists").map(|e| e.expect("entry").path()).collect();
        paths.sort();
        for path in paths {
            let vertex = path.with_extension("vert");
            match path.extension().and_then(|e| e.to_str()) {
                Some("frag") if vertex.is_file() => files.push((path, PassInterface::Scene, Some(vertex))),
                Some("frag") => files.push((path, PassInterface::Filter { inputs: 4 }, None)),
                Some("comp") => files.push((
                    path,
                    PassInterface::Compute { inputs: 1, output: naga::StorageFormat::Rgba16Float },
                    None,
                )),
                _ => {}
            }
        }
    }
    files
}

/// About `count` mutants of `text`, spread over it, and each comma of a
/// `layout(…)` qualifier turned into an index (the mutation that first
/// found naga's frontend panicking).
pub fn mutants(text: &str, count: usize) -> Vec<(usize, String)> {
    let layout_commas = text.match_indices("layout(").flat_map(|(start, _)| {
        let end = text[start..].find(')').map_or(start, |close| start + close);
        text[start..end].match_indices(',').map(move |(at, _)| start + at)
    });
    let indexed: Vec<(usize, String)> =
        layout_commas.map(|at| (at, format!("{}[0]{}", &text[..at], &text[at + 1..]))).collect();
    let sites: Vec<usize> = text.char_indices().filter(|(_, c)| !c.is_whitespace()).map(|(at, _)| at).collect();
    let stride = sites.len().div_ceil(count).max(1);
    let replacements = ["", "[0]", "(", ",", "0.", "}", "@"];
    sites
        .into_iter()
        .step_by(stride)
        .enumerate()
        .map(|(k, at)| {
            let width = text[at..].chars().next().map_or(1, char::len_utf8);
            (at, format!("{}{}{}", &text[..at], replacements[k % replacements.len()], &text[at + width..]))
        })
        .chain(indexed)
        .collect()
}

fn read(path: &Path) -> ShaderSource {
    ShaderSource::read(path).expect("reads")
}

#[test]
fn mutants_of_every_bundled_glsl_shader_are_errors_at_a_line_never_a_crash() {
    let (mut accepted, mut refused, mut panicked_in_naga, mut crashed) = (0, 0, 0, Vec::new());
    for (path, interface, vertex) in bundled() {
        // The fragment file mutated, then (for a pair) the vertex file.
        let roots: Vec<bool> = if vertex.is_some() { vec![false, true] } else { vec![false] };
        for mutate_vertex in roots {
            let target = if mutate_vertex { vertex.clone().expect("a pair") } else { path.clone() };
            let text = std::fs::read_to_string(&target).expect("reads");
            for (at, mutant) in mutants(&text, 60) {
                let mut source = read(&path);
                if let Some(vertex) = vertex.as_deref() {
                    source.companion = Companion::Vertex(Box::new(read(vertex)));
                }
                let mutated = match (mutate_vertex, source.vertex_mut()) {
                    (true, Some(vertex)) => vertex,
                    _ => &mut source,
                };
                mutated.text = mutant;
                match std::panic::catch_unwind(|| check_shader(&source, interface).err()) {
                    Ok(None) => accepted += 1,
                    Ok(Some(diagnostic)) => {
                        refused += 1;
                        panicked_in_naga += usize::from(diagnostic.message.contains("panicked"));
                        assert!(
                            diagnostic.line.is_some(),
                            "{} at byte {at}: {}",
                            target.display(),
                            diagnostic.render()
                        );
                    }
                    Err(_) => crashed.push(format!("{} at byte {at}", target.display())),
                }
            }
        }
    }
    println!("GLSL mutants: {accepted} accepted, {refused} refused ({panicked_in_naga} of them naga's panics, caught)");
    assert!(crashed.is_empty(), "the check crashed on {} mutants: {crashed:#?}", crashed.len());
    assert!(refused >= 300, "only {refused} mutants refused");
    assert!(panicked_in_naga >= 1, "no mutant reached a panic of naga's frontend: the mutations lost their edge");
}
