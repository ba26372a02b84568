//! Syntax colouring for the code panel, WGSL or GLSL by a table of each
//! language's words (one scanner for both): comments, directives (`#import`,
//! GLSL's `#version`), attributes, keywords, types, numbers — a scan of the
//! text, no parser, so that broken code (the code being fixed) still colours
//! — and the line of an error shown with a red background, its columns underlined.

use egui::text::{LayoutJob, TextFormat};
use egui::{Color32, FontId};

/// What a language's scan needs: its words, and whether `@` starts an attribute.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Language {
    keywords: &'static [&'static str],
    types: &'static [&'static str],
    /// Prefixes that make a word a type (`vec3f`, `texture_2d`, `ivec2`).
    type_prefixes: &'static [&'static str],
    attributes: bool,
}

/// WGSL: `@` attributes, `#import` lines as directives.
pub const WGSL: Language = Language {
    keywords: &[
        "alias",
        "break",
        "case",
        "const",
        "const_assert",
        "continue",
        "continuing",
        "default",
        "diagnostic",
        "discard",
        "else",
        "enable",
        "false",
        "fn",
        "for",
        "if",
        "let",
        "loop",
        "override",
        "requires",
        "return",
        "struct",
        "switch",
        "true",
        "var",
        "while",
        "import",
    ],
    types: &[
        "bool",
        "f16",
        "f32",
        "i32",
        "u32",
        "array",
        "atomic",
        "ptr",
        "sampler",
        "sampler_comparison",
        "uniform",
        "storage",
        "function",
    ],
    type_prefixes: &["vec2", "vec3", "vec4", "mat", "texture_"],
    attributes: true,
};

/// GLSL: every `#` line (`#version`, `#define`) a directive.
pub const GLSL: Language = Language {
    keywords: &[
        "break",
        "buffer",
        "case",
        "const",
        "continue",
        "default",
        "discard",
        "do",
        "else",
        "false",
        "flat",
        "for",
        "highp",
        "if",
        "in",
        "inout",
        "layout",
        "lowp",
        "mediump",
        "noperspective",
        "out",
        "precision",
        "readonly",
        "return",
        "shared",
        "smooth",
        "struct",
        "switch",
        "true",
        "uniform",
        "while",
        "writeonly",
    ],
    types: &["bool", "double", "float", "int", "uint", "void", "sampler", "samplerShadow"],
    type_prefixes: &[
        "vec", "ivec", "uvec", "bvec", "dvec", "mat", "dmat", "sampler", "texture", "image", "isampler", "usampler",
    ],
    attributes: false,
};

/// The words to colour a file in, for the language it is read in (decided
/// by its pass, `PassDesc::shader`): Shadertoy's is GLSL.
pub fn words_of(language: &crate::shader::Language) -> Language {
    match language {
        crate::shader::Language::Wgsl => WGSL,
        crate::shader::Language::Glsl | crate::shader::Language::LegacyGlsl | crate::shader::Language::Shadertoy(_) => {
            GLSL
        }
    }
}

/// What a run of text is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
enum Kind {
    Plain,
    Comment,
    Directive,
    Attribute,
    Keyword,
    Type,
    Number,
}

fn colour(kind: Kind, dark: bool) -> Color32 {
    let (light, dark_colour) = match kind {
        Kind::Plain => (Color32::from_gray(30), Color32::from_gray(220)),
        Kind::Comment => (Color32::from_rgb(90, 120, 90), Color32::from_rgb(120, 160, 120)),
        Kind::Directive => (Color32::from_rgb(150, 80, 160), Color32::from_rgb(200, 140, 220)),
        Kind::Attribute => (Color32::from_rgb(160, 110, 20), Color32::from_rgb(230, 190, 90)),
        Kind::Keyword => (Color32::from_rgb(40, 80, 190), Color32::from_rgb(110, 160, 250)),
        Kind::Type => (Color32::from_rgb(20, 130, 130), Color32::from_rgb(90, 210, 200)),
        Kind::Number => (Color32::from_rgb(170, 70, 40), Color32::from_rgb(240, 150, 110)),
    };
    if dark { dark_colour } else { light }
}

/// A word's kind: vector and matrix shorthands (`vec3f`, `mat4x4<f32>`) count as types.
fn word_kind(word: &str, language: Language) -> Kind {
    if language.keywords.contains(&word) {
        Kind::Keyword
    } else if language.types.contains(&word) || language.type_prefixes.iter().any(|prefix| word.starts_with(prefix)) {
        Kind::Type
    } else {
        Kind::Plain
    }
}

/// The runs of one line, by byte range.
fn line_runs(line: &str, language: Language) -> Vec<(usize, usize, Kind)> {
    let trimmed = line.trim_start();
    if trimmed.starts_with("#import") || (!language.attributes && trimmed.starts_with('#')) {
        return vec![(0, line.len(), Kind::Directive)];
    }
    let bytes = line.as_bytes();
    let mut runs = Vec::new();
    let mut at = 0;
    while at < bytes.len() {
        let start = at;
        let byte = bytes[at];
        let kind = if line[at..].starts_with("//") {
            at = bytes.len();
            Kind::Comment
        } else if (byte == b'@' && language.attributes) || byte.is_ascii_alphabetic() || byte == b'_' {
            at += 1;
            while at < bytes.len() && (bytes[at].is_ascii_alphanumeric() || bytes[at] == b'_') {
                at += 1;
            }
            if byte == b'@' { Kind::Attribute } else { word_kind(&line[start..at], language) }
        } else if byte.is_ascii_digit() {
            while at < bytes.len() && (bytes[at].is_ascii_alphanumeric() || bytes[at] == b'.') {
                at += 1;
            }
            Kind::Number
        } else {
            // Anything else, up to the next byte that can start a run (a
            // character boundary: those bytes are ASCII).
            at += 1;
            while at < bytes.len()
                && !(bytes[at].is_ascii_alphanumeric() || bytes[at] == b'_' || bytes[at] == b'@' || bytes[at] == b'/')
            {
                at += 1;
            }
            Kind::Plain
        };
        runs.push((start, at, kind));
    }
    runs
}

