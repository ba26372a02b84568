//! An audio input as Shadertoy gives a music channel: a 512×2 texture made
//! from the sound at the frame's time the way Web Audio's `AnalyserNode`
//! makes it for the site (fftSize 2048, the W3C Web Audio spec, §1.8):
//!
//! - the spectrum: the 2048 samples ending at the time (its nearest sample), a Blackman window
//!   (α = 0.16), their DFT over N, each bin's magnitude smoothed over the
//!   frames before with τ = 0.8, in decibels, −100…−30 dB mapped to a byte;
//!   its first 512 bins;
//! - the waveform: the first 512 samples of that window as bytes,
//!   128 × (1 + x).
//!
//! A texel is its byte over 255 in red, (v, 0, 0, 1), as the site's
//! one-channel texture reads. The site's row 0 (the spectrum) is at v = 0,
//! the bottom, so the texture holds it as its last row, as the keyboard's
//! rows are held. The smoothing reaches back over the frames of the 60 Hz
//! clock before the time (`SMOOTHED_FRAMES` of them, τ⁴⁰ ≈ 10⁻⁴ of a byte
//! beyond), so a frame's texture depends on its time alone: `render --time T`
//! gives what a clip's frame at T gives, whether or not sound plays. The
//! track loops from time 0, as the site's music does; before 0 is silence.
//! The analyser runs at the file's own rate (the site's at its audio
//! output's, 44.1 or 48 kHz): a file at another rate has its bins that far
//! apart, rate / 2048 Hz.

use std::sync::Arc;

use rustfft::num_complex::Complex;
use rustfft::{Fft, FftPlanner};

use crate::audio_file::Track;
use crate::gpu::TextureData;

/// Columns: the spectrum's bins shown, and the waveform's samples.
pub const AUDIO_TEXTURE_WIDTH: usize = 512;
/// The analyser's window.
pub const FFT_SIZE: usize = 2048;
/// Web Audio's defaults, which the site keeps.
const SMOOTHING: f64 = 0.8;
const MIN_DECIBELS: f64 = -100.0;
const MAX_DECIBELS: f64 = -30.0;
/// The frames, 1/60 s apart, whose spectra the smoothing folds in.
pub const SMOOTHED_FRAMES: usize = 40;
const FRAME_RATE: f64 = 60.0;

/// A track ready to be analysed at any time.
pub struct AudioInput {
    track: Track,
    fft: Arc<dyn Fft<f64>>,
    window: Vec<f64>,
}

impl AudioInput {
    pub fn new(track: Track) -> Self {
        let fft = FftPlanner::new().plan_fft_forward(FFT_SIZE);
        let window = (0..FFT_SIZE).map(blackman).collect();
        Self { track, fft, window }
    }

    /// The track's samples a second.
    pub fn rate(&self) -> u32 {
        self.track.rate
    }

    /// Where in the track the frame at `time` is, in seconds: the site's
    /// `iChannelTime` of a music channel (the track loops; 0 before time 0).
    pub fn position(&self, time: f32) -> f32 {
        let length = self.track.samples.len() as f64 / f64::from(self.track.rate.max(1));
        let time = f64::from(time);
        if time > 0.0 && length > 0.0 { time.rem_euclid(length) as f32 } else { 0.0 }
    }

    /// The sample at `index` of the track, which plays over and over from
    /// time 0 (the site loops a music channel); silence before it.
    fn sample(&self, index: i64) -> f64 {
        let length = self.track.samples.len() as i64;
        match usize::try_from(index.rem_euclid(length.max(1))) {
            Ok(at) if index >= 0 => self.track.samples.get(at).map_or(0.0, |&s| f64::from(s)),
            _ => 0.0,
        }
    }

    /// The index one past the last sample heard at `time`: the nearest
    /// sample's, so that a time a float cannot hold exactly (1.51 s) is
    /// not a sample early. A time beyond a day's samples either way (or
    /// not a number) is held there, so no index arithmetic overflows.
    fn end_at(&self, time: f64) -> i64 {
        let day = 86_400.0 * f64::from(self.track.rate);
        let index = (time * f64::from(self.track.rate)).round();
        if index.is_nan() { 0 } else { index.clamp(-day, day) as i64 }
    }

