//! Shadertoy's convention: a pass `shadertoy: "x.glsl"` defining
//! `mainImage` reads the site's uniforms with the site's values, its buffers
//! feed each other in the site's order, `import` turns the site's JSON into a
//! preset folder and refuses a hostile one case by case, the debugger's trace
//! is on the author's lines (Common code's in its own file), and a broken
//! shader is an error at its line.

pub mod channels;
pub mod corpus;
pub mod degraded;
pub mod editor;
pub mod mutants;
pub mod rewrites;

use crate::common;

use std::path::Path;

/// Every uniform of the site, each in a band of the picture (red), with a
/// channel read in green: band k of 8 across.
const UNIFORMS: &str = "// Every uniform, a band each.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    int band = int(fragCoord.x / (iResolution.x / 8.0));
    float value = 0.0;
    if (band == 0) value = iTime;
    if (band == 1) value = iTimeDelta * 60.0;
    if (band == 2) value = iFrameRate / 60.0;
    if (band == 3) value = float(iFrame);
    if (band == 4) value = iDate.x - 2000.0 + iDate.y + iDate.z / 100.0 + iDate.w / 86400.0;
    if (band == 5) value = iSampleRate / 44100.0 + float(HW_PERFORMANCE);
    if (band == 6) value = iChannelResolution[0].x / iResolution.x + iChannelResolution[0].z;
    if (band == 7) value = iChannelTime[0] + iMouse.x + iMouse.w + iResolution.z;
    vec2 uv = fragCoord / iResolution.xy;
    fragColor = vec4(value, texture(iChannel0, uv).g, uv.y, 1.0);
}
";

/// A gradient channel: green rises towards the top of the picture (y up).
const GRADIENT: &str = r#"void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(0.0, fragCoord.y / iResolution.y, 0.0, 1.0);
}
"#;

fn write(dir: &Path, name: &str, text: &str) {
    std::fs::write(dir.join(name), text).expect("writes");
}

#[test]
fn every_uniform_has_the_sites_value_and_the_pass_equals_its_exact_evaluation() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "uniforms.glsl", UNIFORMS);
    write(dir.path(), "gradient.glsl", GRADIENT);
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "u", size: (64, 32), passes: [
            (name: "gradient", shadertoy: "gradient.glsl"),
            (name: "image", shadertoy: "uniforms.glsl", inputs: ["gradient"])], output: "image")"#,
    )
    .expect("writes");
    let clock = ["--frames", "3", "--time", "1.0", "--date", "2025-03-04T06:00:00"];
    let image = common::render_exr(&preset, &clock);
    let band = |k: u32| image.texel(8 * k + 4, 16)[0];
    // iChannelTime is a media channel's playback time on the site, 0 for a buffer (band 7).
    let expected = [1.0, 1.0, 1.0, 2.0, 25.0 + 2.0 + 0.04 + 0.25, 2.0, 2.0, 0.0 + 1.0];
    for (k, want) in expected.iter().enumerate() {
        assert!((band(k as u32) - want).abs() < 1e-3, "band {k}: {} against {want}", band(k as u32));
    }
    // fragCoord is bottom-left, and a channel read comes back upright.
    let (top, bottom) = (image.texel(4, 0), image.texel(4, 31));
    assert!(top[2] > 0.95 && bottom[2] < 0.05, "uv.y rises upwards: top {top:?}, bottom {bottom:?}");
    assert!((top[1] - top[2]).abs() < 1e-3 && (bottom[1] - bottom[2]).abs() < 1e-3, "the channel is upright");

    let figures = common::reference_report(&preset, "image", &clock);
    assert!(figures["max_abs"].as_f64().is_some_and(|e| e < 1e-5), "the rgba32float buffer against f64: {figures}");
}

