//! Cubes: a cube image of six faces the test makes, and a Cubemap pass
//! drawing `mainCubemap` on six faces, each sampled by direction. The face
//! and texel a direction meets are worked out here from the OpenGL
//! specification's table of cube faces (4.6, table 8.19: major axis, sc,
//! tc), apart from shaderlab's own table.

use crate::common;

use std::path::Path;

/// The face a direction meets and where: OpenGL's table, written out here.
fn gl_face(d: [f64; 3]) -> (usize, f64, f64) {
    let [x, y, z] = d;
    let (face, sc, tc, ma) = if x.abs() >= y.abs() && x.abs() >= z.abs() {
        if x > 0.0 { (0, -z, -y, x) } else { (1, z, -y, x) }
    } else if y.abs() >= z.abs() {
        if y > 0.0 { (2, x, z, y) } else { (3, x, -z, y) }
    } else if z > 0.0 {
        (4, x, -y, z)
    } else {
        (5, -x, -y, z)
    };
    (face, (sc / ma.abs() + 1.0) / 2.0, (tc / ma.abs() + 1.0) / 2.0)
}

/// The direction of face `face`'s point (s, t): OpenGL's table run backwards.
fn gl_direction(face: usize, s: f64, t: f64) -> [f64; 3] {
    let (u, v) = (2.0 * s - 1.0, 2.0 * t - 1.0);
    match face {
        0 => [1.0, -v, -u],
        1 => [-1.0, -v, u],
        2 => [u, 1.0, v],
        3 => [u, -1.0, -v],
        4 => [u, -v, 1.0],
        _ => [-u, -v, -1.0],
    }
}

fn normalized(d: [f64; 3]) -> [f64; 3] {
    let length = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
    d.map(|c| c / length)
}

/// The directions the readers sample, one a pixel of a 16×16 picture: a
/// spiral over the sphere, away from face edges and texel boundaries where
/// the test's arithmetic and the GPU's might pick differently.
const DIRECTION: &str = "vec3 direction(vec2 p) {
    float i = floor(p.x) + 16.0 * floor(p.y);
    float z = 1.0 - (i + 0.5) / 128.0;
    float r = sqrt(max(0.0, 1.0 - z * z));
    float a = i * 2.399963;
    return vec3(r * cos(a), r * sin(a), z);
}
";

fn direction(i: u32) -> [f64; 3] {
    let i = f64::from(i);
    let z = 1.0 - (i + 0.5) / 128.0;
    let r = (1.0 - z * z).max(0.0).sqrt();
    let a = i * 2.399963;
    [r * a.cos(), r * a.sin(), z]
}

/// Whether (s, t) on a face of `size` texels lies well inside one texel
/// (and the face): where f32 and f64 pick the same texel.
fn clear_of_edges(s: f64, t: f64, size: f64) -> bool {
    [s, t].iter().all(|c| {
        let texel = c * size;
        (texel - texel.round()).abs() > 0.02
    })
}

/// The pixel (x, y), y down, of the 16×16 picture whose fragCoord is p:
/// index i = x + 16·(15 − y).
fn index_of(x: u32, y: u32) -> u32 {
    x + 16 * (15 - y)
}

const FACE: u32 = 4;

/// Face k's texel (x, y): its own colour, that no other texel has.
fn face_texel(face: usize, x: u32, y: u32) -> [u8; 4] {
    [(face * 40 + 5) as u8, (x * 60) as u8, (y * 60) as u8, 255]
}

/// Writes a PNG of `size` from row-major RGBA8 texels.
fn write_png(path: &Path, (width, height): (u32, u32), texels: &[[u8; 4]]) {
    let bytes: Vec<u8> = texels.iter().flatten().copied().collect();
    image::RgbaImage::from_raw(width, height, bytes).expect("sized").save(path).expect("writes");
}

/// Writes `dir/look.glsl`: an Image pass sampling its cube channel at the spiral's directions.
fn write_look(dir: &Path) {
    std::fs::write(
        dir.join("look.glsl"),
        format!("{DIRECTION}void mainImage(out vec4 c, in vec2 p) {{ c = texture(iChannel0, direction(p)); }}\n"),
    )
    .expect("writes");
}

/// A preset in `dir` whose Image pass samples cube image `faces` at the
/// spiral's directions, nearest.
fn cube_image_preset(dir: &Path, faces: &str) -> std::path::PathBuf {
    write_look(dir);
    let preset = dir.join("cube.ron");
    std::fs::write(
        &preset,
        format!(
            r#"Preset(version: 1, name: "c", size: (16, 16), passes: [
            (name: "sky", cube_image: "{faces}", as_stored: true),
            (name: "image", shadertoy: "look.glsl", inputs: ["sky"], channel_dimensions: [Cube], samplers: [(filter: Nearest)])],
          output: "image")"#
        ),
    )
    .expect("writes");
    preset
}

