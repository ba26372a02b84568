//! The out-of-memory path on a real device. The editor's workbench opens
//! `bloom.ron` and renders; then 1 GiB textures are allocated (and cleared,
//! so that the memory is really taken) until wgpu reports an error, then
//! smaller ones down to 16 MiB to fill what is left (on a GPU), or until
//! the cap is reached. With that memory still held:
//!
//! - the workbench, asked for 3840×2160, must refuse with the size named
//!   and go on rendering its previous graph;
//! - `shaderlab render` at 3840×2160 in another process must fail with one
//!   `error:` line naming the size (on a GPU, whose memory the processes
//!   share; a software adapter's memory is each process's own).
//!
//! A software adapter's "GPU memory" is this machine's RAM: there the cap
//! (2 GiB unless `--cap-gib N`) keeps the probe from exhausting it, and the
//! report says that no out-of-memory error was reached. Under `ulimit -v`
//! lavapipe does refuse a block as out of memory; the probe stops at that
//! first refusal, since the rest of the process allocates from the same memory.
//!
//! Run: `cargo bench --bench out_of_memory [-- --cap-gib N]`; the binary it
//! runs for `render` is `SHADERLAB_BIN` where set.
#![allow(clippy::unwrap_used, clippy::expect_used)] // A bench fails by panicking.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use shaderlab::app::Workbench;
use shaderlab::gpu::GpuContext;

/// Each block of ballast: an rgba32float texture of this side, 1 GiB at 8192.
const BLOCK_SIDE: u32 = 8192;

/// The smallest block tried once a larger one is refused (16 MiB).
const MIN_BLOCK_SIDE: u32 = 1024;

/// The size asked for once the memory is full.
const LARGE: (u32, u32) = (3840, 2160);

fn cap_gib(software: bool) -> u64 {
    let mut args = std::env::args().skip_while(|arg| arg != "--cap-gib").skip(1);
    args.next().and_then(|value| value.parse().ok()).unwrap_or(if software { 2 } else { 1024 })
}

/// One block of ballast, cleared so that a driver that commits memory
/// lazily commits it; `Err` with wgpu's message when it cannot be had.
fn allocate_block(gpu: &GpuContext, side: u32, index: u64) -> Result<wgpu::Texture, String> {
    let texture = gpu
        .scoped(&format!("allocating ballast block {index}"), |device| {
            device.create_texture(&wgpu::TextureDescriptor {
                label: Some("ballast"),
                size: wgpu::Extent3d { width: side, height: side, depth_or_array_layers: 1 },
                mip_level_count: 1,
                sample_count: 1,
                dimension: wgpu::TextureDimension::D2,
                format: wgpu::TextureFormat::Rgba32Float,
                usage: wgpu::TextureUsages::RENDER_ATTACHMENT,
                view_formats: &[],
            })
        })
        .map_err(|error| error.to_string())?;
    gpu.scoped(&format!("clearing ballast block {index}"), |device| {
        let view = texture.create_view(&wgpu::TextureViewDescriptor::default());
        let mut encoder = device.create_command_encoder(&wgpu::CommandEncoderDescriptor { label: Some("ballast") });
        encoder.begin_render_pass(&wgpu::RenderPassDescriptor {
            label: Some("clear ballast"),
            color_attachments: &[Some(wgpu::RenderPassColorAttachment {
                view: &view,
                depth_slice: None,
                resolve_target: None,
                ops: wgpu::Operations { load: wgpu::LoadOp::Clear(wgpu::Color::BLACK), store: wgpu::StoreOp::Store },
            })],
            ..Default::default()
        });
        gpu.queue.submit([encoder.finish()]);
    })
    .map_err(|error| error.to_string())?;
    gpu.wait_idle().map_err(|error| error.to_string())?;
    Ok(texture)
}

/// Frames until nothing is left to render (a bounded number: a frame that
/// fails is logged, not retried for ever).
fn settle(workbench: &mut Workbench) {
    for _ in 0..10_000 {
        workbench.frame();
        if !workbench.renderer().is_some_and(|renderer| renderer.needs_frame()) {
            return;
        }
    }
}

