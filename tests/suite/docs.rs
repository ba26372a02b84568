//! The front door cannot rot: every command-line example in the README and
//! the book (`docs/`) is run and its output checked, every `--help` page of
//! the book is the binary's own, and every relative link and image resolves.
//!
//! An example is a fenced ```` ```console ```` block: a line `$ shaderlab …`
//! is a command (after any `NAME=VALUE` words, its environment), run in a
//! scratch folder (one per Markdown file, so a page's examples may build
//! on each other) where the project's `presets/`,
//! `shaders/`, `assets/` and `tests/` are visible under those names; the
//! lines after it are its output (stdout, then stderr), where a line `...`
//! alone stands for any lines and `[..]` for any text within a line, and a
//! last line `? failed` says the command exits non-zero. With
//! `SHADERLAB_BLESS=1` a block whose output differs is rewritten with what
//! the command printed (then trim what varies by hand with `...`/`[..]`).

use std::path::{Path, PathBuf};

use crate::common;

/// The Markdown files of the front door: the README, the book's pages and
/// the files the book includes from the root.
fn pages() -> Vec<PathBuf> {
    let mut pages = vec![common::project("README.md"), common::project("ARCHITECTURE.md")];
    let mut folders = vec![common::project("docs")];
    while let Some(folder) = folders.pop() {
        let Ok(entries) = std::fs::read_dir(&folder) else { continue };
        for path in entries.map(|entry| entry.expect("a folder entry").path()) {
            if path.is_dir() {
                folders.push(path);
            } else if path.extension().is_some_and(|extension| extension == "md") {
                pages.push(path);
            }
        }
    }
    pages.sort();
    pages
}

/// A fenced block: its info string, its first line's index (after the
/// fence) and its lines.
struct Fence<'a> {
    info: &'a str,
    first_line: usize,
    lines: Vec<&'a str>,
}