fn assert_reads_the_faces(picture: &shaderlab::gpu::TextureData) {
    let mut checked = 0;
    for y in 0..16 {
        for x in 0..16 {
            let (face, s, t) = gl_face(direction(index_of(x, y)));
            if !clear_of_edges(s, t, f64::from(FACE)) {
                continue;
            }
            let (tx, ty) = ((s * f64::from(FACE)) as u32, (t * f64::from(FACE)) as u32);
            let want = face_texel(face, tx, ty).map(|c| f64::from(c) / 255.0);
            let got = picture.texel(x, y);
            assert!(
                want.iter().zip(got).all(|(w, g)| (w - f64::from(g)).abs() < 1e-6),
                "pixel ({x}, {y}) meets face {face} texel ({tx}, {ty}): {got:?}, not {want:?}"
            );
            checked += 1;
        }
    }
    assert!(checked > 200, "only {checked} directions were clear of texel edges");
}

#[test]
fn six_face_files_and_a_cross_of_them_are_read_where_opengl_reads_a_cube() {
    let dir = tempfile::tempdir().expect("temp dir");
    let texels =
        |face: usize| -> Vec<[u8; 4]> { (0..FACE * FACE).map(|i| face_texel(face, i % FACE, i / FACE)).collect() };
    for face in 0..6 {
        let name = if face == 0 { "sky.png".to_string() } else { format!("sky_{face}.png") };
        write_png(&dir.path().join(name), (FACE, FACE), &texels(face));
    }
    assert_reads_the_faces(&common::render_exr(&cube_image_preset(dir.path(), "sky.png"), &[]));
    // The same faces in a cross: +Y above +Z; −X, +Z, +X, −Z across; −Y below.
    let cells = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];
    let mut cross = vec![[0u8; 4]; (16 * FACE * 3 * FACE) as usize];
    for (face, (column, row)) in cells.iter().enumerate() {
        for (i, texel) in texels(face).into_iter().enumerate() {
            let (x, y) = (column * FACE + i as u32 % FACE, row * FACE + i as u32 / FACE);
            cross[(y * 4 * FACE + x) as usize] = texel;
        }
    }
    let crossed = dir.path().join("crossed");
    std::fs::create_dir_all(&crossed).expect("makes");
    write_png(&crossed.join("cross.png"), (4 * FACE, 3 * FACE), &cross);
    assert_reads_the_faces(&common::render_exr(&cube_image_preset(&crossed, "cross.png"), &[]));
}

#[test]
fn a_face_of_another_size_is_refused_by_its_file() {
    let dir = tempfile::tempdir().expect("temp dir");
    for face in 0..6 {
        let name = if face == 0 { "sky.png".to_string() } else { format!("sky_{face}.png") };
        let size = if face == 3 { 5 } else { FACE };
        write_png(&dir.path().join(name), (size, size), &vec![[9, 9, 9, 255]; (size * size) as usize]);
    }
    let preset = cube_image_preset(dir.path(), "sky.png");
    for (command, output) in common::check_and_render(&preset, dir.path()) {
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{command} took it");
        assert!(stderr.contains("sky_3.png") && stderr.contains("5×5"), "{command}: {stderr}");
    }
}

/// A Cubemap pass of `FACE`-texel faces writing (rayDir, the count of
/// frames it has run: its own last frame's alpha + 1), and an Image pass
/// sampling it at the spiral's directions.
fn cubemap_preset(dir: &Path) -> std::path::PathBuf {
    std::fs::write(
        dir.join("cube_a.glsl"),
        "void mainCubemap(out vec4 c, in vec2 p, in vec3 o, in vec3 d) {
    c = vec4(d, texture(iChannel0, d).a + 1.0);
}
",
    )
    .expect("writes");
    write_look(dir);
    let preset = dir.join("cubemap.ron");
    std::fs::write(
        &preset,
        format!(
            r#"Preset(version: 1, name: "c", size: (16, 16), passes: [
            (name: "cube", cubemap: "cube_a.glsl", face_size: {FACE}, inputs: ["cube@prev"], channel_dimensions: [Cube],
             samplers: [(filter: Nearest)]),
            (name: "image", shadertoy: "look.glsl", inputs: ["cube"], channel_dimensions: [Cube], samplers: [(filter: Nearest)])],
          output: "image")"#
        ),
    )
    .expect("writes");
    preset
}

