//! Volumes: the site's `.bin` files as 3D textures. A volume the test
//! makes, read texel by texel and between texels, against the values the
//! test computes from its own bytes (trilinear mixing done here, in f64);
//! a file whose header disagrees with its length refused by name.

use crate::common;

use std::path::Path;

const SIZE: [u32; 3] = [5, 4, 3];

/// The test's volume: three byte channels of a small generator's numbers.
fn bytes() -> Vec<u8> {
    let mut state = 0x2545_f491_u32;
    (0..SIZE.iter().product::<u32>() * 3)
        .map(|_| {
            state = state.wrapping_mul(1_664_525).wrapping_add(1_013_904_223);
            (state >> 24) as u8
        })
        .collect()
}

/// The RGBA the site reads at texel `at`: the three channels over 255, alpha 1.
fn texel(bytes: &[u8], [x, y, z]: [u32; 3]) -> [f64; 4] {
    let at = (((z * SIZE[1] + y) * SIZE[0] + x) * 3) as usize;
    [f64::from(bytes[at]) / 255.0, f64::from(bytes[at + 1]) / 255.0, f64::from(bytes[at + 2]) / 255.0, 1.0]
}

/// A preset whose Image pass shows every texel of the volume (a row of
/// slices: x across, y and z down, texelFetch) in its first 12 rows, and
/// below them the trilinear mix at a point between texels, wrapping in z.
fn volume_preset(dir: &Path, file: &[u8]) -> std::path::PathBuf {
    std::fs::write(dir.join("noise.bin"), file).expect("writes");
    std::fs::write(
        dir.join("show.glsl"),
        "void mainImage(out vec4 c, in vec2 p) {
    ivec2 q = ivec2(p);
    int row = int(iResolution.y) - 1 - q.y;
    if (row < 12) {
        c = texelFetch(iChannel0, ivec3(q.x, row % 4, row / 4), 0);
    } else {
        // Between texels (1, 1, 2) and (2, 2, 0): z wraps from the last slice to the first.
        c = texture(iChannel0, vec3(1.75, 2.25, 2.9) / vec3(textureSize(iChannel0, 0)));
    }
}
",
    )
    .expect("writes");
    let preset = dir.join("volume.ron");
    std::fs::write(
        &preset,
        r#"Preset(version: 1, name: "v", size: (5, 13), passes: [
            (name: "noise", volume: "noise.bin"),
            (name: "image", shadertoy: "show.glsl", inputs: ["noise"], channel_dimensions: [D3],
             samplers: [(filter: Linear, wrap: Repeat)])],
          output: "image")"#,
    )
    .expect("writes");
    preset
}

#[test]
fn a_volume_reads_its_texels_where_they_are_and_mixes_them_trilinearly() {
    let dir = tempfile::tempdir().expect("temp dir");
    let texels = bytes();
    let preset = volume_preset(dir.path(), &shaderlab::volume_file::volume_bytes(SIZE, 3, &texels));
    let picture = common::render_exr(&preset, &[]);
    for row in 0..12 {
        for x in 0..SIZE[0] {
            let expected = texel(&texels, [x, row % 4, row / 4]);
            let found = picture.texel(x, row);
            for (channel, (want, got)) in expected.iter().zip(found).enumerate() {
                assert!(
                    (want - f64::from(got)).abs() < 1e-6,
                    "texel ({x}, {}, {}) channel {channel}: {got}, not {want}",
                    row % 4,
                    row / 4
                );
            }
        }
    }
    // The mix, worked out here: texel centres sit at n + 0.5, so x = 1.75 lies 0.25 of the way from
    // texel 1 to 2, y = 2.25 0.75 from 1 to 2, and z = 2.9 0.4 from the last slice, 2, to 0 (wrapped).
    let mut expected = [0.0f64; 4];
    for (z, wz) in [(2, 0.6), (0, 0.4)] {
        for (y, wy) in [(1, 0.25), (2, 0.75)] {
            for (x, wx) in [(1, 0.75), (2, 0.25)] {
                let value = texel(&texels, [x, y, z]);
                expected.iter_mut().zip(value).for_each(|(sum, v)| *sum += wx * wy * wz * v);
            }
        }
    }
    let found = picture.texel(0, 12);
    for (channel, (want, got)) in expected.iter().zip(found).enumerate() {
        // The GPU's filter weights have 8 bits of fraction (Vulkan's least): 1/256 of a texel's step.
        assert!((want - f64::from(got)).abs() < 2.0 / 256.0, "the mix's channel {channel}: {got}, not {want}");
    }
}

