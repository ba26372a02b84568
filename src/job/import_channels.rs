//! How `import` binds each channel of a site's pass: a buffer as this
//! frame or the last left it, a texture from the files beside the JSON, the
//! keyboard as the one keyboard pass `keyboard`, a music channel as an audio
//! pass of the file beside the JSON that its path names, and — where the site shows black — the image pass `black`, one texel of
//! (0, 0, 0, 0), with a warning naming the pass, the channel and why: a
//! channel the code reads and the JSON binds nothing to, a texture that is
//! not there, a music file that is not there or is not audio, the
//! microphone, a read of an output no pass writes, an input kind shaderlab
//! does not have yet (video). A cubemap or volume channel is marked in the
//! pass's `channel_dimensions`, its code sampling it in 3D: a Cubemap
//! pass's cube, bound as a buffer is, or a file's (`import_shaped.rs`).

use std::collections::BTreeMap;
use std::path::Path;

use super::JobError;
use super::import::{SiteInput, SitePass, refused};
use super::import_shaped::ShapedInputs;
use crate::preset::{InputSampler, PassDesc, SamplerFilter, SamplerWrap};
use crate::shader::ChannelDimension;

/// What one pass's channels read, in channel order.
pub(super) struct ChannelBinding {
    pub inputs: Vec<String>,
    /// Empty where every channel is sampled as the default is.
    pub samplers: Vec<InputSampler>,
    /// Up to the last channel sampled in 3D; empty where all are 2D.
    pub dimensions: Vec<ChannelDimension>,
}

/// Binds the channels of a JSON's passes, one pass after another, and
/// gathers the image passes they read.
pub(super) struct ChannelBinder<'a> {
    file: &'a Path,
    staging: &'a Path,
    /// The pass writing each output id: its place in the frame and its name.
    writers: &'a BTreeMap<&'a str, (usize, String)>,
    /// The image pass of each texture file (and whether it is read upside down).
    textures: BTreeMap<(String, bool), String>,
    /// The audio pass of each music file.
    music: BTreeMap<String, String>,
    /// The cube image and volume passes.
    shaped: ShapedInputs,
    warnings: Vec<String>,
    /// Some channel reads `black`.
    reads_black: bool,
    /// Some channel reads the keyboard.
    reads_keyboard: bool,
}

impl<'a> ChannelBinder<'a> {
    pub fn new(file: &'a Path, staging: &'a Path, writers: &'a BTreeMap<&'a str, (usize, String)>) -> Self {
        Self {
            file,
            staging,
            writers,
            textures: BTreeMap::new(),
            music: BTreeMap::new(),
            shaped: ShapedInputs::default(),
            warnings: Vec::new(),
            reads_black: false,
            reads_keyboard: false,
        }
    }

    /// The `channels` channels of `pass`, which runs `at` in the frame.
    pub(crate) fn bind(&mut self, pass: &SitePass, at: usize, channels: usize) -> Result<ChannelBinding, JobError> {
        let mut inputs: Vec<Option<String>> = vec![None; channels];
        let mut samplers = vec![InputSampler::default(); channels];
        let mut dimensions = vec![ChannelDimension::D2; channels];
        for input in pass.inputs.iter().filter(|input| input.channel < channels) {
            let place = format!("{}'s iChannel{}", pass.name, input.channel);
            inputs[input.channel] = self.input(input, at, &place, &mut dimensions[input.channel])?;
            let from_file = !self.writers.contains_key(input.id.as_str());
            samplers[input.channel] = site_sampler(&place, (input, from_file), &mut self.warnings);
        }
        let inputs = inputs
            .into_iter()
            .enumerate()
            .map(|(channel, bound)| {
                bound.unwrap_or_else(|| {
                    if !pass.inputs.iter().any(|input| input.channel == channel) {
                        self.warnings.push(format!(
                            "{}'s code reads iChannel{channel}, which the JSON gives no input: it reads black (0, 0, 0, 0), as on the site",
                            pass.name
                        ));
                    }
                    self.reads_black = true;
                    BLACK.to_string()
                })
            })
            .collect();
        if samplers.iter().all(|sampler| *sampler == InputSampler::default()) {
            samplers.clear();
        }
        let sampled_in_3d = dimensions.iter().rposition(|d| *d != ChannelDimension::D2).map_or(0, |last| last + 1);
        dimensions.truncate(sampled_in_3d);
        Ok(ChannelBinding { inputs, samplers, dimensions })
    }