#[test]
fn a_cubemap_pass_draws_each_face_texel_at_the_direction_a_reader_finds_it_and_reads_its_last_frame() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = cubemap_preset(dir.path());
    // The cross, as the inspector shows it: each face texel holds the direction of its centre.
    let cross = common::render_exr(&preset, &["--pass", "cube", "--frames", "3"]);
    assert_eq!((cross.width, cross.height), (4 * FACE, 3 * FACE));
    let cells = [(2, 1), (0, 1), (1, 0), (1, 2), (1, 1), (3, 1)];
    for (face, (column, row)) in cells.iter().enumerate() {
        for y in 0..FACE {
            for x in 0..FACE {
                let centre = |c: u32| (f64::from(c) + 0.5) / f64::from(FACE);
                let want = normalized(gl_direction(face, centre(x), centre(y)));
                let got = cross.texel(column * FACE + x, row * FACE + y);
                assert!(
                    want.iter().zip(got).all(|(w, g)| (w - f64::from(g)).abs() < 1e-5),
                    "face {face} texel ({x}, {y}): {got:?}, not {want:?}"
                );
                assert_eq!(got[3], 3.0, "three frames, each its last one's count + 1");
            }
        }
    }
    // A reader finds there the direction of the texel centre its direction meets.
    let picture = common::render_exr(&preset, &[]);
    for y in 0..16 {
        for x in 0..16 {
            let (face, s, t) = gl_face(direction(index_of(x, y)));
            if !clear_of_edges(s, t, f64::from(FACE)) {
                continue;
            }
            let centre = |c: f64| ((c * f64::from(FACE)).floor() + 0.5) / f64::from(FACE);
            let want = normalized(gl_direction(face, centre(s), centre(t)));
            let got = picture.texel(x, y);
            assert!(
                want.iter().zip(got).all(|(w, g)| (w - f64::from(g)).abs() < 1e-5),
                "pixel ({x}, {y}): {got:?}, not {want:?}"
            );
        }
    }
}

