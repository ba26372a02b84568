//! `shaderlab record`: a clip of a preset's output, frame after frame at a
//! frame rate (time i / fps, the frame counter i): a folder of numbered PNGs
//! (written whole or not at all, `staging.rs`), an animated GIF, or an MP4
//! through an `ffmpeg` found on PATH (refused with a message where there is
//! none). Each frame is what the output pass holds, written as `render`
//! writes a PNG: clamped and sRGB-encoded. With an audio file, the preset's
//! Sound pass for as long as the clip lasts is written there as a WAV
//! (`sound.rs`), and an MP4 carries it too.

use std::io::Write as _;
use std::path::Path;
use std::process::{Command, Stdio};

use super::sound::{render_sound, sound_pass_for, write_wav};
use super::staging::staged;
use super::{Job, JobError, JobOptions};
use crate::atomic_file::write_atomically;
use crate::gpu::{GpuContext, TextureData};
use crate::image_file::{linear_to_srgb_clamped, to_byte, write_image};

/// What a recording writes, by the name of its output.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ClipKind {
    Pngs,
    Gif,
    Mp4,
}

impl ClipKind {
    /// The kind `output`'s name asks for: `.gif`, `.mp4`, else a folder.
    pub fn of(output: &Path) -> Self {
        match output.extension().and_then(|extension| extension.to_str()) {
            Some("gif") => ClipKind::Gif,
            Some("mp4") => ClipKind::Mp4,
            _ => ClipKind::Pngs,
        }
    }
}

/// Renders `frames` frames of `job` at `fps` and writes them to `output`,
/// and where `audio` names a file its sound for as long there, telling
/// `progress` how many frames are done.
pub fn record(
    gpu: &GpuContext,
    job: &Job,
    options: &JobOptions,
    (output, frames, fps): (&Path, u32, f32),
    audio: Option<&Path>,
    mut progress: impl FnMut(u32, u32),
) -> Result<(), JobError> {
    if audio.is_some() {
        // Before the frames: a preset without a Sound pass, or a clip too long, is refused at once.
        sound_pass_for(job, frames.max(1) as f32 / fps, output)?;
    }
    let kind = ClipKind::of(output);
    if kind == ClipKind::Mp4 && Command::new("ffmpeg").arg("-version").output().is_err() {
        return Err(JobError::Io {
            path: output.to_path_buf(),
            action: "cannot record it",
            reason: "an .mp4 is written through ffmpeg, which is not on PATH: install it, or record a .gif or a folder"
                .into(),
        });
    }
    let request = job.request(options)?;
    let mut renderer = job.build(gpu, &request, output)?;
    let pass = renderer.built().output.clone();
    let mut clip = Vec::with_capacity(frames as usize);
    let mut keys = options.keys.player();
    for index in 0..frames.max(1) {
        if index > 0 {
            renderer.advance_frame_by(index as f32 / fps, 1.0 / fps);
            keys.play_until(&mut renderer, index as f32 / fps);
        } else {
            keys.play_first(&mut renderer, 0.0, 1.0 / fps);
        }
        renderer.render(gpu)?;
        clip.push(renderer.read(gpu, &pass)?);
        progress(index + 1, frames.max(1));
    }
    if let Some(parent) = output.parent().filter(|parent| kind != ClipKind::Pngs && !parent.as_os_str().is_empty()) {
        std::fs::create_dir_all(parent).map_err(|error| io(parent, error))?;
    }
    if let Some(audio) = audio {
        let seconds = frames.max(1) as f32 / fps;
        write_wav(audio, &render_sound(gpu, job, options, seconds, output)?)?;
    }
    match kind {
        ClipKind::Pngs => {
            let earlier = |dir: &Path| dir.join("frame_0000.png").is_file();
            staged(output, ("recording", earlier), |staging| {
                std::fs::create_dir_all(staging).map_err(|error| io(staging, error))?;
                for (index, frame) in clip.iter().enumerate() {
                    write_image(&staging.join(format!("frame_{index:04}.png")), frame)?;
                }
                Ok(())
            })
        }
        ClipKind::Gif => write_gif(output, &clip, fps),
        ClipKind::Mp4 => write_mp4(output, &clip, fps, audio),
    }
}

fn io(path: &Path, error: impl ToString) -> JobError {
    JobError::Io { path: path.to_path_buf(), action: "cannot record it", reason: error.to_string() }
}

/// A frame as 8-bit RGBA, as a PNG of it holds it.
fn displayed(frame: &TextureData) -> Vec<u8> {
    frame
        .texels
        .iter()
        .flat_map(|&[r, g, b, a]| {
            [
                to_byte(linear_to_srgb_clamped(r)),
                to_byte(linear_to_srgb_clamped(g)),
                to_byte(linear_to_srgb_clamped(b)),
                to_byte(a),
            ]
        })
        .collect()
}

fn write_gif(output: &Path, clip: &[TextureData], fps: f32) -> Result<(), JobError> {
    let delay = image::Delay::from_numer_denom_ms(1000, fps.max(1.0).round() as u32);
    let frames: Vec<image::Frame> = clip
        .iter()
        .filter_map(|frame| image::RgbaImage::from_raw(frame.width, frame.height, displayed(frame)))
        .map(|pixels| image::Frame::from_parts(pixels, 0, 0, delay))
        .collect();
    write_atomically(output, |file| {
        let mut encoder = image::codecs::gif::GifEncoder::new_with_speed(file, 10);
        encoder.set_repeat(image::codecs::gif::Repeat::Infinite).map_err(std::io::Error::other)?;
        encoder.encode_frames(frames).map_err(std::io::Error::other)
    })
    .map_err(|error| io(output, error))
}

/// The clip through ffmpeg, with the WAV at `audio` as its sound where given.
fn write_mp4(output: &Path, clip: &[TextureData], fps: f32, audio: Option<&Path>) -> Result<(), JobError> {
    let Some(first) = clip.first() else { return Ok(()) };
    let partial = output.with_extension("partial.mp4");
    let mut command = Command::new("ffmpeg");
    command.args(["-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba"]).args([
        "-s",
        &format!("{}x{}", first.width, first.height),
        "-r",
        &fps.to_string(),
        "-i",
        "-",
    ]);
    if let Some(audio) = audio {
        command.arg("-i").arg(audio).args(["-c:a", "aac", "-shortest"]);
    }
    let mut ffmpeg = command
        // Even sizes for yuv420p.
        .args(["-vf", "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p"])
        .arg(&partial)
        .stdin(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .map_err(|error| io(output, error))?;
    if let Some(mut stdin) = ffmpeg.stdin.take() {
        for frame in clip {
            stdin.write_all(&displayed(frame)).map_err(|error| io(output, error))?;
        }
    }
    let finished = ffmpeg.wait_with_output().map_err(|error| io(output, error))?;
    if !finished.status.success() {
        let _ = std::fs::remove_file(&partial);
        return Err(io(output, format!("ffmpeg failed: {}", String::from_utf8_lossy(&finished.stderr).trim())));
    }
    std::fs::rename(&partial, output).map_err(|error| io(output, error))
}
