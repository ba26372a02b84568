//! Functions that take a `sampler2D`, as Shadertoy's code often has
//! (`vec3 tex3D(sampler2D t, vec3 p, vec3 n)` called with `iChannel0`), or
//! a `samplerCube` or `sampler3D`:
//! naga's GLSL frontend has no combined sampler value (its `sampler2D(t, s)`
//! is only ever a texture call's first argument), so such a parameter
//! becomes a texture and a sampler, `texture2D t_sl_t, sampler t_sl_s`
//! (`textureCube`, `texture3D`); the
//! function's uses of `t` become `sampler2D(t_sl_t, t_sl_s)`; and every call
//! passes the two: `iChannelK` as the channel's texture and sampler, a
//! sampler parameter of the calling function as its own two — also where
//! the argument is a macro naming one (`#define ROCKS iChannel1`). A
//! parameter's uses are rewritten in the `#define`s of its body too. A
//! function-like macro whose body passes one of its parameters on to such
//! a function (`#define writeWord(w, p, font, c) … writeChar(w[i], p, font,
//! c)`, common in the site's text-printing code) is rewritten as one: the
//! parameter becomes two, passed on as two, and its uses in the body
//! `sampler2D(…)` (a macro's parameter has no type: one passed a cube or
//! volume is read as 2D where the body samples it itself, and naga says
//! so). The lines stay where they are. One of the rewrites of
//! `naga_rewrites.rs`'s list.

use std::collections::BTreeMap;
use std::ops::Range;

use crate::shader::glsl_text::{
    MacroDefinition, apply_edits, call_arguments, calls, identifiers, macro_definitions, matching_close,
    with_macro_bodies, without_comments,
};
use crate::shader::tokens::tokens;

/// The functions of a pass's files that take a `sampler2D`: for each name,
/// the indices of those parameters; and the object-like macros that name
/// one identifier (`#define ROCKS iChannel1`), which a call may pass.
#[derive(Default)]
pub(crate) struct SamplerFunctions {
    functions: BTreeMap<String, Vec<usize>>,
    aliases: BTreeMap<String, String>,
}

/// The combined sampler types a parameter may have, with the texture type
/// each becomes.
const SAMPLER_TYPES: [(&str, &str); 3] =
    [("sampler2D", "texture2D"), ("samplerCube", "textureCube"), ("sampler3D", "texture3D")];

/// The most aliases of aliases followed to what a macro names, and the most
/// macros of macros followed to a function taking a sampler.
const MAX_ALIAS_CHAIN: usize = 16;

/// A sampler parameter in one file: the range of its declaration
/// (qualifiers included), its name, its type (`SAMPLER_TYPES`) and the
/// body it is visible in.
struct Parameter {
    declaration: Range<usize>,
    name: String,
    sampler_type: (&'static str, &'static str),
    body: Option<Range<usize>>,
}

impl SamplerFunctions {
    /// The functions taking a sampler in any of `texts` (a pass's Common
    /// code and its own: one may define what the other calls).
    pub fn of(texts: &[&str]) -> Self {
        let mut functions = SamplerFunctions::default();
        for text in texts {
            let code = without_comments(text);
            for (function, index, _) in parameters(&code) {
                functions.functions.entry(function).or_default().push(index);
            }
            for line in code.lines().filter(|line| line.trim_start().starts_with('#')) {
                if let [hash, define, name, named] = tokens(line, 0).as_slice()
                    && hash.is("#")
                    && define.is("define")
                    && name.is_identifier()
                    && named.is_identifier()
                {
                    functions.aliases.insert(name.text.clone(), named.text.clone());
                }
            }
        }
        for indices in functions.functions.values_mut() {
            indices.sort_unstable();
            indices.dedup();
        }
        // Macros passing a parameter on to a function taking a sampler take one there,
        // and a macro passing it on to such a macro too.
        // Each file's function-like macros, with its text as the scanners read it (macro bodies as code).
        let macros: Vec<(Vec<MacroDefinition>, String)> = texts
            .iter()
            .map(|text| {
                let code = without_comments(text);
                let definitions = macro_definitions(&code).into_iter().filter(|d| d.parameters.is_some()).collect();
                (definitions, with_macro_bodies(&code))
            })
            .collect();
        for _ in 0..MAX_ALIAS_CHAIN {
            let mut found = false;
            for (definition, code) in
                macros.iter().flat_map(|(definitions, code)| definitions.iter().map(move |d| (d, code)))
            {
                for index in functions.macro_sampler_parameters(definition, code) {
                    let indices = functions.functions.entry(definition.name.clone()).or_default();
                    if !indices.contains(&index) {
                        indices.push(index);
                        found = true;
                    }
                }
            }
            if !found {
                break;
            }
        }
        functions
    }

