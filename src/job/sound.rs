//! A preset's sound, as the site makes it: its Sound pass (`sound:
//! "x.glsl"`, the site's `mainSound`) rendered on the GPU a block of
//! samples at a time — one a texel of the pass's texture, its parameter
//! `first_sample` set to where each block starts — and written as a WAV:
//! 16-bit stereo at 44 100 samples a second, each value clamped to −1…1 as
//! the site's output is. `render-sound` writes it alone; `record --audio`
//! beside a clip, for as long as the clip lasts.

use std::io::Write as _;
use std::path::Path;

use super::{Job, JobError, JobOptions};
use crate::atomic_file::write_atomically;
use crate::gpu::GpuContext;
use crate::shader::ParamValue;

/// Samples a second, the site's `iSampleRate`.
pub const SAMPLE_RATE: u32 = 44_100;

/// The longest sound written: ten minutes, 106 MB of 16-bit stereo
/// samples, a bound before anything is allocated for them.
pub const MAX_SECONDS: f32 = 600.0;

/// A stereo sample as the WAV holds it.
type Sample = [i16; 2];

/// `seconds` of `job`'s Sound pass, from its first sample; `origin` names
/// the preset in errors.
pub fn render_sound(
    gpu: &GpuContext,
    job: &Job,
    options: &JobOptions,
    seconds: f32,
    origin: &Path,
) -> Result<Vec<Sample>, JobError> {
    let pass = sound_pass_for(job, seconds, origin)?;
    let options = JobOptions { passes: vec![pass.clone()], ..options.clone() };
    let request = job.request(&options)?;
    let mut document = job.document();
    let mut renderer = job.build(gpu, &request, origin)?;
    let total = (f64::from(seconds) * f64::from(SAMPLE_RATE)).round() as usize;
    let mut samples = Vec::with_capacity(total);
    while samples.len() < total {
        let first = ParamValue::Number(samples.len() as f64);
        document.set_param(&mut renderer, gpu, &pass, "first_sample", first)?;
        renderer.render(gpu)?;
        let block = renderer.read(gpu, &pass)?;
        let wanted = total - samples.len();
        samples.extend(block.texels.iter().take(wanted).map(|&[left, right, ..]| [pcm(left), pcm(right)]));
    }
    Ok(samples)
}

/// The name of `job`'s Sound pass, for a sound `seconds` long: refused
/// before anything renders where either is wrong.
pub(super) fn sound_pass_for(job: &Job, seconds: f32, origin: &Path) -> Result<String, JobError> {
    if !(seconds.is_finite() && seconds > 0.0 && seconds <= MAX_SECONDS) {
        return Err(JobError::Sound {
            preset: origin.to_path_buf(),
            reason: format!("{seconds} seconds: a sound is longer than 0 and at most {MAX_SECONDS} seconds"),
        });
    }
    sound_pass(job, origin)
}

/// The name of `job`'s Sound pass.
fn sound_pass(job: &Job, origin: &Path) -> Result<String, JobError> {
    let mut sounds = job.preset.passes.iter().filter(|pass| pass.sound.is_some());
    match (sounds.next(), sounds.next()) {
        (Some(pass), None) => Ok(pass.name.clone()),
        (None, _) => Err(JobError::Sound {
            preset: origin.to_path_buf(),
            reason: "it has no Sound pass (a pass sound: \"x.glsl\" defining the site's mainSound)".to_string(),
        }),
        (Some(one), Some(other)) => Err(JobError::Sound {
            preset: origin.to_path_buf(),
            reason: format!("it has two Sound passes, {} and {}: the site has one", one.name, other.name),
        }),
    }
}

/// A value the shader returned as a 16-bit sample: clamped to −1…1, NaN silent.
fn pcm(value: f32) -> i16 {
    if value.is_nan() { 0 } else { (value.clamp(-1.0, 1.0) * 32767.0).round() as i16 }
}

/// Writes `samples` to `path` as a 16-bit stereo WAV at `SAMPLE_RATE`,
/// whole or not at all.
pub fn write_wav(path: &Path, samples: &[Sample]) -> Result<(), JobError> {
    let data_bytes =
        u32::try_from(samples.len() * 4).ok().filter(|&bytes| bytes <= u32::MAX - 36).ok_or_else(|| JobError::Io {
            path: path.to_path_buf(),
            action: "cannot write it",
            reason: "more samples than a WAV holds".to_string(),
        })?;
    write_atomically(path, |file| {
        let mut out = std::io::BufWriter::new(file);
        out.write_all(b"RIFF")?;
        out.write_all(&(36 + data_bytes).to_le_bytes())?;
        out.write_all(b"WAVEfmt ")?;
        out.write_all(&16u32.to_le_bytes())?;
        // PCM, two channels, the rate, bytes a second, bytes a frame, bits a sample.
        out.write_all(&1u16.to_le_bytes())?;
        out.write_all(&2u16.to_le_bytes())?;
        out.write_all(&SAMPLE_RATE.to_le_bytes())?;
        out.write_all(&(SAMPLE_RATE * 4).to_le_bytes())?;
        out.write_all(&4u16.to_le_bytes())?;
        out.write_all(&16u16.to_le_bytes())?;
        out.write_all(b"data")?;
        out.write_all(&data_bytes.to_le_bytes())?;
        for [left, right] in samples {
            out.write_all(&left.to_le_bytes())?;
            out.write_all(&right.to_le_bytes())?;
        }
        out.flush()
    })
    .map_err(|error| JobError::Io {
        path: path.to_path_buf(),
        action: "cannot write it",
        reason: error.to_string(),
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_value_is_clamped_and_rounded_to_16_bits() {
        assert_eq!(
            [pcm(0.0), pcm(1.0), pcm(-1.0), pcm(2.5), pcm(-7.0), pcm(f32::NAN)],
            [0, 32767, -32767, 32767, -32767, 0]
        );
        assert_eq!(pcm(0.5), 16384);
    }
}
