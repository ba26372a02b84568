//! The preset format, version 1. Optional fields carry `#[serde(default)]`
//! so older files keep loading; unknown fields are rejected by name. Paths
//! (shaders, models, images) are relative to the preset file.

use std::collections::BTreeMap;

use serde::{Deserialize, Serialize};

use crate::scene::{Light, Material, OrbitCamera};
use crate::shader::{ChannelDimension, Language, ParamValue, PassInterface, Shadertoy, ShadertoyMain};

/// A whole preset.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Preset {
    /// The format's version; this build reads up to `SUPPORTED_VERSION`.
    pub version: u32,
    /// A name for people.
    pub name: String,
    /// Width and height of the output in pixels.
    #[serde(default = "default_size")]
    pub size: (u32, u32),
    /// What the scene passes draw.
    #[serde(default)]
    pub scene: SceneSettings,
    /// Code put before every Shadertoy pass's own (the site's Common tab).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub common: Option<String>,
    /// The passes, in any order that respects their inputs.
    pub passes: Vec<PassDesc>,
    /// The pass whose texture is the result.
    pub output: String,
}

fn default_size() -> (u32, u32) {
    (1280, 720)
}

/// The model, camera, light, material and background of the scene passes.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct SceneSettings {
    /// A built-in (`sphere`, `sphere:N`, `torus`, `cube`, `plane`) or an OBJ path.
    pub model: String,
    pub camera: OrbitCamera,
    pub light: Light,
    pub material: Material,
    /// Linear RGBA the scene passes clear to.
    pub background: [f32; 4],
}

impl Default for SceneSettings {
    fn default() -> Self {
        Self {
            model: "torus".to_string(),
            camera: OrbitCamera::default(),
            light: Light::default(),
            material: Material::default(),
            background: [0.02, 0.02, 0.03, 1.0],
        }
    }
}

