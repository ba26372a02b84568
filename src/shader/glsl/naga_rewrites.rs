//! Valid GLSL ES that naga's GLSL frontend refuses or reads wrongly,
//! rewritten into what it takes before it parses a Shadertoy pass. Each
//! rewrite keeps the author's lines (a changed line's later columns may
//! move) and is tested below; the list is the one the book documents (`docs/languages/shadertoy.md`):
//! - `const in` on a parameter (naga: "Expected Void, Struct or a type,
//!   found In") becomes `in`, padded to the same width;
//! - a compound assignment to a swizzle, `p.xz *= m;` or `a[i].xy += d;`
//!   (naga: "Can't lookup field on this type"), becomes `p.xz = p.xz * (m);`,
//!   and a swizzle stored into an indexed target, which may be a matrix's
//!   column naga cannot store into (`m[0].xyz *= s`, `m[1].xy = v`), stores
//!   it whole: `m[0] = sl_with_xyz(m[0], m[0].xyz * (s));`, the helper
//!   written into the prelude (`swizzle_helpers`);
//! - a declaration whose declarator is an array followed by others,
//!   `vec3 a[2], b;` (naga gives `b`, and every later one, `a`'s array
//!   type), is split after the array: `vec3 a[2]; vec3 b;`; so is one of
//!   an unsized array type, `float[] a = …, b = …;`, each sized from its
//!   own initialiser (naga: "Initializer doesn't match the variable type");
//! - an array declared without a size and sized by its initializer,
//!   `float[] w = float[4](…)` or `float w[] = float[](1., 2.)` (naga: a
//!   runtime-sized array, "Type flags … do not meet the required"), gets
//!   the size: the constructor's, or its number of arguments (these two
//!   in `array_declarations.rs`);
//! - `mat2` made of one vector, `mat2(v)` (naga: "Composing 0's component
//!   type is not expected"), becomes `sl_mat2(v)`, overloaded in
//!   `PRELUDE` for what `mat2` of one argument takes;
//! - `dot` of two floats (naga: "BuiltinArgumentsInvalid(Dot)") is the
//!   product, and `normalize` of a float (`BuiltinArgumentsInvalid(Normalize)`)
//!   its sign, through overloads in `PRELUDE`;
//! - a struct declared without a name, `struct { … } state;` (naga:
//!   "Expected identifier, found LeftBrace"), gets one: `struct sl_struct1 {`;
//! - code after a `return` in its block, which never runs (naga drops it,
//!   but not what an `inout` swizzle in it made: "Expression not visited
//!   by the appropriate statement"), is blanked, its `#define`s kept; a
//!   block with a `case`, or a conditional directive (`#else`, `#endif`),
//!   after the `return` is left alone;
//! - `buffer` and `shared`, names in GLSL ES but qualifiers to naga
//!   ("Expected identifier or Semicolon, found Buffer"), are macros for
//!   `sl_buffer` and `sl_shared` (`PRELUDE_NAMES`, after the prelude);
//! - `step(edge, x)` of an `x` that is NaN is 0 on the site's GPUs (ANGLE's
//!   HLSL `x >= edge ? 1 : 0`, Mesa's OpenGL) and in the debugger, but 1
//!   through naga's SPIR-V `Step` on lavapipe — a ray that misses a sphere
//!   (its `t` the square root of a negative) counted as a hit: `step`
//!   becomes `sl_step`, `x >= edge` component by component in `PRELUDE`,
//!   in code and in what a `#define` expands to;
//! - a `mat2` member of a struct (naga lays out every struct as std140,
//!   which cannot hold a matCx2: "unsupported matrix of the form matCx2 …
//!   in std140 block layout", gfx-rs/wgpu#4375) is stored as `mat2x3`,
//!   whose columns std140 holds: a store to it is `s.m = mat2x3(…);` and
//!   every read `mat2(s.m)`, the 2×2 stored;
//! - `isnan(x)` and `isinf(x)` become `sl_isnan` and `sl_isinf`, which test
//!   the bits (`floatBitsToUint`) in `PRELUDE`: naga's `isnan` has no WGSL
//!   (its writer refuses the module), and `x != x`, the usual stand-in, is
//!   false for a NaN through naga's SPIR-V (`FOrdNotEqual`); the bits give
//!   the same answer everywhere, so a pass exported as WGSL renders as here;
//! - a function taking a `sampler2D` (naga has no combined sampler value)
//!   takes a texture and a sampler (`sampler_params.rs`).

