//! Sound in: an audio pass makes the site's 512×2 music texture from a
//! file at the frame's time. The test writes its own tones as WAV files and
//! works the texture out apart from shaderlab — a direct DFT in f64 (no FFT
//! library), the Web Audio spec's Blackman window, smoothing and decibel
//! bytes, the window's first samples as the waveform — and holds every
//! texel to it within one byte; a file that is not audio, or stops short,
//! is an error naming it.

use crate::common;

use std::f64::consts::TAU;
use std::path::Path;

const READ_ROWS: &str = "void mainImage(out vec4 c, in vec2 f)
{
    c = vec4(texelFetch(iChannel0, ivec2(f.x, 0), 0).x, texelFetch(iChannel0, ivec2(f.x, 1), 0).x, 0.0, 1.0);
}
";

/// A 16-bit WAV of `channels` channels at `rate`, each frame `sample(i)` in every channel.
fn write_wav(path: &Path, rate: u32, channels: u16, frames: usize, sample: impl Fn(usize) -> f64) {
    let mut bytes = Vec::new();
    let data = (frames * 2 * usize::from(channels)) as u32;
    bytes.extend(b"RIFF");
    bytes.extend((36 + data).to_le_bytes());
    bytes.extend(b"WAVEfmt ");
    bytes.extend(16u32.to_le_bytes());
    bytes.extend(1u16.to_le_bytes());
    bytes.extend(channels.to_le_bytes());
    bytes.extend(rate.to_le_bytes());
    bytes.extend((rate * 2 * u32::from(channels)).to_le_bytes());
    bytes.extend((2 * channels).to_le_bytes());
    bytes.extend(16u16.to_le_bytes());
    bytes.extend(b"data");
    bytes.extend(data.to_le_bytes());
    for index in 0..frames {
        let value = (sample(index).clamp(-1.0, 1.0) * 32767.0).round() as i16;
        for _ in 0..channels {
            bytes.extend(value.to_le_bytes());
        }
    }
    std::fs::write(path, bytes).expect("writes");
}

/// The samples as the WAV holds them, over 32767.
fn quantised(sample: impl Fn(usize) -> f64, index: i64) -> f64 {
    if index < 0 {
        return 0.0;
    }
    (sample(index as usize).clamp(-1.0, 1.0) * 32767.0).round() / 32767.0
}

/// The site's texture at `time` worked out here: (spectrum bytes, waveform bytes).
fn expected(rate: u32, frames: usize, sample: &dyn Fn(usize) -> f64, time: f64) -> (Vec<u8>, Vec<u8>) {
    const N: usize = 2048;
    // The track loops from time 0, as the site's music does.
    let at =
        |index: i64| quantised(sample, index.rem_euclid(frames as i64) - if index < 0 { frames as i64 } else { 0 });
    let end = |time: f64| (time * f64::from(rate)).round() as i64;
    let blackman =
        |n: usize| 0.42 - 0.5 * (TAU * n as f64 / N as f64).cos() + 0.08 * (2.0 * TAU * n as f64 / N as f64).cos();
    let (cos, sin): (Vec<f64>, Vec<f64>) =
        (0..N).map(|j| ((TAU * j as f64 / N as f64).cos(), (TAU * j as f64 / N as f64).sin())).unzip();
    let mut smoothed = vec![0.0; 512];
    for frame in (0..40).rev() {
        let start = end(time - frame as f64 / 60.0) - N as i64;
        let windowed: Vec<f64> = (0..N).map(|n| at(start + n as i64) * blackman(n)).collect();
        for (k, kept) in smoothed.iter_mut().enumerate() {
            let (mut re, mut im) = (0.0, 0.0);
            for (n, value) in windowed.iter().enumerate() {
                re += value * cos[(k * n) % N];
                im -= value * sin[(k * n) % N];
            }
            *kept = 0.8 * *kept + 0.2 * (re * re + im * im).sqrt() / N as f64;
        }
    }
    let spectrum = smoothed
        .iter()
        .map(|&magnitude| (255.0 / 70.0 * (20.0 * magnitude.log10() + 100.0)).floor().clamp(0.0, 255.0) as u8)
        .collect();
    let start = end(time) - N as i64;
    let waveform = (0..512).map(|n| (128.0 * (1.0 + at(start + n))).floor().clamp(0.0, 255.0) as u8).collect();
    (spectrum, waveform)
}

