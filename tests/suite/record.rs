//! `shaderlab record`: a 60-frame clip of the Shadertoy example as a GIF and
//! as a folder of numbered PNGs, the frames differing as the animation
//! moves; an MP4 where ffmpeg is installed (skipped, saying so, where not).

use crate::common;

use image::AnimationDecoder;

fn record(output: &std::path::Path) -> std::process::Output {
    common::binary()
        .args(["record", "presets/shadertoy.ron", "--frames", "60", "--size", "32x18", "--date", "2025-01-01T00:00:00"])
        .arg("-o")
        .arg(output)
        .output()
        .expect("runs")
}

#[test]
fn a_clip_is_recorded_as_a_gif_and_as_numbered_pngs() {
    let dir = tempfile::tempdir().expect("temp dir");
    let gif = dir.path().join("clip.gif");
    let output = record(&gif);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let file = std::io::BufReader::new(std::fs::File::open(&gif).expect("the GIF"));
    let frames =
        image::codecs::gif::GifDecoder::new(file).expect("a GIF").into_frames().collect_frames().expect("frames");
    assert_eq!(frames.len(), 60);
    assert_ne!(frames[0].buffer().as_raw(), frames[59].buffer().as_raw(), "the ripples move");

    let folder = dir.path().join("frames");
    let output = record(&folder);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let names: Vec<String> = std::fs::read_dir(&folder)
        .expect("lists")
        .map(|e| e.expect("entry").file_name().to_string_lossy().into_owned())
        .collect();
    assert_eq!(names.len(), 60, "{names:?}");
    assert!(folder.join("frame_0000.png").is_file() && folder.join("frame_0059.png").is_file());

    let mp4 = dir.path().join("clip.mp4");
    let output = record(&mp4);
    if std::process::Command::new("ffmpeg").arg("-version").output().is_err() {
        assert!(String::from_utf8_lossy(&output.stderr).contains("ffmpeg, which is not on PATH"), "{output:?}");
        use std::io::Write;
        let _ = writeln!(
            std::io::stderr(),
            "skipped: the MP4 of a_clip_is_recorded_as_a_gif_and_as_numbered_pngs: ffmpeg is not on PATH"
        );
        return;
    }
    assert!(output.status.success() && mp4.is_file(), "{}", String::from_utf8_lossy(&output.stderr));
}

/// The editor's Record button writes the preset as edited (here a size the
/// file does not have) on a thread of its own, while the editor's device
/// keeps rendering beside it.
#[test]
fn the_editors_recording_writes_the_preset_as_edited_beside_the_ui() {
    let dir = tempfile::tempdir().expect("temp dir");
    let job = edited_to_24_by_16("presets/shadertoy.ron");
    let gpu = common::gpu();
    let folder = dir.path().join("clip");
    let recording = shaderlab::app::ClipRecording::start(&gpu, job.clone(), folder.clone(), 12, 30.0);
    let request = job.request(&shaderlab::job::JobOptions::default()).expect("a request");
    let mut beside = job.build(&gpu, &request, std::path::Path::new("presets/shadertoy.ron")).expect("builds");
    let outcome = loop {
        beside.render(&gpu).expect("the UI's own frames keep rendering");
        match recording.progress() {
            shaderlab::app::ClipProgress::Rendering { done, of } => assert!(done <= of),
            outcome => break outcome,
        }
    };
    assert_eq!(outcome, shaderlab::app::ClipProgress::Written);
    let names = std::fs::read_dir(&folder).expect("lists").count();
    assert_eq!(names, 12);
    let first = image::open(folder.join("frame_0000.png")).expect("a PNG");
    assert_eq!((first.width(), first.height()), (24, 16), "the size as edited, not the file's");
}

/// A preset with a Sound pass has the editor's clip's sound written beside
/// it, for as long as the clip lasts.
#[test]
fn the_editors_recording_of_a_preset_with_sound_writes_the_sound_beside_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let job = edited_to_24_by_16("presets/sound.ron");
    let folder = dir.path().join("clip");
    let recording = shaderlab::app::ClipRecording::start(&common::gpu(), job, folder.clone(), 6, 30.0);
    let outcome = loop {
        match recording.progress() {
            shaderlab::app::ClipProgress::Rendering { .. } => std::thread::sleep(std::time::Duration::from_millis(20)),
            outcome => break outcome,
        }
    };
    assert_eq!(outcome, shaderlab::app::ClipProgress::Written);
    let wav = std::fs::metadata(dir.path().join("clip.wav")).expect("the sound beside the clip");
    assert_eq!(wav.len(), 44 + 8_820 * 4, "6 frames at 30 fps: 0.2 s of 16-bit stereo samples");
}

/// The bundled preset at `path`, as the editor would hold it after its size was changed to 24×16.
fn edited_to_24_by_16(path: &str) -> shaderlab::job::Job {
    let mut preset = shaderlab::preset::load_preset(std::path::Path::new(path)).expect("loads");
    preset.size = (24, 16);
    shaderlab::job::Job { preset, base_dir: "presets".into() }
}
