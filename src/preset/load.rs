//! Reading a preset file. Every error names the file, and the line and
//! column where the parser knows them; loading never changes anything but
//! its return value, so a failed load leaves the caller's current preset be.

use std::path::{Path, PathBuf};

use serde::Deserialize;

use super::{PassDesc, PassFormat, PassKind, Preset};
use crate::scene::{BUILTIN_MODELS, builtin_mesh};
use crate::shader::{embedded_shader, resolve_shader_path};

/// The newest preset version this build reads.
pub const SUPPORTED_VERSION: u32 = 1;

/// Largest width or height a preset may ask for before a device is known;
/// the device's own limit is checked when the graph is built.
const MAX_SIZE: u32 = 65536;
/// The largest face a Cubemap pass may ask for (its cross is four faces wide; the device may allow less).
const MAX_FACE_SIZE: u32 = 4096;

/// RON as presets use it: `scene: "phong.wgsl"` rather than `Some("phong.wgsl")`.
pub(super) fn ron_options() -> ron::Options {
    ron::Options::default().with_default_extension(ron::extensions::Extensions::IMPLICIT_SOME)
}

/// Why a preset could not be loaded.
#[derive(Debug, thiserror::Error)]
pub enum PresetError {
    #[error("{}: {reason}", path.display())]
    Read { path: PathBuf, reason: String },
    #[error("{}:{line}:{column}: {reason}", path.display())]
    Parse { path: PathBuf, line: usize, column: usize, reason: String },
    #[error("{}: {reason}", path.display())]
    Invalid { path: PathBuf, reason: String },
}

/// Loads and checks the preset at `path`.
pub fn load_preset(path: &Path) -> Result<Preset, PresetError> {
    let bytes = std::fs::read(path)
        .map_err(|e| PresetError::Read { path: path.to_path_buf(), reason: format!("cannot read it: {e}") })?;
    let text = String::from_utf8(bytes).map_err(|e| {
        let valid = &e.as_bytes()[..e.utf8_error().valid_up_to()];
        let line = valid.iter().filter(|&&b| b == b'\n').count() + 1;
        let column = valid.iter().rev().take_while(|&&b| b != b'\n').count() + 1;
        PresetError::Parse { path: path.to_path_buf(), line, column, reason: "the file is not UTF-8 text".to_string() }
    })?;
    let preset = parse_preset(&text, path)?;
    let base_dir = path.parent().unwrap_or(Path::new(""));
    check_files(&preset, base_dir).map_err(|reason| PresetError::Invalid { path: path.to_path_buf(), reason })?;
    Ok(preset)
}

/// Every file the preset names must exist: shaders (beside the preset, or a
/// built-in), images, and a model that is not built in. The message names
/// the path as resolved.
fn check_files(preset: &Preset, base_dir: &Path) -> Result<(), String> {
    for pass in &preset.passes {
        let kind = pass.kind().map_err(|error| error.to_string())?;
        match kind {
            PassKind::Scene(shader)
            | PassKind::Filter(shader)
            | PassKind::Compute(shader)
            | PassKind::Shadertoy(shader)
            | PassKind::Sound(shader)
            | PassKind::Cubemap(shader) => {
                if resolve_shader_path(shader, base_dir).is_none() && embedded_shader(shader).is_none() {
                    return Err(format!(
                        "pass {}: shader {} does not exist",
                        pass.name,
                        base_dir.join(shader).display()
                    ));
                }
            }
            PassKind::Image(image) => {
                if !base_dir.join(image).is_file() {
                    return Err(format!("pass {}: image {} does not exist", pass.name, base_dir.join(image).display()));
                }
            }
            PassKind::CubeImage(faces) => {
                if !base_dir.join(faces).exists() {
                    return Err(format!(
                        "pass {}: cube image {} does not exist",
                        pass.name,
                        base_dir.join(faces).display()
                    ));
                }
            }
            PassKind::Volume(volume) => {
                if !base_dir.join(volume).is_file() {
                    return Err(format!(
                        "pass {}: volume {} does not exist",
                        pass.name,
                        base_dir.join(volume).display()
                    ));
                }
            }
            PassKind::Audio(audio) => {
                if !base_dir.join(audio).is_file() {
                    return Err(format!("pass {}: audio {} does not exist", pass.name, base_dir.join(audio).display()));
                }
            }
            // Its passes use the engine's own shaders; its parameters are checked as it expands.
            // A keyboard pass reads no file.
            PassKind::Effect(_) | PassKind::Keyboard => {}
        }
    }
    let model = &preset.scene.model;
    if builtin_mesh(model).is_none() && !base_dir.join(model).is_file() {
        return Err(format!(
            "model {} does not exist (and is not one of {})",
            base_dir.join(model).display(),
            BUILTIN_MODELS.join(", ")
        ));
    }
    Ok(())
}

