//! Shader files: finding them (disk first, embedded copies as the fallback),
//! resolving their `#import`s, turning WGSL or GLSL into naga's IR and
//! validating it before wgpu sees it (`diagnostic::validate`, the one place
//! a language enters), checking them against the binding convention of their pass, and
//! reflecting their `Params` and what they declare about themselves.

mod annotations;
mod call_order;
mod caught;
mod check;
mod compose;
mod diagnostic;
mod frame_check;
mod glsl;
mod glsl_text;
mod interface;
mod legacy;
mod legacy_compose;
mod legacy_prelude;
mod merge;
mod naga_rewrites;
mod param_value;
mod params;
mod sampler_params;
mod shadertoy;
mod source;
mod statements;
mod traits;

pub use check::{CheckedShader, check_shader, composed_builtin};
pub use compose::{ComposedShader, engine_modules};
pub use diagnostic::{Diagnostic, validate};
pub use frame_check::{FrameLayout, FrameMember, engine_frame};
pub use glsl::{glsl_refusal, glsl_stage};
pub use interface::{InterfaceInfo, PassInterface, check_interface};
pub use param_value::{ParamValue, ValueSyntaxError};
pub use params::{ParamError, ParamInfo, ParamLayout, ParamType, ScalarKind, Specialisation, reflect_params};
pub use shadertoy::channel_count as shadertoy_channel_count;
pub use source::{
    BUILTIN_SHADERS, ShaderSource, SourceError, embedded_shader, is_engine_module, load_pass_shader, load_shader,
    resolve_shader_path, tidy,
};
pub use traits::{ShaderTraits, shader_traits};
