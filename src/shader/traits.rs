//! What a shader says about itself as a whole, in a line comment of its own
//! at the start of a line: `// @zero_preserving` (prose may follow after a
//! colon) — zero colour in every input
//! gives zero colour out (a blur, a downsample, a weighted sum of its inputs).
//! The engine uses it to skip a chain that has nothing to work on.

/// Whole-shader annotations.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ShaderTraits {
    /// `// @zero_preserving`: all-zero inputs give an all-zero output (RGB).
    pub zero_preserving: bool,
}

/// The annotations in `text`.
pub fn shader_traits(text: &str) -> ShaderTraits {
    let annotated = |name: &str| {
        text.lines().any(|line| {
            line.strip_prefix("//").and_then(|rest| rest.trim_start().strip_prefix('@')).is_some_and(|rest| {
                let word: String = rest.chars().take_while(|c| c.is_ascii_alphanumeric() || *c == '_').collect();
                word == name
            })
        })
    };
    ShaderTraits { zero_preserving: annotated("zero_preserving") }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn only_a_line_of_its_own_counts() {
        assert!(shader_traits("// A blur.\n// @zero_preserving\nfn f() {}").zero_preserving);
        assert!(shader_traits("// @zero_preserving: a blur of zeros is zero\n").zero_preserving);
        assert!(!shader_traits("// not @zero_preserving here\n").zero_preserving);
        assert!(!shader_traits("    // @zero_preserving_not\n").zero_preserving);
        assert!(!shader_traits("fn f() {}").zero_preserving);
    }
}
