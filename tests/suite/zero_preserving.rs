//! What the engine trusts a shader to say of itself: every shader under
//! `shaders/` that says `// @zero_preserving` maps all-zero inputs to an
//! all-zero output, at its parameters' defaults and at the top of their
//! ranges. The engine clears such a pass instead of running it while its
//! inputs are known to be zero, so a false claim would change pictures; a new
//! shader with one fails here.

use crate::common;

use shaderlab::document::Document;
use shaderlab::gpu::TextureData;
use shaderlab::graph::RenderRequest;
use shaderlab::preset::parse_preset;
use shaderlab::shader::{ComposedShader, ParamLayout, ParamValue, ShaderSource, shader_traits, validate};

/// The number of inputs a filter shader binds: its textures at group 2.
fn input_count(module: &naga::Module) -> usize {
    module
        .global_variables
        .iter()
        .filter(|(_, global)| global.binding.as_ref().is_some_and(|b| b.group == 2 && b.binding % 2 == 0))
        .count()
}

/// Each parameter at the top of its `@range`, where it has one.
fn at_range_tops(layout: &ParamLayout) -> Vec<(String, ParamValue)> {
    layout
        .params
        .iter()
        .filter_map(|param| {
            let (_, high) = param.range?;
            let value = match param.ty.components {
                1 => ParamValue::Number(high.floor()),
                n => ParamValue::Vector(vec![high; n as usize]),
            };
            Some((param.name.clone(), value))
        })
        .collect()
}

#[test]
fn every_zero_preserving_shader_keeps_zero_at_zero() {
    let gpu = common::gpu();
    let dir = tempfile::tempdir().expect("a temporary folder");
    let zero = dir.path().join("zero.exr");
    shaderlab::image_file::write_image(&zero, &TextureData::filled(48, 48, [0.0; 4])).expect("writes");
    let folder = common::project("shaders");
    let mut files: Vec<_> = std::fs::read_dir(&folder).expect("shaders/").map(|e| e.expect("entry").path()).collect();
    files.sort();
    let mut checked = Vec::new();
    for file in files.iter().filter(|file| file.extension().is_some_and(|e| e == "wgsl")) {
        let source = ShaderSource::read(file).expect("reads");
        if !shader_traits(&source.text).zero_preserving {
            continue;
        }
        let name = file.file_name().expect("a name").to_string_lossy().into_owned();
        let composed = ComposedShader::compose(&source).expect("composes");
        let (module, _) = validate(&composed).expect("valid");
        let inputs = input_count(&module);
        let kind = if module.entry_points.iter().any(|entry| entry.name == "cs_main") { "compute" } else { "filter" };
        assert!(inputs > 0, "{name}: a zero-preserving shader reads inputs");
        let layout = shaderlab::shader::reflect_params(&module, &composed).expect("reflects");
        let input_passes: Vec<String> =
            (0..inputs).map(|k| format!(r#"(name: "in{k}", image: "zero.exr"),"#)).collect();
        let input_names: Vec<String> = (0..inputs).map(|k| format!("\"in{k}\"")).collect();
        for values in [Vec::new(), at_range_tops(&layout)] {
            let params: Vec<String> =
                values.iter().map(|(name, value)| format!("{name:?}: {}", ron_value(value))).collect();
            let text = format!(
                r#"Preset(version: 1, name: "zero", size: (32, 32), passes: [
                    {}
                    (name: "pass", {kind}: {:?}, inputs: [{}], params: {{{}}}),
                ], output: "pass")"#,
                input_passes.join("\n"),
                file.display().to_string(),
                input_names.join(", "),
                params.join(", ")
            );
            let preset = parse_preset(&text, &dir.path().join("zero.ron")).expect("parses");
            let mut renderer = Document::new(preset.clone())
                .build(&gpu, dir.path(), &RenderRequest::default())
                .unwrap_or_else(|error| panic!("{name}: {error}"));
            renderer.render(&gpu).expect("renders");
            let output = renderer.read(&gpu, "pass").expect("reads");
            let colour = output.texels.iter().find(|texel| texel[..3].iter().any(|&c| c != 0.0));
            assert!(colour.is_none(), "{name} with {values:?} turns zero inputs into {colour:?}");
        }
        checked.push(name);
    }
    println!("zero-preserving shaders checked: {}", checked.join(", "));
    assert!(checked.len() >= 6, "only {checked:?}");
}

fn ron_value(value: &ParamValue) -> String {
    match value {
        ParamValue::Bool(value) => value.to_string(),
        ParamValue::Number(value) => format!("{value:?}"),
        ParamValue::Vector(values) => {
            format!("({})", values.iter().map(|v| format!("{v:?}")).collect::<Vec<_>>().join(", "))
        }
        ParamValue::Name(name) => format!("{name:?}"),
    }
}
