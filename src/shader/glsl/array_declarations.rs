//! Array declarations naga's GLSL frontend reads wrongly, two of
//! `naga_rewrites.rs`'s list: a declarator after an array declarator
//! (`vec3 a[2], b;`, where naga gives `b` the array's type) split off, and
//! an array declared unsized (`float[] w = float[4](…)`, `float w[] =
//! float[](…)`, or an initialiser a macro names) sized from its
//! initialiser. The lines stay where they are.

use std::ops::Range;

use crate::shader::glsl_text::{
    apply_edits, call_arguments, code_of, identifiers, macro_definitions, parts, statement_end, without_comments,
};

/// GLSL's scalar, vector and matrix type names: the declarations the
/// array rewrites look at.
fn is_builtin_type(name: &str) -> bool {
    let vector = |prefix: &str| name.strip_prefix(prefix).is_some_and(|n| matches!(n, "2" | "3" | "4"));
    let matrix = name.strip_prefix("mat").is_some_and(|rest| {
        let (columns, rows) = rest.split_once('x').unwrap_or((rest, "2"));
        matches!(columns, "2" | "3" | "4") && matches!(rows, "2" | "3" | "4")
    });
    matches!(name, "float" | "int" | "uint" | "bool")
        || ["vec", "ivec", "uvec", "bvec"].into_iter().any(vector)
        || matrix
}

/// The names of the structs `code` declares (`struct NAME {`).
fn struct_names(code: &str) -> Vec<&str> {
    let words = identifiers(code);
    words
        .windows(2)
        .filter(|pair| pair[0].1 == "struct" && code[pair[1].0 + pair[1].1.len()..].trim_start().starts_with('{'))
        .map(|pair| pair[1].1)
        .collect()
}

/// One declaration statement: the text of its qualifiers and type
/// (`const vec3`), whether the type carries an array size, where the
/// declarators start and where the `;` is.
struct Declaration {
    head: Range<usize>,
    type_is_array: bool,
    declarators: Range<usize>,
}

/// Every declaration of a built-in type in `code` (comments blanked),
/// outside preprocessor lines and parentheses.
fn declarations(code: &str) -> Vec<Declaration> {
    let words = identifiers(code);
    let structs = struct_names(code);
    let mut found = Vec::new();
    for (index, &(at, word)) in words.iter().enumerate() {
        if !is_builtin_type(word) && !structs.contains(&word) {
            continue;
        }
        // The statement starts at this type, or at the qualifiers right before it.
        let mut head_start = at;
        let mut previous = index;
        while previous > 0 && matches!(words[previous - 1].1, "const" | "highp" | "mediump" | "lowp") {
            previous -= 1;
            head_start = words[previous].0;
        }
        let before = code[..head_start].trim_end();
        if !(before.is_empty() || before.ends_with([';', '{', '}'])) {
            continue;
        }
        let mut type_end = at + word.len();
        let after_type = code[type_end..].trim_start();
        let type_is_array = after_type.starts_with('[');
        if type_is_array {
            let Some(close) = code[type_end..].find(']') else { continue };
            type_end += close + 1;
        }
        let Some(end) = code[type_end..].find([';', '{', '(']).map(|at| type_end + at) else { continue };
        // `float f(` is a function; `float x = f(…);` a declaration with a call in it.
        let first = code[type_end..end].trim();
        let is_declaration = code.as_bytes()[end] == b';' || (code.as_bytes()[end] == b'(' && first.contains('='));
        if !is_declaration || first.is_empty() {
            continue;
        }
        let Some(semicolon) = statement_end(code, type_end) else { continue };
        found.push(Declaration { head: head_start..type_end, type_is_array, declarators: type_end..semicolon });
    }
    found
}

/// The declarators of `declaration`, split at the commas of their own depth.
fn declarators(code: &str, declaration: &Declaration) -> Vec<Range<usize>> {
    parts(code, declaration.declarators.clone())
}

/// The size of the array `value` constructs, `T[N](…)` or `T[](…)` (its
/// number of arguments), where it is an array's constructor.
fn constructor_size(value: &str, is_type: &dyn Fn(&str) -> bool) -> Option<String> {
    let open = value.find('[').filter(|&at| is_type(value[..at].trim()))?;
    let close = value[open..].find(']').map(|at| open + at)?;
    let size = value[open + 1..close].trim();
    if !size.is_empty() {
        return Some(size.to_string());
    }
    let paren = value[close..].find('(').map(|at| close + at)?;
    call_arguments(value, paren).map(|(arguments, _)| arguments.len().to_string())
}

