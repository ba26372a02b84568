//! A mesh on the GPU: the vertex and index buffers scene passes draw.

use wgpu::util::DeviceExt;

use super::GraphError;
use crate::gpu::GpuContext;
use crate::scene::Mesh;

/// The vertex and index buffers of a mesh.
pub struct MeshBuffers {
    pub vertices: wgpu::Buffer,
    pub indices: wgpu::Buffer,
    pub index_count: u32,
}

/// Uploads `mesh` for drawing.
pub fn upload_mesh(gpu: &GpuContext, mesh: &Mesh) -> Result<MeshBuffers, GraphError> {
    Ok(gpu.scoped("uploading the mesh", |device| MeshBuffers {
        vertices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("vertices"),
            contents: bytemuck::cast_slice(&mesh.vertices()),
            usage: wgpu::BufferUsages::VERTEX,
        }),
        indices: device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("indices"),
            contents: bytemuck::cast_slice(&mesh.indices),
            usage: wgpu::BufferUsages::INDEX,
        }),
        index_count: mesh.indices.len() as u32,
    })?)
}
