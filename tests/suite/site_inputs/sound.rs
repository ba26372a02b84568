//! Sound out: a Sound pass (the site's `mainSound`) rendered on the GPU by
//! `render-sound` and `record --audio` into a 16-bit stereo WAV, read back
//! here by the test's own reader and held against the tone computed in f64:
//! every sample, its frequency from its zero crossings, its amplitude.

use crate::common;

use std::path::Path;

const TONE: &str = "vec2 mainSound(int samp, float time)
{
    return vec2(0.5 * sin(6.2831853 * 440.0 * time), 0.25 * sin(6.2831853 * 1000.0 * time));
}
";

/// The site's older form, the time alone.
const OLD_TONE: &str = "vec2 mainSound(float time) { return vec2(0.8 * sin(6.2831853 * 220.0 * time)); }\n";

/// A preset of a picture and the Sound pass `sound.glsl` in `dir`.
fn sound_preset(dir: &Path, code: &str) -> std::path::PathBuf {
    std::fs::write(dir.join("sound.glsl"), code).expect("writes");
    std::fs::write(dir.join("image.glsl"), "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }\n")
        .expect("writes");
    let preset = dir.join("tone.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "tone", size: (16, 8), passes: [
            (name: "image", shadertoy: "image.glsl"),
            (name: "sound", sound: "sound.glsl")], output: "image")"#,
    )
    .expect("writes");
    preset
}

/// The WAV's rate and its stereo samples over 32767, read apart from shaderlab.
fn read_wav(path: &Path) -> (u32, Vec<[f64; 2]>) {
    let bytes = std::fs::read(path).expect("reads");
    assert_eq!(&bytes[..4], b"RIFF");
    assert_eq!(&bytes[8..16], b"WAVEfmt ");
    let u16_at = |at: usize| u16::from_le_bytes([bytes[at], bytes[at + 1]]);
    let u32_at = |at: usize| u32::from_le_bytes([bytes[at], bytes[at + 1], bytes[at + 2], bytes[at + 3]]);
    assert_eq!((u16_at(20), u16_at(22), u16_at(34)), (1, 2, 16), "PCM, stereo, 16 bits");
    assert_eq!(&bytes[36..40], b"data");
    let data = &bytes[44..44 + u32_at(40) as usize];
    let samples = data
        .chunks_exact(4)
        .map(|frame| {
            let value = |at: usize| f64::from(i16::from_le_bytes([frame[at], frame[at + 1]])) / 32767.0;
            [value(0), value(2)]
        })
        .collect();
    (u32_at(24), samples)
}

fn render_sound(preset: &Path, out: &Path, args: &[&str]) -> std::process::Output {
    common::binary().arg("render-sound").arg(preset).arg("-o").arg(out).args(args).output().expect("runs")
}

/// `shaderlab record PRESET -o FRAMES ARGS --audio WAV`, as it ended.
fn record_with_audio(preset: &Path, frames: &Path, args: &[&str], wav: &Path) -> std::process::Output {
    let mut record = common::binary();
    record.arg("record").arg(preset).arg("-o").arg(frames).args(args).arg("--audio").arg(wav);
    record.output().expect("runs")
}

/// Upward zero crossings a second.
fn frequency(samples: &[f64], rate: f64) -> f64 {
    let crossings = samples.windows(2).filter(|pair| pair[0] < 0.0 && pair[1] >= 0.0).count();
    crossings as f64 * rate / samples.len() as f64
}

