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
