//! Functions that take a `sampler2D`, as Shadertoy's code often has
//! (`vec3 tex3D(sampler2D t, vec3 p, vec3 n)` called with `iChannel0`):
//! naga's GLSL frontend has no combined sampler value (its `sampler2D(t, s)`
//! is only ever a texture call's first argument), so such a parameter
//! becomes a texture and a sampler, `texture2D t_sl_t, sampler t_sl_s`; the
//! function's uses of `t` become `sampler2D(t_sl_t, t_sl_s)`; and every call
//! passes the two: `iChannelK` as the channel's texture and sampler, a
//! sampler parameter of the calling function as its own two. The lines stay
//! where they are. One of the rewrites of `naga_rewrites.rs`'s list.

use std::collections::BTreeMap;
use std::ops::Range;

use super::glsl_text::{apply_edits, call_arguments, calls, identifiers, matching_close, without_comments};

/// The functions of a pass's files that take a `sampler2D`: for each name,
/// the indices of those parameters.
#[derive(Default)]
pub struct SamplerFunctions(BTreeMap<String, Vec<usize>>);

/// A `sampler2D` parameter in one file: the range of its declaration
/// (qualifiers included), its name and the body it is visible in.
struct Parameter {
    declaration: Range<usize>,
    name: String,
    body: Option<Range<usize>>,
}

impl SamplerFunctions {
    /// The functions taking a `sampler2D` in any of `texts` (a pass's Common
    /// code and its own: one may define what the other calls).
    pub fn of(texts: &[&str]) -> Self {
        let mut functions = SamplerFunctions::default();
        for text in texts {
            for (function, index, _) in parameters(&without_comments(text)) {
                functions.0.entry(function).or_default().push(index);
            }
        }
        for indices in functions.0.values_mut() {
            indices.sort_unstable();
            indices.dedup();
        }
        functions
    }

    /// `text` with those functions' parameters, uses and calls rewritten.
    pub fn rewrite(&self, text: &str) -> String {
        if self.0.is_empty() {
            return text.to_string();
        }
        let code = without_comments(text);
        let parameters: Vec<Parameter> = parameters(&code).into_iter().map(|(_, _, parameter)| parameter).collect();
        let mut edits: Vec<(Range<usize>, String)> = parameters
            .iter()
            .map(|p| (p.declaration.clone(), format!("texture2D {0}_sl_t, sampler {0}_sl_s", p.name)))
            .collect();
        for (_, function, arguments) in calls(&code, |name| self.0.contains_key(name)) {
            let Some(indices) = self.0.get(function) else { continue };
            for &index in indices {
                let Some(argument) = arguments.get(index) else { continue };
                let passed = &code[argument.clone()];
                let channel =
                    passed.strip_prefix("iChannel").filter(|k| k.len() == 1 && k.as_bytes()[0].is_ascii_digit());
                let pair = match channel {
                    Some(k) => format!("sl_channel{k}, sl_channel{k}_sampler"),
                    None if passed.chars().all(|c| c.is_alphanumeric() || c == '_') => {
                        format!("{passed}_sl_t, {passed}_sl_s")
                    }
                    None => continue,
                };
                if !edits.iter().any(|(range, _)| range.start < argument.end && argument.start < range.end) {
                    edits.push((argument.clone(), pair));
                }
            }
        }
        for parameter in &parameters {
            let Some(body) = &parameter.body else { continue };
            for (at, word) in identifiers(&code[body.clone()]) {
                let at = body.start + at;
                let taken = edits.iter().any(|(range, _)| range.start <= at && at < range.end);
                if word == parameter.name && !taken {
                    edits.push((at..at + word.len(), format!("sampler2D({0}_sl_t, {0}_sl_s)", parameter.name)));
                }
            }
        }
        apply_edits(text, edits)
    }
}

/// Every `sampler2D NAME` parameter in `code` (comments blanked): its
/// function's name, its index among the parameters, and where it is.
fn parameters(code: &str) -> Vec<(String, usize, Parameter)> {
    let words = identifiers(code);
    let mut found = Vec::new();
    for (index, &(at, word)) in words.iter().enumerate() {
        let Some(&(name_at, name)) = words.get(index + 1).filter(|_| word == "sampler2D") else { continue };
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
        found.push((function.to_string(), position, Parameter { declaration, name: name.to_string(), body }));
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
        let image = "/* vec3 doBump( sampler2D tx, vec3 p); */\nvec3 bump(in sampler2D tx, vec3 p) { return tex3D(tx, p) + tex3D(tx, p * 2.); }\nvoid mainImage(out vec4 c, in vec2 f) { c = vec4(tex3D(iChannel0, vec3(f, 1.)) + bump(iChannel2, vec3(1.)), 1.); }\n";
        let functions = SamplerFunctions::of(&[common, image]);
        assert_eq!(functions.0.keys().collect::<Vec<_>>(), ["bump", "tex3D"]);
        assert_eq!(
            functions.rewrite(common),
            "vec3 tex3D( texture2D tex_sl_t, sampler tex_sl_s, in vec3 p ){\n    return texture(sampler2D(tex_sl_t, tex_sl_s), p.yz).xyz; // tex\n}\n"
        );
        let rewritten = functions.rewrite(image);
        assert_eq!(
            rewritten,
            "/* vec3 doBump( sampler2D tx, vec3 p); */\nvec3 bump(texture2D tx_sl_t, sampler tx_sl_s, vec3 p) { return tex3D(tx_sl_t, tx_sl_s, p) + tex3D(tx_sl_t, tx_sl_s, p * 2.); }\nvoid mainImage(out vec4 c, in vec2 f) { c = vec4(tex3D(sl_channel0, sl_channel0_sampler, vec3(f, 1.)) + bump(sl_channel2, sl_channel2_sampler, vec3(1.)), 1.); }\n"
        );
        assert_eq!(rewritten.lines().count(), image.lines().count());
        assert_eq!(SamplerFunctions::of(&["vec4 f(vec2 uv) { return texture(iChannel0, uv); }"]).rewrite("x"), "x");
    }
}