    /// The magnitude of each bin of the window ending at `end`, over N.
    fn magnitudes(&self, end: i64) -> Vec<f64> {
        let start = end - FFT_SIZE as i64;
        let mut buffer: Vec<Complex<f64>> =
            (0..FFT_SIZE).map(|n| Complex::new(self.sample(start + n as i64) * self.window[n], 0.0)).collect();
        self.fft.process(&mut buffer);
        buffer[..AUDIO_TEXTURE_WIDTH].iter().map(|bin| bin.norm() / FFT_SIZE as f64).collect()
    }

    /// The spectrum's bytes at `time`: smoothed over the frames before it.
    pub fn spectrum_bytes(&self, time: f64) -> Vec<u8> {
        let mut smoothed = vec![0.0; AUDIO_TEXTURE_WIDTH];
        for frame in (0..SMOOTHED_FRAMES).rev() {
            let magnitudes = self.magnitudes(self.end_at(time - frame as f64 / FRAME_RATE));
            for (kept, now) in smoothed.iter_mut().zip(magnitudes) {
                *kept = SMOOTHING * *kept + (1.0 - SMOOTHING) * now;
            }
        }
        smoothed.iter().map(|&magnitude| decibel_byte(magnitude)).collect()
    }

    /// The waveform's bytes at `time`: the window's first samples.
    pub fn waveform_bytes(&self, time: f64) -> Vec<u8> {
        let start = self.end_at(time) - FFT_SIZE as i64;
        (0..AUDIO_TEXTURE_WIDTH)
            .map(|n| (128.0 * (1.0 + self.sample(start + n as i64))).floor().clamp(0.0, 255.0) as u8)
            .collect()
    }

    /// The texture at `time`: the waveform's row, then the spectrum's.
    pub fn texels_at(&self, time: f32) -> TextureData {
        let time = f64::from(time);
        let texel = |byte: u8| [f32::from(byte) / 255.0, 0.0, 0.0, 1.0];
        let texels =
            self.waveform_bytes(time).into_iter().chain(self.spectrum_bytes(time)).map(texel).collect::<Vec<_>>();
        TextureData { width: AUDIO_TEXTURE_WIDTH as u32, height: 2, texels }
    }
}

/// The Blackman window's weight of sample `n` (α = 0.16).
fn blackman(n: usize) -> f64 {
    let phase = std::f64::consts::TAU * n as f64 / FFT_SIZE as f64;
    0.42 - 0.5 * phase.cos() + 0.08 * (2.0 * phase).cos()
}

/// A magnitude as the analyser's byte: its decibels from −100 to −30 over 0…255, floored.
fn decibel_byte(magnitude: f64) -> u8 {
    let decibels = 20.0 * magnitude.log10();
    let byte = (255.0 / (MAX_DECIBELS - MIN_DECIBELS) * (decibels - MIN_DECIBELS)).floor();
    if byte.is_nan() { 0 } else { byte.clamp(0.0, 255.0) as u8 }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn decibels_map_minus_100_to_0_and_minus_30_to_255() {
        assert_eq!(decibel_byte(0.0), 0);
        assert_eq!(decibel_byte(1e-5), 0);
        assert_eq!(decibel_byte(10f64.powf(-30.0 / 20.0)), 255);
        assert_eq!(decibel_byte(1.0), 255);
        assert_eq!(decibel_byte(10f64.powf(-65.0 / 20.0)), 127);
    }

    #[test]
    fn silence_is_zero_and_the_waveform_sits_at_128() {
        let input = AudioInput::new(Track { rate: 44_100, samples: vec![0.0; 44_100] });
        assert!(input.spectrum_bytes(0.5).iter().all(|&b| b == 0));
        assert!(input.waveform_bytes(0.5).iter().all(|&b| b == 128));
        let texels = input.texels_at(0.5);
        assert_eq!((texels.width, texels.height), (512, 2));
    }
}