/// A preset in `dir` of the audio pass `music` of `file`, read by `READ_ROWS` at 512×2.
fn music_preset(dir: &Path, file: &str) -> std::path::PathBuf {
    std::fs::write(dir.join("rows.glsl"), READ_ROWS).expect("writes");
    let preset = dir.join("music.ron");
    std::fs::write(
        &preset,
        format!(
            r#"Preset(version: 1, name: "m", size: (512, 2), passes: [
                (name: "music", audio: "{file}"),
                (name: "image", shadertoy: "rows.glsl", inputs: ["music"])], output: "image")"#
        ),
    )
    .expect("writes");
    preset
}

/// The texture's bytes as a pass read them: (the site's row 0, its row 1).
fn rows_read(picture: &shaderlab::gpu::TextureData) -> (Vec<u8>, Vec<u8>) {
    let byte = |value: f32| (value * 255.0).round() as u8;
    // y down in the picture: its row 1 is fragCoord.y = 0.5, which read the site's row 0 and 1 as red and green.
    let row = |channel: usize| (0..512).map(|x| byte(picture.texel(x, 1)[channel])).collect::<Vec<u8>>();
    (row(0), row(1))
}

fn assert_within_a_byte(label: &str, got: &[u8], want: &[u8]) {
    let worst = got.iter().zip(want).map(|(a, b)| a.abs_diff(*b)).max().unwrap_or(0);
    let at = got.iter().zip(want).position(|(a, b)| a.abs_diff(*b) == worst).unwrap_or(0);
    assert!(worst <= 1, "{label}: byte {at} is {} against {} worked out here", got[at], want[at]);
}

#[test]
fn a_tones_spectrum_and_waveform_are_the_analysers_within_a_byte() {
    let dir = tempfile::tempdir().expect("temp dir");
    // Two tones, one loud between bins, one quiet on a bin, for 1.5 s, and again (1.51 s reads across the seam).
    let rate = 44_100;
    let frames = 66_150;
    let tone = |i: usize| {
        let t = i as f64 / 44_100.0;
        0.5 * (TAU * 1000.0 * t).sin() + 0.01 * (TAU * 30.0 * 44_100.0 / 2048.0 * t).sin()
    };
    write_wav(&dir.path().join("tone.wav"), rate, 1, frames, tone);
    let preset = music_preset(dir.path(), "tone.wav");
    for time in ["0.02", "1", "1.51"] {
        let picture = common::render_exr(&preset, &["--time", time]);
        let (spectrum, waveform) = rows_read(&picture);
        let (want_spectrum, want_waveform) = expected(rate, frames, &tone, time.parse().expect("a number"));
        assert_within_a_byte(&format!("the spectrum at {time} s"), &spectrum, &want_spectrum);
        assert_within_a_byte(&format!("the waveform at {time} s"), &waveform, &want_waveform);
        if time == "1" {
            // A loud tone fills its neighbours to the top too: its own bin is among the loudest.
            let nearest = (1000.0f64 / (44_100.0 / 2048.0)).round() as usize;
            assert_eq!(spectrum[nearest], *spectrum.iter().max().expect("bins"), "the loud tone's bin {nearest}");
            assert!(spectrum[30] > spectrum[20] + 20, "the quiet tone stands out: {:?}", &spectrum[18..34]);
        }
    }
    // The frame at a time is the same whether the frames before it were drawn or not.
    let alone = common::render_exr(&preset, &["--time", "1"]);
    let after = common::render_exr(&preset, &["--time", "1", "--frames", "30"]);
    assert_eq!(alone.texels, after.texels, "render --time T is the clip's frame at T");
}