    /// The pass `input` reads, or `None` where it reads black (said in the warnings).
    fn input(
        &mut self,
        input: &SiteInput,
        at: usize,
        place: &str,
        dimension: &mut ChannelDimension,
    ) -> Result<Option<String>, JobError> {
        Ok(match input.kind.as_str() {
            "buffer" => self.written(input, at, place),
            "texture" => texture_input(self.file, input, place, self.staging, &mut self.textures, &mut self.warnings)?,
            "keyboard" => {
                self.reads_keyboard = true;
                Some(KEYBOARD.to_string())
            }
            "mic" => {
                self.warnings.push(format!(
                    "{place} is the microphone, which shaderlab does not listen to: it reads black (0, 0, 0, 0); an audio pass (audio: \"x.wav\") gives it a file's sound instead"
                ));
                None
            }
            "music" | "musicstream" => {
                music_input(self.file, input, place, self.staging, &mut self.music, &mut self.warnings)?
            }
            "cubemap" | "volume" => {
                *dimension = if input.kind == "cubemap" { ChannelDimension::Cube } else { ChannelDimension::D3 };
                match self.writers.contains_key(input.id.as_str()) {
                    // A Cubemap pass's cube.
                    true => self.written(input, at, place),
                    false => Some(self.shaped.bind((self.file, self.staging), input, place, &mut self.warnings)?),
                }
            }
            "" => {
                self.warnings.push(format!("{place} is an input the JSON gives no type: it reads black (0, 0, 0, 0)"));
                None
            }
            other => {
                self.warnings.push(format!(
                    "{place} is a {other} input, which shaderlab does not have yet: it reads black (0, 0, 0, 0)"
                ));
                None
            }
        })
    }

    /// The pass writing the output `input` reads: this frame's where it
    /// runs earlier in the frame, else (itself, a later pass) the last
    /// frame's; `None` (black, with a warning) where no pass writes it.
    fn written(&mut self, input: &SiteInput, at: usize, place: &str) -> Option<String> {
        match self.writers.get(input.id.as_str()) {
            Some((writer_at, writer)) if *writer_at < at => Some(writer.clone()),
            Some((_, writer)) => Some(format!("{writer}@prev")),
            None => {
                self.warnings.push(format!(
                    "{place} reads the output {} that no pass writes: it reads black (0, 0, 0, 0)",
                    input.id
                ));
                None
            }
        }
    }

    /// The image passes the channels read (`black` written where one reads
    /// it) and the keyboard pass where one reads it, and the warnings of the binding.
    pub fn finish(self) -> Result<(Vec<PassDesc>, Vec<String>), JobError> {
        let mut images: Vec<PassDesc> = self
            .textures
            .into_iter()
            .map(|((texture, upside_down), pass)| {
                let image = PassDesc::image_of(&pass, &format!("textures/{texture}"));
                PassDesc { as_stored: true, upside_down, ..image }
            })
            .collect();
        if self.reads_black {
            let folder = self.staging.join("textures");
            write_black(&folder).map_err(|error| JobError::Io {
                path: folder.join(BLACK_FILE),
                action: "cannot write it",
                reason: error.to_string(),
            })?;
            let image = PassDesc::image_of(BLACK, &format!("textures/{BLACK_FILE}"));
            images.push(PassDesc { as_stored: true, ..image });
        }
        if self.reads_keyboard {
            images.push(PassDesc { keyboard: true, ..PassDesc::named(KEYBOARD) });
        }
        for (file, pass) in self.music {
            images.push(PassDesc { audio: Some(format!("{MUSIC_FOLDER}/{file}")), ..PassDesc::named(&pass) });
        }
        images.extend(self.shaped.finish(self.staging)?);
        Ok((images, self.warnings))
    }
}

