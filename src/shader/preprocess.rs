//! GLSL's preprocessor as shaderlab runs it before naga's: `#define` (object-
//! and function-like), `#undef`, and `#if`/`#ifdef`/`#ifndef`/`#elif`/
//! `#else`/`#endif`, over the text with its comments blanked. It has two
//! jobs.
//!
//! - **A bound.** naga's preprocessor (pp-rs) expands a macro's arguments
//!   whole before it yields a token, so a macro that doubles itself forty
//!   times never returns. Here every token made, in an argument or a body,
//!   counts against `MAX_EXPANDED_TOKENS`, invocations nest at most
//!   `MAX_MACRO_DEPTH` deep and conditionals `MAX_CONDITIONAL_DEPTH`: past
//!   one, the text is refused at the outermost invocation, naming the macro
//!   and the limit, before naga sees it.
//! - **What the code says.** The tokens that survive the conditionals and
//!   the macros: a Shadertoy pass's entry point and the channels it reads,
//!   however its Common code spells them (`#define A(U) texture(iChannel0, U)`),
//!   and the nesting the parser will meet (`limits.rs`).
//!
//! Each token made by a macro carries the offset of the invocation it came
//! from at the top level, so whatever is said of it lands on that line.
//! A directive this reader does not understand is passed over: naga's
//! preprocessor is still the one that decides what the text means, and
//! reports what is wrong with it.

use std::collections::HashMap;
use std::rc::Rc;

use super::glsl_text::{lone_cr_as_lf, without_comments};
use super::limits::Crossed;
use super::pp_condition::evaluate_condition;
use super::tokens::{Token, TokenKind, tokens};

/// The most tokens expanding a text may make, arguments and bodies counted
/// as they are made. Real shaders make a few tens of thousands
/// (`docs/limits.md`).
pub const MAX_EXPANDED_TOKENS: usize = 1 << 19;
/// The deepest macro invocations may nest (a macro used in a macro's body
/// or argument is one level deeper).
pub const MAX_MACRO_DEPTH: usize = 128;
/// The deepest `#if` blocks may nest.
pub const MAX_CONDITIONAL_DEPTH: usize = 256;

struct Macro {
    /// `None` for an object-like macro.
    params: Option<Vec<String>>,
    body: Vec<Token>,
}

/// One `#if` block being read.
struct Conditional {
    /// The block this one stands in is read.
    outer_active: bool,
    /// One of its branches was taken already.
    taken: bool,
    /// The branch now read is taken.
    active: bool,
}

struct Preprocessor {
    macros: HashMap<String, Rc<Macro>>,
    /// The macros being expanded, innermost last (`None` an argument being
    /// expanded): none expands inside itself.
    expanding: Vec<Option<String>>,
    /// How deep invocations and arguments nest now.
    depth: usize,
    /// Tokens made so far.
    made: usize,
    /// The outermost invocation being expanded, for a refusal.
    outermost: Option<(String, usize)>,
    conditionals: Vec<Conditional>,
    output: Vec<Token>,
}

/// The tokens of `text` after its conditionals and macros, or the limit it
/// crossed; each token's offset is in `text`.
pub fn preprocess(text: &str) -> Result<Vec<Token>, Crossed> {
    let (spliced, origins) = spliced(&lone_cr_as_lf(text));
    let placed = |at: usize| origins.get(at).copied().unwrap_or(text.len());
    match preprocess_spliced(&spliced) {
        Ok(tokens) => Ok(tokens.into_iter().map(|token| Token { at: placed(token.at), ..token }).collect()),
        Err(crossed) => Err(Crossed { at: placed(crossed.at), ..crossed }),
    }
}

/// `text` with every backslash that ends a line deleted with its line end,
/// as GLSL's preprocessor does first (and naga's: a name or a directive may
/// go on over the next line), and the offset in `text` of each byte kept.
fn spliced(text: &str) -> (String, Vec<usize>) {
    let mut joined = String::with_capacity(text.len());
    let mut origins = Vec::with_capacity(text.len());
    let mut rest = text;
    let mut offset = 0;
    while let Some(at) = rest.find('\\') {
        let after = &rest[at + 1..];
        let line_end = if after.starts_with("\r\n") || after.starts_with("\n\r") {
            2
        } else if after.starts_with('\n') || after.starts_with('\r') {
            1
        } else {
            0
        };
        let kept = if line_end == 0 { at + 1 } else { at };
        joined.push_str(&rest[..kept]);
        origins.extend(offset..offset + kept);
        let skipped = at + 1 + line_end;
        rest = &rest[skipped..];
        offset += skipped;
    }
    joined.push_str(rest);
    origins.extend(offset..offset + rest.len());
    (joined, origins)
}

