//! Shadertoy's convention (a pass `shadertoy: "x.glsl"`): the author's file
//! defines `mainImage(out vec4 fragColor, in vec2 fragCoord)` (a Sound
//! pass's `mainSound`, `sound.rs`; a Cubemap pass's `mainCubemap`,
//! `cubemap.rs`) and no `main`,
//! and reads the site's uniforms. It is composed as GLSL 4.50 by wrapping it:
//! a prelude declares the uniforms as variables filled from the engine's
//! `Frame` (`iResolution` the pass's size with z = 1, `iTime`, `iTimeDelta`,
//! `iFrameRate`, `iFrame`, `iDate`, `iMouse` with the site's signs,
//! `iSampleRate`, `iChannelResolution`, `iChannelTime`, `HW_PERFORMANCE`)
//! and the channels the code reads as the pass's inputs; the preset's Common
//! code follows; a postlude's `main` calls `mainImage` with `fragCoord`
//! bottom-left at pixel centres, as on the site.
//!
//! shaderlab's textures stay y-down, so every read of a channel is turned
//! upside down: the coordinate of a `texture`, `textureLod`, `textureGrad`
//! or `texelFetch` whose first argument is `iChannelN` is wrapped in a flip
//! (`sl_up`; a cube's direction and a volume's coordinate are not turned:
//! their faces and slices are stored as the site's are). That rewrite inserts text, so the author's lines keep their
//! numbers while a changed line's later columns move (the composer opens a
//! segment at the next line).

mod cubemap;
mod sound;

use std::fmt::Write as _;

use super::naga_rewrites::{rewrite_for_naga, swizzle_helpers};
use super::sampler_params::SamplerFunctions;
use crate::shader::glsl_text::{
    apply_edits, calls, function_like_macros, identifiers, with_macro_bodies, without_comments,
};
use crate::shader::preprocess::preprocess;
use crate::shader::tokens::Token;
use crate::shader::{ChannelDimension, ComposedShader, Diagnostic, ShaderSource, Shadertoy, ShadertoyMain};
use cubemap::cubemap_postlude;
use sound::sound_postlude;

/// The tokens of a Shadertoy pass's `texts` (the Common code, then the
/// pass's, as they are composed) once their macros expand; none for text
/// the preprocessor refuses (validating it refuses it, with the reason).
pub(crate) fn preprocessed_code(texts: &[&str]) -> Vec<Token> {
    preprocess(&texts.join("\n")).unwrap_or_default()
}

/// The number of channels a Shadertoy pass of `texts` (its Common code,
/// then its own) binds.
pub fn channels_of(texts: &[&str]) -> usize {
    channel_count(&preprocessed_code(texts))
}

/// The channels `0..4` that `code` reads, as a bit set: a channel named
/// only in a comment, an unused macro or a branch the preprocessor drops
/// is not read.
fn channels_read(code: &[Token]) -> [bool; 4] {
    let mut read = [false; 4];
    for token in code.iter().filter(|token| token.is_identifier()) {
        if let Some(k) = token.text.strip_prefix("iChannel").and_then(|k| k.parse::<usize>().ok()).filter(|&k| k < 4) {
            read[k] = true;
        }
    }
    read
}

/// The number of channels a Shadertoy pass with this code binds: up to the
/// highest it reads (input k is `iChannelk`), its Common code's macros
/// expanded in it (`code`: its tokens preprocessed, `preprocessed_code`).
pub(crate) fn channel_count(code: &[Token]) -> usize {
    channels_read(code).iter().rposition(|&read| read).map_or(0, |last| last + 1)
}

const SAMPLING: [&str; 5] = ["texture", "textureLod", "textureGrad", "textureOffset", "texelFetch"];

