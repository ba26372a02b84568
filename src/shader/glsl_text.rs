//! Reading GLSL source as text, for the rewrites that run before naga's
//! parser (the legacy dialect's translation, the Shadertoy workarounds):
//! comments blanked with every offset kept, the identifiers outside
//! preprocessor lines, and the arguments of a call.

use std::ops::Range;

/// `text` with each carriage return that no line feed follows made one: a
/// file of old Mac line ends (`\r` alone) is lines to naga's preprocessor,
/// and so to every reader of shaderlab's, which split at `\n`. One byte for
/// one, so every offset stays the file's.
pub(super) fn lone_cr_as_lf(text: &str) -> std::borrow::Cow<'_, str> {
    if !text.contains('\r') {
        return std::borrow::Cow::Borrowed(text);
    }
    let bytes = text.as_bytes();
    let unified: String = text
        .char_indices()
        .map(|(at, c)| if c == '\r' && bytes.get(at + 1) != Some(&b'\n') { '\n' } else { c })
        .collect();
    std::borrow::Cow::Owned(unified)
}

/// `text` with its comments turned to spaces (newlines kept), so that every
/// byte offset is the original's.
pub(super) fn without_comments(text: &str) -> String {
    let bytes = text.as_bytes();
    let mut out = String::with_capacity(text.len());
    let mut i = 0;
    while i < bytes.len() {
        let rest = &text[i..];
        let end = if rest.starts_with("//") {
            rest.find('\n').map_or(text.len(), |at| i + at)
        } else if let Some(inside) = rest.strip_prefix("/*") {
            inside.find("*/").map_or(text.len(), |at| i + 2 + at + 2)
        } else {
            let c = rest.chars().next().unwrap_or(' ');
            out.push(c);
            i += c.len_utf8();
            continue;
        };
        // A space per byte, so that a character of several bytes keeps its width.
        out.extend(text[i..end].bytes().map(|b| if b == b'\n' { '\n' } else { ' ' }));
        i = end;
    }
    out
}

/// `code` (comments blanked) with each `#define`'s body left as code and
/// the rest of every directive line blanked (the `#define`, the macro's
/// name and parameters), so the scanners below read what a macro expands
/// to as code: a rewrite of texture reads or of `gl_FragCoord` reaches the
/// reads a macro makes (`#define tex(a, b) textureLod(a, b, 0.)`), and
/// never a macro's own name and parameters (`#define texture(s, u) …`).
pub(super) fn with_macro_bodies(code: &str) -> String {
    code.split_inclusive('\n')
        .map(|line| {
            let Some(directive) = line.trim_start().strip_prefix('#') else { return line.to_string() };
            let blank = |text: &str| text.chars().map(|c| if c == '\n' { '\n' } else { ' ' }).collect::<String>();
            let Some(after_define) = directive.trim_start().strip_prefix("define") else { return blank(line) };
            let name_start = line.len() - after_define.trim_start().len();
            let name_end =
                name_start + line[name_start..].find(|c: char| !is_ident(c)).unwrap_or(line.len() - name_start);
            // A function-like macro's parameters touch its name.
            let body_start = match line[name_end..].starts_with('(') {
                true => line[name_end..].find(')').map_or(line.len(), |close| name_end + close + 1),
                false => name_end,
            };
            format!("{}{}", blank(&line[..body_start]), &line[body_start..])
        })
        .collect()
}

/// A `#define` in one file: its name, its parameters where it is
/// function-like (each name with its place in the parameter list), and its
/// body, to the end of its line and of the lines a `\` continues it on.
pub(super) struct MacroDefinition {
    pub name: String,
    pub parameters: Option<Vec<(String, Range<usize>)>>,
    pub body: Range<usize>,
}

impl MacroDefinition {
    /// Its body in `code` as one line, the continuing `\`s taken out.
    pub(crate) fn body_text(&self, code: &str) -> String {
        code[self.body.clone()]
            .lines()
            .map(|line| line.trim_end().trim_end_matches('\\'))
            .collect::<String>()
            .trim()
            .to_string()
    }
}

