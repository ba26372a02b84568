//! Shader files: finding them (disk first, embedded copies as the fallback),
//! resolving their `#import`s, turning WGSL or GLSL into naga's IR and
//! validating it before wgpu sees it (`diagnostic::validate`, the one place
//! a language enters), checking them against the binding convention of their pass, and
//! reflecting their `Params` and what they declare about themselves. The GLSL
//! frontend — GLSL 4.50, the 1.10/1.20 translation (`glsl/legacy/`) and the
//! Shadertoy wrapper (`glsl/shadertoy/`) — is the folder `glsl/`; WGSL and
//! what every language shares (sources, `#import`, the preprocessor and the
//! text scanner, the limits, the checks) stay here.

mod annotations;
mod backend_check;
mod caught;
mod check;
mod compose;
pub mod cube_faces;
mod diagnostic;
mod driver_spirv;
mod frame_check;
mod glsl;
mod glsl_text;
mod interface;
mod language;
mod limits;
mod param_value;
mod params;
mod pp_condition;
mod preprocess;
mod short_loops;
mod source;
mod statements;
pub use statements::can_discard;
mod text_figures;
mod tile_marks;
mod tokens;
mod traits;
mod worker;
mod writers;

pub use backend_check::{DriverLanguage, check_driver_writer};
pub use check::{CheckedShader, check_shader, composed_builtin};
pub use compose::{ComposedShader, engine_modules};
pub use diagnostic::{Diagnostic, validate};
pub use driver_spirv::driver_spirv;
pub use frame_check::{FrameLayout, FrameMember, engine_frame};
pub use glsl::shadertoy::channels_of as shadertoy_channel_count;
pub use glsl::{glsl_refusal, glsl_stage};
pub use interface::{InterfaceInfo, MAX_INPUT_SHAPES, PassInterface, check_interface};
pub use language::{ChannelDimension, Language, Shadertoy, ShadertoyMain};
pub use param_value::{ParamValue, ValueSyntaxError};
pub use params::{ParamError, ParamInfo, ParamLayout, ParamType, ScalarKind, Specialisation, reflect_params};
pub use source::{
    BUILTIN_SHADERS, Companion, ShaderSource, SourceError, embedded_shader, is_engine_module, load_pass_shader,
    load_shader, resolve_shader_path, tidy,
};
pub use text_figures::{TextFigures, text_figures};
pub use tile_marks::{TILE_MARKS_GROUP, TILE_SIDE, mark_tiles};
pub use traits::{ShaderTraits, shader_traits};
pub use worker::{deep_stack_thread, on_deep_stack};
pub use writers::{
    Resource, ResourceRole, Slot, TargetLanguage, WrittenCode, WrittenFile, as_compiled, parse_back_wgsl, resources_of,
    slot, write_module,
};

/// shaderlab's limits on shader text, for the docs and the test that
/// measures real shaders against them.
pub mod text_limits {
    pub use super::limits::{MAX_BLOCK_DEPTH, MAX_FILE_BYTES, MAX_LINE_BYTES, MAX_NESTING, MAX_STATEMENT_TOKENS};
    pub use super::preprocess::{MAX_CONDITIONAL_DEPTH, MAX_EXPANDED_TOKENS, MAX_MACRO_DEPTH};
}