#[test]
fn import_binds_a_cube_of_six_files_a_volume_and_a_cubemap_pass_and_black_for_what_is_not_there() {
    let dir = tempfile::tempdir().expect("temp dir");
    for face in 0..6 {
        let name = if face == 0 { "sky.png".to_string() } else { format!("sky_{face}.png") };
        write_png(&dir.path().join(name), (2, 2), &[[(face * 40 + 5) as u8, 100, 200, 255]; 4]);
    }
    std::fs::write(dir.path().join("noise.bin"), shaderlab::volume_file::volume_bytes([2, 1, 2], 1, &[10, 20, 30, 40]))
        .expect("writes");
    let nearest = serde_json::json!({"filter": "nearest", "wrap": "clamp", "vflip": "false"});
    let json = serde_json::json!({"Shader": {"info": {"name": "shapes"}, "renderpass": [
        {"type": "cubemap", "name": "Cube A", "inputs": [], "outputs": [{"id": "cubeA", "channel": 0}],
         "code": "void mainCubemap(out vec4 c, in vec2 p, in vec3 o, in vec3 d) { c = vec4(d, 1.0); }"},
        {"type": "image", "name": "Image", "outputs": [{"id": "image", "channel": 0}],
         "inputs": [
            {"channel": 0, "type": "cubemap", "id": "sky", "filepath": "/media/a/sky.png", "sampler": nearest},
            {"channel": 1, "type": "volume", "id": "noise", "filepath": "/media/a/noise.bin", "sampler": nearest},
            {"channel": 2, "type": "cubemap", "id": "cubeA", "filepath": "/media/previz/cubemap00.png", "sampler": nearest},
            {"channel": 3, "type": "volume", "id": "gone", "filepath": "/media/a/gone.bin", "sampler": nearest}],
         "code": "void mainImage(out vec4 c, in vec2 p) {
    if (p.x < 1.0) c = texture(iChannel0, vec3(0.0, 0.0, -1.0));
    else if (p.x < 2.0) c = texelFetch(iChannel1, ivec3(1, 0, 1), 0);
    else if (p.x < 3.0) c = texture(iChannel2, vec3(0.3, 1.0, 0.3));
    else c = texture(iChannel3, vec3(0.5)) + vec4(vec3(textureSize(iChannel3, 0)), 0.0);
}"}]}});
    let (warnings, folder, preset) = super::imported(dir.path(), &json);
    let kinds: Vec<(String, bool, bool, bool)> = preset
        .passes
        .iter()
        .map(|pass| (pass.name.clone(), pass.cube_image.is_some(), pass.volume.is_some(), pass.cubemap.is_some()))
        .collect();
    assert!(kinds.contains(&("cube_sky".into(), true, false, false)), "{kinds:?}");
    assert!(kinds.contains(&("volume_noise".into(), false, true, false)), "{kinds:?}");
    assert!(kinds.contains(&("cube_a".into(), false, false, true)), "{kinds:?}");
    assert!(warnings.contains("gone.bin are neither beside the JSON"), "{warnings}");
    assert!(!warnings.contains("sky") && !warnings.contains("noise"), "{warnings}");
    let file = folder.join("preset.ron");
    let text = std::fs::read_to_string(&file).expect("reads");
    std::fs::write(&file, text.replace("face_size: 1024", "face_size: 8")).expect("writes");
    let picture = common::render_exr(&file, &["--size", "4x1"]);
    // The Image pass's colour is the site's canvas colour, kept as 8-bit codes: within half of one.
    let close = |got: [f32; 4], want: [f64; 4], what: &str| {
        let [r, g, b, a] = got;
        let got = [r, g, b].map(shaderlab::srgb::linear_to_srgb).into_iter().chain([a]);
        let near = want.iter().zip(got).all(|(w, g)| (w - f64::from(g)).abs() < 0.5 / 255.0 + 1e-5);
        assert!(near, "{what}: {:?}, not {want:?}", [r, g, b, a]);
    };
    close(picture.texel(0, 0), [205.0 / 255.0, 100.0 / 255.0, 200.0 / 255.0, 1.0], "the cube's −Z face");
    close(picture.texel(1, 0), [40.0 / 255.0, 0.0, 0.0, 1.0], "the volume's texel (1, 0, 1)");
    // (0.3, 1, 0.3) meets +Y at s = t = 0.65: texel 5 of 8, whose centre looks along (0.375, 1, 0.375).
    let [x, y, z] = normalized([0.375, 1.0, 0.375]);
    close(picture.texel(2, 0), [x, y, z, 1.0], "the Cubemap pass's cube");
    close(picture.texel(3, 0), [1.0, 1.0, 1.0, 0.0], "the black volume, one texel of (0, 0, 0, 0)");
}

/// The book's picture: the Cubemap pass of `presets/sky.ron` in the
/// inspector, a cross of its six faces, beside the picture reading it.
#[test]
fn the_inspector_shows_a_cube_as_a_cross_of_its_faces() {
    use egui_kittest::kittest::Queryable;

    let mut harness = crate::editor::editor(Path::new("presets/sky.ron"));
    harness.get_by_role_and_label(egui::Role::Button, "sky").click();
    harness.run_steps(2);
    crate::editor::bring_inspector_to_front(&mut harness);
    harness.run_steps(3);
    let (width, height) = {
        let data = harness.state_mut().workbench.texture_data("sky").expect("the cube's cross");
        (data.width, data.height)
    };
    assert_eq!((width, height), (4 * 128, 3 * 128));
    // +Y's cell (column 1, row 0) holds sky; the corner cell (0, 0) no face.
    let zenith = harness.state_mut().workbench.texel("sky", 192, 64).expect("a texel");
    assert!(zenith[2] > zenith[0] && zenith[3] == 1.0, "{zenith:?}");
    assert_eq!(harness.state_mut().workbench.texel("sky", 10, 10), Some([0.0; 4]));
    crate::editor::snapshot_without_timings(&mut harness, "inspector_cube_cross");
}

#[test]
fn the_debugger_samples_a_cube_at_the_face_and_texel_the_gpu_does() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = cubemap_preset(dir.path());
    let preset = preset.to_str().expect("a path");
    let mut debugged = 0;
    for y in 0..16 {
        for x in 0..16 {
            let (face, s, t) = gl_face(direction(index_of(x, y)));
            if !clear_of_edges(s, t, f64::from(FACE)) || (x + y) % 5 != 0 {
                continue;
            }
            let pixel = format!("{x},{y}");
            // The Image pass reads the cube this frame drew: the texel of face `face` its direction meets.
            let report = common::debug_report(&[preset, "--pass", "image", "--pixel", &pixel], 1e-6);
            assert!(report["first_fault"].is_null(), "pixel {pixel} (face {face}): {report}");
            debugged += 1;
        }
    }
    assert!(debugged > 20, "only {debugged} pixels debugged");
}
