//! A bloom's levels drawn on live tiles alone (`live_tiles`) are the levels
//! drawn whole, their colour texel for texel (off the tiles alpha is 0, as
//! a zero-preserving pass cleared for zero input has it): on every picture of the bench's set, at
//! sizes whose tiles fall differently, with the default σ and with wide
//! ones (whose levels sit at a half, a quarter and an eighth), for
//! gaussian-mip and the methods of full-size pairs (seed, gaussian,
//! gaussian-linear), and the tiles left out are counted. The suite keeps to
//! small sizes; `SHADERLAB_TILE_SIZES=1920x1080,3840x2160` adds each method
//! at those sizes with the node's default σ, the bench's larger sizes (some
//! minutes in release).

use crate::common;

use shaderlab::bench::Picture;
use shaderlab::document::Document;
use shaderlab::graph::RenderRequest;
use shaderlab::preset::parse_preset;

/// Each generated pass's texels, by name.
type Textures = Vec<(String, Vec<[f32; 4]>)>;

/// Each pass on live tiles: the tiles it drew, of how many.
type TileCounts = Vec<(String, [u32; 2])>;

/// Each generated pass's texture and the frame's tile counts, with `live_tiles` on or off.
fn bloomed(
    gpu: &shaderlab::gpu::GpuContext,
    dir: &std::path::Path,
    (width, height): (u32, u32),
    (method, sigma): (&str, &str),
    live_tiles: u8,
) -> (Textures, TileCounts) {
    let text = format!(
        r#"Preset(version: 1, name: "tiles", size: ({width}, {height}), passes: [
            (name: "picture", image: "picture.exr"),
            (name: "bloom", effect: "bloom", inputs: ["picture"],
             params: {{"method": "{method}", "sigma": {sigma}, "live_tiles": {live_tiles}}}),
        ], output: "bloom")"#
    );
    let preset = parse_preset(&text, &dir.join("tiles.ron")).expect("parses");
    let mut renderer = Document::new(preset).build(gpu, dir, &RenderRequest::default()).expect("builds");
    let report = renderer.render(gpu).expect("renders");
    let names: Vec<String> =
        renderer.built().passes.iter().map(|pass| pass.name.clone()).filter(|name| name.starts_with("bloom")).collect();
    let textures =
        names.into_iter().map(|name| (name.clone(), renderer.read(gpu, &name).expect("reads").texels)).collect();
    let tiles: TileCounts = report.passes.iter().filter_map(|pass| Some((pass.name.clone(), pass.tiles?))).collect();
    // The inspector's map of each pass's live tiles is the mask the GPU counted.
    for (name, [drawn, of]) in &tiles {
        let map = renderer.live_tiles(gpu, name).expect("reads").expect("a pass on live tiles");
        let live = map.live.iter().filter(|live| **live).count() as u32;
        assert_eq!((map.live.len() as u32, map.drawn_whole || live == *drawn), (*of, true), "{name}: {live} live");
    }
    (textures, tiles)
}

/// The methods on live tiles: gaussian-mip's halvings and the full-size separable pairs.
const TILED_METHODS: [&str; 4] = ["gaussian-mip", "seed", "gaussian", "gaussian-linear"];