use std::ops::Range;

use std::fmt::Write as _;

use super::array_declarations::{size_unsized_arrays, split_array_declarations};
use crate::shader::glsl_text::{
    apply_edits, calls, code_of, identifiers, matching_close, statement_end, with_macro_bodies, without_comments,
};
use crate::shader::tokens::tokens;

/// What the rewritten text calls, for the prelude before it.
pub(crate) const PRELUDE: &str = "float dot(float a, float b) { return a * b; }\n\
     float normalize(float x) { return sign(x); }\n\
     mat2 sl_mat2(float s) { return mat2(s); }\n\
     mat2 sl_mat2(vec4 v) { return mat2(v.xy, v.zw); }\n\
     mat2 sl_mat2(mat2 m) { return m; }\n\
     mat2 sl_mat2(mat3 m) { return mat2(m[0].xy, m[1].xy); }\n\
     mat2 sl_mat2(mat4 m) { return mat2(m[0].xy, m[1].xy); }\n\
     float sl_step(float e, float x) { return x >= e ? 1.0 : 0.0; }\n\
     vec2 sl_step(vec2 e, vec2 x) { return vec2(greaterThanEqual(x, e)); }\n\
     vec3 sl_step(vec3 e, vec3 x) { return vec3(greaterThanEqual(x, e)); }\n\
     vec4 sl_step(vec4 e, vec4 x) { return vec4(greaterThanEqual(x, e)); }\n\
     vec2 sl_step(float e, vec2 x) { return vec2(greaterThanEqual(x, vec2(e))); }\n\
     vec3 sl_step(float e, vec3 x) { return vec3(greaterThanEqual(x, vec3(e))); }\n\
     vec4 sl_step(float e, vec4 x) { return vec4(greaterThanEqual(x, vec4(e))); }\n\
     bool sl_isnan(float x) { return (floatBitsToUint(x) & 0x7fffffffu) > 0x7f800000u; }\n\
     bvec2 sl_isnan(vec2 x) { return greaterThan(floatBitsToUint(x) & uvec2(0x7fffffffu), uvec2(0x7f800000u)); }\n\
     bvec3 sl_isnan(vec3 x) { return greaterThan(floatBitsToUint(x) & uvec3(0x7fffffffu), uvec3(0x7f800000u)); }\n\
     bvec4 sl_isnan(vec4 x) { return greaterThan(floatBitsToUint(x) & uvec4(0x7fffffffu), uvec4(0x7f800000u)); }\n\
     bool sl_isinf(float x) { return (floatBitsToUint(x) & 0x7fffffffu) == 0x7f800000u; }\n\
     bvec2 sl_isinf(vec2 x) { return equal(floatBitsToUint(x) & uvec2(0x7fffffffu), uvec2(0x7f800000u)); }\n\
     bvec3 sl_isinf(vec3 x) { return equal(floatBitsToUint(x) & uvec3(0x7fffffffu), uvec3(0x7f800000u)); }\n\
     bvec4 sl_isinf(vec4 x) { return equal(floatBitsToUint(x) & uvec4(0x7fffffffu), uvec4(0x7f800000u)); }\n";

/// The last of the prelude, right before the author's code: GLSL ES names
/// that naga reads as GLSL 4.50's qualifiers.
pub(crate) const PRELUDE_NAMES: &str = "#define buffer sl_buffer\n#define shared sl_shared\n";

/// `text` with every rewrite of this module's list but the sampler
/// parameters', which need every file of the pass at once.
pub(crate) fn rewrite_for_naga(text: &str) -> String {
    // Split first, so that each declarator of an unsized array type is sized from its own initialiser.
    let text =
        size_unsized_arrays(&split_array_declarations(&one_argument_mat2(&steps_as_the_site(&bits_tested(text)))));
    let text = mat2_members(&name_anonymous_structs(&text));
    let text = unreachable_after_return(&text);
    swizzle_compound_assignments(&text.replace("const in ", "      in "))
}