/// `text` with the coordinate of every texture read flipped (`sl_up`,
/// `sl_up_texel`): every sampler a Shadertoy pass has is a channel, read
/// through `iChannelN` or a function's `sampler2D` parameter, in code or in
/// what a `#define` expands to. A call of a function-like macro named
/// after a sampling function (`macros`, of the pass and its Common code) is
/// left as it is: the macro's body is turned over, and turning both would
/// read the texture upside down. The lines stay as they are.
pub(crate) fn flip_channel_reads(text: &str, macros: &[String]) -> String {
    let code = with_macro_bodies(&without_comments(text));
    let mut edits = Vec::new();
    let sampling = |name: &str| SAMPLING.contains(&name) && !macros.iter().any(|macro_name| macro_name == name);
    for (_, name, arguments) in calls(&code, sampling) {
        let [channel, coordinate, ..] = arguments.as_slice() else { continue };
        let wrapped = &text[coordinate.clone()];
        let flipped = if name == "texelFetch" {
            format!("sl_up_texel({wrapped}, textureSize({}, 0))", &text[channel.clone()])
        } else {
            format!("sl_up({wrapped})")
        };
        edits.push((coordinate.clone(), flipped));
    }
    apply_edits(text, edits)
}

/// The author's `gl_FragCoord`, y-down in wgpu, read as the site's y-up
/// one: renamed to a variable of the same length that the prelude fills
/// (its name restored in the IR, `legacy::restore_names`).
pub(crate) const FRAG_COORD: &str = "FragCoord";

fn frag_coord_y_up(text: &str) -> String {
    let code = with_macro_bodies(&without_comments(text));
    let edits = identifiers(&code)
        .into_iter()
        .filter(|&(_, name)| name == "gl_FragCoord")
        .map(|(at, _)| (at..at + 2, "sl".to_string()))
        .collect();
    apply_edits(text, edits)
}

