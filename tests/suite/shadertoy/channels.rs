//! A Shadertoy pass's channels and colour as the site has them: the mipmap
//! filter reads an image's smaller levels where the picture shrinks it (and
//! linear beside it still reads level 0), `vflip: false` reads the file's
//! first row at the bottom, `import` keeps both, the debugger refuses the
//! level the GPU picks rather than guess it, and an Image pass's colour is
//! the site's sRGB-encoded canvas colour.

use crate::common;

use std::path::Path;

/// The same image through two channels, red through iChannel0, green through iChannel1.
const TWO_READS: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    fragColor = vec4(texture(iChannel0, uv).r, texture(iChannel1, uv).r, 0.0, 1.0);
}
";

/// 64×64, one lit texel (code 255) at every (8i, 8j), black elsewhere.
fn sparse_dots(path: &Path) {
    let png = image::RgbaImage::from_fn(64, 64, |x, y| {
        let lit = x % 8 == 0 && y % 8 == 0;
        image::Rgba([if lit { 255 } else { 0 }, 0, 0, 255])
    });
    png.save(path).expect("writes");
}

#[test]
fn the_mipmap_filter_reads_the_mean_where_the_picture_shrinks_the_image_and_linear_reads_level_0() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("two.glsl"), TWO_READS).expect("writes");
    sparse_dots(&dir.path().join("dots.png"));
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "m", size: (8, 8), passes: [
            (name: "dots", image: "dots.png", as_stored: true),
            (name: "image", shadertoy: "two.glsl", inputs: ["dots", "dots"],
             samplers: [(filter: Mipmap), (filter: Linear)])], output: "image")"#,
    )
    .expect("writes");
    let picture = common::render_exr(&preset, &[]);
    // Each pixel spans 8×8 texels: level 3, each texel the mean of a block
    // holding one lit texel, 1/64 (level 2 sampled there gives the same).
    for y in 0..8 {
        for x in 0..8 {
            let [mipmap, linear, ..] = picture.texel(x, y);
            assert!((mipmap - 1.0 / 64.0).abs() < 1e-3, "({x}, {y}): mipmap read {mipmap}, the mean is {}", 1.0 / 64.0);
            // Pixel centres fall between texels 8i + 3 and 8i + 4, both dark.
            assert!(linear.abs() < 1e-6, "({x}, {y}): linear reads level 0 alone, got {linear}");
        }
    }
}

const FETCH_ORIGIN: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(texelFetch(iChannel0, ivec2(0, 0), 0).r, 0.0, 0.0, 1.0);
}
";

#[test]
fn an_upside_down_image_puts_the_files_first_row_at_the_bottom_as_vflip_false_does() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("fetch.glsl"), FETCH_ORIGIN).expect("writes");
    // 1×2: the file's first (top) row lit.
    let mut png = image::RgbaImage::from_pixel(1, 2, image::Rgba([0, 0, 0, 255]));
    png.put_pixel(0, 0, image::Rgba([255, 0, 0, 255]));
    png.save(dir.path().join("t.png")).expect("writes");
    let preset = |upside_down: bool| {
        let path = dir.path().join(format!("p{upside_down}.ron"));
        std::fs::write(
            &path,
            format!(
                r#"Preset(version: 1, name: "v", size: (4, 4), passes: [
                (name: "t", image: "t.png", as_stored: true, upside_down: {upside_down}),
                (name: "image", shadertoy: "fetch.glsl", inputs: ["t"])], output: "image")"#
            ),
        )
        .expect("writes");
        common::render_exr(&path, &[]).texel(1, 1)[0]
    };
    assert_eq!(preset(false), 0.0, "upright (the site's vflip: true), texel (0, 0) y-up is the file's last row");
    assert_eq!(preset(true), 1.0, "upside down, texel (0, 0) is the file's first row");
}

#[test]
fn import_keeps_a_texture_channels_mipmap_filter_and_vflip_and_the_debugger_names_what_it_cannot_replay() {
    let dir = tempfile::tempdir().expect("temp dir");
    sparse_dots(&dir.path().join("dots.png"));
    let code = TWO_READS.replace('\n', "\\n");
    let json = format!(
        r#"{{"Shader": {{"info": {{"name": "Samplers"}}, "renderpass": [{{"type": "image", "name": "Image",
        "code": "{code}",
        "inputs": [{{"channel": 0, "ctype": "texture", "src": "/media/a/dots.png", "sampler": {{"filter": "mipmap", "wrap": "repeat", "vflip": "false"}}}},
                   {{"channel": 1, "ctype": "texture", "src": "/media/a/dots.png", "sampler": {{"filter": "linear", "wrap": "clamp", "vflip": "true"}}}}],
        "outputs": [{{"id": "37", "channel": 0}}]}}]}}}}"#
    );
    std::fs::write(dir.path().join("shader.json"), json).expect("writes");
    let folder = dir.path().join("imported");
    let output = common::import(&dir.path().join("shader.json"), &folder);
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert!(output.status.success(), "{stderr}");
    assert!(!stderr.contains("not kept"), "nothing of a texture's sampler is lost: {stderr}");
    let preset = std::fs::read_to_string(folder.join("preset.ron")).expect("a preset");
    for wanted in [
        "filter: Mipmap",
        "wrap: Repeat",
        "upside_down: true",
        "texture_dots_upside_down",
        "\"texture_dots\"",
        "srgb_colour: true",
    ] {
        assert!(preset.contains(wanted), "{wanted} in {preset}");
    }
    let picture = common::render_exr(&folder.join("preset.ron"), &["--size", "8x8"]);
    assert!(picture.texels.iter().all(|texel| texel[0] > 0.0 && texel[0] < 0.05), "the mipmap channel reads means");
    let debug = common::binary()
        .arg("debug")
        .arg(folder.join("preset.ron"))
        .args(["--pass", "image", "--pixel", "3,3"])
        .output()
        .expect("runs");
    let text = format!("{}{}", String::from_utf8_lossy(&debug.stdout), String::from_utf8_lossy(&debug.stderr));
    assert!(text.contains("mipmapped texture") && text.contains("image.glsl:4:"), "{text}");
}