/// `p.xz *= m;` → `p.xz = p.xz * (m);` (the module's second rewrite); a
/// target with an index, which may be a matrix's column that naga cannot
/// store a swizzle into (`m[0].xyz *= s`, `m[1].xy = v`), is stored whole
/// through a helper instead: `m[0] = sl_with_xyz(m[0], m[0].xyz * (s));`
/// (`swizzle_helpers` writes the helpers the text calls). Comments are left
/// as they are.
fn swizzle_compound_assignments(text: &str) -> String {
    let code = code_of(text);
    let mut edits = Vec::new();
    let mut from = 0;
    while let Some((target, operator, value)) = swizzle_assignment(&code, from) {
        let Some(end) = code[value..].find(';').map(|at| value + at) else { break };
        // The value as code, and what follows it to the `;` (a comment, a line end) left in place:
        // a comment inside the brackets put around it would swallow the `)`.
        let value_end = value + code[value..end].trim_end().len();
        let (target_text, value_text) = (&text[target.clone()], code[value..value_end].trim());
        let new_value = match operator {
            Some(operator) => format!("{target_text} {operator} ({value_text})"),
            None => value_text.to_string(),
        };
        let rewritten = match target_text.rsplit_once('.').filter(|(base, _)| base.contains('[')) {
            Some((base, swizzle)) => format!("{base} = sl_with_{}({base}, {new_value})", as_xyzw(swizzle)),
            None => format!("{target_text} = {new_value}"),
        };
        edits.push((target.start..value_end, rewritten));
        from = end;
    }
    apply_edits(text, edits)
}

/// A swizzle in `xyzw` letters (`rgba` mapped).
fn as_xyzw(swizzle: &str) -> String {
    swizzle
        .chars()
        .map(|c| match c {
            'r' => 'x',
            'g' => 'y',
            'b' => 'z',
            'a' => 'w',
            c => c,
        })
        .collect()
}

/// The helpers `sl_with_SWIZZLE(vector, value)` that the rewritten `texts`
/// call: the vector with those components replaced, for every vector type
/// the swizzle fits.
pub(crate) fn swizzle_helpers(texts: &[&str]) -> String {
    let mut swizzles: Vec<&str> = texts
        .iter()
        .flat_map(|text| text.match_indices("sl_with_").map(move |(at, found)| &text[at + found.len()..]))
        .map(|rest| &rest[..rest.find(|c: char| !"xyzw".contains(c)).unwrap_or(rest.len())])
        .filter(|swizzle| (2..=4).contains(&swizzle.len()))
        .collect();
    swizzles.sort_unstable();
    swizzles.dedup();
    let mut helpers = String::new();
    for swizzle in swizzles {
        let needs = swizzle.chars().filter_map(|c| "xyzw".find(c)).max().unwrap_or(0) + 1;
        for prefix in ["vec", "ivec", "uvec", "bvec"] {
            for size in needs.max(2)..=4 {
                let _ = writeln!(
                    helpers,
                    "{prefix}{size} sl_with_{swizzle}({prefix}{size} v, {prefix}{n} part) {{ v.{swizzle} = part; return v; }}",
                    n = swizzle.len()
                );
            }
        }
    }
    helpers
}

/// The first `TARGET.SWIZZLE OP= ` in `code` after byte `from`, or a plain
/// `TARGET[…].SWIZZLE = ` (naga stores a swizzle into a variable, but not
/// into a matrix's column): the target's range, the operator, and where
/// what follows the `=` starts.
fn swizzle_assignment(code: &str, mut from: usize) -> Option<(Range<usize>, Option<char>, usize)> {
    while let Some(found) = code[from..].find('=').map(|at| from + at) {
        from = found + 1;
        if code[found + 1..].starts_with('=') {
            from = found + 2;
            continue;
        }
        let head = code[..found].trim_end_matches(' ');
        let (operator, target_text) = match head.chars().next_back() {
            Some(c @ ('*' | '+' | '-' | '/')) => (Some(c), head[..head.len() - 1].trim_end()),
            Some('=' | '!' | '<' | '>' | '%' | '&' | '|' | '^') | None => continue,
            Some(_) => (None, head),
        };
        let start = target_start(target_text);
        let target = &target_text[start..];
        let Some((name, swizzle)) = target.rsplit_once('.') else { continue };
        let is_swizzle = (2..=4).contains(&swizzle.len())
            && (swizzle.chars().all(|c| "xyzw".contains(c)) || swizzle.chars().all(|c| "rgba".contains(c)));
        let plain_name = name.split('[').next().unwrap_or_default();
        if !is_swizzle
            || plain_name.is_empty()
            || name.contains('.')
            || plain_name.starts_with(|c: char| c.is_ascii_digit())
            || (operator.is_none() && !name.contains('['))
        {
            continue;
        }
        return Some((start..target_text.len(), operator, found + 1));
    }
    None
}

