//! A pass's two uniform buffers and their bind groups: the engine's `Frame`
//! at group 0 and the pass's own `Params` at group 1, packed from the
//! reflected layout.

use std::collections::BTreeMap;

use wgpu::util::DeviceExt;

use super::shared::SharedLayouts;
use super::{FRAME_UNIFORM_SIZE, FrameUniform, GraphError};
use crate::gpu::GpuContext;
use crate::shader::{ParamLayout, ParamValue};

/// A pass's uniforms: the frame at group 0, its parameters at group 1.
pub(super) struct PassUniforms {
    pub frame_buffer: wgpu::Buffer,
    pub frame_group: wgpu::BindGroup,
    pub params_buffer: wgpu::Buffer,
    pub params_group: wgpu::BindGroup,
    pub layout: ParamLayout,
}

impl PassUniforms {
    /// The buffers for pass `pass` with `layout`, holding `values`.
    pub fn new(
        gpu: &GpuContext,
        shared: &SharedLayouts,
        pass: &str,
        layout: ParamLayout,
        values: &BTreeMap<String, ParamValue>,
    ) -> Result<Self, GraphError> {
        let bytes = layout.pack(values).map_err(|error| GraphError::Param { pass: pass.to_string(), error })?;
        let device = &gpu.device;
        let frame_buffer = device.create_buffer(&wgpu::BufferDescriptor {
            label: Some("frame"),
            size: u64::from(FRAME_UNIFORM_SIZE),
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
            mapped_at_creation: false,
        });
        let params_buffer = device.create_buffer_init(&wgpu::util::BufferInitDescriptor {
            label: Some("params"),
            contents: &bytes,
            usage: wgpu::BufferUsages::UNIFORM | wgpu::BufferUsages::COPY_DST,
        });
        let group = |buffer: &wgpu::Buffer| {
            device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: None,
                layout: &shared.uniform,
                entries: &[wgpu::BindGroupEntry { binding: 0, resource: buffer.as_entire_binding() }],
            })
        };
        let (frame_group, params_group) = (group(&frame_buffer), group(&params_buffer));
        Ok(Self { frame_buffer, frame_group, params_buffer, params_group, layout })
    }

    /// Packs `values` into the parameter buffer.
    pub(crate) fn write_params(
        &self,
        gpu: &GpuContext,
        pass: &str,
        values: &BTreeMap<String, ParamValue>,
    ) -> Result<(), GraphError> {
        let bytes = self.layout.pack(values).map_err(|error| GraphError::Param { pass: pass.to_string(), error })?;
        gpu.queue.write_buffer(&self.params_buffer, 0, &bytes);
        Ok(())
    }

    /// Writes this frame's `Frame`.
    pub(crate) fn write_frame(&self, gpu: &GpuContext, frame: &FrameUniform) {
        gpu.queue.write_buffer(&self.frame_buffer, 0, bytemuck::bytes_of(frame));
    }

    /// Binds both groups on `render_pass`.
    pub(crate) fn bind(&self, render_pass: &mut wgpu::RenderPass<'_>) {
        render_pass.set_bind_group(0, &self.frame_group, &[]);
        render_pass.set_bind_group(1, &self.params_group, &[]);
    }

    /// Binds both groups on a compute pass.
    pub(crate) fn bind_compute(&self, compute_pass: &mut wgpu::ComputePass<'_>) {
        compute_pass.set_bind_group(0, &self.frame_group, &[]);
        compute_pass.set_bind_group(1, &self.params_group, &[]);
    }
}