/// One pass. Exactly one of `scene`, `filter`, `compute`, `shadertoy`,
/// `sound`, `cubemap`, `image`, `cube_image`, `volume`, `audio`, `keyboard`
/// and `effect` says its kind.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct PassDesc {
    /// The pass's name, which is also the name of the texture it writes.
    pub name: String,
    /// A scene pass: draws the model with this WGSL file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene: Option<String>,
    /// A GLSL scene pass's vertex shader (`scene: "x.frag", vertex: "x.vert"`):
    /// GLSL keeps one stage to a file, WGSL both in the scene's file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub vertex: Option<String>,
    /// A Shadertoy pass: a GLSL file defining `mainImage` as the site does,
    /// its `inputs` the channels `iChannel0..3` in order (`src/shader/glsl/shadertoy/`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub shadertoy: Option<String>,
    /// A Sound pass: a GLSL file defining the site's `mainSound`, one
    /// stereo sample a texel (left in red, right in green), row after row
    /// from its parameter `first_sample`, at 44 100 a second; what
    /// `render-sound` and `record --audio` write. Its `inputs` are its
    /// channels, as a Shadertoy pass's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub sound: Option<String>,
    /// A Cubemap pass: a GLSL file defining the site's `mainCubemap` (or a
    /// WGSL filter drawing a face of the cross at each texel, as an export
    /// writes one), drawn on the six faces of a cube `face_size` texels a side. Its
    /// texture is the cube (`texture(iChannelN, direction)`), shown as a
    /// cross of its faces (`shader::cube_faces`); its `inputs` are its
    /// channels, as a Shadertoy pass's.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cubemap: Option<String>,
    /// A Cubemap pass's face size in texels: the site's, `SITE_FACE_SIZE`, where not given.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub face_size: Option<u32>,
    /// A filter pass: a full-screen pass of this WGSL file over `inputs`.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub filter: Option<String>,
    /// An image pass: the pixels of this PNG or EXR file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub image: Option<String>,
    /// A cube image pass: six square faces of one size, from `NAME.png` and
    /// `NAME_1.png` … `NAME_5.png` beside it (the site's names, +X −X +Y −Y
    /// +Z −Z), or one image of them in a cross four faces wide and three
    /// tall (`shader::cube_faces`), or a folder of `px nx py ny pz nz`
    /// images (`crate::graph::CubeFaces`). `as_stored` and `upside_down`
    /// apply to each face as to an image.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub cube_image: Option<String>,
    /// A volume pass: the site's `.bin` volume (a 20-byte header, then the
    /// texels), a 3D texture sampled with `texture(iChannelN, vec3)`
    /// (`crate::volume_file`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub volume: Option<String>,
    /// An audio pass: the sound of this file (WAV, FLAC, MP3, Ogg Vorbis)
    /// as the site gives a music channel, a 512×2 texture of its spectrum
    /// and waveform at the frame's time (`crate::graph::AudioInput`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub audio: Option<String>,
    /// A keyboard pass: the site's keyboard input, a 256×3 texture whose
    /// column is a key's JavaScript keyCode — row 0 1 while the key is down,
    /// row 1 1 on the frame it went down, row 2 flipped at each press
    /// (`crate::graph::Keyboard`). The editor fills it from the keys pressed
    /// while the viewport has focus; `render` and `record` from `--keys`.
    #[serde(default, skip_serializing_if = "is_false")]
    pub keyboard: bool,
    /// An image pass's file as stored: at its own size, not the preset's,
    /// and its PNG or JPEG 8-bit codes over 255, not decoded from sRGB — a
    /// texture used as data, and what Shadertoy gives a shader's channel.
    #[serde(default, skip_serializing_if = "is_false")]
    pub as_stored: bool,
    /// An image pass's rows in the other order, the file's first row last:
    /// what a Shadertoy channel with `vflip: false` reads (its y-up
    /// coordinates meet the file's first row at the bottom).
    #[serde(default, skip_serializing_if = "is_false")]
    pub upside_down: bool,
    /// A pass whose colour is what the site puts on its canvas —
    /// sRGB-encoded, as a browser shows it — rather than a linear value:
    /// stored as the canvas stores it, in an `Rgba8UnormSrgb` texture, so
    /// that the viewport, a PNG and a clip show what the site shows and a
    /// pass reading it reads linear values (`import` sets it on the Image
    /// pass).
    #[serde(default, skip_serializing_if = "is_false")]
    pub srgb_colour: bool,
    /// How a Shadertoy pass's code samples its channels, in the order of
    /// its inputs: `D2` (the default), `Cube` or `D3`, as the site's
    /// texture, cubemap and volume inputs; each input must be a texture of
    /// that shape (a cube image or Cubemap pass, a volume pass).
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub channel_dimensions: Vec<ChannelDimension>,
    /// A compute shader (`cs_main`) writing the pass's texture as storage.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub compute: Option<String>,
    /// An effect node (`bloom`): described by its parameters, turned into
    /// passes for the size it runs at (`crate::effect`).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub effect: Option<String>,
    /// The passes whose textures this one reads, in binding order.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub inputs: Vec<String>,
    /// How each input is sampled, in the same order (Shadertoy's per-channel
    /// sampler); an input past the list's end is sampled linear and clamped.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub samplers: Vec<InputSampler>,
    /// Parameter values by name; a missing one takes the shader's default.
    #[serde(default, skip_serializing_if = "BTreeMap::is_empty")]
    pub params: BTreeMap<String, ParamValue>,
    /// A disabled pass does not run; nothing that runs may need it.
    #[serde(default = "enabled_by_default", skip_serializing_if = "is_true")]
    pub enabled: bool,
    /// The texture format this pass writes.
    #[serde(default, skip_serializing_if = "is_default_format")]
    pub format: PassFormat,
    /// Size relative to the preset's size (0.5 = half resolution).
    #[serde(default = "full_scale", skip_serializing_if = "is_full_scale")]
    pub scale: f32,
    /// A zero-preserving filter drawn only on the tiles of its texture
    /// that something non-zero in pass `of` can reach: the rest is zero.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub live_tiles: Option<LiveTiles>,
}