/// Parses and checks preset `text`; `path` is only used in messages.
pub fn parse_preset(text: &str, path: &Path) -> Result<Preset, PresetError> {
    let invalid = |reason: String| PresetError::Invalid { path: path.to_path_buf(), reason };
    if text.trim().is_empty() {
        return Err(invalid("the file is empty; a preset starts with `Preset(version: 1, …)`".to_string()));
    }
    // The version is read on its own first, so a newer file says so instead
    // of failing on whatever field it added.
    #[derive(Deserialize)]
    #[serde(rename = "Preset")]
    struct VersionOnly {
        version: u32,
    }
    if let Ok(VersionOnly { version }) = ron_options().from_str::<VersionOnly>(text)
        && version > SUPPORTED_VERSION
    {
        return Err(invalid(format!(
            "version {version} is newer than this build reads (version {SUPPORTED_VERSION}); update shaderlab"
        )));
    }
    let preset: Preset = ron_options().from_str(text).map_err(|error| PresetError::Parse {
        path: path.to_path_buf(),
        line: error.span.start.line,
        column: error.span.start.col,
        reason: error.code.to_string(),
    })?;
    check(&preset).map_err(invalid)?;
    Ok(preset)
}

/// The checks a well-formed file must still pass.
fn check(preset: &Preset) -> Result<(), String> {
    if preset.version == 0 || preset.version > SUPPORTED_VERSION {
        return Err(format!("version {} is not one this build reads (1 to {SUPPORTED_VERSION})", preset.version));
    }
    let (width, height) = preset.size;
    if width == 0 || height == 0 || width > MAX_SIZE || height > MAX_SIZE {
        return Err(format!("size ({width}, {height}): width and height must be 1 to {MAX_SIZE}"));
    }
    if preset.passes.is_empty() {
        return Err("the preset has no passes".to_string());
    }
    let scene = &preset.scene;
    let camera = &scene.camera;
    let numbers = [
        ("scene.camera.yaw", camera.yaw),
        ("scene.camera.pitch", camera.pitch),
        ("scene.camera.distance", camera.distance),
        ("scene.camera.fov_y", camera.fov_y),
        ("scene.camera.near", camera.near),
        ("scene.camera.far", camera.far),
        ("scene.material.shininess", scene.material.shininess),
    ];
    let vectors = [
        ("scene.camera.target", &camera.target[..]),
        ("scene.light.direction", &scene.light.direction[..]),
        ("scene.light.ambient", &scene.light.ambient[..]),
        ("scene.light.diffuse", &scene.light.diffuse[..]),
        ("scene.light.specular", &scene.light.specular[..]),
        ("scene.material.ambient", &scene.material.ambient[..]),
        ("scene.material.diffuse", &scene.material.diffuse[..]),
        ("scene.material.specular", &scene.material.specular[..]),
        ("scene.background", &scene.background[..]),
    ];
    for (name, value) in
        numbers.into_iter().chain(vectors.into_iter().flat_map(|(name, values)| values.iter().map(move |v| (name, *v))))
    {
        if !value.is_finite() {
            return Err(format!("{name} is {value}; it must be a finite number"));
        }
    }
    for (index, pass) in preset.passes.iter().enumerate() {
        check_pass(index, pass)?;
    }
    if preset.pass(&preset.output).is_none() {
        return Err(format!("output {:?} is not one of the passes", preset.output));
    }
    for pass in &preset.passes {
        if let Some(tiles) = pass.live_tiles.as_ref().filter(|tiles| preset.pass(&tiles.of).is_none()) {
            return Err(format!("pass {}: live_tiles of {:?}, which is not one of the passes", pass.name, tiles.of));
        }
    }
    Ok(())
}