#[test]
fn a_stereo_file_at_another_rate_is_mixed_down_and_read_at_its_rate() {
    let dir = tempfile::tempdir().expect("temp dir");
    let (rate, frames) = (48_000, 48_000);
    let tone = |i: usize| 0.3 * (TAU * 3000.0 * i as f64 / 48_000.0).sin();
    write_wav(&dir.path().join("stereo.wav"), rate, 2, frames, tone);
    let preset = music_preset(dir.path(), "stereo.wav");
    let picture = common::render_exr(&preset, &["--time", "0.5"]);
    let (spectrum, waveform) = rows_read(&picture);
    let (want_spectrum, want_waveform) = expected(rate, frames, &tone, 0.5);
    assert_within_a_byte("the spectrum", &spectrum, &want_spectrum);
    assert_within_a_byte("the waveform", &waveform, &want_waveform);
}

#[test]
fn a_file_that_is_not_audio_or_stops_short_is_an_error_naming_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let tone = |i: usize| (TAU * 440.0 * i as f64 / 44_100.0).sin();
    write_wav(&dir.path().join("whole.wav"), 44_100, 1, 44_100, tone);
    let whole = std::fs::read(dir.path().join("whole.wav")).expect("reads");
    std::fs::write(dir.path().join("short.wav"), &whole[..whole.len() / 3]).expect("writes");
    std::fs::write(dir.path().join("text.wav"), "not a sound").expect("writes");
    std::fs::write(dir.path().join("empty.mp3"), "").expect("writes");
    for (file, says) in [("short.wav", "stops short"), ("text.wav", "not audio"), ("empty.mp3", "not audio")] {
        let preset = music_preset(dir.path(), file);
        for (command, output) in common::check_and_render(&preset, dir.path()) {
            let stderr = String::from_utf8_lossy(&output.stderr);
            let stdout = String::from_utf8_lossy(&output.stdout);
            assert!(!output.status.success(), "{command} {file}: {stdout}");
            let said = format!("{stderr}{stdout}");
            assert!(
                said.contains(file) && said.contains(says) && !said.contains("panicked"),
                "{command} {file}: {said}"
            );
        }
    }
}

#[test]
fn import_gives_a_music_channel_the_file_beside_the_json_and_a_stream_reads_black() {
    let dir = tempfile::tempdir().expect("temp dir");
    let tone = |i: usize| 0.5 * (TAU * 2000.0 * i as f64 / 44_100.0).sin();
    std::fs::create_dir_all(dir.path().join("media/a")).expect("creates");
    write_wav(&dir.path().join("media/a/song.wav"), 44_100, 1, 44_100, tone);
    // A second file whose name begins as the first's does: a pass of its own.
    write_wav(&dir.path().join("media/a/song.v2.wav"), 44_100, 1, 44_100, |i| {
        0.5 * (TAU * 4000.0 * i as f64 / 44_100.0).sin()
    });
    let sampler = serde_json::json!({"filter": "linear", "wrap": "clamp", "vflip": "true"});
    let json = serde_json::json!({"Shader": {"info": {"name": "music"}, "renderpass": [{
        "name": "Image", "type": "image",
        "code": "void mainImage(out vec4 c, in vec2 f) { c = vec4(texelFetch(iChannel0, ivec2(f.x, 0), 0).x, texelFetch(iChannel1, ivec2(f.x, 0), 0).x, texelFetch(iChannel2, ivec2(f.x, 0), 0).x, 1.0); }",
        "inputs": [
            {"channel": 0, "type": "music", "id": "m", "filepath": "/media/a/song.wav", "sampler": sampler},
            {"channel": 1, "type": "musicstream", "id": "s", "filepath": "https://soundcloud.com/a/b", "sampler": sampler},
            {"channel": 2, "type": "music", "id": "m2", "filepath": "/media/a/song.v2.wav", "sampler": sampler}],
        "outputs": [{"id": "o", "channel": 0}]}]}});
    let (stderr, imported, preset) = super::imported(dir.path(), &json);
    assert!(
        stderr.contains("iChannel1") && stderr.contains("soundcloud") && stderr.contains("reads black"),
        "{stderr}"
    );
    let reader = preset.pass("image").expect("the image pass");
    let music = preset.pass(&reader.inputs[0]).expect("its channel's pass");
    assert!(music.audio.as_deref().is_some_and(|file| imported.join(file).is_file()), "{music:?}");
    let picture = common::render_exr(&imported.join("preset.ron"), &["--size", "512x2", "--time", "0.5"]);
    let loudest = (0..512).map(|x| picture.texel(x, 1)[0]).fold(0.0, f32::max);
    let nearest = (2000.0f64 / (44_100.0 / 2048.0)).round() as u32;
    assert!(loudest > 0.5 && picture.texel(nearest, 1)[0] == loudest, "the song's tone, through the import");
    assert!((0..512).all(|x| picture.texel(x, 1)[1] == 0.0), "the stream reads black");
    assert_ne!(reader.inputs[0], reader.inputs[2], "two files, two passes");
    let second = (4000.0f64 / (44_100.0 / 2048.0)).round() as u32;
    assert_eq!(picture.texel(second, 1)[2], (0..512).map(|x| picture.texel(x, 1)[2]).fold(0.0, f32::max));
}

