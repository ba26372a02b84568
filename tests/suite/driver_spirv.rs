//! The SPIR-V shaderlab writes for the driver where a pass has short loops
//! (`shader::driver_spirv`, #42): the same picture as wgpu's own writing
//! of the same module, bit for bit, on loops of every counted style the
//! site's shaders use, beside loops that are not short.

use crate::common;

/// Loops of the kinds Shadertoy shaders count with: float bounces, an
/// integer anti-aliasing pair (the inner one short), a count down, an
/// unsigned `!=` test, a short loop that breaks early, and a long march.
const LOOPS: &str = r#"
float march(vec3 ro, vec3 rd) {
    float t = 0.0;
    for (int i = 0; i < 64; i++) {
        float d = length(ro + rd * t) - 1.0;
        if (d < 0.001) break;
        t += d;
    }
    return t;
}

void mainImage(out vec4 fragColor, in vec2 fragCoord) {
    vec3 col = vec3(0.0);
    for (int m = 0; m < 2; m++)
    for (int n = 0; n < 2; n++) {
        vec2 uv = (fragCoord + vec2(m, n) * 0.5 - 0.5 * iResolution.xy) / iResolution.y;
        vec3 rd = normalize(vec3(uv, 1.5));
        float t = march(vec3(0.0, 0.0, -3.0), rd);
        vec3 alpha = vec3(1.0);
        for (float i = 0.0; i < 3.0; ++i) {
            col += alpha * sin(rd * (t + i) * 7.3);
            rd = reflect(rd, normalize(vec3(sin(i), 1.0, cos(t))));
            alpha *= 0.6;
        }
    }
    for (int k = 6; k > 0; k -= 2) {
        col = col * 0.9 + 0.05 * fract(sin(float(k) * fragCoord.x) * 43758.5453);
    }
    for (uint k = 0u; k != 4u; k++) {
        if (col.x > 3.0) break;
        col.yz += 0.01 * float(k);
    }
    fragColor = vec4(col / 4.0, 1.0);
}
"#;

fn render(preset: &std::path::Path, out: &std::path::Path, driver_spirv: &str) -> shaderlab::gpu::TextureData {
    let output = common::binary()
        .env("SHADERLAB_DRIVER_SPIRV", driver_spirv)
        .arg("render")
        .arg(preset)
        .args(["--size", "96x64", "-o"])
        .arg(out)
        .output()
        .expect("runs");
    assert!(output.status.success(), "{}", String::from_utf8_lossy(&output.stderr));
    shaderlab::image_file::read_image(out).expect("reads")
}

#[test]
fn a_pass_with_short_loops_renders_as_wgpu_writes_it() {
    let dir = tempfile::tempdir().expect("temp dir");
    let shader = dir.path().join("loops.glsl");
    std::fs::write(&shader, LOOPS).expect("writes");
    let imported = common::import(&shader, &dir.path().join("imported"));
    assert!(imported.status.success(), "{}", String::from_utf8_lossy(&imported.stderr));
    let preset = dir.path().join("imported/preset.ron");
    let ours = render(&preset, &dir.path().join("ours.exr"), "shaderlab");
    let wgpu = render(&preset, &dir.path().join("wgpu.exr"), "wgpu");
    assert!(ours.texels.iter().any(|texel| texel[0] > 0.0), "the picture is not black");
    assert!(ours.texels == wgpu.texels, "the two writings of the module drew different pictures");
}

#[test]
fn lavapipe_takes_the_spirv_shaderlab_writes() {
    let gpu = common::gpu();
    if gpu.adapter.get_info().backend == wgpu::Backend::Vulkan {
        assert!(gpu.takes_written_spirv(), "a Vulkan device here takes SPIR-V as written");
    }
}