/// The checks of what a pass's texture holds and how it is drawn: canvas
/// colour, an sRGB format, live tiles.
fn check_texture(pass: &PassDesc, kind: &PassKind<'_>) -> Result<(), String> {
    if pass.srgb_colour && !matches!(kind, PassKind::Shadertoy(_) | PassKind::Filter(_)) {
        return Err(format!(
            "pass {}: srgb_colour is for a Shadertoy or filter pass (shadertoy: \"….glsl\", filter: \"….wgsl\")",
            pass.name
        ));
    }
    if pass.srgb_colour && !matches!(pass.format, PassFormat::Rgba16Float | PassFormat::Rgba8UnormSrgb) {
        return Err(format!(
            "pass {}: srgb_colour stores the pass as the site's canvas, Rgba8UnormSrgb; leave out format",
            pass.name
        ));
    }
    if let Some(tiles) = &pass.live_tiles {
        if !matches!(kind, PassKind::Filter(_)) {
            return Err(format!("pass {}: live_tiles is for a filter pass (filter: \"….wgsl\")", pass.name));
        }
        if !tiles.reach.iter().all(|reach| reach.is_finite() && (0.0..=MAX_SIZE as f32).contains(reach)) {
            return Err(format!(
                "pass {}: live_tiles' reach {:?} must be 0 to {MAX_SIZE} texels of {}",
                pass.name, tiles.reach, tiles.of
            ));
        }
    }
    if matches!(kind, PassKind::Compute(_)) && pass.format == PassFormat::Rgba8UnormSrgb {
        return Err(format!(
            "pass {}: a compute pass writes its texture as storage, which an sRGB texture cannot be; \
             give it Rgba8Unorm, Rgba16Float or Rgba32Float",
            pass.name
        ));
    }
    Ok(())
}

