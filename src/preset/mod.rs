//! Presets: the user's work as a RON file — passes, shaders, parameters,
//! model, camera, light and size — loaded with errors that name the file and
//! line, and saved atomically so that a failed save never loses the old file.

mod load;
mod overrides;
mod save;
mod schema;

pub use load::{PresetError, SUPPORTED_VERSION, load_preset, parse_preset};
pub use overrides::{SettingError, apply_setting};
pub use save::{save_preset, to_text};
pub use schema::{
    InputSampler, LiveTiles, PREVIOUS_FRAME, PassDesc, PassFormat, PassKind, PassKindError, PassShader, Preset,
    SITE_FACE_SIZE, SamplerFilter, SamplerWrap, SceneSettings, input_pass, scaled_size,
};
