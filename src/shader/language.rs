//! What a shader file is written in, decided once where the file enters:
//! the pass kind that names it in a preset (`shadertoy:` is Shadertoy's
//! convention whatever the text says), else its extension. Composing,
//! parsing and validating read `ShaderSource::language` and never look at
//! the extension or the text again to ask. (Within GLSL, `#version` picks
//! 1.10/1.20 or 4.50 — GLSL's own rule — and the extension its stage.)

use super::preprocess::preprocess;
use crate::shader::glsl::glsl_stage;
use crate::shader::glsl::legacy::is_legacy;

/// A shader file's language.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Language {
    /// WGSL, shaderlab's own (`.wgsl`).
    Wgsl,
    /// GLSL 4.50 (`.frag`, `.vert`, `.comp`, `.glsl`).
    Glsl,
    /// GLSL 1.10/1.20 — a GLSL file whose `#version` says 110 or 120, or
    /// that has none —, translated to 4.50 before naga reads it (`glsl/legacy/`).
    LegacyGlsl,
    /// A Shadertoy pass: GLSL ES defining `mainImage`, wrapped in the site's
    /// uniforms as its pass says.
    Shadertoy(Shadertoy),
}

/// How a Shadertoy pass is wrapped: what its preset says beyond its file.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Shadertoy {
    /// How its code samples each channel `iChannel0..3`.
    pub channels: [ChannelDimension; 4],
    /// What its code defines: a picture's `mainImage` or a Sound pass's `mainSound`.
    pub main: ShadertoyMain,
}

/// The function a Shadertoy pass's code defines, which its `main` calls.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum ShadertoyMain {
    /// `void mainImage(out vec4 fragColor, in vec2 fragCoord)`: a picture.
    #[default]
    Image,
    /// `vec2 mainSound(int samp, float time)` (or the site's older
    /// `mainSound(float time)`): one stereo sample a texel, row after row
    /// from the pass's `first_sample` (`glsl/shadertoy/sound.rs`).
    Sound,
    /// `void mainCubemap(out vec4 fragColor, in vec2 fragCoord, in vec3
    /// rayOri, in vec3 rayDir)`: the six faces of a cube, drawn into a cross
    /// of them (`glsl/shadertoy/cubemap.rs`).
    Cubemap,
}

/// How a texture is sampled: a 2D texture, a cube of six faces sampled by
/// direction, or a volume sampled in 3D — a Shadertoy channel's texture,
/// cubemap and volume inputs (`sampler2D`, `samplerCube`, `sampler3D`),
/// and a WGSL pass's `texture_2d`, `texture_cube` and `texture_3d`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
pub enum ChannelDimension {
    #[default]
    D2,
    Cube,
    D3,
}

impl Language {
    /// A file's language by its name, where nothing else says: GLSL for
    /// GLSL's extensions, WGSL otherwise.
    pub(crate) fn of_file(name: &str) -> Self {
        if glsl_stage(name).is_some() { Language::Glsl } else { Language::Wgsl }
    }

    /// This language as the file's `text` says beyond its kind and name, the
    /// last step of deciding it, taken where a file's text enters
    /// (`ShaderSource::new`, `load_pass_shader`): GLSL whose `#version` is
    /// 1.10/1.20, or absent, is legacy GLSL. Every other language stays.
    pub(crate) fn read_in(self, text: &str) -> Self {
        match self {
            Language::Glsl if is_legacy(text) => Language::LegacyGlsl,
            language => language,
        }
    }

    /// The language of a file named on the command line, with no preset to
    /// say: a `.glsl` file that defines `mainImage` (after its macros
    /// expand) is a Shadertoy pass, as `import` and the site take it.
    pub(crate) fn of_lone_file(name: &str, text: &str) -> Self {
        let defines_main_image =
            || preprocess(text).is_ok_and(|tokens| tokens.iter().any(|token| token.text == "mainImage"));
        match Self::of_file(name) {
            Language::Glsl if name.ends_with(".glsl") && defines_main_image() => {
                Language::Shadertoy(Shadertoy::default())
            }
            language => language.read_in(text),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lone_file_is_shadertoy_when_its_macros_define_main_image() {
        assert_eq!(Language::of_file("a/b.wgsl"), Language::Wgsl);
        assert_eq!(Language::of_file("b.frag"), Language::Glsl);
        let by_macro = "#define Main void mainImage(out vec4 Q, in vec2 U)\nMain { Q = vec4(U, 0.0, 1.0); }\n";
        assert_eq!(Language::of_lone_file("x.glsl", by_macro), Language::Shadertoy(Shadertoy::default()));
        // Only a .glsl can be the site's; this .frag, with no `#version`, is GLSL 1.10.
        assert_eq!(Language::of_lone_file("x.frag", by_macro), Language::LegacyGlsl);
        let in_a_comment = "#version 450\n// mainImage is not here\nvoid main() {}\n";
        assert_eq!(Language::of_lone_file("x.glsl", in_a_comment), Language::Glsl);
    }

    #[test]
    fn glsl_is_legacy_by_its_version_and_nothing_else_is() {
        use crate::shader::ShaderSource;
        assert_eq!(Language::Glsl.read_in("#version 450\nvoid main() {}\n"), Language::Glsl);
        assert_eq!(Language::Glsl.read_in("#version 120\nvoid main() {}\n"), Language::LegacyGlsl);
        assert_eq!(Language::Glsl.read_in("// no version\nvoid main() {}\n"), Language::LegacyGlsl);
        assert_eq!(Language::Wgsl.read_in("#version 110\n"), Language::Wgsl);
        let shadertoy = Language::Shadertoy(Shadertoy::default());
        assert_eq!(shadertoy.read_in("void mainImage(out vec4 c, in vec2 p) {}\n"), shadertoy);
        assert_eq!(ShaderSource::new("old.frag", "#version 110\nvoid main() {}\n").language, Language::LegacyGlsl);
    }
}