/// The book's picture: the audio pass of `presets/music.ron` in the
/// inspector, its waveform row over its spectrum row, beside the picture.
#[test]
fn the_inspector_shows_the_music_texture() {
    use egui_kittest::kittest::Queryable;

    let mut harness = crate::editor::editor(Path::new("presets/music.ron"));
    harness.get_by_role_and_label(egui::Role::Button, "music").click();
    harness.run_steps(2);
    crate::editor::bring_inspector_to_front(&mut harness);
    // A third of a second in, a frame at a time: the window ending at 0 hears nothing yet.
    // Each Step's frame finished before the next, however busy the cores: the status bar's count is 18 more.
    for _ in 0..18 {
        let before = harness.state().workbench.generation;
        harness.state_mut().send(shaderlab::app::EditorCommand::Step);
        for _ in 0..200 {
            harness.run_steps(1);
            if harness.state().workbench.generation > before {
                break;
            }
        }
    }
    harness.run_steps(3);
    let texel = harness.state_mut().workbench.texel("music", 12, 1).expect("the music texture");
    assert!(texel[0] > 0.5, "the chord's root in its bin: {texel:?}");
    crate::editor::snapshot_without_timings(&mut harness, "inspector_music_texture");
}

/// The site's `iChannelTime` of a music channel is the track's place, which
/// loops; a buffer's is 0. `iSampleRate` is the track's rate where a pass
/// hears one (its bins are rate / 2048 apart), the site's 44 100 where none.
#[test]
fn a_music_channels_time_is_its_place_in_the_looping_track_and_the_rate_is_the_tracks() {
    let dir = tempfile::tempdir().expect("temp dir");
    // Half a second at 22 050 Hz: at 1.3 s the track is 0.3 s into its third playing.
    write_wav(&dir.path().join("short.wav"), 22_050, 1, 11_025, |i| (i as f64 * 0.01).sin() * 0.5);
    std::fs::write(
        dir.path().join("times.glsl"),
        "void mainImage(out vec4 c, in vec2 p) {
    // Both channels read, so both are bound; the reads add nothing.
    vec4 unread = 0.0 * (texelFetch(iChannel0, ivec2(0), 0) + texelFetch(iChannel1, ivec2(0), 0));
    c = vec4(iChannelTime[0], iSampleRate, iChannelTime[1], 1.0) + unread;
}
",
    )
    .expect("writes");
    std::fs::write(dir.path().join("flat.glsl"), "void mainImage(out vec4 c, in vec2 p) { c = vec4(iSampleRate); }\n")
        .expect("writes");
    let preset = dir.path().join("times.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "t", size: (2, 1), passes: [
            (name: "music", audio: "short.wav"),
            (name: "flat", shadertoy: "flat.glsl"),
            (name: "image", shadertoy: "times.glsl", inputs: ["music", "flat"])],
          output: "image")"#,
    )
    .expect("writes");
    let picture = common::render_exr(&preset, &["--time", "1.3"]);
    let [time, rate, buffer_time, _] = picture.texel(0, 0);
    assert!((time - 0.3).abs() < 1e-4, "iChannelTime[0] = {time}");
    assert_eq!((rate, buffer_time), (22_050.0, 0.0));
    let flat = common::render_exr(&preset, &["--time", "1.3", "--pass", "flat"]);
    assert_eq!(flat.texel(0, 0)[0], 44_100.0, "a pass that hears no track");
}