/// Where the assignment target that `text` ends with starts: names, dots
/// and whole `[…]` indices, read backwards.
fn target_start(text: &str) -> usize {
    let mut depth = 0usize;
    for (at, c) in text.char_indices().rev() {
        match c {
            ']' => depth += 1,
            '[' if depth > 0 => depth -= 1,
            _ if depth > 0 => {}
            c if c.is_alphanumeric() || c == '_' || c == '.' => {}
            _ => return at + c.len_utf8(),
        }
    }
    0
}

/// `struct S { mat2 m; }` → `struct S { mat2x3 m; }`, `s.m = e;` →
/// `s.m = mat2x3(e);`, and any other `s.m` → `mat2(s.m)`. A member name
/// that another struct gives another type is left alone.
fn mat2_members(text: &str) -> String {
    let code = code_of(text);
    let words = identifiers(&code);
    let mut edits = Vec::new();
    let mut bodies = Vec::new();
    let (mut stored, mut other) = (Vec::new(), Vec::new());
    for (index, &(at, word)) in words.iter().enumerate() {
        if word != "struct" {
            continue;
        }
        let Some(open) = code[at..].find('{').map(|offset| at + offset) else { continue };
        // `struct Name {` or `struct {`: nothing else stands before the brace.
        let between = code[at + word.len()..open].trim();
        if !between.chars().all(crate::shader::glsl_text::is_ident) || words.get(index + 1).is_none() {
            continue;
        }
        let Some(close) = matching_close(&code, open) else { continue };
        bodies.push(open..close);
        for member in code[open + 1..close].split(';') {
            let start = open + 1 + (member.as_ptr() as usize - code[open + 1..close].as_ptr() as usize);
            let declared = member.trim_start();
            let type_at = start + (member.len() - declared.len());
            let names = declared.split_once(char::is_whitespace).map_or("", |(_, names)| names);
            let names = names.split(',').map(|name| name.trim().to_string()).filter(|name| !name.is_empty());
            if declared.split_whitespace().next() == Some("mat2") && !declared.contains('[') {
                edits.push((type_at..type_at + 4, "mat2x3".to_string()));
                stored.extend(names);
            } else {
                other.extend(names.map(|name| name.split('[').next().unwrap_or_default().to_string()));
            }
        }
    }
    stored.retain(|name| !other.contains(name));
    if stored.is_empty() {
        return text.to_string();
    }
    for &(at, word) in &words {
        if !stored.iter().any(|name| name == word) || bodies.iter().any(|body| body.contains(&at)) {
            continue;
        }
        if !code[..at].trim_end().ends_with('.') {
            continue;
        }
        let end = at + word.len();
        let start = target_start(&code[..end]);
        let after = code[end..].trim_start();
        let is_store = after.starts_with('=') && !after.starts_with("==");
        if is_store {
            let value = end + (code[end..].len() - after.len()) + 1;
            let Some(semicolon) = statement_end(&code, value) else { continue };
            edits.push((value..value, " mat2x3(".to_string()));
            edits.push((semicolon..semicolon, ")".to_string()));
        } else if !["+=", "-=", "*=", "/="].iter().any(|compound| after.starts_with(compound)) {
            edits.push((start..start, "mat2(".to_string()));
            edits.push((end..end, ")".to_string()));
        }
    }
    apply_edits(text, edits)
}

/// `step(e, x)` → `sl_step(e, x)`, in code and in `#define` bodies.
fn steps_as_the_site(text: &str) -> String {
    let code = with_macro_bodies(&without_comments(text));
    let edits = calls(&code, |name| name == "step").into_iter().map(|(at, _, _)| (at..at, "sl_".to_string())).collect();
    apply_edits(text, edits)
}

/// `isnan(x)` → `sl_isnan(x)`, `isinf(x)` → `sl_isinf(x)`, in code and in
/// what a `#define` expands to.
fn bits_tested(text: &str) -> String {
    let code = with_macro_bodies(&without_comments(text));
    let edits = calls(&code, |name| name == "isnan" || name == "isinf")
        .into_iter()
        .map(|(at, _, _)| (at..at, "sl_".to_string()))
        .collect();
    apply_edits(text, edits)
}