/// Every `#define` of `code` (comments blanked), object-like and function-like.
pub(super) fn macro_definitions(code: &str) -> Vec<MacroDefinition> {
    let mut found = Vec::new();
    let mut offset = 0;
    let lines: Vec<&str> = code.split_inclusive('\n').collect();
    let mut index = 0;
    while index < lines.len() {
        let (start, line) = (offset, lines[index]);
        // The logical line: this one and those a trailing `\` continues it on.
        let mut end = start + line.len();
        let mut last = line;
        while last.trim_end().ends_with('\\') && index + 1 < lines.len() {
            index += 1;
            last = lines[index];
            end += last.len();
        }
        offset = end;
        index += 1;
        let Some(after_hash) = line.trim_start().strip_prefix('#') else { continue };
        let Some(after_define) = after_hash.trim_start().strip_prefix("define") else { continue };
        let named = after_define.trim_start();
        let name_length = named.find(|c: char| !is_ident(c)).unwrap_or(named.len());
        if name_length == 0 || named.len() == after_define.len() {
            continue;
        }
        let name = named[..name_length].to_string();
        let name_end = start + (line.len() - named.len()) + name_length;
        if !named[name_length..].starts_with('(') {
            found.push(MacroDefinition { name, parameters: None, body: name_end..end });
            continue;
        }
        let open = name_end;
        let Some(close) = code[open..end].find(')').map(|at| open + at) else { continue };
        let mut parameters = Vec::new();
        let mut at = open + 1;
        for parameter in code[open + 1..close].split(',') {
            let parameter_name = parameter.trim();
            let place = at + (parameter.len() - parameter.trim_start().len());
            if !parameter_name.is_empty() {
                parameters.push((parameter_name.to_string(), place..place + parameter_name.len()));
            }
            at += parameter.len() + 1;
        }
        found.push(MacroDefinition { name, parameters: Some(parameters), body: close + 1..end });
    }
    found
}

/// The names the `texts` (a pass and its Common code) define as
/// function-like macros, `#define NAME(…) …`: a call of one is the macro's
/// use, not a call of the function it may be named after
/// (`#define texture(s, u) textureLod(s, u, 0.)` in Common).
pub(super) fn function_like_macros(texts: &[&str]) -> Vec<String> {
    texts
        .iter()
        .flat_map(|text| macro_definitions(&without_comments(text)))
        .filter(|definition| definition.parameters.is_some())
        .map(|definition| definition.name)
        .collect()
}

pub(super) fn is_ident(c: char) -> bool {
    c.is_ascii_alphanumeric() || c == '_'
}

/// Every identifier of `code` outside preprocessor lines, with its offset.
pub(super) fn identifiers(code: &str) -> Vec<(usize, &str)> {
    let mut found = Vec::new();
    let mut offset = 0;
    for line in code.split_inclusive('\n') {
        if !line.trim_start().starts_with('#') {
            let mut chars = line.char_indices().peekable();
            while let Some((at, c)) = chars.next() {
                if c.is_ascii_alphabetic() || c == '_' {
                    let mut end = at + 1;
                    while let Some(&(next, c)) = chars.peek().filter(|(_, c)| is_ident(*c)) {
                        end = next + c.len_utf8();
                        chars.next();
                    }
                    found.push((offset + at, &line[at..end]));
                } else if c.is_ascii_digit() {
                    while chars.peek().is_some_and(|&(_, c)| is_ident(c) || c == '.') {
                        chars.next();
                    }
                }
            }
        }
        offset += line.len();
    }
    found
}

/// Every call `NAME(…)` in `code` (comments blanked) whose name `named`
/// accepts, outside preprocessor lines — white space may stand between the
/// name and its `(`, as GLSL allows (`texture (txBuf, uv)`): where the
/// name starts, the name, and its arguments' ranges.
pub(super) fn calls(code: &str, named: impl Fn(&str) -> bool) -> Vec<(usize, &str, Vec<Range<usize>>)> {
    identifiers(code)
        .into_iter()
        .filter(|&(_, name)| named(name))
        .filter_map(|(at, name)| {
            let after = &code[at + name.len()..];
            let open = at + name.len() + (after.len() - after.trim_start().len());
            code[open..].starts_with('(').then_some(())?;
            call_arguments(code, open).map(|(arguments, _)| (at, name, arguments))
        })
        .collect()
}

/// The byte ranges of the arguments of the call whose `(` is at `open` in
/// `code` (comments already blanked), each trimmed, and the offset of its
/// `)`; `None` where the call does not close.
pub(super) fn call_arguments(code: &str, open: usize) -> Option<(Vec<Range<usize>>, usize)> {
    let mut depth = 0i32;
    for (offset, c) in code[open + 1..].char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' if depth == 0 => {
                let close = open + 1 + offset;
                return Some((parts(code, open + 1..close), close));
            }
            ')' | ']' | '}' => depth -= 1,
            ';' if depth == 0 => return None,
            _ => {}
        }
    }
    None
}

