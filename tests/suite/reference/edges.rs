//! The bloom's edge rule on the GPU against the references' mirror: the
//! WGSL `mirrored_index` (`shaders/lib/edges.wgsl`) folds every index as
//! `reference::mirrored_index` (`Image64::load_mirrored`'s) folds it —
//! inside, one reflection out, and many periods out either side, lines one
//! texel long included — since every Gaussian and tent of the bloom reads
//! past the edge through it.

use crate::common;

use shaderlab::document::Document;
use shaderlab::graph::RenderRequest;
use shaderlab::preset::parse_preset;
use shaderlab::reference::mirrored_index;

/// Texel (x, y) asks for index `(x − 128) × 37` in red and `x − 128` in
/// green of a line `y + 1` long.
const PROBE: &str = r#"
#import shaderlab::edges

@fragment
fn fs_main(@builtin(position) position: vec4<f32>) -> @location(0) vec4<f32> {
    let x = i32(position.x) - 128;
    let length = i32(position.y) + 1;
    return vec4<f32>(f32(mirrored_index(x * 37, length)), f32(mirrored_index(x, length)), 0.0, 1.0);
}
"#;

#[test]
fn the_edge_mirror_folds_every_index_as_the_reference_does() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("a temporary folder");
    std::fs::write(dir.path().join("probe.wgsl"), PROBE).expect("writes");
    let text = r#"Preset(version: 1, name: "edges", size: (256, 64), passes: [
        (name: "probe", filter: "probe.wgsl", format: Rgba32Float),
    ], output: "probe")"#;
    let preset = parse_preset(text, &dir.path().join("edges.ron")).expect("parses");
    let request = RenderRequest { outputs: vec!["probe".into()], ..Default::default() };
    let mut renderer = Document::new(preset).build(&gpu, dir.path(), &request).expect("builds");
    renderer.render(&gpu).expect("renders");
    let data = renderer.read(&gpu, "probe").expect("reads");
    let mut wrong = Vec::new();
    for y in 0..data.height {
        for x in 0..data.width {
            let texel = data.texels[(y * data.width + x) as usize];
            let (i, length) = (i64::from(x) - 128, y + 1);
            let expected = [mirrored_index(i * 37, length), mirrored_index(i, length)];
            if [f64::from(texel[0]), f64::from(texel[1])] != expected.map(|e| e as f64) {
                wrong.push(format!("({}, {length}) → {:?}, not {expected:?}", i, &texel[..2]));
            }
        }
    }
    assert!(
        wrong.is_empty(),
        "{} of {} wrong, first {:?}",
        wrong.len(),
        data.texels.len(),
        &wrong[..wrong.len().min(5)]
    );
}