fn render_binary() -> PathBuf {
    std::env::var_os("SHADERLAB_BIN").map_or_else(|| PathBuf::from(env!("CARGO_BIN_EXE_shaderlab")), PathBuf::from)
}

fn main() {
    let gpu = GpuContext::new_headless().expect("a GPU adapter");
    let software = gpu.is_software();
    let cap = cap_gib(software);
    println!("out-of-memory probe on {} ({})", gpu.adapter_name(), gpu.backend_name());
    let preset = Path::new(env!("CARGO_MANIFEST_DIR")).join("presets/bloom.ron");
    let mut workbench = Workbench::open(gpu.clone(), &preset, Arc::new(|| {})).expect("the preset opens");
    settle(&mut workbench);
    let size = workbench.preset().size;
    println!("  the workbench renders bloom.ron at {}x{}", size.0, size.1);

    // Blocks of 1 GiB until one is refused, then smaller ones to fill what is left.
    let mut side = BLOCK_SIDE.min(gpu.device.limits().max_texture_dimension_2d);
    let gib = |side: u32| f64::from(side) * f64::from(side) * 16.0 / f64::from(1u32 << 30);
    let mut ballast = Vec::new();
    let mut held = 0.0;
    let mut refusal = None;
    while held < cap as f64 && side >= MIN_BLOCK_SIDE {
        match allocate_block(&gpu, side, ballast.len() as u64) {
            Ok(texture) => {
                ballast.push(texture);
                held += gib(side);
            }
            // A software adapter's memory is the process's own: filling it
            // to the brim would starve the probe itself, so it stops here.
            Err(message) if software => {
                refusal = Some(message);
                break;
            }
            Err(message) => {
                refusal.get_or_insert(message);
                side /= 2;
            }
        }
    }
    let Some(refusal) = refusal else {
        println!("  no out-of-memory error within the cap: {held:.1} GiB allocated and cleared (cap {cap} GiB)");
        if software {
            println!("  (a software adapter's memory is this machine's RAM: the probe stops at the cap)");
        }
        return;
    };
    println!("  out of memory: the first refusal ({refusal}); {held:.2} GiB held in all");

    let asked = workbench.edit(|preset| {
        preset.size = LARGE;
        Ok(())
    });
    let kept = workbench.preset().size;
    match asked {
        Ok(()) => println!("  the workbench built {}x{} even so (the driver found the memory)", LARGE.0, LARGE.1),
        Err(reason) => {
            let named = reason.to_string().contains(&format!("{}×{}", LARGE.0, LARGE.1));
            println!(
                "  the workbench refused {}x{}: {reason} (size named: {}; kept {}x{})",
                LARGE.0,
                LARGE.1,
                if named { "yes" } else { "NO" },
                kept.0,
                kept.1
            );
        }
    }
    let mut scene = workbench.preset().scene.clone();
    scene.camera.yaw += 10.0;
    workbench.set_scene(scene);
    let before = workbench.generation;
    settle(&mut workbench);
    let rendered = workbench.generation > before;
    println!("  the previous graph renders afterwards: {}", if rendered { "yes" } else { "NO" });

    let out = std::env::temp_dir().join("shaderlab-oom-probe.png");
    let output = std::process::Command::new(render_binary())
        .args(["render", preset.to_str().expect("a UTF-8 path"), "-o", out.to_str().expect("a UTF-8 path")])
        .args(["--size", &format!("{}x{}", LARGE.0, LARGE.1)])
        .output()
        .expect("shaderlab render runs");
    let stderr = String::from_utf8_lossy(&output.stderr);
    let panicked = stderr.contains("panicked");
    println!(
        "  shaderlab render at {}x{} beside it: exit {:?}{}: {}",
        LARGE.0,
        LARGE.1,
        output.status.code(),
        if panicked { " (PANICKED)" } else { "" },
        stderr.lines().find(|line| line.starts_with("error:")).unwrap_or("(no error line)")
    );
    drop(ballast);
}