/// `preprocess` on text whose lines are spliced already.
fn preprocess_spliced(text: &str) -> Result<Vec<Token>, Crossed> {
    let code = without_comments(text);
    let mut preprocessor = Preprocessor {
        macros: HashMap::new(),
        expanding: Vec::new(),
        depth: 0,
        made: 0,
        outermost: None,
        conditionals: Vec::new(),
        output: Vec::new(),
    };
    let mut chunk: Vec<Token> = Vec::new();
    let mut offset = 0;
    for line in code.split_inclusive('\n') {
        let start = offset;
        offset += line.len();
        if !line.trim_start().starts_with('#') {
            if preprocessor.active() {
                chunk.extend(tokens(line, start));
            }
            continue;
        }
        let directive = tokens(line, start);
        let code_so_far = std::mem::take(&mut chunk);
        preprocessor.expand_into_output(&code_so_far)?;
        preprocessor.directive(&directive)?;
    }
    preprocessor.expand_into_output(&chunk)?;
    Ok(preprocessor.output)
}

impl Preprocessor {
    fn active(&self) -> bool {
        self.conditionals.last().is_none_or(|conditional| conditional.active)
    }

    fn expand_into_output(&mut self, chunk: &[Token]) -> Result<(), Crossed> {
        let mut output = std::mem::take(&mut self.output);
        let expanded = self.expand(chunk, &mut output, None);
        self.output = output;
        expanded
    }

    /// Reads one directive line (its `#` first).
    fn directive(&mut self, line: &[Token]) -> Result<(), Crossed> {
        let Some(name) = line.get(1).filter(|token| token.is_identifier()) else { return Ok(()) };
        let rest = &line[2..];
        match name.text.as_str() {
            "ifdef" | "ifndef" | "if" => {
                if self.conditionals.len() >= MAX_CONDITIONAL_DEPTH {
                    return Err(Crossed {
                        at: line[0].at,
                        length: 1,
                        message: format!(
                            "#if blocks nest deeper than {MAX_CONDITIONAL_DEPTH} (shaderlab's limit on conditional nesting)"
                        ),
                    });
                }
                let outer_active = self.active();
                let holds = outer_active && self.holds(name.text.as_str(), rest)?;
                self.conditionals.push(Conditional { outer_active, taken: holds, active: holds });
            }
            "elif" => {
                let take = self.conditionals.last().is_some_and(|c| c.outer_active && !c.taken);
                let holds = take && self.holds("if", rest)?;
                if let Some(conditional) = self.conditionals.last_mut() {
                    conditional.active = holds;
                    conditional.taken |= holds;
                }
            }
            "else" => {
                if let Some(conditional) = self.conditionals.last_mut() {
                    conditional.active = conditional.outer_active && !conditional.taken;
                    conditional.taken = true;
                }
            }
            "endif" => {
                self.conditionals.pop();
            }
            "define" if self.active() => self.define(rest),
            "undef" if self.active() => {
                if let Some(name) = rest.first() {
                    self.macros.remove(&name.text);
                }
            }
            _ => {}
        }
        Ok(())
    }

    /// `#define NAME body` or `#define NAME(a, b) body`: function-like only
    /// where the `(` touches the name.
    fn define(&mut self, rest: &[Token]) {
        let Some(name) = rest.first().filter(|token| token.is_identifier()) else { return };
        let touching = rest.get(1).is_some_and(|open| open.is("(") && open.at == name.at + name.text.len());
        if !touching {
            self.macros.insert(name.text.clone(), Rc::new(Macro { params: None, body: rest[1..].to_vec() }));
            return;
        }
        let Some(close) = rest.iter().position(|token| token.is(")")) else { return };
        let params =
            rest[2..close].iter().filter(|token| token.is_identifier()).map(|token| token.text.clone()).collect();
        let body = rest[close + 1..].to_vec();
        self.macros.insert(name.text.clone(), Rc::new(Macro { params: Some(params), body }));
    }

