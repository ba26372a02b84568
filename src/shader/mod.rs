//! WGSL files: finding them (disk first, embedded copies as the fallback),
//! validating them with naga before wgpu sees them, checking them against
//! the binding convention of their pass, and reflecting their `Params` and
//! what they declare about themselves.

mod diagnostic;
mod interface;
mod params;
mod source;
mod traits;

pub use diagnostic::{Diagnostic, validate_wgsl};
pub use interface::{InterfaceInfo, PassInterface, check_interface};
pub use params::{ParamInfo, ParamLayout, ParamType, ParamValue, ScalarKind, Specialisation, reflect_params};
pub use source::{BUILTIN_SHADERS, ShaderSource, embedded_shader, load_shader, resolve_shader_path};
pub use traits::{ShaderTraits, shader_traits};
