//! Audio on disk as the samples an audio input analyses: a WAV, FLAC, MP3
//! or Ogg Vorbis file decoded by symphonia, its channels mixed down to one
//! as Web Audio's analyser mixes them, at the file's own rate. The file is
//! a stranger's: its size is bounded before it is read, the decoded length
//! before it is kept, a panic of the decoder is caught at its boundary, and
//! a file that is not audio, or stops short, is an error naming the file
//! and what is wrong.

use std::path::{Path, PathBuf};

use symphonia::core::audio::SampleBuffer;
use symphonia::core::codecs::DecoderOptions;
use symphonia::core::errors::Error as DecodeError;
use symphonia::core::formats::FormatOptions;
use symphonia::core::io::MediaSourceStream;
use symphonia::core::meta::MetadataOptions;
use symphonia::core::probe::Hint;

/// The largest audio file read: 256 MiB.
const MAX_FILE_BYTES: u64 = 256 << 20;
/// The most samples kept: 20 minutes at 48 kHz, 230 MB as f32.
const MAX_SAMPLES: usize = 20 * 60 * 48_000;

/// An audio file's sound, mixed down to mono.
#[derive(Clone, Debug, PartialEq)]
pub struct Track {
    /// Samples a second.
    pub rate: u32,
    /// The samples, −1…1, in time order.
    pub samples: Vec<f32>,
}

/// Why an audio file could not be read.
#[derive(Debug, thiserror::Error)]
#[error("{}: {reason}", path.display())]
pub struct AudioError {
    pub path: PathBuf,
    pub reason: String,
}

/// Decodes the audio file at `path`.
pub fn read_audio(path: &Path) -> Result<Track, AudioError> {
    let fail = |reason: String| AudioError { path: path.to_path_buf(), reason };
    let size = std::fs::metadata(path).map_err(|error| fail(error.to_string()))?.len();
    if size > MAX_FILE_BYTES {
        return Err(fail(format!("{size} bytes, past the {MAX_FILE_BYTES} an audio file may have")));
    }
    let file = std::fs::File::open(path).map_err(|error| fail(error.to_string()))?;
    let mut hint = Hint::new();
    if let Some(extension) = path.extension().and_then(|extension| extension.to_str()) {
        hint.with_extension(extension);
    }
    std::panic::catch_unwind(|| decode(MediaSourceStream::new(Box::new(file), Default::default()), &hint))
        .unwrap_or_else(|_| Err("the decoder failed on it (a panic, caught)".to_string()))
        .map_err(fail)
}

/// The whole stream, mixed down.
fn decode(stream: MediaSourceStream, hint: &Hint) -> Result<Track, String> {
    let probed = symphonia::default::get_probe()
        .format(hint, stream, &FormatOptions::default(), &MetadataOptions::default())
        .map_err(|error| format!("not audio shaderlab reads (WAV, FLAC, MP3, Ogg Vorbis): {error}"))?;
    let mut format = probed.format;
    let track = format.default_track().ok_or("it holds no audio track")?;
    let (track_id, rate) = (track.id, track.codec_params.sample_rate.ok_or("its track gives no sample rate")?);
    let declared = track.codec_params.n_frames;
    if rate == 0 {
        return Err("its sample rate is 0".to_string());
    }
    let mut decoder = symphonia::default::get_codecs()
        .make(&track.codec_params, &DecoderOptions::default())
        .map_err(|error| format!("its codec is not one shaderlab decodes: {error}"))?;
    let mut samples = Vec::new();
    let mut buffer: Option<SampleBuffer<f32>> = None;
    loop {
        let packet = match format.next_packet() {
            Ok(packet) => packet,
            Err(DecodeError::IoError(error)) if error.kind() == std::io::ErrorKind::UnexpectedEof => break,
            Err(error) => return Err(format!("reading it stopped: {error}")),
        };
        if packet.track_id() != track_id {
            continue;
        }
        let decoded = match decoder.decode(&packet) {
            Ok(decoded) => decoded,
            // A damaged packet is skipped, as a player skips it.
            Err(DecodeError::DecodeError(_)) => continue,
            Err(error) => return Err(format!("decoding it stopped: {error}")),
        };
        let spec = *decoded.spec();
        let channels = spec.channels.count().max(1);
        let buffer = match &mut buffer {
            Some(buffer) if buffer.capacity() >= decoded.capacity() * channels => buffer,
            _ => buffer.insert(SampleBuffer::new(decoded.capacity() as u64, spec)),
        };
        buffer.copy_interleaved_ref(decoded);
        if samples.len() + buffer.samples().len() / channels > MAX_SAMPLES {
            return Err(format!("longer than the {MAX_SAMPLES} samples an audio input keeps"));
        }
        samples
            .extend(buffer.samples().chunks_exact(channels).map(|frame| frame.iter().sum::<f32>() / channels as f32));
    }
    if samples.is_empty() {
        return Err("it holds no samples".to_string());
    }
    // An MP3's declared length may count an encoder's padding: two frames of 1152 samples are let go.
    if let Some(declared) = declared.filter(|&declared| samples.len() as u64 + 2 * 1152 < declared) {
        return Err(format!("it stops short: {} of the {declared} samples its header declares", samples.len()));
    }
    Ok(Track { rate, samples })
}
