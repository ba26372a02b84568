//! The seed's shading models on the GPU against their f64 references,
//! evaluated from a captured G-buffer of the same draw, pixel by pixel.
//!
//! Bounds: the GPU writes rgba16float (11 significant bits, a relative step
//! of 4.9e-4; 2.4e-4 rounding error per value near 0.5–1) and shades in f32.
//! Lavapipe (llvmpipe 15, 256 bits) measured max abs errors of a few 1e-4 on
//! the Phong and Gouraud images; the bounds leave a factor of about 3.

use crate::common;

use shaderlab::document::Document;
use shaderlab::graph::capture_gbuffer;
use shaderlab::graph::{RenderRequest, ramp_values};
use shaderlab::reference::{Image64, ShadingModel, compare, shade_gbuffer};
use shaderlab::scene::load_model;

const SIZE: (u32, u32) = (160, 160);

/// Renders `preset` and compares its output with the f64 `model`; returns the max abs error.
fn max_error(preset: &str, model: &str, settings: &[&str], shading: ShadingModel) -> f64 {
    let gpu = common::gpu();
    let prepared = common::preset(preset, SIZE, settings, Some(model));
    let mut renderer = Document::new(prepared.preset.clone())
        .build(&gpu, &prepared.base_dir, &RenderRequest::default())
        .expect("builds");
    renderer.render(&gpu).expect("renders");
    let measured = Image64::from(&renderer.read(&gpu, "original").expect("reads"));
    let mesh = load_model(&prepared.preset.scene.model, &prepared.base_dir).expect("model");
    let gbuffer = capture_gbuffer(&gpu, &prepared.preset.scene, &mesh, SIZE).expect("captures");
    let reference = shade_gbuffer(&gbuffer, &shading);
    let stats = compare(&measured, &reference.image, |x, y| reference.comparable[(y * SIZE.0 + x) as usize]);
    println!("{preset} on {model}: {stats:?}");
    assert!(stats.count > 5000, "too few pixels compared: {}", stats.count);
    stats.max_abs
}

#[test]
fn phong_matches_its_f64_reference() {
    let phong = ShadingModel::Phong { ka: 0.2, kd: 0.8, ks: 0.6 };
    assert!(max_error("phong.ron", "torus", &[], phong.clone()) < 2e-3);
    assert!(max_error("phong.ron", "sphere", &[], phong) < 2e-3);
}

#[test]
fn gouraud_matches_its_f64_reference() {
    let gouraud = ShadingModel::Gouraud { ka: 0.2, kd: 0.8, ks: 0.6 };
    assert!(max_error("gouraud.ron", "sphere:16", &[], gouraud) < 2e-3);
}

#[test]
fn toon_matches_its_f64_reference() {
    let toon = ShadingModel::Toon { ramp: ramp_values(7.0), tint: [1.0, 0.55, 0.2] };
    // The outline is compared on its own below; here only the surface.
    assert!(max_error("toon.ron", "sphere", &["original.outline_width=0"], toon) < 2e-3);
}

/// The seed's pitfall was a linearly filtered ramp, which shows hundreds of
/// shades. Nearest filtering shows exactly the ramp's levels, plus the outline.
#[test]
fn toon_sphere_shows_exactly_the_ramp_levels_and_an_outline() {
    let gpu = common::gpu();
    let prepared = common::preset("toon.ron", SIZE, &[], Some("sphere"));
    let mut renderer = Document::new(prepared.preset.clone())
        .build(&gpu, &prepared.base_dir, &RenderRequest::default())
        .expect("builds");
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(report.passes[0].draws, 2, "the outline and the surface");
    let image = renderer.read(&gpu, "original").expect("reads");
    // The corner shows the background as the texture stores it (rounded to f16).
    let background = image.texel(0, 0);
    let mut colours = std::collections::BTreeSet::new();
    let mut outline = 0;
    for texel in &image.texels {
        if texel[..3] == [0.0, 0.0, 0.0] {
            outline += 1;
        } else if texel[..3] != background[..3] {
            colours.insert(texel.map(f32::to_bits));
        }
    }
    assert_eq!(colours.len(), 7, "distinct shades on the object: {colours:?}");
    assert!(outline > 300, "the outline covers {outline} pixels");

    let prepared = common::preset("toon.ron", SIZE, &["original.outline_width=0"], Some("sphere"));
    let mut renderer = Document::new(prepared.preset.clone())
        .build(&gpu, &prepared.base_dir, &RenderRequest::default())
        .expect("builds");
    let report = renderer.render(&gpu).expect("renders");
    assert_eq!(report.passes[0].draws, 1, "width 0 skips the outline draw");
    let image = renderer.read(&gpu, "original").expect("reads");
    assert!(!image.texels.iter().any(|t| t[..3] == [0.0, 0.0, 0.0]), "no outline at width 0");
}