/// Where an error is: 1-based line and column, and how many characters.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) struct ErrorMark {
    pub line: u32,
    pub column: u32,
    pub length: u32,
}

/// `text` coloured as `language`, the line of each of `errors` on a red
/// background and its columns underlined (the first error of a line, where
/// one line has several).
pub fn highlight(text: &str, language: Language, font: FontId, dark: bool, errors: &[ErrorMark]) -> LayoutJob {
    let mut job = LayoutJob::default();
    let error_background = if dark { Color32::from_rgb(90, 30, 30) } else { Color32::from_rgb(255, 215, 215) };
    let underline = egui::Stroke::new(1.5, Color32::from_rgb(240, 60, 60));
    for (index, line) in text.split_inclusive('\n').enumerate() {
        let marked = errors.iter().find(|error| error.line == index as u32 + 1);
        let background = if marked.is_some() { error_background } else { Color32::TRANSPARENT };
        let content = line.strip_suffix('\n').unwrap_or(line);
        // The underlined bytes, on a character boundary.
        let underlined = marked.map(|error| {
            let start =
                content.char_indices().nth(error.column.saturating_sub(1) as usize).map_or(content.len(), |(at, _)| at);
            let end = content[start..]
                .char_indices()
                .nth(error.length.max(1) as usize)
                .map_or(content.len(), |(at, _)| start + at);
            (start, end)
        });
        for (start, end, kind) in line_runs(content, language) {
            let mut cuts = vec![start, end];
            if let Some((from, to)) = underlined {
                cuts.extend([from, to].into_iter().filter(|&cut| cut > start && cut < end));
            }
            cuts.sort_unstable();
            for piece in cuts.windows(2) {
                let inside = underlined.is_some_and(|(from, to)| piece[0] >= from && piece[1] <= to && from < to);
                let format = TextFormat {
                    font_id: font.clone(),
                    color: colour(kind, dark),
                    background,
                    underline: if inside { underline } else { egui::Stroke::NONE },
                    ..Default::default()
                };
                job.append(&content[piece[0]..piece[1]], 0.0, format);
            }
        }
        if content.len() < line.len() {
            job.append("\n", 0.0, TextFormat { font_id: font.clone(), background, ..Default::default() });
        }
    }
    job
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn runs_cover_every_byte_and_tell_the_kinds_apart() {
        let line = "@fragment fn fs_main(uv: vec2<f32>) -> vec4f { let x = 1.5e-3; } // é done";
        let runs = line_runs(line, WGSL);
        assert_eq!(runs.first().map(|run| run.0), Some(0));
        assert!(runs.windows(2).all(|pair| pair[0].1 == pair[1].0), "contiguous");
        assert_eq!(runs.last().map(|run| run.1), Some(line.len()));
        let kind_of = |word: &str| runs.iter().find(|run| &line[run.0..run.1] == word).map(|run| run.2);
        assert!(kind_of("@fragment") == Some(Kind::Attribute));
        assert!(kind_of("fn") == Some(Kind::Keyword));
        assert!(kind_of("vec4f") == Some(Kind::Type));
        assert!(kind_of("1.5e") == Some(Kind::Number) || kind_of("1.5e-3") == Some(Kind::Number));
        assert!(runs.last().is_some_and(|run| run.2 == Kind::Comment));
        assert_eq!(line_runs("#import shaderlab::frame", WGSL)[0].2, Kind::Directive);
    }

    #[test]
    fn glsl_has_its_own_words_and_directives() {
        let line = "layout(set = 1) uniform sampler2D source; ivec2 at = ivec2(0); // @range(0, 1)";
        let runs = line_runs(line, GLSL);
        let kind_of = |word: &str| runs.iter().find(|run| &line[run.0..run.1] == word).map(|run| run.2);
        assert_eq!(kind_of("layout"), Some(Kind::Keyword));
        assert_eq!(kind_of("uniform"), Some(Kind::Keyword));
        assert_eq!(kind_of("sampler2D"), Some(Kind::Type));
        assert_eq!(kind_of("ivec2"), Some(Kind::Type));
        assert!(runs.last().is_some_and(|run| run.2 == Kind::Comment), "an annotation in a comment is a comment");
        assert_eq!(line_runs("#version 450", GLSL)[0].2, Kind::Directive);
        assert_eq!(words_of(&crate::shader::Language::Glsl), GLSL);
        assert_eq!(words_of(&crate::shader::Language::Shadertoy(Default::default())), GLSL);
        assert_eq!(words_of(&crate::shader::Language::Wgsl), WGSL);
    }
}
