//! naga's own WGSL test inputs (a sample in `../shared/naga-wgsl/`, under
//! naga's licence, read where present and never copied here) through
//! `shaderlab check`: each is accepted or refused at a file:line:column, and
//! none panics. Many use what a pass cannot (storage buffers, ray queries,
//! f64, subgroups), so a refusal with its place is an answer.

use crate::common;

/// The place a refusal must start with: `FILE:LINE:COLUMN: `.
fn located(line: &str, file: &str) -> bool {
    let Some(rest) = line.strip_prefix("error: ").and_then(|rest| rest.split_once(&format!("{file}:"))) else {
        return false;
    };
    let mut parts = rest.1.splitn(3, ':');
    let number = |part: Option<&str>| part.is_some_and(|p| !p.is_empty() && p.bytes().all(|b| b.is_ascii_digit()));
    number(parts.next()) && number(parts.next()) && parts.next().is_some_and(|message| message.starts_with(' '))
}

#[test]
fn every_naga_input_is_accepted_or_refused_at_its_place() {
    let folder = common::project("../shared/naga-wgsl");
    let Ok(entries) = std::fs::read_dir(&folder) else {
        return common::skipped("every_naga_input_is_accepted_or_refused_at_its_place", "../shared/naga-wgsl");
    };
    let mut files: Vec<_> = entries
        .map(|entry| entry.expect("entry").path())
        .filter(|path| path.extension().is_some_and(|e| e == "wgsl"))
        .collect();
    files.sort();
    assert!(!files.is_empty(), "{} holds no .wgsl file", folder.display());
    let (mut accepted, mut refused) = (0, 0);
    for path in &files {
        let name = path.file_name().and_then(|n| n.to_str()).expect("a UTF-8 name");
        let output = common::binary().arg("check").arg(path).output().expect("the binary runs");
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!stderr.contains("panicked"), "{name} panicked check:\n{stderr}");
        match output.status.code() {
            Some(0) => accepted += 1,
            Some(1) => {
                let errors: Vec<&str> = stderr.lines().filter(|line| line.starts_with("error:")).collect();
                assert!(!errors.is_empty(), "{name}: refused without an error line:\n{stderr}");
                for error in errors {
                    assert!(located(error, name), "{name}: an error without file:line:column: {error}");
                }
                refused += 1;
            }
            other => panic!("{name}: check ended with {other:?}:\n{stderr}"),
        }
    }
    eprintln!("naga's inputs: {} files, {accepted} accepted, {refused} refused at their place", files.len());
}