/// `mat2(v)` → `sl_mat2(v)` (the module's fifth rewrite).
fn one_argument_mat2(text: &str) -> String {
    let code = code_of(text);
    let edits = calls(&code, |name| name == "mat2")
        .into_iter()
        .filter(|(_, _, arguments)| arguments.len() == 1)
        .map(|(at, _, _)| (at..at, "sl_".to_string()))
        .collect();
    apply_edits(text, edits)
}

/// `struct {` → `struct sl_struct1 {`, numbered in the file (the module's
/// sixth rewrite).
fn name_anonymous_structs(text: &str) -> String {
    let code = code_of(text);
    let edits = identifiers(&code)
        .into_iter()
        .filter(|&(at, word)| word == "struct" && code[at + word.len()..].trim_start().starts_with('{'))
        .enumerate()
        .map(|(k, (at, word))| (at + word.len()..at + word.len(), format!(" sl_struct{}", k + 1)))
        .collect();
    apply_edits(text, edits)
}

/// What follows a `return` statement to the end of its block, blanked
/// (the module's seventh rewrite). A `return` that is the body of a
/// braceless `if`, `else` or loop is not the block's last word, so only one
/// that follows `;`, `{` or `}` counts.
fn unreachable_after_return(text: &str) -> String {
    let code = code_of(text);
    let words = tokens(&code, 0);
    let mut edits = Vec::new();
    let mut dead_until = 0;
    for (index, token) in words.iter().enumerate() {
        if token.at < dead_until || !token.is("return") {
            continue;
        }
        let after_statement = index.checked_sub(1).is_some_and(|before| {
            let before = &words[before];
            before.is(";") || before.is("{") || before.is("}")
        });
        let Some(end) = after_statement.then(|| statement_end(&code, token.at)).flatten() else { continue };
        let Some(close) = block_close(&code, end + 1) else { continue };
        let dead = end + 1..close;
        let labelled = identifiers(&code[dead.clone()]).iter().any(|&(_, word)| word == "case" || word == "default");
        // A conditional between the `return` and the block's end (`#if 0 … return …; #else … #endif`) may
        // hold the code that runs: only the preprocessor knows, so such a block is left alone.
        let conditional = text[dead.clone()].lines().any(|line| {
            let line = line.trim_start();
            line.starts_with('#') && !line.trim_start_matches(['#', ' ', '\t']).starts_with("define")
        });
        if code[dead.clone()].trim().is_empty() || labelled || conditional {
            continue;
        }
        let blanked: String = text[dead.clone()]
            .split_inclusive('\n')
            .map(|line| match line.trim_start().starts_with('#') {
                true => line.to_string(),
                false => line.chars().map(|c| if c == '\n' { '\n' } else { ' ' }).collect(),
            })
            .collect();
        edits.push((dead, blanked));
        dead_until = close;
    }
    apply_edits(text, edits)
}

