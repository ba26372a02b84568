//! f64 versions of every built-in pass (the examples' compute vignette and
//! feedback accumulation too), evaluated on the CPU from the same
//! inputs the GPU gets, to measure how far the GPU's output is from exact:
//! the shading models from a captured G-buffer of barycentric coordinates,
//! the post passes (and the pyramid blooms' chains) from the very texture the GPU read.

mod bloom;
mod compare;
mod gbuffer;
mod image;
mod pyramid;
mod shading;
mod temporal;
mod vignette;

pub use bloom::{
    bilinear_resample, box_blur, bright_pass, combine, combine_cubic, gaussian_blur, gaussian_blur_2d,
    gaussian_blur_linear, mip_sigma, smoothstep_or_step, tent_downsample,
};
pub use compare::{ErrorStats, compare};
pub use gbuffer::{GBuffer, SceneFrame};
pub use image::{Image64, mirrored_index};
pub use pyramid::{
    PyramidKernel, cod_downsample, dual_downsample, dual_upsample, pyramid_bloom, pyramid_downs, tent_upsample,
};
pub use shading::{ShadedReference, ShadingModel, shade_gbuffer};
pub use temporal::accumulate;
pub use vignette::vignette;