    /// The indices of `definition`'s parameters that its body (in `code`,
    /// macro bodies visible) passes on to a function taking a sampler there.
    fn macro_sampler_parameters(&self, definition: &MacroDefinition, code: &str) -> Vec<usize> {
        let body = &code[..definition.body.end];
        let passed_on = |name: &str| {
            calls(body, |function| self.functions.contains_key(function)).into_iter().any(
                |(call, function, arguments)| {
                    call >= definition.body.start
                        && self.functions[function].iter().any(|&index| {
                            arguments.get(index).is_some_and(|argument| code[argument.clone()].trim() == name)
                        })
                },
            )
        };
        definition
            .parameters
            .iter()
            .flatten()
            .enumerate()
            .filter(|(_, (name, _))| passed_on(name))
            .map(|(index, _)| index)
            .collect()
    }

    /// `text` with those functions' parameters, uses and calls rewritten.
    pub fn rewrite(&self, text: &str) -> String {
        if self.functions.is_empty() {
            return text.to_string();
        }
        let code = without_comments(text);
        let mut parameters: Vec<Parameter> = parameters(&code).into_iter().map(|(_, _, parameter)| parameter).collect();
        let mut edits: Vec<(Range<usize>, String)> = parameters
            .iter()
            .map(|p| (p.declaration.clone(), format!("{} {1}_sl_t, sampler {1}_sl_s", p.sampler_type.1, p.name)))
            .collect();
        // A macro's sampler parameter is declared as two, and is in scope in its body as a function's is.
        for definition in macro_definitions(&code) {
            let Some(indices) = self.functions.get(&definition.name) else { continue };
            for &index in indices {
                let Some((name, place)) = definition.parameters.as_ref().and_then(|parameters| parameters.get(index))
                else {
                    continue;
                };
                edits.push((place.clone(), format!("{name}_sl_t, {name}_sl_s")));
                parameters.push(Parameter {
                    declaration: place.clone(),
                    name: name.clone(),
                    sampler_type: SAMPLER_TYPES[0],
                    body: Some(definition.body.clone()),
                });
            }
        }
        // Calls in what a `#define` expands to pass channels too.
        let with_macros = with_macro_bodies(&code);
        for (call, function, arguments) in calls(&with_macros, |name| self.functions.contains_key(name)) {
            // A name passed is rewritten where it is a sampler parameter of the function the call is in.
            let in_scope = |name: &str| {
                parameters.iter().any(|p| p.name == name && p.body.as_ref().is_some_and(|body| body.contains(&call)))
            };
            let Some(indices) = self.functions.get(function) else { continue };
            for &index in indices {
                let Some(argument) = arguments.get(index) else { continue };
                let passed = self.named(code[argument.clone()].trim());
                let channel =
                    passed.strip_prefix("iChannel").filter(|k| k.len() == 1 && k.as_bytes()[0].is_ascii_digit());
                let pair = match channel {
                    Some(k) => format!("sl_channel{k}, sl_channel{k}_sampler"),
                    None if in_scope(passed) => format!("{passed}_sl_t, {passed}_sl_s"),
                    _ => continue,
                };
                if !edits.iter().any(|(range, _)| range.start < argument.end && argument.start < range.end) {
                    edits.push((argument.clone(), pair));
                }
            }
        }
        for parameter in &parameters {
            let Some(body) = &parameter.body else { continue };
            // Every token, so a `#define` in the body that names the parameter is rewritten too.
            for token in tokens(&code[body.clone()], body.start).iter().filter(|token| token.is_identifier()) {
                let at = token.at;
                let taken = edits.iter().any(|(range, _)| range.start <= at && at < range.end);
                if token.text == parameter.name && !taken {
                    let combined = format!("{}({1}_sl_t, {1}_sl_s)", parameter.sampler_type.0, parameter.name);
                    edits.push((at..at + token.text.len(), combined));
                }
            }
        }
        apply_edits(text, edits)
    }