const CANVAS_COLOUR: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(0.5, 0.2, 1.5, 1.0);
}
";

#[test]
fn an_image_pass_with_the_sites_canvas_colour_writes_the_same_bytes_to_a_png_as_the_site_shows() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("canvas.glsl"), CANVAS_COLOUR).expect("writes");
    let render_png = |srgb_colour: bool| {
        let preset = dir.path().join(format!("p{srgb_colour}.ron"));
        std::fs::write(
            &preset,
            format!(
                r#"Preset(version: 1, name: "c", size: (4, 4), passes: [
                (name: "image", shadertoy: "canvas.glsl", srgb_colour: {srgb_colour})], output: "image")"#
            ),
        )
        .expect("writes");
        let png = preset.with_extension("png");
        let output = common::binary().arg("render").arg(&preset).arg("-o").arg(&png).output().expect("runs");
        assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
        let image = image::open(&png).expect("a PNG").to_rgba8();
        (preset, image.get_pixel(1, 1).0)
    };
    let (preset, bytes) = render_png(true);
    // 0.5 and 0.2 of 255, rounded; 1.5 clamped, as the site's 8-bit canvas holds them.
    assert_eq!(bytes, [128, 51, 255, 255], "the canvas colour's own bytes");
    // Readers, an EXR among them, see those codes decoded, as a sampler decodes them.
    let linear = common::render_exr(&preset, &[]).texel(1, 1);
    let decoded = |code: f32| ((code / 255.0 + 0.055) / 1.055).powf(2.4);
    for (stored, code) in linear.iter().zip([128.0f32, 51.0, 255.0]) {
        assert!((stored - decoded(code)).abs() < 1e-6, "stored decoded: {linear:?}");
    }
    // The f64 reference is the colour as the canvas stores it.
    let figures = common::reference_report(&preset, "image", &[]);
    assert!(figures["max_abs"].as_f64().is_some_and(|e| e < 1e-5), "{figures}");
    let (_, linear_bytes) = render_png(false);
    assert_eq!(linear_bytes[0], 188, "without it 0.5 is a linear value, encoded for the PNG: {linear_bytes:?}");
}

const A_QUARTER_AND_A_FIFTH: &str = "@fragment
fn fs_main(@location(0) uv: vec2<f32>) -> @location(0) vec4<f32> {
    return vec4<f32>(0.25, 0.2, 0.0, 1.0);
}
";

#[test]
fn an_srgb_texture_encodes_what_a_pass_writes_unless_the_pass_writes_canvas_colour() {
    let dir = tempfile::tempdir().expect("temp dir");
    std::fs::write(dir.path().join("quarter.wgsl"), A_QUARTER_AND_A_FIFTH).expect("writes");
    let render = |options: &str| {
        let preset = dir.path().join(format!("p{}.ron", options.len()));
        let text = format!(
            r#"Preset(version: 1, name: "c", size: (4, 4), passes: [
            (name: "quarter", filter: "quarter.wgsl", {options})], output: "quarter")"#
        );
        std::fs::write(&preset, text).expect("writes");
        common::render_exr(&preset, &[]).texel(1, 1)
    };
    let decoded = |code: f32| ((code / 255.0 + 0.055) / 1.055).powf(2.4);
    // Linear values, encoded by the GPU to the nearest code: 0.25 is 137 (136.96), 0.2 is 124 (123.60).
    let linear = render("format: Rgba8UnormSrgb");
    for (read, code) in linear.iter().zip([137.0, 124.0]) {
        assert!((read - decoded(code)).abs() < 1e-6, "{linear:?}");
    }
    // Canvas colour, kept as written: 0.25 is code 64 (63.75), 0.2 code 51, read decoded.
    let canvas = render("srgb_colour: true");
    for (read, code) in canvas.iter().zip([64.0, 51.0]) {
        assert!((read - decoded(code)).abs() < 1e-6, "{canvas:?}");
    }
}
