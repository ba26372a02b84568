//! What a shader says about itself as a whole, in a line comment of its own
//! at the start of a line: `// @zero_preserving` (prose may follow after a
//! colon) — zero colour in every input
//! gives zero colour out (a blur, a downsample, a weighted sum of its inputs).
//! The engine uses it to skip a chain that has nothing to work on.
//! `// @keeps_discarded_texels`: a fragment the shader discards leaves its
//! texel as the last frame did, as the site does for a Shadertoy pass (a
//! Shadertoy pass has it without saying; its export as WGSL says it).

/// Whole-shader annotations.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct ShaderTraits {
    /// `// @zero_preserving`: all-zero inputs give an all-zero output (RGB).
    pub zero_preserving: bool,
    /// `// @keeps_discarded_texels`: a discarded fragment keeps the last frame's texel.
    pub keeps_discarded_texels: bool,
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
    ShaderTraits {
        zero_preserving: annotated("zero_preserving"),
        keeps_discarded_texels: annotated("keeps_discarded_texels"),
    }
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
        assert!(shader_traits("// @keeps_discarded_texels\n").keeps_discarded_texels);
        assert!(!shader_traits("// @zero_preserving\n").keeps_discarded_texels);
    }
}