/// Where a zero-preserving filter pass has work: each texel of its output
/// is zero unless a texel of pass `of` within `reach` of it (in `of`'s
/// texels, across and down) has colour. The engine marks `of`'s 16×16
/// tiles holding colour each frame, widens them by `reach`, and draws the
/// pass only on its own tiles they touch, clearing the rest: the same
/// texels as drawing it all, where `reach` is at least the pass's footprint
/// on `of` (a bloom's levels set it from their kernels).
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct LiveTiles {
    pub of: String,
    pub reach: [f32; 2],
}

/// How a pass samples one of its inputs.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(deny_unknown_fields, default)]
pub struct InputSampler {
    pub filter: SamplerFilter,
    pub wrap: SamplerWrap,
}

/// Between texels: the bilinear mix (where the format filters), or the
/// nearest texel; `Mipmap` mixes bilinearly within and linearly between the
/// mip levels the GPU picks for the footprint (trilinear: Shadertoy's
/// `mipmap`). Only an image pass's texture has smaller levels (made when a
/// reader asks for `Mipmap`); another pass's has one, read as `Linear`.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SamplerFilter {
    #[default]
    Linear,
    Nearest,
    Mipmap,
}

/// Outside 0…1: the edge texel, or the texture again.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum SamplerWrap {
    #[default]
    Clamp,
    Repeat,
}

fn enabled_by_default() -> bool {
    true
}
fn is_true(value: &bool) -> bool {
    *value
}
fn is_false(value: &bool) -> bool {
    !*value
}
fn full_scale() -> f32 {
    1.0
}
fn is_full_scale(value: &f32) -> bool {
    *value == 1.0
}
fn is_default_format(format: &PassFormat) -> bool {
    *format == PassFormat::default()
}

/// The face size of the site's Cubemap pass, in texels.
pub const SITE_FACE_SIZE: u32 = 1024;

/// The suffix of an input that reads a pass's texture as the previous frame
/// left it (`"accum@prev"`): feedback.
pub const PREVIOUS_FRAME: &str = "@prev";

/// The pass an input names, and whether it reads that pass's previous frame.
pub fn input_pass(input: &str) -> (&str, bool) {
    match input.strip_suffix(PREVIOUS_FRAME) {
        Some(name) => (name, true),
        None => (input, false),
    }
}