/// A size, and a method with its σ (the node's `sigma`, as RON).
type Case = ((u32, u32), (&'static str, String));

/// The sizes `SHADERLAB_TILE_SIZES` names (`WIDTHxHEIGHT`, comma-separated), each method at each.
fn sizes_asked_for() -> Vec<Case> {
    let Ok(sizes) = std::env::var("SHADERLAB_TILE_SIZES") else { return Vec::new() };
    let sigma = shaderlab::effect::DEFAULT_SIGMA.map(|sigma| sigma.to_string()).join(", ");
    sizes
        .split(',')
        .map(|size| {
            let (width, height) = size.trim().split_once('x').expect("WIDTHxHEIGHT");
            (width.parse().expect("a width"), height.parse().expect("a height"))
        })
        .flat_map(|size| TILED_METHODS.map(|method| (size, (method, format!("({sigma})")))))
        .collect()
}

#[test]
fn the_levels_on_live_tiles_are_the_levels_drawn_whole_texel_for_texel() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let small = [
        ((320, 180), ("gaussian-mip", "(0.0037, 0.0111, 0.0333)")),
        ((256, 144), ("gaussian-mip", "(0.02, 0.06, 0.2)")),
        ((203, 117), ("gaussian-mip", "(0.03, 0.08, 0.25)")),
        // The methods whose levels are full-size separable pairs: the seed's chained boxes among them.
        ((160, 90), ("seed", "(0.02, 0.06, 0.2)")),
        ((160, 90), ("gaussian", "(0.02, 0.06, 0.2)")),
        ((160, 90), ("gaussian-linear", "(0.02, 0.06, 0.2)")),
    ];
    let cases =
        small.map(|(size, (method, sigma))| (size, (method, sigma.to_string()))).into_iter().chain(sizes_asked_for());
    let mut skipped_somewhere = false;
    for (size, (method, sigma)) in cases {
        let method = (method, sigma.as_str());
        for picture in Picture::ALL.into_iter().filter(|picture| *picture != Picture::Scene) {
            let texels = picture.generate(size).expect("generated");
            shaderlab::image_file::write_image(&dir.path().join("picture.exr"), &texels).expect("writes");
            let (whole, no_tiles) = bloomed(&gpu, dir.path(), size, method, 0);
            let (tiled, tiles) = bloomed(&gpu, dir.path(), size, method, 1);
            assert!(no_tiles.is_empty(), "live_tiles 0 draws every texel: {no_tiles:?}");
            assert!(!tiles.is_empty(), "{} at {size:?}: the levels are on live tiles", picture.name());
            for ((name, whole), (_, tiled)) in whole.iter().zip(&tiled) {
                let differs = whole
                    .iter()
                    .zip(tiled)
                    .position(|(a, b)| a[..3].iter().zip(&b[..3]).any(|(a, b)| a.to_bits() != b.to_bits()));
                assert!(
                    differs.is_none(),
                    "{} at {size:?} {method:?}: {name} differs at texel {differs:?}",
                    picture.name()
                );
            }
            let (drawn, of): (u32, u32) = tiles.iter().fold((0, 0), |(d, o), (_, [drawn, of])| (d + drawn, o + of));
            assert!(drawn <= of, "{tiles:?}");
            skipped_somewhere |= drawn < of;
            if picture == Picture::Noise {
                assert_eq!(drawn, of, "every tile of the noise has colour within reach: {tiles:?}");
            }
        }
    }
    assert!(skipped_somewhere, "some picture leaves tiles out");
}

/// A horizontal blur of pass `picture` (σ 3 px: its taps reach 12 texels,
/// and a bilinear tap one more), on live tiles of it where `tiles` is set.
fn blur_preset(dir: &std::path::Path, size: (u32, u32), tiles: bool) -> shaderlab::preset::Preset {
    let live_tiles = if tiles { r#"live_tiles: (of: "picture", reach: (14.0, 0.0)),"# } else { "" };
    let text = format!(
        r#"Preset(version: 1, name: "blur", size: ({}, {}), passes: [
            (name: "picture", image: "picture.exr"),
            (name: "blur", filter: "blur_gaussian_linear.wgsl", inputs: ["picture"],
             params: {{"sigma": 3.0, "horizontal": 1}}, {live_tiles}),
        ], output: "blur")"#,
        size.0, size.1
    );
    parse_preset(&text, &dir.join("blur.ron")).expect("parses")
}

#[test]
fn a_filter_on_the_live_tiles_of_an_image_is_its_whole_draw_and_a_full_mask_is_drawn_whole() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let size = (160, 96);
    // Three lone texels on black, one at a corner and one at an edge; and noise, every tile live.
    let mut sparse = shaderlab::gpu::TextureData::filled(size.0, size.1, [0.0; 4]);
    for (x, y, value) in [(5, 5, [3.0, 1.0, 0.5, 1.0]), (100, 40, [0.0, 0.0, 2.0, 0.0]), (159, 95, [1.0; 4])] {
        sparse.texels[(y * size.0 + x) as usize] = value;
    }
    let noise = Picture::Noise.generate(size).expect("generated");
    for (name, texels) in [("sparse", sparse), ("noise", noise)] {
        shaderlab::image_file::write_image(&dir.path().join("picture.exr"), &texels).expect("writes");
        let mut whole = Document::new(blur_preset(dir.path(), size, false))
            .build(&gpu, dir.path(), &RenderRequest::default())
            .expect("builds");
        whole.render(&gpu).expect("renders");
        let expected = whole.read(&gpu, "blur").expect("reads").texels;
        // An image pass runs no shader of its own: its tiles are marked by reading it after.
        let mut tiled = Document::new(blur_preset(dir.path(), size, true))
            .build(&gpu, dir.path(), &RenderRequest::default())
            .expect("builds");
        for frame in 0..2 {
            tiled.set_time(frame as f32);
            let report = tiled.render(&gpu).expect("renders");
            let blur = report.passes.iter().find(|pass| pass.name == "blur").expect("reported");
            let [drawn, of] = blur.tiles.expect("counted");
            let got = tiled.read(&gpu, "blur").expect("reads").texels;
            let differs =
                got.iter().zip(&expected).position(|(a, b)| a.iter().zip(b).any(|(a, b)| a.to_bits() != b.to_bits()));
            assert!(
                differs.is_none(),
                "{name} frame {frame}: the tiled blur is not the whole one at {differs:?}: {:?} against {:?} ({drawn} of {of})",
                differs.map(|at| got[at]),
                differs.map(|at| expected[at])
            );
            if name == "noise" {
                // Every tile live: the second frame knows it and draws whole, one draw without the mask's.
                assert_eq!((drawn, blur.draws), (of, if frame == 0 { 2 } else { 1 }));
            } else {
                // The tiles across whose 16 texels widened by 14 reach a marked tile:
                // 2 for (5, 5) at the left edge, 3 for (100, 40), 2 for the corner's.
                assert!(drawn == 7 && blur.draws == 2, "{name}: {drawn} of {of}");
            }
        }
    }
}