/// Where an import keeps its music files.
const MUSIC_FOLDER: &str = "audio";

/// The audio pass a music channel reads: the file its path ends in (the
/// site's `/media/a/FILE.mp3`, or a stream's URL) beside the JSON, or in
/// `audio/` or `media/a/` there, copied into `staging/audio/`. One found
/// nowhere, or that does not decode, reads black (`None`), named in
/// `warnings`, as the site shows a stream that has not loaded.
fn music_input(
    file: &Path,
    input: &SiteInput,
    place: &str,
    staging: &Path,
    music: &mut BTreeMap<String, String>,
    warnings: &mut Vec<String>,
) -> Result<Option<String>, JobError> {
    let name = input.source.split(['?', '#']).next().unwrap_or_default().rsplit('/').next().unwrap_or_default();
    if let Some(pass) = music.get(name) {
        return Ok(Some(pass.clone()));
    }
    let plain = !name.is_empty() && !name.starts_with('.') && !name.contains(['\\', '\0', ':']);
    let Some(found) = found_beside(file, MUSIC_FOLDER, name).filter(|_| plain) else {
        warnings.push(format!(
            "{place}: the {} {:?} is neither beside the JSON nor in {MUSIC_FOLDER}/ or media/a/ there: it reads black (0, 0, 0, 0); put the file in the imported folder and bind it as an audio pass (audio: \"{MUSIC_FOLDER}/FILE\")",
            input.kind, input.source
        ));
        return Ok(None);
    };
    if let Err(error) = crate::audio_file::read_audio(&found) {
        warnings.push(format!("{place}: {error}: it does not decode, so it reads black (0, 0, 0, 0)"));
        return Ok(None);
    }
    copy_into(staging, MUSIC_FOLDER, name, (file, &found))?;
    let pass =
        unused_name(&format!("audio_{}", stem_of(name, "music")), |pass| music.values().any(|other| other == pass));
    music.insert(name.to_string(), pass.clone());
    Ok(Some(pass))
}

/// The image pass a channel reads where the site reads black: a texture of
/// one texel, (0, 0, 0, 0).
const BLACK: &str = "black";
const BLACK_FILE: &str = "black.png";
/// The keyboard pass every channel reading the site's keyboard reads.
const KEYBOARD: &str = "keyboard";

/// Writes `folder/black.png`, one texel of (0, 0, 0, 0).
fn write_black(folder: &Path) -> std::io::Result<()> {
    std::fs::create_dir_all(folder)?;
    image::RgbaImage::new(1, 1)
        .save_with_format(folder.join(BLACK_FILE), image::ImageFormat::Png)
        .map_err(std::io::Error::other)
}

/// The image pass a texture channel reads, its file copied into
/// `staging/textures/`; a texture found nowhere reads black (`None`), named
/// in `warnings`, as the site shows one that has not loaded. A channel with
/// `vflip: false` reads an image pass of its own, upside down.
fn texture_input(
    file: &Path,
    input: &SiteInput,
    place: &str,
    staging: &Path,
    textures: &mut BTreeMap<(String, bool), String>,
    warnings: &mut Vec<String>,
) -> Result<Option<String>, JobError> {
    let name = input.source.rsplit('/').next().unwrap_or_default().to_string();
    let prefix_ok =
        input.source.strip_suffix(name.as_str()).is_some_and(|prefix| prefix.is_empty() || prefix == "/media/a/");
    if name.is_empty() || name.contains(['\\', '\0']) || name == ".." || name.starts_with('.') || !prefix_ok {
        return Err(refused(
            file,
            format!("{place} names the texture {:?}: only /media/a/FILE is taken", input.source),
        ));
    }
    let upside_down = input.sampler["vflip"].as_str() == Some("false");
    if let Some(pass) = textures.get(&(name.clone(), upside_down)) {
        return Ok(Some(pass.clone()));
    }
    let Some(found) = found_beside(file, "textures", &name) else {
        warnings.push(format!(
            "{place}: the texture {name} is neither beside the JSON nor in textures/ or media/a/ there: it reads black (0, 0, 0, 0); put the file at textures/{name} in the imported folder and bind it as an image pass"
        ));
        return Ok(None);
    };
    copy_into(staging, "textures", &name, (file, &found))?;
    let stem = stem_of(&name, "image");
    let base = if upside_down { format!("texture_{stem}_upside_down") } else { format!("texture_{stem}") };
    let pass = unused_name(&base, |pass| textures.values().any(|other| other == pass));
    textures.insert((name, upside_down), pass.clone());
    Ok(Some(pass))
}