#[test]
fn a_sine_comes_out_at_its_frequency_and_amplitude_sample_for_sample() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = sound_preset(dir.path(), TONE);
    let wav = dir.path().join("tone.wav");
    // 128 samples a block: the second's 345 blocks must meet without a gap or a repeat.
    let output = render_sound(&preset, &wav, &["--seconds", "1"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let (rate, samples) = read_wav(&wav);
    assert_eq!((rate, samples.len()), (44_100, 44_100));
    // f32 time and sin on the GPU, then 16 bits: within 5e-4 of the f64 tone over the first second.
    let mut worst: f64 = 0.0;
    for (index, [left, right]) in samples.iter().enumerate() {
        let time = index as f64 / 44_100.0;
        let want =
            [0.5 * (std::f64::consts::TAU * 440.0 * time).sin(), 0.25 * (std::f64::consts::TAU * 1000.0 * time).sin()];
        worst = worst.max((left - want[0]).abs()).max((right - want[1]).abs());
    }
    assert!(worst < 5e-4, "the worst sample is {worst} from the f64 tone");
    let left: Vec<f64> = samples.iter().map(|s| s[0]).collect();
    let right: Vec<f64> = samples.iter().map(|s| s[1]).collect();
    assert!((frequency(&left, 44_100.0) - 440.0).abs() <= 1.0, "left at {} Hz", frequency(&left, 44_100.0));
    assert!((frequency(&right, 44_100.0) - 1000.0).abs() <= 1.0, "right at {} Hz", frequency(&right, 44_100.0));
    let peak = left.iter().fold(0.0_f64, |peak, v| peak.max(v.abs()));
    assert!((peak - 0.5).abs() < 1e-3, "left's amplitude {peak}");

    // The older form, at another block size.
    let preset = sound_preset(dir.path(), OLD_TONE);
    let output = render_sound(&preset, &wav, &["--seconds", "0.5", "--size", "100x7"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let (_, samples) = read_wav(&wav);
    assert_eq!(samples.len(), 22_050);
    let left: Vec<f64> = samples.iter().map(|s| s[0]).collect();
    assert!((frequency(&left, 44_100.0) - 220.0).abs() <= 2.0, "at {} Hz", frequency(&left, 44_100.0));
    assert!(samples.iter().all(|[l, r]| l == r), "mono on both sides");
}

#[test]
fn record_writes_the_clips_sound_beside_it_and_a_preset_without_one_is_refused() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = sound_preset(dir.path(), TONE);
    let wav = dir.path().join("clip.wav");
    let output = record_with_audio(&preset, &dir.path().join("frames"), &["--frames", "6", "--fps", "30"], &wav);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let (_, samples) = read_wav(&wav);
    assert_eq!(samples.len(), 8_820, "6 frames at 30 fps are 0.2 s");

    let silent = dir.path().join("silent.ron");
    std::fs::write(
        &silent,
        r#"Preset(version: 1, name: "s", passes: [(name: "image", shadertoy: "image.glsl")], output: "image")"#,
    )
    .expect("writes");
    for output in [
        render_sound(&silent, &wav, &["--seconds", "1"]),
        record_with_audio(&silent, &dir.path().join("f2"), &["--frames", "2"], &wav),
    ] {
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success() && stderr.contains("has no Sound pass"), "{stderr}");
    }
    let long = record_with_audio(&preset, &dir.path().join("f3"), &["--frames", "100000", "--fps", "10"], &wav);
    let stderr = String::from_utf8_lossy(&long.stderr);
    assert!(!long.status.success() && stderr.contains("at most 600 seconds"), "refused before any frame: {stderr}");
    for seconds in ["0", "-1", "1e9", "nan"] {
        let output = render_sound(&preset, &wav, &[&format!("--seconds={seconds}")]);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success() && stderr.contains("at most 600 seconds"), "{seconds}: {stderr}");
    }
}

#[test]
fn import_keeps_a_jsons_sound_pass_and_it_renders() {
    let dir = tempfile::tempdir().expect("temp dir");
    let json = serde_json::json!({"Shader": {"info": {"name": "tone"}, "renderpass": [
        {"name": "Image", "type": "image", "code": "void mainImage(out vec4 c, in vec2 p) { c = vec4(1.0); }",
         "inputs": [], "outputs": [{"id": "o", "channel": 0}]},
        {"name": "Sound", "type": "sound", "code": TONE, "inputs": [], "outputs": []}]}});
    let (stderr, imported, preset) = super::imported(dir.path(), &json);
    assert!(!stderr.contains("Sound"), "no warning about the Sound pass");
    assert_eq!(preset.output, "image");
    assert!(preset.pass("sound").is_some_and(|pass| pass.sound.is_some()), "{:?}", preset.passes);
    let wav = dir.path().join("tone.wav");
    let output = render_sound(&imported.join("preset.ron"), &wav, &["--seconds", "0.1"]);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let (_, samples) = read_wav(&wav);
    let left: Vec<f64> = samples.iter().map(|s| s[0]).collect();
    assert!((frequency(&left, 44_100.0) - 440.0).abs() <= 10.0, "at {} Hz", frequency(&left, 44_100.0));
}