    /// Whether `#ifdef`, `#ifndef` or `#if` with `rest` holds.
    fn holds(&mut self, directive: &str, rest: &[Token]) -> Result<bool, Crossed> {
        let defined = |name: Option<&Token>| name.is_some_and(|name| self.macros.contains_key(&name.text));
        match directive {
            "ifdef" => return Ok(defined(rest.first())),
            "ifndef" => return Ok(!defined(rest.first())),
            _ => {}
        }
        // `defined X` and `defined(X)` are answered before macros expand.
        let mut answered = Vec::with_capacity(rest.len());
        let mut i = 0;
        while i < rest.len() {
            if rest[i].is("defined") {
                let bracketed = rest.get(i + 1).is_some_and(|token| token.is("("));
                let name = rest.get(if bracketed { i + 2 } else { i + 1 });
                let value = if defined(name) { "1" } else { "0" };
                answered.push(Token { kind: TokenKind::Number, text: value.to_string(), at: rest[i].at });
                i += if bracketed { 4 } else { 2 };
            } else {
                answered.push(rest[i].clone());
                i += 1;
            }
        }
        let mut expanded = Vec::new();
        self.expand(&answered, &mut expanded, None)?;
        Ok(evaluate_condition(&expanded).is_some_and(|value| value != 0))
    }

    /// Appends `input` to `out` with its macros expanded. `origin` is the
    /// offset of the outermost invocation the tokens come from.
    fn expand(&mut self, input: &[Token], out: &mut Vec<Token>, origin: Option<usize>) -> Result<(), Crossed> {
        let mut i = 0;
        while i < input.len() {
            let token = &input[i];
            let invoked = token
                .is_identifier()
                .then(|| self.macros.get(&token.text))
                .flatten()
                .filter(|_| !self.expanding.iter().flatten().any(|name| *name == token.text))
                .cloned();
            let Some(definition) = invoked else {
                self.count(token, origin)?;
                out.push(Token { at: origin.unwrap_or(token.at), ..token.clone() });
                i += 1;
                continue;
            };
            let at = origin.unwrap_or(token.at);
            let body = match &definition.params {
                None => {
                    i += 1;
                    definition.body.clone()
                }
                Some(params) => {
                    let Some((arguments, close)) = arguments_at(input, i + 1) else {
                        // A function-like macro's name with no call after it is a plain name.
                        self.count(token, origin)?;
                        out.push(Token { at, ..token.clone() });
                        i += 1;
                        continue;
                    };
                    i = close + 1;
                    // An argument is expanded before it is put in, the macro
                    // itself still expandable there (`f(f(x))`), one level deeper.
                    self.enter(&token.text, false, at)?;
                    let mut expanded_arguments = Vec::with_capacity(arguments.len());
                    for argument in arguments {
                        let mut expanded = Vec::new();
                        self.expand(argument, &mut expanded, Some(at))?;
                        expanded_arguments.push(expanded);
                    }
                    self.leave();
                    let mut body = Vec::with_capacity(definition.body.len());
                    for part in &definition.body {
                        match params.iter().position(|param| part.is_identifier() && *param == part.text) {
                            Some(index) => {
                                let argument = expanded_arguments.get(index).map_or(&[][..], Vec::as_slice);
                                for made in argument {
                                    self.count(made, Some(at))?;
                                }
                                body.extend_from_slice(argument);
                            }
                            None => body.push(part.clone()),
                        }
                    }
                    body
                }
            };
            self.enter(&token.text, true, at)?;
            self.expand(&body, out, Some(at))?;
            self.leave();
        }
        Ok(())
    }

    /// One level deeper: into the body of the macro `name` (`disable`: it
    /// does not expand inside itself), or into an argument of it.
    fn enter(&mut self, name: &str, disable: bool, at: usize) -> Result<(), Crossed> {
        if self.depth >= MAX_MACRO_DEPTH {
            let outermost = self.outermost.as_ref().map_or("", |(name, _)| name.as_str());
            return Err(Crossed {
                at,
                length: 1,
                message: format!(
                    "the macro `{outermost}` nests macro invocations deeper than {MAX_MACRO_DEPTH} (shaderlab's limit on macro nesting)"
                ),
            });
        }
        if self.depth == 0 {
            self.outermost = Some((name.to_string(), at));
        }
        self.depth += 1;
        self.expanding.push(disable.then(|| name.to_string()));
        Ok(())
    }

    fn leave(&mut self) {
        self.depth -= 1;
        self.expanding.pop();
    }

    /// Counts one token made against the budget.
    fn count(&mut self, token: &Token, origin: Option<usize>) -> Result<(), Crossed> {
        self.made += 1;
        if self.made <= MAX_EXPANDED_TOKENS {
            return Ok(());
        }
        let (what, at) = match &self.outermost {
            Some((name, at)) if origin.is_some() => (format!("the macro `{name}` expands"), *at),
            _ => ("the text expands".to_string(), token.at),
        };
        Err(Crossed {
            at,
            length: 1,
            message: format!(
                "{what} past {MAX_EXPANDED_TOKENS} tokens (shaderlab's limit on macro expansion): a macro that doubles itself, or one used too often"
            ),
        })
    }
}