/// `vec3 a[2], b;` → `vec3 a[2]; vec3 b;` (the module's third rewrite).
pub(super) fn split_array_declarations(text: &str) -> String {
    let code = code_of(text);
    let mut edits = Vec::new();
    for declaration in declarations(&code) {
        // `float[] a = …, b = …;` sizes each from its own initialiser: one declaration each.
        let unsized_type = declaration.type_is_array && code[declaration.head.clone()].replace(' ', "").ends_with("[]");
        if declaration.type_is_array && !unsized_type {
            continue;
        }
        let parts = declarators(&code, &declaration);
        for pair in parts.windows(2) {
            let name = code[pair[0].clone()].split('=').next().unwrap_or_default();
            if name.contains('[') || unsized_type {
                let comma = pair[0].end + code[pair[0].end..pair[1].start].find(',').unwrap_or(0);
                edits.push((comma..comma + 1, format!("; {}", &text[declaration.head.clone()])));
            }
        }
    }
    apply_edits(text, edits)
}

/// `float[] w = float[4](…)`, `float w[] = float[](a, b)` → the size filled
/// in (the module's fourth rewrite); also where the initialiser is a macro
/// naming the constructor (`const vec2[] taps = MS_STANDARD_4;`).
pub(super) fn size_unsized_arrays(text: &str) -> String {
    let code = code_of(text);
    // The object-like macros, each name with its body: an initialiser may be one.
    let uncommented = without_comments(text);
    let macros: std::collections::BTreeMap<String, String> = macro_definitions(&uncommented)
        .into_iter()
        .filter(|definition| definition.parameters.is_none())
        .map(|definition| {
            let body = definition.body_text(&uncommented);
            (definition.name, body)
        })
        .collect();
    let structs = struct_names(&code);
    let is_type = |name: &str| is_builtin_type(name) || structs.contains(&name);
    let mut edits = Vec::new();
    for declaration in declarations(&code) {
        for part in declarators(&code, &declaration) {
            let Some((name, value)) = code[part.clone()].split_once('=') else { continue };
            let type_brackets = declaration.type_is_array.then(|| &code[declaration.head.clone()]);
            let empty = match type_brackets {
                Some(head) if head.replace(' ', "").ends_with("[]") => {
                    declaration.head.start + head.rfind('[').unwrap_or(0)
                }
                Some(_) => continue,
                None if name.replace(' ', "").ends_with("[]") => part.start + name.rfind('[').unwrap_or(0),
                None => continue,
            };
            let value = value.trim();
            let mut named = value;
            for _ in 0..16 {
                match macros.get(named) {
                    Some(body) => named = body.trim(),
                    None => break,
                }
            }
            let Some(size) = constructor_size(named, &is_type) else { continue };
            let close_of_empty = empty + code[empty..].find(']').unwrap_or(0);
            edits.push((empty..close_of_empty + 1, format!("[{size}]")));
        }
    }
    apply_edits(text, edits)
}

#[cfg(test)]
mod tests {
    use crate::shader::glsl::naga_rewrites::rewrite_for_naga;

    #[test]
    fn array_declarations_are_split_and_sized_as_glsl_means_them() {
        let text = r#"vec3 a[2], b, c;
const float[] w = float[3](1., 2., 3.);
void f() {
    float k[] = float[](1., 2.), m = 1.;
    mat2 r = mat2(1.), s[2]; // t[2], u
}
"#;
        let rewritten = rewrite_for_naga(text);
        assert_eq!(
            rewritten,
            r#"vec3 a[2]; vec3 b, c;
const float[3] w = float[3](1., 2., 3.);
void f() {
    float k[2] = float[](1., 2.); float m = 1.;
    mat2 r = sl_mat2(1.), s[2]; // t[2], u
}
"#
        );
        assert_eq!(rewritten.lines().count(), text.lines().count());
        let several = "float[]\n    a = float[](1., 2.),\n    b = float[](3., 4., 5.);\n";
        assert_eq!(
            rewrite_for_naga(several),
            "float[2]\n    a = float[](1., 2.); float[3]\n    b = float[](3., 4., 5.);\n"
        );
        let structs = "struct P { vec3 at; };\nconst P points[] = P[](P(vec3(0)), P(vec3(1)));\nP a[2], b;\n";
        assert_eq!(
            rewrite_for_naga(structs),
            "struct P { vec3 at; };\nconst P points[2] = P[](P(vec3(0)), P(vec3(1)));\nP a[2]; P b;\n"
        );
        let untouched = r#"float f(vec3 p[2], float q);
vec2 g(float x) { return vec2(x); }
float[2] h = float[2](1., 2.), i;
"#;
        assert_eq!(rewrite_for_naga(untouched), untouched);
    }

    #[test]
    fn an_array_sized_by_a_macro_naming_its_constructor_gets_the_size() {
        let text = r#"#define TAPS vec2[](          \
    vec2(0.1), vec2(0.2),      \
    vec2(0.3))
#define AA \
  const vec2[] taps = TAPS;
const float[] w = WEIGHTS;
"#;
        assert_eq!(
            rewrite_for_naga(text),
            r#"#define TAPS vec2[](          \
    vec2(0.1), vec2(0.2),      \
    vec2(0.3))
#define AA \
  const vec2[3] taps = TAPS;
const float[] w = WEIGHTS;
"#
        );
    }
}