#[test]
fn a_volume_whose_header_disagrees_with_its_length_is_refused_by_file_and_length() {
    let dir = tempfile::tempdir().expect("temp dir");
    let mut file = shaderlab::volume_file::volume_bytes(SIZE, 3, &bytes());
    file.truncate(file.len() - 7);
    let preset = volume_preset(dir.path(), &file);
    for (command, output) in common::check_and_render(&preset, dir.path()) {
        let stderr = String::from_utf8_lossy(&output.stderr);
        assert!(!output.status.success(), "{command} took it");
        assert!(
            stderr.contains("noise.bin") && stderr.contains("180 bytes after the header, and it has 173"),
            "{command}: {stderr}"
        );
    }
}

#[test]
fn the_debugger_loads_and_samples_a_volume_as_the_gpu_does() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = volume_preset(dir.path(), &shaderlab::volume_file::volume_bytes(SIZE, 3, &bytes()));
    let preset = preset.to_str().expect("a path");
    // Texel loads in the slices' rows, exactly; the trilinear mix in the last row, within the
    // GPU's 8-bit filter weights (the debugger's f32 lane mixes with f32 weights).
    for (pixel, tolerance) in [("0,0", 1e-7), ("4,5", 1e-7), ("2,11", 1e-7), ("1,12", 2.0 / 256.0)] {
        let report = common::debug_report(&[preset, "--pass", "image", "--pixel", pixel], tolerance);
        assert!(report["first_fault"].is_null(), "pixel {pixel}: {report}");
    }
}

/// The inspector shows a volume one slice at a time: its slider's arrow
/// keys step through the slices, one press after another, and the picture
/// and probe follow.
#[test]
fn the_inspectors_slider_shows_the_volumes_slices() {
    use egui_kittest::kittest::Queryable;

    let dir = tempfile::tempdir().expect("temp dir");
    let texels = bytes();
    let preset = volume_preset(dir.path(), &shaderlab::volume_file::volume_bytes(SIZE, 3, &texels));
    let mut harness = crate::editor::editor(&preset);
    harness.get_by_role_and_label(egui::Role::Button, "noise").click();
    harness.run_steps(2);
    crate::editor::bring_inspector_to_front(&mut harness);
    harness.run_steps(3);
    let at = |harness: &mut egui_kittest::Harness<'_, shaderlab::app::EditorApp>, x, y| {
        harness.state_mut().workbench.texel("noise", x, y).map(|texel| texel.map(f64::from))
    };
    let same = |shown: [f64; 4], want: [f64; 4]| shown.iter().zip(want).all(|(s, w)| (s - w).abs() < 1e-6);
    let first = at(&mut harness, 3, 2).expect("a texel");
    assert!(same(first, texel(&texels, [3, 2, 0])), "slice 0 first: {first:?}");
    // Focused once, as a click focuses it: egui lets a slider hold the arrow keys from the frame
    // after it gained the focus (before, an arrow also moves the focus on, to its number field).
    harness.get_by_role_and_label(egui::Role::Slider, "slice z").focus();
    harness.run_steps(2);
    for z in 1..3 {
        harness.key_press(egui::Key::ArrowRight);
        harness.run_steps(2);
        let shown = at(&mut harness, 3, 2).expect("a texel");
        let want = texel(&texels, [3, 2, z]);
        assert!(same(shown, want), "slice {z}: {shown:?}, not {want:?}");
    }
}

#[test]
fn a_files_volume_has_no_last_frame_to_read() {
    let dir = tempfile::tempdir().expect("temp dir");
    let preset = volume_preset(dir.path(), &shaderlab::volume_file::volume_bytes(SIZE, 3, &bytes()));
    let text =
        std::fs::read_to_string(&preset).expect("reads").replace("inputs: [\"noise\"]", "inputs: [\"noise@prev\"]");
    std::fs::write(&preset, text).expect("writes");
    let [_, (_, render)] = common::check_and_render(&preset, dir.path());
    let stderr = String::from_utf8_lossy(&render.stderr);
    assert!(
        !render.status.success() && stderr.contains("noise@prev") && stderr.contains("does not change"),
        "{stderr}"
    );
}