/// The arguments of the call whose `(` is `input[open]`, each a slice of
/// tokens, and the index of its `)`; `None` where there is no call.
fn arguments_at(input: &[Token], open: usize) -> Option<(Vec<&[Token]>, usize)> {
    if !input.get(open)?.is("(") {
        return None;
    }
    let mut depth = 0usize;
    let mut arguments = Vec::new();
    let mut start = open + 1;
    for (index, token) in input.iter().enumerate().skip(open + 1) {
        match token.text.as_str() {
            "(" => depth += 1,
            ")" if depth == 0 => {
                if index > open + 1 || !arguments.is_empty() {
                    arguments.push(&input[start..index]);
                }
                return Some((arguments, index));
            }
            ")" => depth -= 1,
            "," if depth == 0 => {
                arguments.push(&input[start..index]);
                start = index + 1;
            }
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A macro doubling itself 39 times (`B1` … `B39`), its lines ended by `line_end`.
    fn bomb(line_end: &str) -> String {
        let mut text = format!("#define A(x) x x{line_end}#define B1 A(1.0){line_end}");
        for k in 2..40 {
            text.push_str(&format!("#define B{k} A(B{}){line_end}", k - 1));
        }
        text
    }

    fn texts(text: &str) -> Vec<String> {
        preprocess(text).expect("within the limits").into_iter().map(|token| token.text).collect()
    }

    #[test]
    fn macros_expand_with_their_arguments_and_never_inside_themselves() {
        let text = r#"#define R iResolution
#define A(U) texture(iChannel1, (U) / R.xy)
#define X X + 1
vec4 c = A(p + 1.0); X;
"#;
        let joined = texts(text).join(" ");
        assert_eq!(joined, "vec4 c = texture ( iChannel1 , ( p + 1.0 ) / iResolution . xy ) ; X + 1 ;");
        let invocation = text.find("A(p").expect("there");
        assert!(preprocess(text).expect("fine").iter().filter(|t| t.is("iChannel1")).all(|t| t.at == invocation));
    }

    #[test]
    fn conditionals_choose_their_branch() {
        let text = r#"#define HW 1
#if HW == 0 && !defined(HW)
a
#elif defined HW
b
#else
c
#endif
#ifndef NOPE
d
#endif
"#;
        assert_eq!(texts(text), ["b", "d"]);
        let continued = "#define LONG(a) \\\n  a + \\\n  a\nLONG(x)\n";
        assert_eq!(texts(continued), ["x", "+", "x"]);
    }

    #[test]
    fn a_macro_that_doubles_itself_is_refused_at_its_use_with_its_name() {
        let text = bomb("\n") + "float f = B39;\n";
        let started = std::time::Instant::now();
        let crossed = preprocess(&text).expect_err("a bomb");
        assert!(started.elapsed().as_secs() < 5, "{:?}", started.elapsed());
        assert_eq!(crossed.at, text.find("B39;").expect("there"));
        assert!(
            crossed.message.contains("`B39`") && crossed.message.contains("macro expansion"),
            "{}",
            crossed.message
        );
    }

    #[test]
    fn lines_are_spliced_and_ended_as_naga_reads_them() {
        // A backslash before a line end joins the lines, inside a name too;
        // a carriage return alone ends a line. Naga's preprocessor reads the
        // bomb in each of these spellings, so this one must too.
        let bomb = bomb("\r") + "float f = B3\\\n9;\r";
        let crossed = preprocess(&bomb).expect_err("a bomb");
        assert_eq!(crossed.at, bomb.find("B3\\").expect("there"), "placed in the text as written");
        assert_eq!(texts("#def\\\r\nine X 1\nX"), ["1"]);
        // A backslash not at a line's end stays.
        assert_eq!(texts("a \\ b"), ["a", "\\", "b"]);
    }

    #[test]
    fn deep_macro_chains_and_conditionals_are_refused() {
        let mut chain = String::from("#define M0 1\n");
        for k in 1..=MAX_MACRO_DEPTH + 5 {
            chain.push_str(&format!("#define M{k} M{}\n", k - 1));
        }
        chain.push_str(&format!("float f = M{};\n", MAX_MACRO_DEPTH + 5));
        assert!(preprocess(&chain).expect_err("deep").message.contains("macro nesting"));
        let conditionals = "#if 1\n".repeat(MAX_CONDITIONAL_DEPTH + 1);
        assert!(preprocess(&conditionals).expect_err("deep").message.contains("conditional nesting"));
    }
}