/// The GLSL before a Shadertoy pass's code, for `channels` bound channels.
/// The site's uniforms are variables the postlude fills through
/// `sl_uniforms` (defined here, before the author's macros — `#define time
/// iTime` is common — can reach it); the channels are macros over a texture
/// and a sampler each: a 2D texture, a cube or a volume as `dimensions` say.
fn prelude(channels: usize, dimensions: [ChannelDimension; 4]) -> String {
    let mut prelude = String::from(
        "#version 450\n\
         #include <shaderlab/frame.glsl>\n\
         #define HW_PERFORMANCE 1\n\
         vec3 iResolution;\n\
         float iTime;\n\
         float iTimeDelta;\n\
         float iFrameRate;\n\
         int iFrame;\n\
         vec4 iMouse;\n\
         vec4 iDate;\n\
         float iSampleRate;\n\
         vec3 iChannelResolution[4];\n\
         float iChannelTime[4];\n\
         // shaderlab's textures are y-down, the site's y-up: reads are turned over.\n\
         vec2 sl_up(vec2 uv) { return vec2(uv.x, 1.0 - uv.y); }\n\
         ivec2 sl_up_texel(ivec2 texel, ivec2 size) { return ivec2(texel.x, size.y - 1 - texel.y); }\n\
         // A cube's faces and a volume's slices are stored as the site's are: not turned over.\n\
         vec3 sl_up(vec3 at) { return at; }\n\
         ivec3 sl_up_texel(ivec3 texel, ivec3 size) { return texel; }\n\
         vec4 sl_FragCoord;\n",
    );
    prelude.push_str(super::naga_rewrites::PRELUDE);
    for (k, dimension) in dimensions.iter().enumerate().take(channels) {
        let (texture, combined) = match dimension {
            ChannelDimension::D2 => ("texture2D", "sampler2D"),
            ChannelDimension::Cube => ("textureCube", "samplerCube"),
            ChannelDimension::D3 => ("texture3D", "sampler3D"),
        };
        let _ = write!(
            prelude,
            "layout(set = 2, binding = {}) uniform {texture} sl_channel{k};\n\
             layout(set = 2, binding = {}) uniform sampler sl_channel{k}_sampler;\n\
             #define iChannel{k} {combined}(sl_channel{k}, sl_channel{k}_sampler)\n",
            2 * k,
            2 * k + 1
        );
    }
    let mut channels_filled = String::new();
    for (k, dimension) in dimensions.iter().enumerate() {
        let resolution = match (k < channels, dimension) {
            (true, ChannelDimension::D3) => format!("vec3(textureSize(iChannel{k}, 0))"),
            (true, _) => format!("vec3(vec2(textureSize(iChannel{k}, 0)), 1.0)"),
            // No channel at all reads as none.
            (false, _) => "vec3(0.0)".to_string(),
        };
        let _ = writeln!(
            channels_filled,
            // A channel's time is its media's playback time on the site, 0 for a buffer or an image.
            "    iChannelResolution[{k}] = {resolution};\n    iChannelTime[{k}] = frame.channel_time[{k}];"
        );
    }
    let _ = write!(
        prelude,
        "// The site's values from the engine's Frame; fragCoord, bottom-left at pixel centres.\n\
         vec2 sl_uniforms() {{\n\
         \x20   iResolution = vec3(frame.resolution, 1.0);\n\
         \x20   iTime = frame.time;\n\
         \x20   iTimeDelta = frame.time_delta;\n\
         \x20   iFrameRate = frame.frame_rate;\n\
         \x20   iFrame = int(frame.frame_index);\n\
         \x20   iDate = frame.date;\n\
         \x20   iSampleRate = frame.sample_rate;\n\
         {channels_filled}\
         \x20   // xy where the pointer is (or last was) down, zw where it went down:\n\
         \x20   // z positive while down, w positive on the frame it went down; y up.\n\
         \x20   vec2 scale = frame.resolution / frame.output_resolution;\n\
         \x20   vec2 at = frame.pointer.xy * scale;\n\
         \x20   vec2 click = frame.click.xy * scale;\n\
         \x20   at.y = frame.resolution.y - at.y;\n\
         \x20   click.y = frame.resolution.y - click.y;\n\
         \x20   iMouse = frame.click.w < 0.5 ? vec4(0.0)\n\
         \x20       : vec4(at, frame.pointer.z > 0.5 ? click.x : -click.x, frame.click.z > 0.5 ? click.y : -click.y);\n\
         \x20   sl_FragCoord = vec4(gl_FragCoord.x, frame.resolution.y - gl_FragCoord.y, gl_FragCoord.zw);\n\
         \x20   return sl_FragCoord.xy;\n\
         }}\n"
    );
    prelude.push_str(super::naga_rewrites::PRELUDE_NAMES);
    prelude
}

/// The GLSL after it: `main`, which fills the uniforms and calls `mainImage`
/// as the site does, its colour starting at zero (WebGL's, not every
/// driver's, value of an unwritten `out`). The colour is written as the
/// code leaves it: where it is the site's canvas colour (`srgb_colour`),
/// the pass's texture is an sRGB canvas that stores it so.
const IMAGE_POSTLUDE: &str = "layout(location = 0) out vec4 sl_colour;\n\
     void main() {\n\
     \x20   vec2 sl_coord = sl_uniforms();\n\
     \x20   vec4 sl_out = vec4(0.0);\n\
     \x20   mainImage(sl_out, sl_coord);\n\
     \x20   sl_colour = sl_out;\n\
     }\n";