const BUFFER_A: &str = "// Itself from the last frame, plus the texel's height (y up).
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(texelFetch(iChannel0, ivec2(fragCoord), 0).r + fragCoord.y, 0.0, 0.0, 1.0);
}
";
const BUFFER_B: &str = "// This frame's A, sampled, plus itself from the last frame.
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    fragColor = vec4(texture(iChannel0, uv).r + texture(iChannel1, uv).r, 0.0, 0.0, 1.0);
}
";
const IMAGE: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(texelFetch(iChannel0, ivec2(fragCoord), 0).r, texelFetch(iChannel1, ivec2(fragCoord), 0).r, 0.0, 1.0);
}
";

#[test]
fn buffers_feed_each_other_in_the_sites_order() {
    let dir = tempfile::tempdir().expect("temp dir");
    for (name, text) in [("a.glsl", BUFFER_A), ("b.glsl", BUFFER_B), ("image.glsl", IMAGE)] {
        write(dir.path(), name, text);
    }
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "f", size: (8, 6), passes: [
            (name: "buffer_a", shadertoy: "a.glsl", inputs: ["buffer_a@prev"]),
            (name: "buffer_b", shadertoy: "b.glsl", inputs: ["buffer_a", "buffer_b@prev"]),
            (name: "image", shadertoy: "image.glsl", inputs: ["buffer_a", "buffer_b"])], output: "image")"#,
    )
    .expect("writes");
    let frames = 5;
    let image = common::render_exr(&preset, &["--frames", &frames.to_string()]);
    for row in 0..6 {
        // After n frames A = n·y, and B, which reads this frame's A, is Σ k·y for k = 1 … n.
        let y = 6.0 - row as f32 - 0.5;
        let (a, b) = (frames as f32 * y, (1..=frames).map(|k| k as f32 * y).sum::<f32>());
        let texel = image.texel(3, row);
        // B samples A filtered at texel centres: exact but for rounding.
        assert!(texel[0] == a && (texel[1] - b).abs() <= 1e-5 * b, "row {row} (y = {y}): {texel:?} against {a}, {b}");
    }
}

/// Common code that renames `texture` as a macro (a style of the site:
/// `#define texture(s, u) textureLod(s, u, 0.)`), and a macro that reads
/// through it.
const RENAMING_COMMON: &str =
    "#define texture(s, u) textureLod(s, u, 0.)\n#define A(U) texture(iChannel0, (U) / iResolution.xy)\n";
const READ_THROUGH_MACROS: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(A(fragCoord).g, texture(iChannel0, fragCoord / iResolution.xy).g, fragCoord.y / iResolution.y, 1.0);
}
";

/// A read through a macro named `texture` (defined in Common) comes back
/// upright: the macro's body is turned over, its uses not again (Sunset
/// Drive's font came out upside down and from the wrong row of glyphs).
#[test]
fn a_read_through_a_texture_macro_of_the_common_code_is_upright() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "common.glsl", RENAMING_COMMON);
    write(dir.path(), "image.glsl", READ_THROUGH_MACROS);
    write(dir.path(), "gradient.glsl", GRADIENT);
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "m", size: (8, 16), common: "common.glsl", passes: [
            (name: "gradient", shadertoy: "gradient.glsl"),
            (name: "image", shadertoy: "image.glsl", inputs: ["gradient"])], output: "image")"#,
    )
    .expect("writes");
    let image = common::render_exr(&preset, &[]);
    for row in [0, 7, 15] {
        let [through_both, through_one, height, _] = image.texel(3, row);
        assert!(height > 0.0 && (through_both - height).abs() < 1e-5, "row {row}: {through_both} against {height}");
        assert!((through_one - height).abs() < 1e-5, "row {row}: {through_one} against {height}");
    }
}

/// A buffer that draws its bottom row on the first frame only and discards
/// every other fragment, and an Image pass showing it.
const DRAWN_ONCE: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    if (iFrame > 0 || fragCoord.y > 1.0) discard;
    fragColor = vec4(fragCoord.x, 1.0, 0.0, 1.0);
}
";
const SHOWN: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = texelFetch(iChannel0, ivec2(fragCoord), 0);
}
";