/// The file `name` beside the JSON `file`, or in `folder/` or `media/a/`
/// there (the site's own path), where there is one.
pub(super) fn found_beside(file: &Path, folder: &str, name: &str) -> Option<std::path::PathBuf> {
    let beside = file.parent().unwrap_or(Path::new("."));
    [beside.join(name), beside.join(folder).join(name), beside.join("media/a").join(name)]
        .into_iter()
        .find(|candidate| candidate.is_file())
}

/// Copies `found`, a file `file` (the JSON) names, into `staging/folder/name`.
pub(super) fn copy_into(
    staging: &Path,
    folder: &str,
    name: &str,
    (file, found): (&Path, &Path),
) -> Result<(), JobError> {
    std::fs::create_dir_all(staging.join(folder)).map_err(|error| refused(file, error.to_string()))?;
    std::fs::copy(found, staging.join(folder).join(name)).map_err(|error| refused(found, error.to_string()))?;
    Ok(())
}

/// The first 12 characters of `name` before its first `.` (`fallback` for none): a pass's name for its file.
pub(super) fn stem_of(name: &str, fallback: &str) -> String {
    name.split('.').next().unwrap_or(fallback).chars().take(12).collect()
}

/// `base`, or `base_2`, `base_3`, … where `taken` says it is another file's
/// pass: two files may share their stem's first 12 characters (song.mp3,
/// song.ogg).
pub(super) fn unused_name(base: &str, taken: impl Fn(&String) -> bool) -> String {
    std::iter::once(base.to_string())
        .chain((2..).map(|n| format!("{base}_{n}")))
        .find(|name| !taken(name))
        .unwrap_or_default()
}

/// The channel's sampler as the site sets it (filter nearest, linear or
/// mipmap, wrap clamp or repeat; `vflip` is the image pass's, in
/// `texture_input`), and a warning where shaderlab reads it otherwise: the
/// site makes a buffer's (and a Cubemap pass's) mip levels every frame,
/// shaderlab's have level 0 alone, read linear. A file's texture, cube or
/// volume (`from_file`) has its levels.
fn site_sampler(place: &str, (input, from_file): (&SiteInput, bool), warnings: &mut Vec<String>) -> InputSampler {
    let setting = |key: &str| input.sampler[key].as_str().map(str::to_string);
    let file_kind = matches!(input.kind.as_str(), "texture" | "cubemap" | "volume");
    let filter = match setting("filter").as_deref() {
        Some("nearest") => SamplerFilter::Nearest,
        Some("mipmap") if file_kind && from_file => SamplerFilter::Mipmap,
        Some("mipmap") => {
            warnings.push(format!(
                "{place}: the JSON's filter mipmap on a buffer is not kept (read linear from its one level)"
            ));
            SamplerFilter::Linear
        }
        _ => SamplerFilter::Linear,
    };
    let wrap = if setting("wrap").as_deref() == Some("repeat") { SamplerWrap::Repeat } else { SamplerWrap::Clamp };
    InputSampler { filter, wrap }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn files_sharing_a_stem_get_passes_of_their_own() {
        let mut passes: Vec<String> = Vec::new();
        for file in ["experiment_1a.mp3", "experiment_1b.mp3", "experiment_1c.ogg", "other.wav"] {
            let pass = unused_name(&format!("audio_{}", stem_of(file, "music")), |pass| passes.contains(pass));
            passes.push(pass);
        }
        assert_eq!(passes, ["audio_experiment_1", "audio_experiment_1_2", "audio_experiment_1_3", "audio_other"]);
    }
}