/// The `}` that closes the block `from` is in.
fn block_close(code: &str, from: usize) -> Option<usize> {
    let mut depth = 0usize;
    for (offset, c) in code[from..].char_indices() {
        match c {
            '{' => depth += 1,
            '}' if depth == 0 => return Some(from + offset),
            '}' => depth -= 1,
            _ => {}
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn what_naga_refuses_is_rewritten_line_for_line() {
        let text = r#"float f(const in float x) { return x; }
void g() {
    p.xz *= rot(a + b);
    c.rgb += 0.5;
    v.x *= 2.0;
    q.xy /= 3.0; k -= 1.0;
    //uv.xy *= rot(0.1)
    m[i + 1].xyz *= s; // n.xy *= 2.0;
}
"#;
        let rewritten = rewrite_for_naga(text);
        assert_eq!(
            rewritten,
            r#"float f(      in float x) { return x; }
void g() {
    p.xz = p.xz * (rot(a + b));
    c.rgb = c.rgb + (0.5);
    v.x *= 2.0;
    q.xy = q.xy / (3.0); k -= 1.0;
    //uv.xy *= rot(0.1)
    m[i + 1] = sl_with_xyz(m[i + 1], m[i + 1].xyz * (s)); // n.xy *= 2.0;
}
"#
        );
        assert_eq!(rewritten.lines().count(), text.lines().count());
    }

    #[test]
    fn a_swizzle_stored_into_an_indexed_target_goes_through_a_helper() {
        let commented = "u.xy += p.xy * 2.0 // a note (with a bracket\n;u.z = 1.0;\n";
        assert_eq!(rewrite_for_naga(commented), "u.xy = u.xy + (p.xy * 2.0) // a note (with a bracket\n;u.z = 1.0;\n");
        let text = "m[1].xy = v; m[0].rgb += c; a.xy = b; if (m[0].xy == v || q.x <= 1.0) {}\n";
        let rewritten = rewrite_for_naga(text);
        assert_eq!(
            rewritten,
            "m[1] = sl_with_xy(m[1], v); m[0] = sl_with_xyz(m[0], m[0].rgb + (c)); a.xy = b; if (m[0].xy == v || q.x <= 1.0) {}\n"
        );
        let helpers = swizzle_helpers(&[&rewritten]);
        assert!(helpers.contains("vec4 sl_with_xyz(vec4 v, vec3 part) { v.xyz = part; return v; }"), "{helpers}");
        assert!(helpers.contains("vec2 sl_with_xy(vec2 v, vec2 part)") && !helpers.contains("vec2 sl_with_xyz"));
    }

    #[test]
    fn code_after_a_return_is_blanked_to_the_end_of_its_block() {
        let text = r#"vec3 f(vec3 p) {
    if (p.x > 0.0) return p;
    return p * 2.0;
    g(p.xy);
#define K 1.0
    { p += K; }
}
int h(int k) { switch (k) { case 0: return 1; default: return 2; } }
"#;
        assert_eq!(
            rewrite_for_naga(text),
            r#"vec3 f(vec3 p) {
    if (p.x > 0.0) return p;
    return p * 2.0;
            
#define K 1.0
               
}
int h(int k) { switch (k) { case 0: return 1; default: return 2; } }
"#
        );
        // The `return` the preprocessor drops, before the code it keeps (a style of the site's).
        let chosen = "vec3 n(vec3 p) {\n#if 0\n    return p;\n#else\n    vec3 q = p * 2.0;\n    return q;\n#endif\n}\n";
        assert_eq!(rewrite_for_naga(chosen), chosen);
    }

    #[test]
    fn a_struct_without_a_name_is_given_one() {
        let text = r#"struct {
    bool down;
} mouse;
struct Named { int a; };
struct{ float x; } a, b; // struct { }
"#;
        assert_eq!(
            rewrite_for_naga(text),
            r#"struct sl_struct1 {
    bool down;
} mouse;
struct Named { int a; };
struct sl_struct2{ float x; } a, b; // struct { }
"#
        );
    }

    #[test]
    fn a_mat2_of_one_argument_calls_the_preludes_overloads() {
        let text = "mat2 r = mat2(cos(a + vec4(0, 11, 33, 0)));\nmat2 s = mat2(c, -s, s, c) * mat2(1.0);\n";
        assert_eq!(
            rewrite_for_naga(text),
            "mat2 r = sl_mat2(cos(a + vec4(0, 11, 33, 0)));\nmat2 s = mat2(c, -s, s, c) * sl_mat2(1.0);\n"
        );
    }

    #[test]
    fn a_step_is_the_sites_in_code_and_in_macros_and_a_variable_named_step_is_not() {
        let text = "#define S(x) step(0.5, x)\nconst vec3 step = vec3(1);\nfloat h = step(0., t) + S(u) + step.x;\n";
        assert_eq!(
            rewrite_for_naga(text),
            r#"#define S(x) sl_step(0.5, x)
const vec3 step = vec3(1);
float h = sl_step(0., t) + S(u) + step.x;
"#
        );
    }

    #[test]
    fn a_mat2_member_is_stored_as_mat2x3_and_read_back_as_mat2() {
        let text = r#"struct Space {
    mat2 turn;
    float angle;
};
void build(out Space s) { s.turn = mat2(1., 2.,
    3., 4.); }
vec2 f(Space s, vec2 p) { return s.turn * p + s.turn[0] * s.angle; }
"#;
        assert_eq!(
            rewrite_for_naga(text),
            r#"struct Space {
    mat2x3 turn;
    float angle;
};
void build(out Space s) { s.turn = mat2x3( mat2(1., 2.,
    3., 4.)); }
vec2 f(Space s, vec2 p) { return mat2(s.turn) * p + mat2(s.turn)[0] * s.angle; }
"#
        );
        // A member name another struct gives another type is left alone.
        let shared = "struct A { mat2 m; };\nstruct B { vec2 m; };\nvec2 g(A a) { return a.m[0]; }\n";
        assert_eq!(rewrite_for_naga(shared), shared);
    }
}