/// The fenced blocks of `text`, and its lines outside them.
fn fences(text: &str) -> (Vec<Fence<'_>>, Vec<(usize, &str)>) {
    let mut blocks = Vec::new();
    let mut prose = Vec::new();
    // The open block's fence (three or more backticks or tildes) and the block.
    let mut open: Option<(&str, Fence<'_>)> = None;
    for (index, line) in text.lines().enumerate() {
        let trimmed = line.trim();
        let fence_of = |marker: char| trimmed.chars().take_while(|&c| c == marker).count();
        match &mut open {
            Some((fence, block)) => {
                let closes = trimmed.len() >= fence.len() && trimmed.chars().all(|c| fence.starts_with(c));
                if closes {
                    blocks.push(open.take().expect("a block is open").1);
                } else {
                    block.lines.push(line);
                }
            }
            None => match ['`', '~'].into_iter().map(|marker| (marker, fence_of(marker))).find(|&(_, n)| n >= 3) {
                Some((_, length)) => {
                    let (fence, info) = trimmed.split_at(length);
                    open = Some((fence, Fence { info: info.trim(), first_line: index + 1, lines: Vec::new() }));
                }
                None => prose.push((index, line)),
            },
        }
    }
    (blocks, prose)
}

/// The targets of the links and images on a line of prose, outside inline
/// code: `[text](target)`, `![alt](target "title")` and `[label]: target`.
fn link_targets(line: &str) -> Vec<String> {
    let mut outside_code = String::new();
    for (index, part) in line.split('`').enumerate() {
        if index % 2 == 0 {
            outside_code.push_str(part);
        } else {
            outside_code.push_str(&" ".repeat(part.len() + 2));
        }
    }
    let mut targets = Vec::new();
    let mut rest = outside_code.as_str();
    while let Some(at) = rest.find("](") {
        let after = &rest[at + 2..];
        let Some(end) = after.find(')') else { break };
        let target = after[..end].split_whitespace().next().unwrap_or("").trim_matches(['<', '>']);
        targets.push(target.to_string());
        rest = &after[end..];
    }
    if let Some(definition) = outside_code.trim_start().strip_prefix('[')
        && let Some((_, target)) = definition.split_once("]: ")
    {
        targets.push(target.split_whitespace().next().unwrap_or("").to_string());
    }
    targets
}

/// Whether `target` names something outside the project (a URL, an
/// e-mail) or only an anchor of its own page.
fn is_external(target: &str) -> bool {
    target.is_empty() || target.starts_with('#') || target.contains("://") || target.starts_with("mailto:")
}

#[test]
fn every_relative_link_and_image_of_the_readme_and_the_book_resolves() {
    let mut broken = Vec::new();
    let mut checked = 0;
    for page in pages() {
        let text = std::fs::read_to_string(&page).expect("reads");
        let folder = page.parent().expect("a folder");
        for (index, line) in fences(&text).1 {
            for target in link_targets(line).into_iter().filter(|target| !is_external(target)) {
                checked += 1;
                let path = target.split('#').next().expect("a part");
                if !folder.join(path).exists() {
                    broken.push(format!("{}:{}: {target}", page.display(), index + 1));
                }
            }
        }
        // The book's includes ({{#include FILE}}) resolve too.
        for (index, line) in text.lines().enumerate() {
            if let Some(rest) = line.trim().strip_prefix("{{#include ") {
                let file = rest.trim_end_matches("}}").split(':').next().expect("a file").trim();
                checked += 1;
                if !folder.join(file).exists() {
                    broken.push(format!("{}:{}: include {file}", page.display(), index + 1));
                }
            }
        }
    }
    assert!(broken.is_empty(), "links that name no file:\n{}", broken.join("\n"));
    assert!(checked > 20, "only {checked} links found: is the scan reading the pages?");
}

/// Whether `actual` (a line) matches `expected`, where `[..]` stands for any text.
fn line_matches(expected: &str, actual: &str) -> bool {
    let mut parts = expected.split("[..]");
    let first = parts.next().expect("a part");
    let Some(mut rest) = actual.strip_prefix(first) else { return false };
    let parts: Vec<&str> = parts.collect();
    for (index, part) in parts.iter().enumerate() {
        if index == parts.len() - 1 {
            return rest.ends_with(part);
        }
        match rest.find(part) {
            Some(at) => rest = &rest[at + part.len()..],
            None => return false,
        }
    }
    rest.is_empty()
}

/// Whether the lines `actual` match `expected`, where a line `...` stands
/// for any number of lines.
fn lines_match(expected: &[&str], actual: &[&str]) -> bool {
    match expected.split_first() {
        None => actual.is_empty(),
        Some((&"...", rest)) => (0..=actual.len()).any(|skip| lines_match(rest, &actual[skip..])),
        Some((line, rest)) => {
            actual.split_first().is_some_and(|(first, others)| line_matches(line, first) && lines_match(rest, others))
        }
    }
}

/// The words of a command line: split at white space, with '…' and "…"
/// quoting.
fn words(command: &str) -> Vec<String> {
    let mut words = Vec::new();
    let mut word: Option<String> = None;
    let mut quote = None;
    for c in command.chars() {
        match (quote, c) {
            (Some(open), c) if c == open => quote = None,
            (Some(_), c) => word.get_or_insert_default().push(c),
            (None, '\'' | '"') => {
                quote = Some(c);
                word.get_or_insert_default();
            }
            (None, c) if c.is_whitespace() => words.extend(word.take()),
            (None, c) => word.get_or_insert_default().push(c),
        }
    }
    words.extend(word);
    words
}

/// One example: its command, its expected lines, and where the expected
/// lines sit in the page (to rewrite them).
struct Example {
    command: String,
    expected: Vec<String>,
    expect_failure: bool,
    lines: std::ops::Range<usize>,
}

fn examples(fence: &Fence<'_>) -> Vec<Example> {
    let mut examples: Vec<Example> = Vec::new();
    for (offset, line) in fence.lines.iter().enumerate() {
        let index = fence.first_line + offset;
        if let Some(command) = line.strip_prefix("$ ") {
            examples.push(Example {
                command: command.to_string(),
                expected: Vec::new(),
                expect_failure: false,
                lines: index + 1..index + 1,
            });
        } else if let Some(example) = examples.last_mut() {
            example.lines.end = index + 1;
            match line.trim_end() {
                "? failed" => example.expect_failure = true,
                expected => example.expected.push(expected.to_string()),
            }
        }
    }
    examples
}

/// A scratch folder where the project's folders the examples read are
/// visible under their names.
fn scratch() -> tempfile::TempDir {
    let dir = tempfile::tempdir().expect("temp dir");
    for name in ["presets", "shaders", "assets", "tests"] {
        std::os::unix::fs::symlink(common::project(name), dir.path().join(name)).expect("links");
    }
    dir
}

/// What `command` printed, run in `folder`, with the folder's own path
/// taken out; and whether it succeeded.
fn run(command: &str, folder: &Path) -> (Vec<String>, bool) {
    let words = words(command);
    let is_setting = |word: &&String| word.split_once('=').is_some_and(|(name, _)| is_variable_name(name));
    let settings: Vec<(&str, &str)> =
        words.iter().take_while(is_setting).filter_map(|word| word.split_once('=')).collect();
    let (program, arguments) = words[settings.len()..].split_first().expect("a command");
    assert_eq!(program, "shaderlab", "only shaderlab's own commands are run: {command}");
    let output = std::process::Command::new(env!("CARGO_BIN_EXE_shaderlab"))
        .args(arguments)
        .envs(settings)
        .current_dir(folder)
        .output()
        .expect("runs");
    let printed = format!("{}{}", String::from_utf8_lossy(&output.stdout), String::from_utf8_lossy(&output.stderr));
    let place = format!("{}/", folder.display());
    let lines: Vec<String> = printed.replace(&place, "").lines().map(|line| line.trim_end().to_string()).collect();
    let end = lines.iter().rposition(|line| !line.is_empty()).map_or(0, |last| last + 1);
    (lines[..end].to_vec(), output.status.success())
}

/// An environment variable's name as a shell takes one before a command.
fn is_variable_name(name: &str) -> bool {
    name.chars().next().is_some_and(|first| first.is_ascii_uppercase() || first == '_')
        && name.chars().all(|c| c.is_ascii_uppercase() || c.is_ascii_digit() || c == '_')
}

#[test]
fn every_command_line_example_of_the_readme_and_the_book_runs_as_written() {
    let bless = std::env::var_os("SHADERLAB_BLESS").is_some();
    let mut failures = Vec::new();
    let mut ran = 0;
    for page in pages() {
        let text = std::fs::read_to_string(&page).expect("reads");
        let (blocks, _) = fences(&text);
        let runnable: Vec<Example> = blocks.iter().filter(|fence| fence.info == "console").flat_map(examples).collect();
        if runnable.is_empty() {
            continue;
        }
        let folder = scratch();
        let mut rewrites = Vec::new();
        for example in runnable {
            ran += 1;
            let (printed, succeeded) = run(&example.command, folder.path());
            let expected: Vec<&str> = example.expected.iter().map(String::as_str).collect();
            let shown: Vec<&str> = printed.iter().map(String::as_str).collect();
            if lines_match(&expected, &shown) && succeeded != example.expect_failure {
                continue;
            }
            let mut replacement = printed.clone();
            if !succeeded {
                replacement.push("? failed".to_string());
            }
            failures.push(format!(
                "{}:{}: $ {}\n--- expected ({}):\n{}\n--- printed ({}):\n{}",
                page.display(),
                example.lines.start,
                example.command,
                if example.expect_failure { "to fail" } else { "to succeed" },
                example.expected.join("\n"),
                if succeeded { "succeeded" } else { "failed" },
                printed.join("\n")
            ));
            rewrites.push((example.lines, replacement));
        }
        if bless && !rewrites.is_empty() {
            let mut lines: Vec<String> = text.lines().map(str::to_string).collect();
            for (range, replacement) in rewrites.into_iter().rev() {
                lines.splice(range, replacement);
            }
            std::fs::write(&page, lines.join("\n") + "\n").expect("rewrites the page");
        }
    }
    assert!(ran > 10, "only {ran} examples found");
    assert!(
        failures.is_empty() || bless,
        "{} examples differ (SHADERLAB_BLESS=1 rewrites them):\n\n{}",
        failures.len(),
        failures.join("\n\n")
    );
}

/// Each subcommand of the binary has its page in the book, whose reference
/// section is its `--help` (checked as an example above).
#[test]
fn every_subcommand_has_a_book_page_with_its_help() {
    let output = common::binary().arg("--help").output().expect("runs");
    let help = String::from_utf8_lossy(&output.stdout);
    let commands: Vec<&str> = help
        .split("Commands:")
        .nth(1)
        .expect("a list of commands")
        .lines()
        .skip(1)
        .take_while(|line| !line.trim().is_empty())
        .filter_map(|line| line.split_whitespace().next())
        .filter(|&name| name != "help")
        .collect();
    assert!(commands.len() >= 10, "{commands:?}");
    for command in commands {
        let page = common::project(&format!("docs/cli/{command}.md"));
        let text = std::fs::read_to_string(&page).unwrap_or_else(|_| panic!("{} is missing", page.display()));
        assert!(text.contains(&format!("$ shaderlab {command} --help")), "{} shows no --help", page.display());
    }
}

#[test]
fn the_example_matcher_reads_the_wildcards_as_documented() {
    assert!(lines_match(&["a", "...", "d"], &["a", "b", "c", "d"]));
    assert!(lines_match(&["a", "..."], &["a"]));
    assert!(!lines_match(&["a"], &["a", "b"]));
    assert!(line_matches("took [..] ms", "took 1.5 ms"));
    assert!(line_matches("[..]", "anything"));
    assert!(!line_matches("took [..] ms", "took 1.5 s"));
    assert_eq!(
        words("render 'a b.ron' -o \"x y.png\" --size 64x32"),
        ["render", "a b.ron", "-o", "x y.png", "--size", "64x32"]
    );
    let text = "prose [a](x.md) `[b](not.md)`\n```console\n$ shaderlab --help\n...\n```\n![c](img.png \"title\")\n";
    let (blocks, prose) = fences(text);
    assert_eq!(blocks.len(), 1);
    assert_eq!(blocks[0].lines, ["$ shaderlab --help", "..."]);
    let targets: Vec<String> = prose.iter().flat_map(|(_, line)| link_targets(line)).collect();
    assert_eq!(targets, ["x.md", "img.png"]);
}
