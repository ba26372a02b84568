//! A compute pass: a shader's `cs_main` dispatched over the pass's texture
//! in 2D workgroups (ceil(size / workgroup size) of them), reading its inputs
//! at group 2 as a filter does and writing the texture as a storage texture
//! at `@group(3) @binding(0)`. Invocations beyond the texture's edge are
//! the shader's to skip; a write outside the texture is discarded by WGSL's rules.

use super::GraphError;
use super::shared::inputs_group;
use super::target::Target;
use super::uniforms::PassUniforms;
use super::work::{CompiledShader, PassBuild};
use crate::shader::ShaderTraits;

pub(super) struct ComputePass {
    pipeline: wgpu::ComputePipeline,
    inputs_group: wgpu::BindGroup,
    output_group: wgpu::BindGroup,
    pub uniforms: PassUniforms,
    /// The shader's `@workgroup_size`.
    pub workgroup_size: [u32; 3],
    /// What the shader declares about itself (`// @zero_preserving`).
    pub traits: ShaderTraits,
    label: String,
}

/// Refuses a workgroup the device cannot run, naming the limit.
fn check_workgroup(limits: &wgpu::Limits, pass: &str, [x, y, z]: [u32; 3]) -> Result<(), GraphError> {
    let per_axis = [limits.max_compute_workgroup_size_x, limits.max_compute_workgroup_size_y];
    let refuse = |what: String| Err(GraphError::pass(pass, format!("@workgroup_size({x}, {y}, {z}): {what}")));
    if x > per_axis[0] || y > per_axis[1] {
        return refuse(format!("this device allows at most {} × {} per workgroup axis", per_axis[0], per_axis[1]));
    }
    if x * y * z > limits.max_compute_invocations_per_workgroup {
        return refuse(format!(
            "{} invocations, beyond this device's {} per workgroup",
            x * y * z,
            limits.max_compute_invocations_per_workgroup
        ));
    }
    Ok(())
}

impl ComputePass {
    /// Builds the pass over `inputs` (in binding order), writing `build.target`.
    pub fn new(build: &PassBuild, shader: CompiledShader, inputs: &[&Target]) -> Result<Self, GraphError> {
        let PassBuild { gpu, shared, name: pass, target, .. } = *build;
        let CompiledShader { module, checked, .. } = shader;
        let workgroup_size = checked.info.workgroup_size.unwrap_or([1, 1, 1]);
        check_workgroup(&gpu.device.limits(), pass, workgroup_size)?;
        let uniforms = build.uniforms(checked.layout)?;
        let traits = checked.traits;
        Ok(gpu.scoped(&format!("creating the pipeline of pass {pass}"), |device| {
            let (inputs_layout, inputs_group) = inputs_group(device, shared, inputs, build.samplers);
            let output_layout = device.create_bind_group_layout(&wgpu::BindGroupLayoutDescriptor {
                label: Some("output"),
                entries: &[wgpu::BindGroupLayoutEntry {
                    binding: 0,
                    visibility: wgpu::ShaderStages::COMPUTE,
                    ty: wgpu::BindingType::StorageTexture {
                        access: wgpu::StorageTextureAccess::WriteOnly,
                        format: target.format,
                        view_dimension: wgpu::TextureViewDimension::D2,
                    },
                    count: None,
                }],
            });
            let output_group = device.create_bind_group(&wgpu::BindGroupDescriptor {
                label: Some("output"),
                layout: &output_layout,
                entries: &[wgpu::BindGroupEntry {
                    binding: 0,
                    resource: wgpu::BindingResource::TextureView(&target.view),
                }],
            });
            let layout = device.create_pipeline_layout(&wgpu::PipelineLayoutDescriptor {
                label: Some(pass),
                bind_group_layouts: &[
                    Some(&shared.uniform),
                    Some(&shared.uniform),
                    Some(&inputs_layout),
                    Some(&output_layout),
                ],
                immediate_size: 0,
            });
            let pipeline = device.create_compute_pipeline(&wgpu::ComputePipelineDescriptor {
                label: Some(pass),
                layout: Some(&layout),
                module: &module,
                entry_point: Some("cs_main"),
                compilation_options: Default::default(),
                cache: None,
            });
            ComputePass {
                pipeline,
                inputs_group,
                output_group,
                uniforms,
                workgroup_size,
                traits,
                label: pass.to_string(),
            }
        })?)
    }

    /// Records the dispatch over `target`; returns the dispatches recorded.
    pub fn record(
        &self,
        encoder: &mut wgpu::CommandEncoder,
        target: &Target,
        timestamp_writes: Option<wgpu::ComputePassTimestampWrites<'_>>,
    ) -> u32 {
        let mut compute_pass =
            encoder.begin_compute_pass(&wgpu::ComputePassDescriptor { label: Some(&self.label), timestamp_writes });
        self.uniforms.bind_compute(&mut compute_pass);
        compute_pass.set_bind_group(2, &self.inputs_group, &[]);
        compute_pass.set_bind_group(3, &self.output_group, &[]);
        compute_pass.set_pipeline(&self.pipeline);
        let [x, y, _] = self.workgroup_size;
        compute_pass.dispatch_workgroups(target.size.0.div_ceil(x.max(1)), target.size.1.div_ceil(y.max(1)), 1);
        1
    }
}