/// The checks each pass must pass: `index` is its place, for a pass without a name.
fn check_pass(index: usize, pass: &PassDesc) -> Result<(), String> {
    // A pass's name names its texture and, in `render -o DIR` and an export, its files.
    if pass.name.trim().is_empty() {
        return Err(format!("pass {index} has no name; a pass's name names its texture and its files"));
    }
    if pass.name.contains(['/', '\\']) || pass.name == "." || pass.name == ".." || pass.name.contains(char::is_control)
    {
        return Err(format!(
            "pass {:?}: a pass's name names its files, so it cannot be a path or hold a separator",
            pass.name
        ));
    }
    let kind = pass.kind().map_err(|error| error.to_string())?;
    if !(pass.scale.is_finite() && pass.scale > 0.0 && pass.scale <= 4.0) {
        return Err(format!("pass {}: scale {} must be above 0 and at most 4", pass.name, pass.scale));
    }
    if let Some((name, value)) = pass.params.iter().find(|(_, value)| !value.is_finite()) {
        return Err(format!("pass {}: parameter {name} is {value}; it must be finite", pass.name));
    }
    for (set, option) in [(pass.as_stored, "as_stored"), (pass.upside_down, "upside_down")] {
        if set && !matches!(kind, PassKind::Image(_) | PassKind::CubeImage(_)) {
            return Err(format!(
                "pass {}: {option} is for an image or cube image pass (image: \"….png\", cube_image: \"….png\")",
                pass.name
            ));
        }
    }
    check_texture(pass, &kind)?;
    let shadertoy = matches!(kind, PassKind::Shadertoy(_) | PassKind::Sound(_) | PassKind::Cubemap(_));
    if !pass.channel_dimensions.is_empty() && !shadertoy {
        return Err(format!(
            "pass {}: channel_dimensions is for a Shadertoy, Sound or Cubemap pass (shadertoy: \"….glsl\")",
            pass.name
        ));
    }
    match (pass.face_size, kind) {
        (Some(size), PassKind::Cubemap(_)) if !(1..=MAX_FACE_SIZE).contains(&size) => {
            return Err(format!("pass {}: face_size is {size}; it must be 1 to {MAX_FACE_SIZE}", pass.name));
        }
        (Some(_), PassKind::Cubemap(_)) | (None, _) => {}
        (Some(_), _) => {
            return Err(format!("pass {}: face_size is for a Cubemap pass (cubemap: \"….glsl\")", pass.name));
        }
    }
    if pass.channel_dimensions.len() > pass.inputs.len() {
        return Err(format!(
            "pass {}: channel_dimensions gives {} channels, and the pass has {} inputs",
            pass.name,
            pass.channel_dimensions.len(),
            pass.inputs.len()
        ));
    }
    if pass.as_stored && pass.scale != 1.0 {
        return Err(format!("pass {}: an image pass as_stored has its file's size; leave out scale", pass.name));
    }
    let fixed_size = match kind {
        PassKind::Keyboard => Some("a keyboard pass is the site's 256×3 texture"),
        PassKind::Audio(_) => Some("an audio pass is the site's 512×2 texture"),
        PassKind::CubeImage(_) => Some("a cube image pass has its faces' size"),
        PassKind::Volume(_) => Some("a volume pass has its file's size and format"),
        _ => None,
    };
    if let Some(texture) = fixed_size.filter(|_| pass.scale != 1.0 || pass.format != PassFormat::default()) {
        return Err(format!("pass {}: {texture}; leave out scale and format", pass.name));
    }
    if matches!(kind, PassKind::Cubemap(_)) && pass.scale != 1.0 {
        return Err(format!("pass {}: a Cubemap pass's faces are face_size texels a side; leave out scale", pass.name));
    }
    let reads_nothing = matches!(
        kind,
        PassKind::Scene(_)
            | PassKind::Image(_)
            | PassKind::CubeImage(_)
            | PassKind::Volume(_)
            | PassKind::Audio(_)
            | PassKind::Keyboard
    );
    if reads_nothing && !pass.inputs.is_empty() {
        return Err(format!(
            "pass {}: a scene, image, cube image, volume, audio or keyboard pass reads no inputs, but it lists {:?}",
            pass.name, pass.inputs
        ));
    }
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    const MINIMAL: &str =
        r#"Preset(version: 1, name: "t", passes: [(name: "original", scene: "phong.wgsl")], output: "original")"#;

    fn parse(text: &str) -> Result<Preset, PresetError> {
        parse_preset(text, Path::new("test.ron"))
    }

    #[test]
    fn a_minimal_preset_takes_the_defaults() {
        let preset = parse(MINIMAL).expect("loads");
        assert_eq!(preset.size, (1280, 720));
        assert_eq!(preset.scene.model, "torus");
        assert!(preset.passes[0].enabled);
    }

    #[test]
    fn errors_name_the_file_and_position() {
        let cases = [
            ("", "empty"),
            ("Preset(version: 1,", "test.ron:1:"),
            (
                r#"Preset(version: 2, name: "t", passes: [], output: "x", shiny: 1)"#,
                "newer than this build reads (version 1)",
            ),
            (&MINIMAL.replace("name: \"t\"", "name: \"t\", colour: 3"), "colour"),
            (&MINIMAL.replace("version: 1", "version: \"one\""), "test.ron:1:"),
            (&MINIMAL.replace("scene: \"phong.wgsl\"", "shader: \"phong.wgsl\""), "shader"),
            (&MINIMAL.replace(", output: \"original\"", ""), "output"),
            (&MINIMAL.replace("name: \"t\"", "name: \"t\", size: (0, 10)"), "size"),
            (&MINIMAL.replace("scene: \"phong.wgsl\"", "scene: \"phong.wgsl\", params: {\"ka\": inf}"), "finite"),
            (&MINIMAL.replace("scene: \"phong.wgsl\"", "scene: \"a.wgsl\", filter: \"b.wgsl\""), "more than one kind"),
            (
                &MINIMAL.replace("scene: \"phong.wgsl\"", "scene: \"a.wgsl\", as_stored: true"),
                "for an image or cube image pass",
            ),
            (&MINIMAL.replace("scene: \"phong.wgsl\"", "scene: \"a.wgsl\", upside_down: true"), "upside_down is for"),
            (
                &MINIMAL.replace("scene: \"phong.wgsl\"", "scene: \"a.wgsl\", srgb_colour: true"),
                "for a Shadertoy or filter pass",
            ),
            (
                &MINIMAL.replace("scene: \"phong.wgsl\"", "filter: \"a.wgsl\", srgb_colour: true, format: Rgba32Float"),
                "leave out format",
            ),
            (&MINIMAL.replace("scene: \"phong.wgsl\"", "compute: \"a.wgsl\", format: Rgba8UnormSrgb"), "cannot be"),
            (
                &MINIMAL.replace(
                    "scene: \"phong.wgsl\"",
                    "scene: \"a.wgsl\", live_tiles: (of: \"original\", reach: (1, 1))",
                ),
                "live_tiles is for a filter pass",
            ),
            (
                &MINIMAL.replace(
                    "scene: \"phong.wgsl\"",
                    "filter: \"a.wgsl\", live_tiles: (of: \"original\", reach: (-1, 1))",
                ),
                "must be 0 to",
            ),
            (
                &MINIMAL
                    .replace("scene: \"phong.wgsl\"", "filter: \"a.wgsl\", live_tiles: (of: \"gone\", reach: (1, 1))"),
                "which is not one of the passes",
            ),
            (&MINIMAL.replace("scene: \"phong.wgsl\"", "image: \"a.png\", as_stored: true, scale: 0.5"), "file's size"),
            (&MINIMAL.replace("name: \"original\"", "name: \"\""), "pass 0 has no name"),
            (&MINIMAL.replace("name: \"original\"", "name: \"../up\""), "cannot be a path"),
        ];
        for (text, expected) in cases {
            let message = parse(text).expect_err(text).to_string();
            assert!(message.starts_with("test.ron"), "{message}");
            assert!(message.contains(expected), "{text:?} gave {message:?}, wanted {expected:?}");
        }
    }

    #[test]
    fn missing_files_are_named_as_resolved() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("p.ron");
        std::fs::write(&path, MINIMAL.replace("phong.wgsl", "shaders/mine.wgsl")).expect("write");
        let message = load_preset(&path).expect_err("missing shader").to_string();
        assert!(message.contains(&dir.path().join("shaders/mine.wgsl").display().to_string()), "{message}");
        let text = MINIMAL.replace("name: \"t\"", "name: \"t\", scene: (model: \"models/gone.obj\")");
        std::fs::write(&path, text).expect("write");
        let message = load_preset(&path).expect_err("missing model").to_string();
        assert!(message.contains("models/gone.obj") && message.contains("does not exist"), "{message}");
    }

    #[test]
    fn non_utf8_is_reported_with_its_line() {
        let dir = tempfile::tempdir().expect("temp dir");
        let path = dir.path().join("bad.ron");
        std::fs::write(&path, b"Preset(\n  name: \"\xff\"").expect("write");
        let message = load_preset(&path).expect_err("not UTF-8").to_string();
        assert!(message.contains("bad.ron:2:") && message.contains("UTF-8"), "{message}");
    }
}