/// A discarded fragment leaves its texel as the last frame did, as on the
/// site, whose buffers are never cleared: shaders keep their state texels
/// and textures drawn once that way (Voxel Game's block textures went black
/// after frame 10), where a filter of our own starts from transparent black.
#[test]
fn a_shadertoy_buffer_keeps_what_a_discarded_fragment_leaves() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "once.glsl", DRAWN_ONCE);
    write(dir.path(), "shown.glsl", SHOWN);
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "d", size: (8, 4), passes: [
            (name: "buffer_a", shadertoy: "once.glsl", format: Rgba32Float),
            (name: "image", shadertoy: "shown.glsl", inputs: ["buffer_a"], format: Rgba32Float)], output: "image")"#,
    )
    .expect("writes");
    for frames in ["1", "4"] {
        let image = common::render_exr(&preset, &["--frames", frames]);
        for x in 0..8 {
            assert_eq!(image.texel(x, 3), [x as f32 + 0.5, 1.0, 0.0, 1.0], "after {frames} frames, the bottom row");
            assert_eq!(image.texel(x, 0), [0.0; 4], "after {frames} frames, a row never drawn");
        }
    }
}

/// A game's clock: the time summed from iTimeDelta frame by frame, and the
/// frames whose step was exactly a sixtieth counted.
const CLOCK: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec4 last = iFrame == 0 ? vec4(0.0) : texelFetch(iChannel0, ivec2(fragCoord), 0);
    fragColor = vec4(last.r + iTimeDelta, last.g + (iTimeDelta == 1.0 / 60.0 ? 1.0 : 0.0), 0.0, 1.0);
}
";

/// Frames at the command line's pace carry iTimeDelta = 1/60 exactly, as the
/// site's frames at 60 Hz do — not the difference of two rounded times, which
/// wanders by an ulp: a game summing it (Sunset Drive's cars) ran a cell
/// ahead of OpenGL's after a second.
#[test]
fn a_game_clock_summing_i_time_delta_keeps_the_pace_of_sixtieths() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "clock.glsl", CLOCK);
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "c", size: (4, 4), passes: [
            (name: "clock", shadertoy: "clock.glsl", inputs: ["clock@prev"], format: Rgba32Float)], output: "clock")"#,
    )
    .expect("writes");
    let image = common::render_exr(&preset, &["--frames", "61", "--time", "1.0"]);
    let sixtieths = (0..60).fold(0.0f32, |sum, _| sum + 1.0 / 60.0);
    let texel = image.texel(1, 1);
    assert_eq!(texel[1], 60.0, "frames 1 to 60 each a sixtieth exactly: {texel:?}");
    assert_eq!(texel[0], sixtieths, "the clock is sixty sixtieths summed in f32: {texel:?}");
}

/// The site's JSON for a shader with Common code, two buffers and an Image
/// pass, the buffers listed after the image as the site's export lists them.
const SITE_JSON: &str = r#"{"Shader": {"ver": "0.1", "info": {"name": "Two buffers", "username": "shaderlab"},
  "renderpass": [
    {"type": "image", "name": "Image", "code": "void mainImage(out vec4 c, in vec2 p) { c = vec4(texelFetch(iChannel0, ivec2(p), 0).r, texelFetch(iChannel1, ivec2(p), 0).r, 0.0, 8.0) / 8.0; }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": "257", "sampler": {"filter": "mipmap", "wrap": "clamp", "vflip": "true"}},
                {"channel": 1, "ctype": "buffer", "id": "258", "sampler": {"filter": "nearest", "wrap": "clamp", "vflip": "true"}}],
     "outputs": [{"id": "37", "channel": 0}]},
    {"type": "buffer", "name": "Buffer B", "code": "void mainImage(out vec4 c, in vec2 p) { c = vec4(texelFetch(iChannel0, ivec2(p), 0).r + texelFetch(iChannel1, ivec2(p), 0).r, 0.0, 0.0, 1.0); }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": "257"}, {"channel": 1, "ctype": "buffer", "id": "258"}],
     "outputs": [{"id": "258", "channel": 0}]},
    {"type": "common", "name": "Common", "code": "float step_of(float x) {\n    return x + 1.0;\n}\n", "inputs": [], "outputs": []},
    {"type": "buffer", "name": "Buffer A", "code": "void mainImage(out vec4 c, in vec2 p) { c = vec4(step_of(texelFetch(iChannel0, ivec2(p), 0).r), 0.0, 0.0, 1.0); }",
     "inputs": [{"channel": 0, "ctype": "buffer", "id": "257"}],
     "outputs": [{"id": "257", "channel": 0}]}
  ]}}"#;

