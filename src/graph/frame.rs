//! The engine's `Frame` uniform at `@group(0) @binding(0)`: camera, light,
//! material, target size and time, filled from the preset's scene. Its WGSL
//! twin is `struct Frame` in shaders/lib/frame.wgsl, which shaders import;
//! a test keeps the two the same member by member.

use glam::{Mat3, Mat4, Vec4};

use crate::preset::SceneSettings;

/// The `Frame` uniform, laid out as WGSL lays out `struct Frame`.
#[repr(C)]
#[derive(Clone, Copy, Debug, PartialEq, bytemuck::Pod, bytemuck::Zeroable)]
pub struct FrameUniform {
    pub view: [[f32; 4]; 4],
    pub projection: [[f32; 4]; 4],
    pub model: [[f32; 4]; 4],
    /// Inverse transpose of the model matrix's upper 3×3, in a mat4.
    pub normal_matrix: [[f32; 4]; 4],
    /// World space, w = 1.
    pub camera_position: [f32; 4],
    /// Unit vector towards the light (zero for none), w = 0.
    pub light_direction: [f32; 4],
    pub light_ambient: [f32; 4],
    pub light_diffuse: [f32; 4],
    pub light_specular: [f32; 4],
    pub material_ambient: [f32; 4],
    pub material_diffuse: [f32; 4],
    pub material_specular: [f32; 4],
    /// This pass's target size in pixels.
    pub resolution: [f32; 2],
    /// The preset's output size in pixels (σ and widths are given in these).
    pub output_resolution: [f32; 2],
    /// Seconds since the editor started; 0 on the command line.
    pub time: f32,
    pub shininess: f32,
    /// Frames since the start or the last reset (0 on the first).
    pub frame_index: u32,
    pub padding: u32,
    /// The pointer over the viewport while its button is down, in output
    /// pixels (y down), z = 1 while down.
    pub pointer: [f32; 4],
}

/// Bytes of the `Frame` uniform.
pub const FRAME_UNIFORM_SIZE: u32 = std::mem::size_of::<FrameUniform>() as u32;

fn colour(rgb: [f32; 3]) -> [f32; 4] {
    [rgb[0], rgb[1], rgb[2], 1.0]
}

impl FrameUniform {
    /// The uniform for a pass of `target` size in a frame of `output` size.
    pub fn new(scene: &SceneSettings, target: (u32, u32), output: (u32, u32), time: f32) -> Self {
        let camera = &scene.camera;
        let aspect = output.0 as f32 / output.1 as f32;
        let model = Mat4::IDENTITY;
        let normal_matrix = Mat4::from_mat3(Mat3::from_mat4(model).inverse().transpose());
        let light = scene.light.unit_direction();
        Self {
            view: camera.view().to_cols_array_2d(),
            projection: camera.projection(aspect).to_cols_array_2d(),
            model: model.to_cols_array_2d(),
            normal_matrix: normal_matrix.to_cols_array_2d(),
            camera_position: camera.eye().extend(1.0).to_array(),
            light_direction: Vec4::new(light.x, light.y, light.z, 0.0).to_array(),
            light_ambient: colour(scene.light.ambient),
            light_diffuse: colour(scene.light.diffuse),
            light_specular: colour(scene.light.specular),
            material_ambient: colour(scene.material.ambient),
            material_diffuse: colour(scene.material.diffuse),
            material_specular: colour(scene.material.specular),
            resolution: [target.0 as f32, target.1 as f32],
            output_resolution: [output.0 as f32, output.1 as f32],
            time,
            shininess: scene.material.shininess,
            frame_index: 0,
            padding: 0,
            pointer: [0.0; 4],
        }
    }
}

#[cfg(test)]
mod tests {
    use std::mem::offset_of;

    use super::*;

    /// Every member of the WGSL `Frame` sits where the Rust struct puts it.
    #[test]
    fn the_uniform_matches_the_wgsl_struct_member_by_member() {
        let offsets = [
            ("view", offset_of!(FrameUniform, view)),
            ("projection", offset_of!(FrameUniform, projection)),
            ("model", offset_of!(FrameUniform, model)),
            ("normal_matrix", offset_of!(FrameUniform, normal_matrix)),
            ("camera_position", offset_of!(FrameUniform, camera_position)),
            ("light_direction", offset_of!(FrameUniform, light_direction)),
            ("light_ambient", offset_of!(FrameUniform, light_ambient)),
            ("light_diffuse", offset_of!(FrameUniform, light_diffuse)),
            ("light_specular", offset_of!(FrameUniform, light_specular)),
            ("material_ambient", offset_of!(FrameUniform, material_ambient)),
            ("material_diffuse", offset_of!(FrameUniform, material_diffuse)),
            ("material_specular", offset_of!(FrameUniform, material_specular)),
            ("resolution", offset_of!(FrameUniform, resolution)),
            ("output_resolution", offset_of!(FrameUniform, output_resolution)),
            ("time", offset_of!(FrameUniform, time)),
            ("shininess", offset_of!(FrameUniform, shininess)),
            ("frame_index", offset_of!(FrameUniform, frame_index)),
            ("pointer", offset_of!(FrameUniform, pointer)),
        ];
        let wgsl = crate::shader::engine_frame();
        let members: Vec<(&str, usize)> =
            wgsl.members.iter().map(|member| (member.name.as_str(), member.offset as usize)).collect();
        assert_eq!(members, offsets);
        // WGSL rounds the struct up to its 16-byte alignment; the Rust side pads explicitly.
        assert_eq!(wgsl.size.next_multiple_of(16), FRAME_UNIFORM_SIZE);
    }
}