    /// What `passed` names once its aliases are followed: `ROCKS` → `iChannel1`.
    fn named<'a>(&'a self, mut passed: &'a str) -> &'a str {
        for _ in 0..MAX_ALIAS_CHAIN {
            match self.aliases.get(passed) {
                Some(named) => passed = named,
                None => break,
            }
        }
        passed
    }
}

/// Every `sampler2D NAME` (`samplerCube`, `sampler3D`) parameter in `code` (comments blanked): its
/// function's name, its index among the parameters, and where it is.
fn parameters(code: &str) -> Vec<(String, usize, Parameter)> {
    let words = identifiers(code);
    let mut found = Vec::new();
    for (index, &(at, word)) in words.iter().enumerate() {
        let Some(&sampler_type) = SAMPLER_TYPES.iter().find(|(combined, _)| *combined == word) else { continue };
        let Some(&(name_at, name)) = words.get(index + 1) else { continue };
        if !code[at + word.len()..name_at].trim().is_empty()
            || !code[name_at + name.len()..].trim_start().starts_with([',', ')'])
        {
            continue;
        }
        let mut start = at;
        let mut previous = index;
        while previous > 0 && matches!(words[previous - 1].1, "in" | "const" | "highp" | "mediump" | "lowp") {
            previous -= 1;
            start = words[previous].0;
        }
        let before = code[..start].trim_end();
        if !before.ends_with(['(', ',']) {
            continue;
        }
        let Some(open) = list_open(code, start) else { continue };
        let function = code[..open].trim_end();
        let function_start = function.rfind(|c: char| !(c.is_alphanumeric() || c == '_')).map_or(0, |at| at + 1);
        let function = &function[function_start..];
        let Some((arguments, close)) = call_arguments(code, open) else { continue };
        let Some(position) = arguments.iter().position(|argument| argument.start == start) else { continue };
        let after = code[close + 1..].trim_start();
        let body = after
            .starts_with('{')
            .then(|| close + 1 + (code[close + 1..].len() - after.len()))
            .and_then(|brace| matching_close(code, brace).map(|end| brace..end));
        let declaration = start..name_at + name.len();
        found.push((
            function.to_string(),
            position,
            Parameter { declaration, name: name.to_string(), sampler_type, body },
        ));
    }
    found
}