#[test]
fn an_import_of_the_sites_json_renders_in_the_sites_order() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "shader.json", SITE_JSON);
    let folder = dir.path().join("imported");
    let output = common::import(&dir.path().join("shader.json"), &folder);
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    assert!(String::from_utf8_lossy(&output.stderr).contains("filter mipmap"), "the sampler it cannot keep is named");
    let preset = std::fs::read_to_string(folder.join("preset.ron")).expect("a preset");
    assert!(preset.contains("filter: Nearest"), "the sampler it keeps is written: {preset}");
    assert!(preset.contains(r#"common: "common.glsl""#), "{preset}");
    // Buffer A reads itself from the last frame; B reads A from this frame and itself from the last.
    assert!(preset.contains(r#""buffer_a@prev""#) && preset.contains(r#""buffer_b@prev""#), "{preset}");
    let image = common::render_exr(&folder.join("preset.ron"), &["--frames", "3", "--size", "4x4"]);
    // A counts frames: 1, 2, 3; B sums this frame's A onto itself: 1, 3, 6 —
    // over 8, the Image pass's canvas colour, kept as the canvas's 8-bit codes.
    let codes = image.texel(1, 1).map(|c| (shaderlab::srgb::linear_to_srgb(c) * 255.0).round());
    assert_eq!(codes[..2], [(3.0f32 / 8.0 * 255.0).round(), (6.0f32 / 8.0 * 255.0).round()], "{codes:?}");
}

#[test]
fn a_hostile_json_is_refused_case_by_case_with_nothing_written() {
    let corpus = common::project("tests/shadertoy_hostile");
    let mut files: Vec<_> = std::fs::read_dir(&corpus).expect("the corpus").map(|e| e.expect("entry").path()).collect();
    files.sort();
    let dir = tempfile::tempdir().expect("temp dir");
    // Two made here: code of megabytes, and bytes that are not UTF-8.
    let long =
        SITE_JSON.replace("float step_of(float x)", &format!("// {}\\nfloat step_of(float x)", "x".repeat(600 * 1024)));
    write(dir.path(), "code_too_long.json", &long.replace(r#"{"Shader""#, r#"{"expect": "more than the", "Shader""#));
    std::fs::write(dir.path().join("not_utf8.json"), b"{\"expect\": \"not UTF-8\", \"x\": \"\xff\xfe\"}")
        .expect("writes");
    files.extend([dir.path().join("code_too_long.json"), dir.path().join("not_utf8.json")]);
    assert!(files.len() >= 12, "{} hostile files", files.len());
    let out = tempfile::tempdir().expect("temp dir");
    for file in files {
        let bytes = std::fs::read(&file).expect("reads");
        let text = String::from_utf8_lossy(&bytes);
        let expect =
            text.split("\"expect\": \"").nth(1).and_then(|rest| rest.split('"').next()).expect("an expect field");
        let target = out.path().join("imported");
        let output = common::import(&file, &target);
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{} was imported", file.display());
        assert!(stderr.starts_with("error: ") && stderr.contains(expect), "{}: {stderr}", file.display());
        assert!(
            std::fs::read_dir(out.path()).expect("lists").next().is_none(),
            "{}: something was written",
            file.display()
        );
    }
}

#[test]
fn a_shadertoy_pass_is_debugged_at_the_authors_lines_with_its_first_fault() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "common.glsl", "// Shared.\nfloat shade(float x)\n{\n    return sqrt(x - 0.5);\n}\n");
    write(
        dir.path(),
        "image.glsl",
        r#"void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    float x = fragCoord.x / iResolution.x;
    fragColor = vec4(shade(x), x, 0.0, 1.0);
}
"#,
    );
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "d", size: (16, 8), common: "common.glsl", passes: [(name: "image", shadertoy: "image.glsl")], output: "image")"#,
    )
    .expect("writes");
    let output = common::binary()
        .arg("debug")
        .arg(&preset)
        .args(["--pass", "image", "--pixel", "2,3", "--json"])
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    let report: serde_json::Value = serde_json::from_slice(&output.stdout).expect("JSON");
    let trace = report["trace"].as_array().expect("a trace");
    let at = |name: &str| {
        trace.iter().find(|step| step["name"] == name).map(|step| (step["file"].clone(), step["line"].clone()))
    };
    let (file, line) = at("x").expect("x is traced");
    assert!(file.as_str().is_some_and(|f| f.ends_with("image.glsl")) && line == 3, "{report}");
    let fault = &report["first_fault"];
    assert_eq!(fault["line"], 4, "sqrt of a negative in common.glsl's line 4: {report}");
    assert!(trace.iter().any(|step| step["file"].as_str().is_some_and(|f| f.ends_with("common.glsl"))), "{report}");
}