/// `range` of `code` cut at the commas of its own depth, each part trimmed;
/// no part where it is blank.
pub(super) fn parts(code: &str, range: Range<usize>) -> Vec<Range<usize>> {
    if code[range.clone()].trim().is_empty() {
        return Vec::new();
    }
    let mut parts = Vec::new();
    let mut depth = 0i32;
    let mut start = range.start;
    for (offset, c) in code[range.clone()].char_indices() {
        let at = range.start + offset;
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => depth -= 1,
            ',' if depth == 0 => {
                parts.push(trimmed(code, start..at));
                start = at + 1;
            }
            _ => {}
        }
    }
    parts.push(trimmed(code, start..range.end));
    parts
}

/// `range` of `code` without the white space at its ends.
fn trimmed(code: &str, range: Range<usize>) -> Range<usize> {
    let text = &code[range.clone()];
    let start = range.start + (text.len() - text.trim_start().len());
    start..(range.end - (text.len() - text.trim_end().len())).max(start)
}

/// The offset of the bracket that closes the one at `open`.
pub(super) fn matching_close(code: &str, open: usize) -> Option<usize> {
    let mut depth = 0i32;
    for (offset, c) in code[open..].char_indices() {
        match c {
            '(' | '[' | '{' => depth += 1,
            ')' | ']' | '}' => {
                depth -= 1;
                if depth == 0 {
                    return Some(open + offset);
                }
            }
            _ => {}
        }
    }
    None
}

/// `text` with comments and preprocessor lines blanked, offsets kept. A
/// `#define` ends the statement before it (its `#` read as `;`): the lines
/// a `\` continues a macro's body on stay code, and one macro's body (an
/// array's constructor) must not run into the next one's (a declaration).
/// The continuing `\` is blanked too.
pub(super) fn code_of(text: &str) -> String {
    without_comments(text)
        .split_inclusive('\n')
        .map(|line| {
            let directive = line.trim_start();
            if !directive.starts_with('#') {
                return line.replace('\\', " ");
            }
            let indent = line.len() - directive.len();
            let boundary = if directive[1..].trim_start().starts_with("define") { ";" } else { " " };
            let end = if line.ends_with('\n') { "\n" } else { "" };
            let rest = directive.len() - 1 - end.len();
            format!("{}{boundary}{}{end}", " ".repeat(indent), " ".repeat(rest))
        })
        .collect()
}

/// The `;` that ends the statement going on at `from`, at its own depth.
pub(super) fn statement_end(code: &str, from: usize) -> Option<usize> {
    let mut depth = 0i32;
    for (offset, c) in code[from..].char_indices() {
        match c {
            '(' | '[' => depth += 1,
            ')' | ']' => depth -= 1,
            ';' if depth == 0 => return Some(from + offset),
            '{' | '}' => return None,
            _ => {}
        }
    }
    None
}

/// Applies `edits` (ranges of `text` and their replacements, none
/// overlapping) to `text`.
pub(super) fn apply_edits(text: &str, mut edits: Vec<(Range<usize>, String)>) -> String {
    edits.sort_by_key(|(range, _)| range.start);
    let mut out = String::with_capacity(text.len() + 64 * edits.len());
    let mut copied = 0;
    for (range, replacement) in edits {
        if range.start < copied {
            continue;
        }
        out.push_str(&text[copied..range.start]);
        out.push_str(&replacement);
        copied = range.end;
    }
    out.push_str(&text[copied..]);
    out
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn comments_are_blanked_in_place_and_calls_split_at_their_own_depth() {
        let text = "f(a, g(b, c) /* x, y */, d[1, 2]) // e\n";
        let code = without_comments(text);
        assert_eq!(code.len(), text.len());
        assert!(!code.contains('x') && !code.contains('e'));
        let (arguments, close) = call_arguments(&code, 1).expect("closes");
        let texts: Vec<&str> = arguments.iter().map(|range| &code[range.clone()]).collect();
        assert_eq!(texts, ["a", "g(b, c)", "d[1, 2]"]);
        assert_eq!(close, text.find(") //").unwrap());
        assert_eq!(matching_close(&code, 1), Some(close));
        assert_eq!(call_arguments("f()", 1), Some((vec![], 2)));
        assert_eq!(apply_edits("abcdef", vec![(4..5, "E".into()), (0..1, "AA".into())]), "AAbcdEf");
    }
}