/// The `(` of the parameter list that `at` is inside.
fn list_open(code: &str, at: usize) -> Option<usize> {
    let mut depth = 0i32;
    for (offset, c) in code[..at].char_indices().rev() {
        match c {
            ')' => depth += 1,
            '(' if depth == 0 => return Some(offset),
            '(' => depth -= 1,
            ';' | '{' | '}' => return None,
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sampler_parameter_becomes_a_texture_and_a_sampler_at_every_use() {
        let common = "vec3 tex3D( sampler2D tex, in vec3 p ){\n    return texture(tex, p.yz).xyz; // tex\n}\n";
        let image = r#"/* vec3 doBump( sampler2D tx, vec3 p); */
vec3 bump(in sampler2D tx, vec3 p) { return tex3D(tx, p) + tex3D(tx, p * 2.); }
void mainImage(out vec4 c, in vec2 f) { c = vec4(tex3D(iChannel0, vec3(f, 1.)) + bump(iChannel2, vec3(1.)), 1.); }
"#;
        let functions = SamplerFunctions::of(&[common, image]);
        assert_eq!(functions.functions.keys().collect::<Vec<_>>(), ["bump", "tex3D"]);
        assert_eq!(
            functions.rewrite(common),
            r#"vec3 tex3D( texture2D tex_sl_t, sampler tex_sl_s, in vec3 p ){
    return texture(sampler2D(tex_sl_t, tex_sl_s), p.yz).xyz; // tex
}
"#
        );
        let rewritten = functions.rewrite(image);
        assert_eq!(
            rewritten,
            r#"/* vec3 doBump( sampler2D tx, vec3 p); */
vec3 bump(texture2D tx_sl_t, sampler tx_sl_s, vec3 p) { return tex3D(tx_sl_t, tx_sl_s, p) + tex3D(tx_sl_t, tx_sl_s, p * 2.); }
void mainImage(out vec4 c, in vec2 f) { c = vec4(tex3D(sl_channel0, sl_channel0_sampler, vec3(f, 1.)) + bump(sl_channel2, sl_channel2_sampler, vec3(1.)), 1.); }
"#
        );
        assert_eq!(rewritten.lines().count(), image.lines().count());
        assert_eq!(SamplerFunctions::of(&["vec4 f(vec2 uv) { return texture(iChannel0, uv); }"]).rewrite("x"), "x");
    }

    #[test]
    fn a_channel_passed_by_an_alias_and_a_parameter_named_in_a_macro_are_rewritten() {
        let text = r#"#define ROCKS  iChannel1
#define STONE ROCKS
float h(sampler2D t, vec2 p) {
    #define AT(q) texture(t, q).x
    return AT(p);
}
float g() { return h(STONE, vec2(0.)) + h( ROCKS , vec2(1.)); }
"#;
        let rewritten = SamplerFunctions::of(&[text]).rewrite(text);
        assert_eq!(
            rewritten,
            r#"#define ROCKS  iChannel1
#define STONE ROCKS
float h(texture2D t_sl_t, sampler t_sl_s, vec2 p) {
    #define AT(q) texture(sampler2D(t_sl_t, t_sl_s), q).x
    return AT(p);
}
float g() { return h(sl_channel1, sl_channel1_sampler, vec2(0.)) + h( sl_channel1, sl_channel1_sampler , vec2(1.)); }
"#
        );
    }

    #[test]
    fn a_macro_passing_its_parameter_on_to_a_sampler_function_takes_two() {
        let common = "void put(int c, inout vec3 col, sampler2D font) { col += texture(font, vec2(c)).rgb; }\n\
                      #define putWord(w, col, font) \\\n    for (int i = 0; i < 2; i++) put(w[i], col, font);\n\
                      #define putTwice(w, col, font) putWord(w, col, font); put(w[0], col, font)\n\
                      void number(float x, inout vec3 col, sampler2D font) { putTwice(int[](1, 2), col, font); }\n";
        let image = "void mainImage(out vec4 c, in vec2 f) { vec3 col; putWord(int[](3, 4), col, iChannel0); c = vec4(col, 1.); }\n";
        let functions = SamplerFunctions::of(&[common, image]);
        assert_eq!(functions.functions.keys().collect::<Vec<_>>(), ["number", "put", "putTwice", "putWord"]);
        assert_eq!(
            functions.rewrite(common),
            "void put(int c, inout vec3 col, texture2D font_sl_t, sampler font_sl_s) { col += texture(sampler2D(font_sl_t, font_sl_s), vec2(c)).rgb; }\n\
             #define putWord(w, col, font_sl_t, font_sl_s) \\\n    for (int i = 0; i < 2; i++) put(w[i], col, font_sl_t, font_sl_s);\n\
             #define putTwice(w, col, font_sl_t, font_sl_s) putWord(w, col, font_sl_t, font_sl_s); put(w[0], col, font_sl_t, font_sl_s)\n\
             void number(float x, inout vec3 col, texture2D font_sl_t, sampler font_sl_s) { putTwice(int[](1, 2), col, font_sl_t, font_sl_s); }\n"
        );
        assert_eq!(
            functions.rewrite(image),
            "void mainImage(out vec4 c, in vec2 f) { vec3 col; putWord(int[](3, 4), col, sl_channel0, sl_channel0_sampler); c = vec4(col, 1.); }\n"
        );
    }
}