/// No Shadertoy input panicking naga 30's GLSL frontend is known (see the
/// issue's notes): a broken one is an error at the author's line, in
/// `check` and `render` alike, and the pass's file is named.
#[test]
fn a_broken_shadertoy_shader_is_an_error_at_the_authors_line() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(
        dir.path(),
        "broken.glsl",
        r#"// The mix has a void argument.
void nothing() {}
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    fragColor = vec4(mix(vec3(uv, 0.0), nothing(), 0.5), 1.0);
}
"#,
    );
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "p", passes: [(name: "image", shadertoy: "broken.glsl")], output: "image")"#,
    )
    .expect("writes");
    for (command, output) in common::check_and_render(&preset, dir.path()) {
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success() && stderr.contains("broken.glsl:6:"), "{command}: {stderr}");
        assert!(!stderr.contains("panicked"), "{command}: {stderr}");
    }
}

/// A channel read past its edge: repeated where its sampler says so.
const REPEATED: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec2 uv = fragCoord / iResolution.xy;
    fragColor = vec4(texture(iChannel0, uv + vec2(1.0, 0.0)).g, texture(iChannel0, uv).g, texture(iChannel1, uv + vec2(0.0, 0.5)).g, 1.0);
}
";

#[test]
fn a_channels_sampler_repeats_where_it_says_so_on_the_gpu_and_in_the_reference() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "gradient.glsl", GRADIENT);
    write(dir.path(), "repeated.glsl", REPEATED);
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "r", size: (16, 16), passes: [
            (name: "gradient", shadertoy: "gradient.glsl"),
            (name: "image", shadertoy: "repeated.glsl", inputs: ["gradient", "gradient"],
             samplers: [(wrap: Repeat), (filter: Nearest, wrap: Clamp)])], output: "image")"#,
    )
    .expect("writes");
    let image = common::render_exr(&preset, &[]);
    for y in 0..16 {
        let texel = image.texel(8, y);
        assert!((texel[0] - texel[1]).abs() < 1e-5, "u + 1 repeats to u at row {y}: {texel:?}");
    }
    // Clamped, half a picture up reads the top row for the upper half.
    assert!((image.texel(8, 2)[2] - 31.0 / 32.0).abs() < 1e-5, "{:?}", image.texel(8, 2));
    let figures = common::reference_report(&preset, "image", &[]);
    assert!(figures["max_abs"].as_f64().is_some_and(|e| e < 1e-5), "the reference repeats and clamps too: {figures}");
}

