//! Black stand-ins for a Shadertoy pass's cubemap and volume channels.
//! shaderlab's passes are 2D textures; a channel the site gives as a
//! cubemap or a volume (`ChannelDimension::Cube`, `D3`) is sampled in 3D
//! (`texture(iChannel0, direction)`, a function taking a `samplerCube`),
//! which no 2D texture compiles against. So such a channel is a value of a
//! type of the prelude's, `sl_BlackCube` or `sl_BlackVolume`, with the
//! sampling functions GLSL has for the site's type overloaded on it, each
//! returning (0, 0, 0, 0) — what the site's channel reads before its data
//! has loaded — and the sampler type itself (`samplerCube`, `sampler3D`)
//! defined to it, so the author's functions taking one take it. The channel
//! keeps its binding (the 2D texture the pass is given), unread. A pass
//! whose code names `samplerCube` or `sampler3D` (Common code shared with a
//! pass that has such a channel) has the stand-in type too, or it would
//! not parse: naga's GLSL frontend takes neither as a parameter's type.

use std::fmt::Write as _;

use crate::shader::ChannelDimension;
use crate::shader::tokens::Token;

/// The stand-in type of a channel sampled as `dimension`, where it needs one.
fn stand_in(dimension: ChannelDimension) -> Option<&'static str> {
    match dimension {
        ChannelDimension::D2 => None,
        ChannelDimension::Cube => Some("sl_BlackCube"),
        ChannelDimension::D3 => Some("sl_BlackVolume"),
    }
}

/// What `iChannelK` stands for where channel K is sampled as `dimension`:
/// `None` for a 2D channel, which reads its texture.
pub(crate) fn channel_stand_in(dimension: ChannelDimension) -> Option<String> {
    stand_in(dimension).map(|kind| format!("{kind}(0)"))
}

/// The prelude's declarations for the stand-ins a pass needs: its
/// channels sampled as `dimensions`, and its code `texts` (with macros
/// expanded, `tokens`) naming `samplerCube` or `sampler3D`; none where
/// neither is.
pub(crate) fn stand_in_declarations(dimensions: &[ChannelDimension], tokens: &[Token]) -> String {
    let mut text = String::new();
    let named = |type_name: &str| tokens.iter().any(|token| token.is(type_name));
    let cube = dimensions.contains(&ChannelDimension::Cube) || named("samplerCube");
    let volume = dimensions.contains(&ChannelDimension::D3) || named("sampler3D");
    if !(cube || volume) {
        return text;
    }
    text.push_str(
        "// Cubemap and volume channels shaderlab does not have yet read black, as the site's do before they load.\n\
         vec3 sl_up(vec3 direction) { return direction; }\n",
    );
    let mut sampling = |kind: &str, site_type: &str, size: &str| {
        let _ = write!(
            text,
            "struct {kind} {{ int unused; }};\n\
             #define {site_type} {kind}\n\
             vec4 texture({kind} channel, vec3 at) {{ return vec4(0.0); }}\n\
             vec4 texture({kind} channel, vec3 at, float bias) {{ return vec4(0.0); }}\n\
             vec4 textureLod({kind} channel, vec3 at, float lod) {{ return vec4(0.0); }}\n\
             vec4 textureGrad({kind} channel, vec3 at, vec3 dx, vec3 dy) {{ return vec4(0.0); }}\n\
             {size} textureSize({kind} channel, int lod) {{ return {size}(1); }}\n"
        );
    };
    if cube {
        sampling("sl_BlackCube", "samplerCube", "ivec2");
    }
    if volume {
        sampling("sl_BlackVolume", "sampler3D", "ivec3");
        text.push_str(
            "vec4 texelFetch(sl_BlackVolume channel, ivec3 at, int lod) { return vec4(0.0); }\n\
             ivec3 sl_up_texel(ivec3 texel, ivec3 size) { return texel; }\n",
        );
    }
    text
}