impl ComposedShader {
    /// A Shadertoy pass (`Language::Shadertoy`): the prelude, the Common code, the
    /// author's code, the postlude.
    pub(in crate::shader) fn compose_shadertoy(
        &mut self,
        root: &ShaderSource,
        shadertoy: Shadertoy,
    ) -> Result<(), Diagnostic> {
        let common = root.common();
        let mut texts: Vec<&str> = common.map(|common| common.text.as_str()).into_iter().collect();
        texts.push(root.text.as_str());
        let code = preprocessed_code(&texts);
        let channels = channel_count(&code);
        let what = "what shaderlab adds for Shadertoy's convention";
        let functions = SamplerFunctions::of(&texts);
        let macros = function_like_macros(&texts);
        let translated = |source: &ShaderSource| {
            rewrite_for_naga(&functions.rewrite(&flip_channel_reads(&frag_coord_y_up(&source.text), &macros)))
        };
        let common = common.map(|common| (common, translated(common)));
        let own = translated(root);
        // The helpers the rewritten text calls go in the prelude, before anything calls them.
        let mut calling: Vec<&str> = common.iter().map(|(_, text)| text.as_str()).collect();
        calling.push(&own);
        let mut prelude = prelude(channels, shadertoy.channels);
        prelude.push_str(&swizzle_helpers(&calling));
        self.splice_generated(prelude, root, what)?;
        if let Some((common, text)) = &common {
            self.push_translated(common, text);
        }
        self.root_segment = Some(self.segments_len());
        self.push_translated(root, &own);
        let postlude = match shadertoy.main {
            ShadertoyMain::Image => IMAGE_POSTLUDE.to_string(),
            ShadertoyMain::Sound => sound_postlude(&code),
            ShadertoyMain::Cubemap => cubemap_postlude(),
        };
        self.splice_generated(postlude, root, what)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn reads_and_frag_coord_in_a_macro_are_turned_over_too() {
        let text = "#define tex(a, b) textureLod(a, b, 0.)\n#define FC gl_FragCoord.xy\nvec4 c = tex(iChannel0, FC);\n";
        assert_eq!(
            frag_coord_y_up(&flip_channel_reads(text, &[])),
            r#"#define tex(a, b) textureLod(a, sl_up(b), 0.)
#define FC sl_FragCoord.xy
vec4 c = tex(iChannel0, FC);
"#
        );
        // A macro named as a sampling function keeps its parameters; its body is turned over.
        let renamed = "#define texture(s,u) textureLod(s,u,0.)\n#if defined(texture)\n#endif\n";
        assert_eq!(
            flip_channel_reads(renamed, &[]),
            "#define texture(s,u) textureLod(s,sl_up(u),0.)\n#if defined(texture)\n#endif\n"
        );
        // Its uses, in the pass below the Common code that defines it, are the
        // macro's: turned over once, in its body.
        let macros = function_like_macros(&[renamed]);
        assert_eq!(macros, ["texture"]);
        let using = "float a = texture(iChannel3, p / 16.).w;\nvec4 b = textureLod(iChannel0, uv, 0.);\n";
        assert_eq!(
            flip_channel_reads(using, &macros),
            "float a = texture(iChannel3, p / 16.).w;\nvec4 b = textureLod(iChannel0, sl_up(uv), 0.);\n"
        );
        assert!(function_like_macros(&["#define texture textureLod\n#define T (1)\n// #define x(a) a\n"]).is_empty());
    }

    #[test]
    fn channel_reads_are_turned_over_and_lines_kept() {
        let text = r#"vec4 a = texture(iChannel0, uv * 2.0);
vec4 b = texelFetch( iChannel1 , ivec2(p), 0);
vec2 s = vec2(textureSize(iChannel0, 0));
"#;
        let flipped = flip_channel_reads(text, &[]);
        assert_eq!(
            flipped,
            r#"vec4 a = texture(iChannel0, sl_up(uv * 2.0));
vec4 b = texelFetch( iChannel1 , sl_up_texel(ivec2(p), textureSize(iChannel1, 0)), 0);
vec2 s = vec2(textureSize(iChannel0, 0));
"#
        );
        assert_eq!(flipped.lines().count(), text.lines().count());
        // GLSL lets space stand between a function's name and its `(` (dr2's style on the site).
        assert_eq!(
            flip_channel_reads("vec4 s = texture (txBuf, (p + 0.5) / txSize);\n", &[]),
            "vec4 s = texture (txBuf, sl_up((p + 0.5) / txSize));\n"
        );
        assert_eq!(channel_count(&preprocessed_code(&[text])), 2);
        assert_eq!(channel_count(&preprocessed_code(&["iChannel2x iChannel3"])), 4);
        assert_eq!(channel_count(&preprocessed_code(&["void mainImage() {}"])), 0);
    }
}