/// A texture channel's size and a texel's stored value (its red, 8-bit).
const STORED: &str = "void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    fragColor = vec4(texelFetch(iChannel0, ivec2(0, 1), 0).r, iChannelResolution[0].xy, 1.0);
}
";

#[test]
fn a_texture_channel_reads_the_files_own_size_and_stored_values_as_on_the_site() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "stored.glsl", STORED);
    // 3×2: the top-left texel's red 255, the bottom-left's 128.
    let mut png = image::RgbaImage::from_pixel(3, 2, image::Rgba([0, 0, 0, 255]));
    png.put_pixel(0, 1, image::Rgba([128, 0, 0, 255]));
    png.put_pixel(0, 0, image::Rgba([255, 0, 0, 255]));
    png.save(dir.path().join("t.png")).expect("writes");
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "s", size: (8, 8), passes: [
            (name: "t", image: "t.png", as_stored: true),
            (name: "image", shadertoy: "stored.glsl", inputs: ["t"])], output: "image")"#,
    )
    .expect("writes");
    let texel = common::render_exr(&preset, &[]).texel(4, 4);
    assert!((texel[0] - 255.0 / 255.0).abs() < 1e-6, "texelFetch (0, 1) is the top row, y up: {texel:?}");
    assert_eq!((texel[1], texel[2]), (3.0, 2.0), "iChannelResolution is the file's size");
    let fetch_bottom = STORED.replace("ivec2(0, 1)", "ivec2(0, 0)");
    write(dir.path(), "stored.glsl", &fetch_bottom);
    let texel = common::render_exr(&preset, &[]).texel(4, 4);
    assert!((texel[0] - 128.0 / 255.0).abs() < 1e-6, "the stored code over 255, not decoded from sRGB: {texel:?}");
}

/// Parts of variables passed to `inout` parameters: an array's element (by a
/// constant and a loop index), a vector's component, a struct's member.
/// naga's SPIR-V writer panicked on the first (`naga-spv-inout-array-element`
/// in the shared notes); shaderlab copies them in and out, as GLSL means.
const INOUT_PARTS: &str = "struct Body { vec3 at; float mass; };
void grow(inout vec3 v, mat4 m) { v = (m * vec4(v, 1.0)).xyz; }
void twice(inout float x) { x *= 2.0; }
void mainImage(out vec4 fragColor, in vec2 fragCoord)
{
    vec3 vert[4];
    for (int i = 0; i < 4; i++) vert[i] = vec3(float(i) * 0.1);
    mat4 m = mat4(1.0);
    m[3] = vec4(0.05, 0.1, 0.2, 1.0);
    for (int i = 0; i < 4; i++) grow(vert[i], m);
    grow(vert[0], m);
    Body body = Body(vec3(0.0), 0.125);
    twice(body.mass);
    vec4 c = vec4(vert[2], 0.5);
    twice(c.w);
    twice(c[0]);
    fragColor = c + vec4(vert[0].x - 0.1, 0.0, body.mass - 0.25, 0.0);
}
";

#[test]
fn parts_of_variables_passed_inout_render_as_glsl_copies_them() {
    let dir = tempfile::tempdir().expect("temp dir");
    write(dir.path(), "inout.glsl", INOUT_PARTS);
    let preset = dir.path().join("p.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "inout", size: (8, 8), passes: [(name: "image", shadertoy: "inout.glsl")], output: "image")"#,
    )
    .expect("writes");
    let image = common::render_exr(&preset, &[]);
    let texel = image.texel(3, 3);
    for (got, want) in texel.iter().zip([0.5, 0.3, 0.4, 1.0]) {
        assert!((got - want).abs() < 1e-6, "{texel:?}");
    }
    let figures = common::reference_report(&preset, "image", &[]);
    assert!(figures["max_abs"].as_f64().is_some_and(|e| e < 1e-6), "against f64: {figures}");
}
