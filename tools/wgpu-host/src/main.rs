//! `wgpu-host EXPORT_DIR OUT_DIR`: a host that is not shaderlab. It reads
//! a folder `shaderlab export --as wgsl` wrote — `params.json`, the WGSL
//! files, `mesh.bin`, and an image pass's texture from `passes/NAME.exr` —
//! runs the first frame's passes in order on plain wgpu, and writes each
//! pass as `OUT_DIR/NAME.exr`, to be compared with what shaderlab rendered
//! (`tools/wgpu-host.sh`). It links nothing of shaderlab's: what it knows of
//! the passes is what the export says.
//!
//! Not taken yet: the smaller mip levels an image read through a `mipmap`
//! sampler has in shaderlab (the host has level 0 alone), and frames after
//! the first (a pass's previous frame reads zero, as on shaderlab's first).

mod bindings;
mod export_dir;
mod passes;
mod textures;

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::{Context as _, bail};
use wgpu::util::DeviceExt as _;

use export_dir::Export;

fn main() -> anyhow::Result<()> {
    let arguments: Vec<String> = std::env::args().skip(1).collect();
    let [export_dir, out_dir] = arguments.as_slice() else {
        bail!("usage: wgpu-host EXPORT_DIR OUT_DIR");
    };
    run(Path::new(export_dir), Path::new(out_dir))
}

/// The format of every pass the export rendered, from its manifest.
fn formats(dir: &Path) -> anyhow::Result<BTreeMap<String, String>> {
    let path = dir.join("manifest.json");
    let manifest: serde_json::Value = serde_json::from_str(&std::fs::read_to_string(&path).context("manifest.json")?)?;
    let passes = manifest["passes"].as_array().context("manifest.json has no passes")?;
    Ok(passes
        .iter()
        .filter_map(|pass| Some((pass["name"].as_str()?.to_string(), pass["format"].as_str()?.to_string())))
        .collect())
}

fn run(dir: &Path, out: &Path) -> anyhow::Result<()> {
    let export = Export::read(dir)?;
    let formats = formats(dir)?;
    let instance = wgpu::Instance::new(wgpu::InstanceDescriptor::new_without_display_handle());
    let adapter = pollster::block_on(instance.request_adapter(&Default::default())).context("no GPU adapter")?;
    let float32_filterable = adapter.features().contains(wgpu::Features::FLOAT32_FILTERABLE);
    let (device, queue) = pollster::block_on(adapter.request_device(&wgpu::DeviceDescriptor {
        required_features: adapter.features() & wgpu::Features::FLOAT32_FILTERABLE,
        ..Default::default()
    }))?;
    let mesh = match &export.mesh {
        Some(info) => {
            let bytes = std::fs::read(dir.join(&info.file)).with_context(|| format!("reading {}", info.file))?;
            let at = info.indices_at as usize;
            let (vertices, indices) =
                (bytes.get(..at).context("mesh.bin is short")?, bytes.get(at..).context("mesh.bin is short")?);
            let buffer = |contents: &[u8], usage| {
                device.create_buffer_init(&wgpu::util::BufferInitDescriptor { label: None, contents, usage })
            };
            if at != 32 * info.vertices as usize {
                bail!("mesh.bin: {} vertices of 32 bytes do not end at byte {at}", info.vertices);
            }
            Some((
                buffer(vertices, wgpu::BufferUsages::VERTEX),
                buffer(indices, wgpu::BufferUsages::INDEX),
                info.indices,
            ))
        }
        None => None,
    };

    // Every texture a pass reads or writes: the passes' targets, image passes from their EXR,
    // and a pass's previous frame, zero on the first.
    let mut textures: BTreeMap<String, wgpu::Texture> = BTreeMap::new();
    for pass in &export.passes {
        textures.insert(pass.pass.clone(), textures::target(&device, &pass.pass, pass.size, Export::formats_of(pass)?));
    }
    let mut previous: BTreeMap<String, wgpu::Texture> = BTreeMap::new();
    for input in export.passes.iter().flat_map(|pass| &pass.inputs) {
        if input.previous_frame {
            let written =
                export.passes.iter().find(|pass| pass.pass == input.pass).context("a previous frame of no pass")?;
            let formats = Export::formats_of(written)?;
            previous.insert(input.pass.clone(), textures::target(&device, "previous frame", written.size, formats));
        } else if !textures.contains_key(&input.pass) {
            let format =
                formats.get(&input.pass).with_context(|| format!("the manifest has no pass {}", input.pass))?;
            let exr: PathBuf = dir.join("passes").join(format!("{}.exr", input.pass));
            textures.insert(
                input.pass.clone(),
                textures::from_exr((&device, &queue), &exr, textures::format_named(format)?)?,
            );
        }
    }

    let frame =
        passes::Frame { device: &device, queue: &queue, export: &export, float32_filterable, mesh: mesh.as_ref() };
    for pass in in_order(&export)? {
        let inputs: Vec<&wgpu::Texture> = pass
            .inputs
            .iter()
            .map(|input| if input.previous_frame { &previous[&input.pass] } else { &textures[&input.pass] })
            .collect();
        passes::draw(&frame, pass, &textures[&pass.pass], &inputs).with_context(|| format!("pass {}", pass.pass))?;
    }
    std::fs::create_dir_all(out).with_context(|| format!("creating {}", out.display()))?;
    for pass in &export.passes {
        let texels = textures::read_back(&device, &queue, &textures[&pass.pass])?;
        textures::write_exr(&out.join(format!("{}.exr", pass.pass)), pass.size, texels)?;
    }
    println!(
        "{} passes of {} drawn, {} written to {}",
        export.passes.len(),
        dir.display(),
        export.output,
        out.display()
    );
    Ok(())
}

/// The passes in an order where each comes after every pass whose texture
/// it reads this frame.
fn in_order(export: &Export) -> anyhow::Result<Vec<&export_dir::Pass>> {
    let mut done: Vec<&str> = Vec::new();
    let mut order = Vec::new();
    while order.len() < export.passes.len() {
        let ready = export.passes.iter().find(|pass| {
            !done.contains(&pass.pass.as_str())
                && pass.inputs.iter().all(|input| {
                    input.previous_frame
                        || done.contains(&input.pass.as_str())
                        || !export.passes.iter().any(|other| other.pass == input.pass)
                })
        });
        let Some(pass) = ready else { bail!("the passes read each other in a cycle") };
        done.push(&pass.pass);
        order.push(pass);
    }
    Ok(order)
}
