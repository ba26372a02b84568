//! A Sound pass's `main`: the site renders a shader's sound on the GPU, one
//! stereo sample a texel, by calling its `vec2 mainSound(int samp, float
//! time)` (or the older `vec2 mainSound(float time)`) at each. So does
//! shaderlab: texel (x, y) of the pass, y down, is sample `first_sample +
//! y × width + x`, at `time = sample / iSampleRate`, its left value in red
//! and its right in green, as the shader returns them (`render-sound`
//! clamps them to −1…1 as it writes 16-bit samples, as the site's output
//! does). `first_sample` is the pass's one parameter, so a block of sound
//! is rendered after another by setting it, and the editor can scrub it.

use crate::shader::tokens::Token;

/// Whether `code` (a pass's tokens, its macros expanded) defines the older
/// `mainSound(float time)`, not `mainSound(int samp, float time)`: its
/// first parameter's type, past any qualifier (`in`, `const`, a precision).
fn takes_time_alone(code: &[Token]) -> bool {
    const QUALIFIERS: [&str; 5] = ["in", "const", "highp", "mediump", "lowp"];
    code.windows(2).enumerate().filter(|(_, pair)| pair[0].is("mainSound") && pair[1].is("(")).any(|(at, _)| {
        code[at + 2..]
            .iter()
            .find(|token| !QUALIFIERS.iter().any(|q| token.is(q)))
            .is_some_and(|token| token.is("float"))
    })
}

/// The GLSL after a Sound pass's code.
pub(super) fn sound_postlude(code: &[Token]) -> String {
    let call = if takes_time_alone(code) {
        "mainSound(float(sl_sample) / iSampleRate)"
    } else {
        "mainSound(sl_sample, float(sl_sample) / iSampleRate)"
    };
    format!(
        "layout(set = 1, binding = 0) uniform Params {{\n\
         \x20   // The sample the pass's first texel holds; one a texel after it, row after row.\n\
         \x20   // @range(0, 4294967295)\n\
         \x20   uint first_sample;\n\
         }} sl_sound;\n\
         layout(location = 0) out vec4 sl_colour;\n\
         void main() {{\n\
         \x20   sl_uniforms();\n\
         \x20   ivec2 sl_texel = ivec2(gl_FragCoord.xy);\n\
         \x20   int sl_sample = int(sl_sound.first_sample) + sl_texel.y * int(frame.resolution.x) + sl_texel.x;\n\
         \x20   vec2 sl_out = {call};\n\
         \x20   sl_colour = vec4(sl_out, 0.0, 1.0);\n\
         }}\n"
    )
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::shader::preprocess::preprocess;

    #[test]
    fn the_older_form_is_called_with_the_time_alone() {
        let tokens = |text: &str| preprocess(text).expect("preprocesses");
        assert!(!takes_time_alone(&tokens("vec2 mainSound(int samp, float time) { return vec2(0.); }")));
        assert!(takes_time_alone(&tokens("vec2 mainSound( float t ) { return vec2(sin(t)); }")));
        assert!(takes_time_alone(&tokens("vec2 mainSound(in highp float t) { return vec2(t); }")));
        assert!(!takes_time_alone(&tokens("vec2 mainSound(in int s, float t) { return vec2(t); }")));
        assert!(
            sound_postlude(&tokens("vec2 mainSound(float t) { return vec2(t); }"))
                .contains("mainSound(float(sl_sample) / iSampleRate)")
        );
    }
}
