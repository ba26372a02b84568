//! The targets of passes whose texture is not a 2D picture alone: a cube
//! image's six faces, a volume, and the cube a Cubemap pass draws — each
//! with the picture the inspector shows (a cross of the faces, a slice).

use super::Renderer;
use crate::gpu::GpuContext;
use crate::graph::target::Target;
use crate::graph::volume_input::{volume_levels, volume_slice};
use crate::graph::{CubeFaces, GraphError};
use crate::preset::PassKind;
use crate::volume_file::read_volume;

impl Renderer {
    /// Pass `index`'s target where it has a cube or volume (`None` for
    /// another kind), and whether its texels are given (a file's).
    pub(super) fn shaped_target(
        &mut self,
        gpu: &GpuContext,
        index: usize,
    ) -> Result<Option<(Target, bool)>, GraphError> {
        let pass = &self.built.passes[index];
        let name = pass.name.as_str();
        let kind = pass.kind()?;
        if matches!(kind, PassKind::CubeImage(_) | PassKind::Volume(_) | PassKind::Cubemap(_))
            && self.request.injected.contains_key(name)
        {
            return Err(GraphError::pass(name, "--input replaces a 2D texture; this pass's is a cube or a volume"));
        }
        let levels = self.sampled_with_levels(index);
        let limit = gpu.device.limits();
        Ok(Some(match kind {
            PassKind::CubeImage(path) => {
                let faces = CubeFaces::read(&self.base_dir.join(path), pass.as_stored)
                    .map_err(|error| GraphError::Image { pass: name.to_string(), error })?;
                let faces = if pass.upside_down { faces.rows_reversed() } else { faces };
                within(name, "a face", faces.size, limit.max_texture_dimension_2d / 4)?;
                let count = if levels { faces.size.ilog2() + 1 } else { 1 };
                let target = Target::cube(gpu, name, wgpu::TextureFormat::Rgba32Float, faces.size, count)?;
                target.write_faces(gpu, &faces.faces, &faces.cross());
                (target, true)
            }
            PassKind::Volume(path) => {
                let volume = read_volume(&self.base_dir.join(path))
                    .map_err(|error| GraphError::pass(name, error.to_string()))?;
                let largest = volume.size.into_iter().max().unwrap_or(1);
                within(name, "a volume's side", largest, limit.max_texture_dimension_3d)?;
                let levels = volume_levels(&volume, levels);
                let target = Target::volume(gpu, name, volume.size, levels.len() as u32)?;
                target.write_volume(gpu, &levels);
                target.write(gpu, &volume_slice(&volume, 0));
                self.slots[index].volume = Some(volume);
                (target, true)
            }
            PassKind::Cubemap(_) => {
                let face = pass.face_size();
                within(name, "a face", face, limit.max_texture_dimension_2d / 4)?;
                let format = pass.texture_format().texture_format();
                (Target::cube(gpu, name, format, face, 1)?, false)
            }
            _ => return Ok(None),
        }))
    }

    /// Shows slice `z` of volume pass `pass`'s texture in its picture (the
    /// inspector's slider); false where `pass` is not a built volume.
    pub fn show_volume_slice(&self, gpu: &GpuContext, pass: &str, z: u32) -> bool {
        let Some(index) = self.index_of(pass) else { return false };
        let slot = &self.slots[index];
        let (Some(volume), Some(target)) = (&slot.volume, &slot.target) else { return false };
        target.write(gpu, &volume_slice(volume, z));
        slot.shown_slice.store(z, std::sync::atomic::Ordering::Relaxed);
        true
    }

    /// The slice volume pass `pass`'s picture shows, where it is one that is built.
    pub fn volume_slice(&self, pass: &str) -> Option<u32> {
        let index = self.index_of(pass)?;
        let slot = &self.slots[index];
        slot.volume.as_ref().map(|_| slot.shown_slice.load(std::sync::atomic::Ordering::Relaxed))
    }

    /// How a reader samples pass `pass`'s texture (2D where it is not built).
    pub fn sampled_as(&self, pass: &str) -> crate::shader::ChannelDimension {
        let index = self.index_of(pass);
        index.and_then(|index| self.slots[index].target.as_ref()).map(Target::dimension).unwrap_or_default()
    }

    /// The depth of volume pass `pass`, where it is one that is built.
    pub fn volume_depth(&self, pass: &str) -> Option<u32> {
        let index = self.index_of(pass)?;
        self.slots[index].volume.as_ref().map(|volume| volume.size[2])
    }
}

/// `size` where it is within the device's `limit`, else why not.
fn within(pass: &str, what: &str, size: u32, limit: u32) -> Result<(), GraphError> {
    if size > limit {
        return Err(GraphError::pass(
            pass,
            format!("{what} of {size} texels is beyond this device's limit of {limit}"),
        ));
    }
    Ok(())
}
