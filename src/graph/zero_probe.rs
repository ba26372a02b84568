//! Knowing when a chain has nothing to work on: a compute pass sets a flag
//! when any texel of a probed pass (the bright pass) has colour, and the flag
//! is read back after the frame. The renderer uses the answer in the next
//! frame — a frame late, as a GPU would have it without stalling — to skip
//! the zero-preserving passes downstream while their input is all zero.

use crate::gpu::GpuContext;

use super::GraphError;
use super::shared::{read_word, storage_entry, texture_entry, word_buffer};
use super::target::Target;

/// The probe's pipeline, shared by every probed pass.
pub(super) struct ZeroProbePipeline {
    layout: wgpu::BindGroupLayout,
    pipeline: wgpu::ComputePipeline,
}

/// One probed pass: its flag on the GPU, and a copy the CPU can map.
pub(super) struct ZeroProbe {
    group: wgpu::BindGroup,
    flag: wgpu::Buffer,
    readback: wgpu::Buffer,
    size: (u32, u32),
}

impl ZeroProbePipeline {
    pub fn new(gpu: &GpuContext) -> Result<Self, GraphError> {
        Ok(gpu.scoped("building the zero probe", |device| {
            let layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("zero probe"),
                entries: &[
                    wgpu::BindGroupLayoutEntry {
                        visibility: wgpu::ShaderStages::COMPUTE,
                        ..texture_entry(0, false, wgpu::TextureViewDimension::D2)
                    },
                    storage_entry(1, false, wgpu::ShaderStages::COMPUTE),
                ],
            });
            let module = device.create_shader_module(wgpu::ShaderModuleDescriptor {
                label: Some("nonzero_probe.wgsl"),
                source: wgpu::ShaderSource::Wgsl(include_str!("../../shaders/nonzero_probe.wgsl").into()),
            });
            let pipeline_layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some("zero probe"),
                bind_group_layouts: &[Some(&layout)],
                immediate_size: 0,
            });
            let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some("zero probe"),
                layout: Some(&pipeline_layout),
                module: &module,
                entry_point: Some("probe"),
                compilation_options: Default::default(),
                cache: None,
            });
            Self { layout, pipeline }
        })?)
    }

    /// A probe of `target`.
    pub fn probe(&self, gpu: &GpuContext, name: &str, target: &Target) -> Result<ZeroProbe, GraphError> {
        Ok(gpu.scoped(&format!("building the zero probe of pass {name}"), |device| {
            let flag =
                word_buffer(device, "zero probe flag", wgpu::BufferUsages::STORAGE | wgpu::BufferUsages::COPY_SRC);
            let readback = word_buffer(device, "zero probe readback", wgpu::BufferUsages::MAP_READ);
            let group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("zero probe"),
                layout: &self.layout,
                entries: &[
                    wgpu::BindGroupEntry { binding: 0, resource: wgpu::BindingResource::TextureView(&target.view) },
                    wgpu::BindGroupEntry { binding: 1, resource: flag.as_entire_binding() },
                ],
            });
            ZeroProbe { group, flag, readback, size: target.size }
        })?)
    }

    /// Records the probe after its pass: clear the flag, set it, copy it out.
    pub fn record(&self, encoder: &mut wgpu::CommandEncoder, probe: &ZeroProbe) {
        encoder.clear_buffer(&probe.flag, 0, None);
        {
            let mut pass = encoder
                .begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some("zero probe"), timestamp_writes: None });
            pass.set_pipeline(&self.pipeline);
            pass.set_bind_group(0, &probe.group, &[]);
            pass.dispatch_workgroups(probe.size.0.div_ceil(8), probe.size.1.div_ceil(8), 1);
        }
        encoder.copy_buffer_to_buffer(&probe.flag, 0, &probe.readback, 0, 4);
    }
}

impl ZeroProbe {
    /// Whether the probed texture was all zero, once the frame that recorded
    /// the probe has finished on the GPU.
    pub(crate) fn read_all_zero(&self, gpu: &GpuContext) -> Result<bool, GraphError> {
        let found = read_word(gpu, &self.readback)?;
        Ok(found == 0)
    }
}
