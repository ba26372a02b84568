//! Capturing what a scene pass's fragments receive, so the shading models can
//! be evaluated in f64 from the very same interpolated inputs: every pixel
//! gets the perspective-correct barycentric coordinates of the triangle it
//! sees and the triangle's index (shaders/gbuffer.wgsl).

use glam::{DVec3, Vec3};

use crate::gpu::{GpuContext, TextureData, read_texture};
use crate::graph::{FrameUniform, GraphError};
use crate::preset::SceneSettings;
use crate::scene::Mesh;

/// The captured G-buffer and what it was captured from.
pub struct GBuffer {
    /// Per pixel: barycentric (b0, b1, b2) and triangle index + 1 (0: background).
    pub data: TextureData,
    pub mesh: Mesh,
    pub frame: FrameUniform,
}

impl GBuffer {
    /// The triangle index and barycentrics at (x, y), where a triangle covers it.
    pub fn triangle_at(&self, x: u32, y: u32) -> Option<(usize, [f64; 3])> {
        let [b0, b1, b2, id] = self.data.texel(x, y);
        (id >= 1.0).then(|| ((id - 1.0).round() as usize, [f64::from(b0), f64::from(b1), f64::from(b2)]))
    }

    /// True where (x, y) and its four neighbours are all covered: pixels on a
    /// silhouette may be covered differently by two pipelines, interior ones not.
    pub fn interior(&self, x: u32, y: u32) -> bool {
        let covered = |x: i64, y: i64| {
            x >= 0
                && y >= 0
                && x < i64::from(self.data.width)
                && y < i64::from(self.data.height)
                && self.data.texel(x as u32, y as u32)[3] >= 1.0
        };
        let (x, y) = (i64::from(x), i64::from(y));
        covered(x, y) && covered(x - 1, y) && covered(x + 1, y) && covered(x, y - 1) && covered(x, y + 1)
    }

    /// The world-space position and (unnormalised) normal interpolated at (x, y).
    pub fn surface_at(&self, triangle: usize, barycentric: [f64; 3]) -> (DVec3, DVec3) {
        let corners = [0, 1, 2].map(|k| self.mesh.indices[3 * triangle + k] as usize);
        let model = glam::Mat4::from_cols_array_2d(&self.frame.model).as_dmat4();
        let normal_matrix = glam::Mat4::from_cols_array_2d(&self.frame.normal_matrix).as_dmat4();
        let mut position = DVec3::ZERO;
        let mut normal = DVec3::ZERO;
        for (k, &corner) in corners.iter().enumerate() {
            position += barycentric[k] * model.transform_point3(self.mesh.positions[corner].as_dvec3());
            normal += barycentric[k] * normal_matrix.transform_vector3(self.mesh.normals[corner].as_dvec3());
        }
        (position, normal)
    }

    /// The world-space position and normal of vertex `index`.
    pub fn vertex(&self, index: usize) -> (DVec3, DVec3) {
        let model = glam::Mat4::from_cols_array_2d(&self.frame.model).as_dmat4();
        let normal_matrix = glam::Mat4::from_cols_array_2d(&self.frame.normal_matrix).as_dmat4();
        let normal: Vec3 = self.mesh.normals[index];
        (
            model.transform_point3(self.mesh.positions[index].as_dvec3()),
            normal_matrix.transform_vector3(normal.as_dvec3()),
        )
    }
}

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
            depth_stencil: Some(crate::graph::depth_test()),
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
            crate::graph::capture_targets(device, "gbuffer", extent, wgpu::TextureFormat::Rgba32Float);
        let mut encoder = device.create_command_encoder(&Default::default());
        {
            let mut pass = crate::graph::begin_colour_pass(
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
    Ok(GBuffer { data, mesh: mesh.clone(), frame })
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