/// What a pass is, borrowed from its description.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum PassKind<'a> {
    Scene(&'a str),
    Filter(&'a str),
    Shadertoy(&'a str),
    Sound(&'a str),
    Cubemap(&'a str),
    Image(&'a str),
    CubeImage(&'a str),
    Volume(&'a str),
    Audio(&'a str),
    Keyboard,
    Compute(&'a str),
    Effect(&'a str),
}

impl PassDesc {
    /// The pass's kind, or why it has none or several.
    pub fn kind(&self) -> Result<PassKind<'_>, PassKindError> {
        let kinds = [
            self.scene.as_deref().map(PassKind::Scene),
            self.filter.as_deref().map(PassKind::Filter),
            self.shadertoy.as_deref().map(PassKind::Shadertoy),
            self.sound.as_deref().map(PassKind::Sound),
            self.cubemap.as_deref().map(PassKind::Cubemap),
            self.image.as_deref().map(PassKind::Image),
            self.cube_image.as_deref().map(PassKind::CubeImage),
            self.volume.as_deref().map(PassKind::Volume),
            self.audio.as_deref().map(PassKind::Audio),
            self.keyboard.then_some(PassKind::Keyboard),
            self.compute.as_deref().map(PassKind::Compute),
            self.effect.as_deref().map(PassKind::Effect),
        ];
        let mut given = kinds.into_iter().flatten();
        match (given.next(), given.next()) {
            (Some(kind), None) if self.vertex.is_some() && !matches!(kind, PassKind::Scene(_)) => {
                Err(PassKindError::VertexWithoutScene(self.name.clone()))
            }
            (Some(kind), None) => Ok(kind),
            (None, _) => Err(PassKindError::None(self.name.clone())),
            (Some(_), Some(_)) => Err(PassKindError::Several(self.name.clone())),
        }
    }

    /// The Shadertoy convention this pass's file is read in: its colour
    /// rule and how each channel is sampled.
    fn shadertoy_convention(&self) -> Shadertoy {
        let mut channels = [ChannelDimension::D2; 4];
        for (channel, dimension) in channels.iter_mut().zip(&self.channel_dimensions) {
            *channel = *dimension;
        }
        let main = match (self.sound.is_some(), self.cubemap.is_some()) {
            (true, _) => ShadertoyMain::Sound,
            (_, true) => ShadertoyMain::Cubemap,
            _ => ShadertoyMain::Image,
        };
        Shadertoy { channels, main }
    }

    /// A pass `name` with no kind yet (give it one), everything else as a
    /// preset that leaves it out has it.
    pub fn named(name: &str) -> Self {
        PassDesc {
            name: name.to_string(),
            scene: None,
            vertex: None,
            shadertoy: None,
            sound: None,
            cubemap: None,
            face_size: None,
            filter: None,
            image: None,
            cube_image: None,
            volume: None,
            audio: None,
            keyboard: false,
            as_stored: false,
            upside_down: false,
            srgb_colour: false,
            channel_dimensions: Vec::new(),
            compute: None,
            effect: None,
            inputs: Vec::new(),
            samplers: Vec::new(),
            params: BTreeMap::new(),
            enabled: true,
            format: PassFormat::default(),
            scale: 1.0,
            live_tiles: None,
        }
    }

    /// An image pass `name` of the file at `path` (relative to the preset).
    pub(crate) fn image_of(name: &str, path: &str) -> Self {
        PassDesc { image: Some(path.to_string()), ..PassDesc::named(name) }
    }

    /// A Cubemap pass's face size.
    pub fn face_size(&self) -> u32 {
        self.face_size.unwrap_or(SITE_FACE_SIZE)
    }

    /// How input `index` is sampled.
    pub(crate) fn sampler_of(&self, index: usize) -> InputSampler {
        self.samplers.get(index).copied().unwrap_or_default()
    }

    /// The format the pass's texture has: its `format`, except that a pass
    /// of canvas colour (`srgb_colour`) is the site's canvas,
    /// rgba8unorm-srgb, a Shadertoy pass's buffer is rgba32float, as on the
    /// site, and so are a Sound pass's samples, a Cubemap pass's faces and
    /// the keyboard's and an audio pass's texels.
    pub(crate) fn texture_format(&self) -> PassFormat {
        if self.srgb_colour {
            return PassFormat::Rgba8UnormSrgb;
        }
        let float = self.shadertoy.is_some()
            || self.sound.is_some()
            || self.cubemap.is_some()
            || self.audio.is_some()
            || self.keyboard;
        if float { PassFormat::Rgba32Float } else { self.format }
    }

    /// The pass's shader, what the pass offers it, and the language it is
    /// read in — decided here, once, for every reader of a pass's file:
    /// `shadertoy:` is the site's convention, every other kind's file WGSL or
    /// GLSL by its extension (`Language::of_file`; GLSL's dialect by its
    /// `#version`, where it is parsed). `None` for an image pass and an
    /// effect (whose passes have theirs).
    pub fn shader(&self) -> Result<Option<PassShader<'_>>, PassKindError> {
        let filter = PassInterface::Filter { inputs: self.inputs.len() };
        Ok(match self.kind()? {
            PassKind::Scene(file) => {
                Some(PassShader { file, interface: PassInterface::Scene, language: Language::of_file(file) })
            }
            PassKind::Filter(file) => Some(PassShader { file, interface: filter, language: Language::of_file(file) }),
            PassKind::Shadertoy(file) | PassKind::Sound(file) => {
                Some(PassShader { file, interface: filter, language: Language::Shadertoy(self.shadertoy_convention()) })
            }
            // The site's `mainCubemap`, or WGSL drawing a face's cell itself (what an export writes).
            PassKind::Cubemap(file) => Some(PassShader {
                file,
                interface: filter,
                language: match Language::of_file(file) {
                    Language::Wgsl => Language::Wgsl,
                    _ => Language::Shadertoy(self.shadertoy_convention()),
                },
            }),
            PassKind::Compute(file) => Some(PassShader {
                file,
                interface: PassInterface::Compute { inputs: self.inputs.len(), output: self.format.storage_format() },
                language: Language::of_file(file),
            }),
            PassKind::Image(_)
            | PassKind::CubeImage(_)
            | PassKind::Volume(_)
            | PassKind::Audio(_)
            | PassKind::Keyboard
            | PassKind::Effect(_) => None,
        })
    }
}

/// What a pass runs: its shader file, the interface it is checked against
/// and the language the file is read in.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PassShader<'a> {
    pub file: &'a str,
    pub interface: PassInterface,
    pub language: Language,
}

/// Why a pass has no single kind.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum PassKindError {
    #[error(
        "pass {0} has no kind: give one of scene: \"….wgsl\", filter: \"….wgsl\", compute: \"….wgsl\", shadertoy: \"….glsl\", sound: \"….glsl\", cubemap: \"….glsl\", image: \"….png\", cube_image: \"….png\", volume: \"….bin\", audio: \"….wav\", keyboard: true, effect: \"bloom\""
    )]
    None(String),
    #[error(
        "pass {0} has more than one kind (scene, filter, compute, shadertoy, sound, cubemap, image, cube_image, volume, audio, keyboard, effect): give exactly one"
    )]
    Several(String),
    #[error("pass {0} names a vertex shader, which only a scene pass has (scene: \"x.frag\", vertex: \"x.vert\")")]
    VertexWithoutScene(String),
}

/// The formats a pass may write.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash, Serialize, Deserialize)]
pub enum PassFormat {
    /// Half floats: HDR values up to 65504 with 11 bits of precision.
    #[default]
    Rgba16Float,
    /// Full floats, for passes whose precision matters.
    Rgba32Float,
    /// 8 bits per channel, values 0…1.
    Rgba8Unorm,
    /// 8 bits per channel sRGB-encoded, as a browser's canvas and a PNG
    /// hold colour: readers sample linear values 0…1. A pass writes linear
    /// values, which the GPU encodes — except one marked `srgb_colour`,
    /// whose colour is already encoded and is stored as it is.
    Rgba8UnormSrgb,
}

impl PassFormat {
    /// The wgpu format.
    pub(crate) fn texture_format(self) -> wgpu::TextureFormat {
        match self {
            PassFormat::Rgba16Float => wgpu::TextureFormat::Rgba16Float,
            PassFormat::Rgba32Float => wgpu::TextureFormat::Rgba32Float,
            PassFormat::Rgba8Unorm => wgpu::TextureFormat::Rgba8Unorm,
            PassFormat::Rgba8UnormSrgb => wgpu::TextureFormat::Rgba8UnormSrgb,
        }
    }

    /// The format a compute pass declares its output storage texture with.
    /// An sRGB texture cannot be written as storage: a compute pass of that
    /// format is refused when the preset is read, before it is composed.
    pub(crate) fn storage_format(self) -> naga::StorageFormat {
        match self {
            PassFormat::Rgba16Float => naga::StorageFormat::Rgba16Float,
            PassFormat::Rgba32Float => naga::StorageFormat::Rgba32Float,
            PassFormat::Rgba8Unorm | PassFormat::Rgba8UnormSrgb => naga::StorageFormat::Rgba8Unorm,
        }
    }

    /// The name used in manifests and `--json`.
    pub fn name(self) -> &'static str {
        match self {
            PassFormat::Rgba16Float => "rgba16float",
            PassFormat::Rgba32Float => "rgba32float",
            PassFormat::Rgba8Unorm => "rgba8unorm",
            PassFormat::Rgba8UnormSrgb => "rgba8unorm-srgb",
        }
    }

    /// The largest finite value the format holds.
    pub(crate) fn max_value(self) -> f32 {
        match self {
            PassFormat::Rgba16Float => 65504.0,
            PassFormat::Rgba32Float => f32::MAX,
            PassFormat::Rgba8Unorm | PassFormat::Rgba8UnormSrgb => 1.0,
        }
    }
}

/// A pass's size: the preset's size times its scale, at least one pixel.
pub fn scaled_size((width, height): (u32, u32), scale: f32) -> (u32, u32) {
    let scaled = |n: u32| ((n as f64 * f64::from(scale)).round() as u32).max(1);
    (scaled(width), scaled(height))
}

impl Preset {
    /// The Common code pass `pass` is composed with: the preset's `common`
    /// for a Shadertoy pass, nothing for any other.
    pub(crate) fn common_of(&self, pass: &PassDesc) -> Option<&str> {
        matches!(pass.kind(), Ok(PassKind::Shadertoy(_) | PassKind::Sound(_) | PassKind::Cubemap(_)))
            .then_some(self.common.as_deref())
            .flatten()
    }

    /// The pass called `name`.
    pub fn pass(&self, name: &str) -> Option<&PassDesc> {
        self.passes.iter().find(|pass| pass.name == name)
    }

    /// The names of the enabled passes, in order.
    pub fn enabled_passes(&self) -> Vec<String> {
        self.passes.iter().filter(|pass| pass.enabled).map(|pass| pass.name.clone()).collect()
    }

    /// The pass called `name`, to change it.
    pub(crate) fn pass_mut(&mut self, name: &str) -> Option<&mut PassDesc> {
        self.passes.iter_mut().find(|pass| pass.name == name)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The one decision of a pass file's language, for every pass kind.
    #[test]
    fn each_pass_kind_and_file_gets_its_language_here() {
        let pass = |set: &dyn Fn(&mut PassDesc)| {
            let mut pass = PassDesc::named("p");
            set(&mut pass);
            pass.shader().expect("one kind").map(|shader| (shader.file.to_string(), shader.language))
        };
        let wgsl = Some(Language::Wgsl);
        let glsl = Some(Language::Glsl);
        let language = |found: Option<(String, Language)>| found.map(|(_, language)| language);
        assert_eq!(language(pass(&|p| p.filter = Some("blur.wgsl".into()))), wgsl);
        assert_eq!(language(pass(&|p| p.filter = Some("blur.frag".into()))), glsl);
        assert_eq!(language(pass(&|p| p.compute = Some("grade.comp".into()))), glsl);
        assert_eq!(language(pass(&|p| p.compute = Some("grade.wgsl".into()))), wgsl);
        assert_eq!(language(pass(&|p| p.scene = Some("phong.frag".into()))), glsl);
        assert_eq!(language(pass(&|p| p.scene = Some("phong.wgsl".into()))), wgsl);
        // A `shadertoy:` pass is the site's convention whatever its file holds: a
        // `mainImage` made by a Common macro is found when the pass is composed.
        let shadertoy = pass(&|p| {
            p.shadertoy = Some("image.glsl".into());
            p.srgb_colour = true;
            p.channel_dimensions = vec![ChannelDimension::D2, ChannelDimension::Cube];
        });
        let mut channels = [ChannelDimension::D2; 4];
        channels[1] = ChannelDimension::Cube;
        assert_eq!(
            shadertoy,
            Some(("image.glsl".to_string(), Language::Shadertoy(Shadertoy { channels, main: ShadertoyMain::Image })))
        );
        assert_eq!(pass(&|p| p.image = Some("a.png".into())), None);
        assert_eq!(pass(&|p| p.effect = Some("bloom".into())), None);
    }
}
