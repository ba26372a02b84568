//! The tokens of a shader's text as a C-like preprocessor sees them, for
//! what shaderlab reads before naga does: its own bounded preprocessor
//! (`preprocess.rs`) and the limits on nesting and size (`limits.rs`). A
//! token is an identifier, a number, or punctuation (the two-character
//! operators `#if` expressions use kept whole), each with the byte offset
//! where it stands in the text, so a refusal can be placed at its line.
//! Comments are not tokens; everything else that is no token (white space,
//! odd bytes) is skipped.

use super::glsl_text::is_ident;

/// What kind of token it is.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum TokenKind {
    Identifier,
    Number,
    Punct,
}

/// One token: its text and where it stands.
#[derive(Clone, Debug, PartialEq, Eq)]
pub(crate) struct Token {
    pub kind: TokenKind,
    pub text: String,
    /// Byte offset in the text it was read from.
    pub at: usize,
}

impl Token {
    pub fn is(&self, text: &str) -> bool {
        self.text == text
    }

    pub(crate) fn is_identifier(&self) -> bool {
        self.kind == TokenKind::Identifier
    }
}

/// The operators of two characters that are read as one token.
const PAIRS: [&str; 12] = ["&&", "||", "==", "!=", "<=", ">=", "<<", ">>", "++", "--", "##", "::"];

/// The tokens of `code` (comments already blanked, `glsl_text::without_comments`),
/// offsets counted from `offset`.
pub fn tokens(code: &str, offset: usize) -> Vec<Token> {
    let mut found = Vec::new();
    let bytes = code.as_bytes();
    let mut i = 0;
    while i < bytes.len() {
        let c = bytes[i];
        let start = i;
        let kind = if c.is_ascii_alphabetic() || c == b'_' {
            while i < bytes.len() && is_ident(bytes[i] as char) {
                i += 1;
            }
            TokenKind::Identifier
        } else if c.is_ascii_digit() || (c == b'.' && bytes.get(i + 1).is_some_and(u8::is_ascii_digit)) {
            // A preprocessing number: digits, letters, dots, and a sign after an exponent.
            i += 1;
            while i < bytes.len() {
                let b = bytes[i];
                let signed_exponent = (b == b'+' || b == b'-') && matches!(bytes[i - 1], b'e' | b'E');
                if is_ident(b as char) || b == b'.' || signed_exponent {
                    i += 1;
                } else {
                    break;
                }
            }
            TokenKind::Number
        } else if c.is_ascii_whitespace() || !c.is_ascii() {
            // White space, and any character beyond ASCII (no GLSL or WGSL token is one).
            i += code[i..].chars().next().map_or(1, char::len_utf8);
            continue;
        } else {
            i += if PAIRS.iter().any(|pair| code[i..].starts_with(pair)) { 2 } else { 1 };
            TokenKind::Punct
        };
        found.push(Token { kind, text: code[start..i].to_string(), at: offset + start });
    }
    found
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn tokens_keep_their_offsets_and_numbers_their_exponents() {
        let found = tokens("a_1 = 1.5e-3 && b[2];  é .5", 10);
        let texts: Vec<&str> = found.iter().map(|token| token.text.as_str()).collect();
        assert_eq!(texts, ["a_1", "=", "1.5e-3", "&&", "b", "[", "2", "]", ";", ".5"]);
        assert_eq!(found[0].at, 10);
        assert_eq!(found[2].at, 16);
        assert_eq!(found[2].kind, TokenKind::Number);
    }
}
