//! Capturing what a scene pass's fragments receive (`reference::GBuffer`):
//! the mesh drawn as the scene passes would, with shaders/gbuffer.wgsl, each
//! pixel's barycentric coordinates and triangle read back for the f64
//! shading references.

use super::{FrameUniform, GraphError};
use crate::gpu::{GpuContext, read_texture};
use crate::preset::SceneSettings;
use crate::reference::{GBuffer, SceneFrame};
use crate::scene::Mesh;

#[repr(C)]
#[derive(Clone, Copy, bytemuck::Pod, bytemuck::Zeroable)]
struct CornerVertex {
    position: [f32; 3],
    barycentric: [f32; 3],
    triangle: u32,
}

/// Draws `mesh` as the scene passes would at `size` and reads back the G-buffer.
pub fn capture_gbuffer(
    gpu: &GpuContext,
    scene: &SceneSettings,
    mesh: &Mesh,
    size: (u32, u32),
) -> Result<GBuffer, GraphError> {
    let frame = FrameUniform::new(scene, size, size, 0.0);
    let corners = corner_vertices(mesh);
    let source = crate::shader::composed_builtin("gbuffer.wgsl").unwrap_or_default();
    let extent = wgpu::Extent3d { width: size.0, height: size.1, depth_or_array_layers: 1 };
    let target = gpu.scoped("capturing the G-buffer", |device| {
        use wgpu::util::DeviceExt;
        let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
            label: Some("gbuffer.wgsl"),
            source: wgpu::ShaderSource::Wgsl(source.into()),
        });
        let frame_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("frame"),
            contents: bytemuck::bytes_of(&frame),
            usage: wgpu::BufferUsages::UNIFORM,
        });
        let vertices = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("corners"),
            contents: bytemuck::cast_slice(&corners),
            usage: wgpu::BufferUsages::VERTEX,
        });
        let pipeline = device.create_render_pipeline(&wgpu::RenderPipelineDescriptor {
            label: Some("gbuffer"),
            layout: None,
            vertex: wgpu::VertexState {
                module: &module,
                entry_point: Some("vs_main"),
                compilation_options: Default::default(),
                buffers: &[Some(wgpu::VertexBufferLayout {
                    array_stride: std::mem::size_of::<CornerVertex>() as u64,
                    step_mode: wgpu::VertexStepMode::Vertex,
                    attributes: &wgpu::vertex_attr_array![0 => Float32x3, 1 => Float32x3, 2 => Uint32],
                })],
            },
            primitive: wgpu::PrimitiveState { cull_mode: Some(wgpu::Face::Back), ..Default::default() },
            depth_stencil: Some(super::depth_test()),
            multisample: Default::default(),
            fragment: Some(wgpu::FragmentState {
                module: &module,
                entry_point: Some("fs_main"),
                compilation_options: Default::default(),
                targets: &[Some(wgpu::TextureFormat::Rgba32Float.into())],
            }),
            multiview_mask: None,
            cache: None,
        });
        let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
            label: None,
            layout: &pipeline.get_bind_group_layout(0),
            entries: &[wgpu::BindGroupEntry { binding: 0, resource: frame_buffer.as_entire_binding() }],
        });
        let (target, target_view, depth_view) =
            super::capture_targets(device, "gbuffer", extent, wgpu::TextureFormat::Rgba32Float);
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = super::begin_colour_pass(
                &mut encoder,
                "gbuffer",
                &target_view,
                wgpu::Color::TRANSPARENT,
                Some(&depth_view),
                None,
            );
            pass.set_pipeline(&pipeline);
            pass.set_bind_group(0, &group, &[]);
            pass.set_vertex_buffer(0, vertices.slice(..));
            pass.draw(0..corners.len() as u32, 0..1);
        }
        gpu.queue.submit([encoder.finish()]);
        target
    })?;
    let data = read_texture(gpu, &target)?;
    Ok(GBuffer { data, mesh: mesh.clone(), frame: scene_frame(&frame) })
}

/// Every triangle's three corners on their own, each carrying its
/// barycentric unit vector and the triangle's index.
fn corner_vertices(mesh: &Mesh) -> Vec<CornerVertex> {
    mesh.indices
        .chunks_exact(3)
        .enumerate()
        .flat_map(|(triangle, indices)| {
            (0..3).map(move |k| {
                let mut barycentric = [0.0; 3];
                barycentric[k] = 1.0;
                (triangle, indices[k], barycentric)
            })
        })
        .map(|(triangle, index, barycentric)| CornerVertex {
            position: mesh.positions[index as usize].to_array(),
            barycentric,
            triangle: triangle as u32,
        })
        .collect()
}

/// The numbers of `frame` the shading references read.
fn scene_frame(frame: &FrameUniform) -> SceneFrame {
    SceneFrame {
        model: frame.model,
        normal_matrix: frame.normal_matrix,
        camera_position: frame.camera_position,
        light_direction: frame.light_direction,
        light_ambient: frame.light_ambient,
        light_diffuse: frame.light_diffuse,
        light_specular: frame.light_specular,
        material_ambient: frame.material_ambient,
        material_diffuse: frame.material_diffuse,
        material_specular: frame.material_specular,
        shininess: frame.shininess,
    }
}
