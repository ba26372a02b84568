//! Where a shader's text comes from. A path in a preset resolves against the
//! preset's folder; a bare built-in name (`phong.wgsl`) also resolves to the
//! project's `shaders/` folder, and last to the copy embedded in the binary,
//! so the binary works from any folder while hot reload edits the real file.
//! The engine's importable modules (`shaders/lib/`) are embedded the same way.

use std::path::{Path, PathBuf};

use super::Language;
use super::glsl_text::lone_cr_as_lf;

/// A shader's text and where it was read from.
#[derive(Clone, Debug)]
pub struct ShaderSource {
    /// The file it came from; `None` for an embedded copy.
    pub path: Option<PathBuf>,
    /// The name shown in messages: the path, or `embedded:NAME`.
    pub display_name: String,
    pub text: String,
    /// The file read with it, where its language has one.
    pub companion: Companion,
    /// What it is written in, decided where it entered (`language.rs`).
    pub language: Language,
}

/// The file a pass's shader is read with: a GLSL scene pass's vertex
/// shader, which GLSL keeps in a file of its own (`vertex: "x.vert"`), or a
/// Shadertoy pass's Common code (the preset's `common: "x.glsl"`), put
/// before its own. No shader has both.
#[derive(Clone, Debug, Default)]
pub enum Companion {
    #[default]
    None,
    Vertex(Box<ShaderSource>),
    Common(Box<ShaderSource>),
}

impl Companion {
    /// The companion of a pass that names `vertex` and `common` files, as
    /// read (a preset gives a pass at most one of them).
    pub fn of(vertex: Option<ShaderSource>, common: Option<ShaderSource>) -> Self {
        match (vertex, common) {
            (Some(vertex), _) => Companion::Vertex(Box::new(vertex)),
            (None, Some(common)) => Companion::Common(Box::new(common)),
            (None, None) => Companion::None,
        }
    }
}

/// Why a shader's text could not be had.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum SourceError {
    #[error("{}: cannot read it: {reason}", path.display())]
    Unreadable { path: PathBuf, reason: String },
    #[error("shader {}: no such file", path.display())]
    Missing { path: PathBuf },
}

impl ShaderSource {
    /// This source in `language`, as its pass says (`PassDesc::shader`),
    /// with what its text says beyond that (`Language::read_in`): where a
    /// pass's language reaches its source.
    pub(crate) fn in_language(self, language: Language) -> Self {
        let language = language.read_in(&self.text);
        Self { language, ..self }
    }

    /// A GLSL scene pass's vertex shader, read with it.
    pub fn vertex(&self) -> Option<&ShaderSource> {
        match &self.companion {
            Companion::Vertex(vertex) => Some(vertex),
            _ => None,
        }
    }

    /// The same, to change (a test mutates it).
    pub fn vertex_mut(&mut self) -> Option<&mut ShaderSource> {
        match &mut self.companion {
            Companion::Vertex(vertex) => Some(vertex),
            _ => None,
        }
    }

    /// A Shadertoy pass's Common code, read with it.
    pub fn common(&self) -> Option<&ShaderSource> {
        match &self.companion {
            Companion::Common(common) => Some(common),
            _ => None,
        }
    }

    /// A shader of `text` called `display_name`, read from no file, alone
    /// (no vertex shader or Common code beside it).
    pub fn new(display_name: impl Into<String>, text: impl Into<String>) -> Self {
        let display_name = display_name.into();
        let text = lone_cr_as_lf(&text.into()).into_owned();
        Self {
            path: None,
            language: Language::of_file(&display_name).read_in(&text),
            display_name,
            text,
            companion: Companion::None,
        }
    }

    /// Reads the file at `path` whole (`read_settled`).
    pub fn read(path: &Path) -> Result<Self, SourceError> {
        let text = read_settled(path)
            .map_err(|error| SourceError::Unreadable { path: path.to_path_buf(), reason: error.to_string() })?;
        Ok(Self { path: Some(path.to_path_buf()), ..Self::new(path.display().to_string(), text) })
    }
}

/// How often a file that changes while it is read is read again.
const SETTLE_READS: usize = 5;

/// The text of `path`, read again when its size or modification time moved
/// during the read: an editor saving in place (truncate, then write) can be
/// caught half-way, and half a shader is no shader. After `SETTLE_READS`
/// tries the last text is taken; the reloader's retry covers a writer that
/// pauses longer than a read.
pub(crate) fn read_settled(path: &Path) -> std::io::Result<String> {
    let stamp = |path: &Path| std::fs::metadata(path).map(|meta| (meta.len(), meta.modified().ok()));
    let mut before = stamp(path)?;
    for _ in 1..SETTLE_READS {
        let text = std::fs::read_to_string(path)?;
        let after = stamp(path)?;
        if after == before && after.0 == text.len() as u64 {
            return Ok(text);
        }
        before = after;
        std::thread::sleep(std::time::Duration::from_millis(2));
    }
    std::fs::read_to_string(path)
}

/// The shaders shipped in `shaders/`, embedded as the fallback.
pub const BUILTIN_SHADERS: [(&str, &str); 48] = [
    ("accumulate.wgsl", include_str!("../../shaders/accumulate.wgsl")),
    ("bloom_add.wgsl", include_str!("../../shaders/bloom_add.wgsl")),
    ("blur_box.wgsl", include_str!("../../shaders/blur_box.wgsl")),
    ("blur_gaussian.wgsl", include_str!("../../shaders/blur_gaussian.wgsl")),
    ("blur_gaussian_columns.wgsl", include_str!("../../shaders/blur_gaussian_columns.wgsl")),
    ("blur_gaussian_linear.wgsl", include_str!("../../shaders/blur_gaussian_linear.wgsl")),
    ("blur_gaussian_rows.wgsl", include_str!("../../shaders/blur_gaussian_rows.wgsl")),
    ("brightpass.frag", include_str!("../../shaders/brightpass.frag")),
    ("brightpass.wgsl", include_str!("../../shaders/brightpass.wgsl")),
    ("combine.wgsl", include_str!("../../shaders/combine.wgsl")),
    ("combine_cubic.wgsl", include_str!("../../shaders/combine_cubic.wgsl")),
    ("copy.wgsl", include_str!("../../shaders/copy.wgsl")),
    ("display.wgsl", include_str!("../../shaders/display.wgsl")),
    ("dual_down.wgsl", include_str!("../../shaders/dual_down.wgsl")),
    ("dual_up.wgsl", include_str!("../../shaders/dual_up.wgsl")),
    ("fullscreen.wgsl", include_str!("../../shaders/fullscreen.wgsl")),
    ("gbuffer.wgsl", include_str!("../../shaders/gbuffer.wgsl")),
    ("gouraud.wgsl", include_str!("../../shaders/gouraud.wgsl")),
    ("legacy/blur.frag", include_str!("../../shaders/legacy/blur.frag")),
    ("legacy/brightpass.frag", include_str!("../../shaders/legacy/brightpass.frag")),
    ("legacy/combine.frag", include_str!("../../shaders/legacy/combine.frag")),
    ("legacy/phong.frag", include_str!("../../shaders/legacy/phong.frag")),
    ("legacy/phong.vert", include_str!("../../shaders/legacy/phong.vert")),
    ("legacy/toon.frag", include_str!("../../shaders/legacy/toon.frag")),
    ("legacy/toon.vert", include_str!("../../shaders/legacy/toon.vert")),
    ("lib/bspline.wgsl", include_str!("../../shaders/lib/bspline.wgsl")),
    ("lib/combine_levels.wgsl", include_str!("../../shaders/lib/combine_levels.wgsl")),
    ("lib/frame.glsl", include_str!("../../shaders/lib/frame.glsl")),
    ("lib/frame.wgsl", include_str!("../../shaders/lib/frame.wgsl")),
    ("lib/gaussian_tile.wgsl", include_str!("../../shaders/lib/gaussian_tile.wgsl")),
    ("lib/guards.wgsl", include_str!("../../shaders/lib/guards.wgsl")),
    ("lib/mesh.wgsl", include_str!("../../shaders/lib/mesh.wgsl")),
    ("lib/phong_lighting.wgsl", include_str!("../../shaders/lib/phong_lighting.wgsl")),
    ("lib/tent.wgsl", include_str!("../../shaders/lib/tent.wgsl")),
    ("lib/weighted_upsample.wgsl", include_str!("../../shaders/lib/weighted_upsample.wgsl")),
    ("phong.frag", include_str!("../../shaders/phong.frag")),
    ("phong.vert", include_str!("../../shaders/phong.vert")),
    ("phong.wgsl", include_str!("../../shaders/phong.wgsl")),
    ("pyramid_down.wgsl", include_str!("../../shaders/pyramid_down.wgsl")),
    ("pyramid_up.wgsl", include_str!("../../shaders/pyramid_up.wgsl")),
    ("shadertoy/common.glsl", include_str!("../../shaders/shadertoy/common.glsl")),
    ("shadertoy/ripples_buffer.glsl", include_str!("../../shaders/shadertoy/ripples_buffer.glsl")),
    ("shadertoy/ripples_image.glsl", include_str!("../../shaders/shadertoy/ripples_image.glsl")),
    ("tent_down.wgsl", include_str!("../../shaders/tent_down.wgsl")),
    ("toon.wgsl", include_str!("../../shaders/toon.wgsl")),
    ("vignette.comp", include_str!("../../shaders/vignette.comp")),
    ("vignette.wgsl", include_str!("../../shaders/vignette.wgsl")),
    ("visibility.wgsl", include_str!("../../shaders/visibility.wgsl")),
];

/// The embedded copy of a built-in shader.
pub fn embedded_shader(name: &str) -> Option<&'static str> {
    BUILTIN_SHADERS.iter().find(|(builtin, _)| *builtin == name).map(|(_, text)| *text)
}

/// The project's own `shaders/` folder, where it still exists on disk.
pub(super) fn project_shader_dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("shaders")
}

/// True where `path` is one of shaderlab's own engine modules
/// (`shaders/lib/` of the project): what every pass imports, and whose
/// `Frame` the engine's uniform is tested against. The editor does not
/// write them.
pub fn is_engine_module(path: &Path) -> bool {
    let engine = project_shader_dir().join("lib");
    match (path.canonicalize(), engine.canonicalize()) {
        (Ok(path), Ok(engine)) => path.starts_with(engine),
        _ => false,
    }
}

/// The file `name` stands for when read from a preset in `base_dir`, or
/// `None` where only the embedded copy exists.
pub fn resolve_shader_path(name: &str, base_dir: &Path) -> Option<PathBuf> {
    let beside = base_dir.join(name);
    if beside.is_file() {
        return Some(tidy_file(&beside));
    }
    // A name inside the shader folder (`phong.wgsl`, `legacy/phong.frag`) is also a built-in's.
    let inside = Path::new(name).components().all(|part| matches!(part, std::path::Component::Normal(_)));
    if inside {
        for folder in [base_dir.join("../shaders"), base_dir.join("shaders"), project_shader_dir()] {
            let candidate = folder.join(name);
            if candidate.is_file() {
                return Some(tidy_file(&candidate));
            }
        }
    }
    None
}

/// The existing file `path`, tidied where the tidy path is the same file (a
/// `..` after a link is left as it is).
fn tidy_file(path: &Path) -> PathBuf {
    let tidied = tidy(path);
    let same = tidied.canonicalize().ok().is_some_and(|tidied| path.canonicalize().ok() == Some(tidied));
    if same { tidied } else { path.to_path_buf() }
}

/// `path` with `.` dropped and each `dir/..` taken out, as messages should
/// show it (`shaders/brightpass.wgsl`, not `presets/../shaders/brightpass.wgsl`).
/// Lexical only: a `..` after a link may name another folder than the
/// tidied path.
pub fn tidy(path: &Path) -> PathBuf {
    use std::path::Component;
    let mut parts: Vec<Component> = Vec::new();
    for component in path.components() {
        match component {
            Component::CurDir => {}
            Component::ParentDir if matches!(parts.last(), Some(Component::Normal(_))) => {
                parts.pop();
            }
            other => parts.push(other),
        }
    }
    if parts.is_empty() { PathBuf::from(".") } else { parts.iter().collect() }
}

/// Reads the shader `name` as seen from `base_dir`.
pub fn load_shader(name: &str, base_dir: &Path) -> Result<ShaderSource, SourceError> {
    if let Some(path) = resolve_shader_path(name, base_dir) {
        return ShaderSource::read(&path);
    }
    if let Some(text) = embedded_shader(name) {
        return Ok(ShaderSource::new(format!("embedded:{name}"), text));
    }
    Err(SourceError::Missing { path: tidy(&base_dir.join(name)) })
}

/// Reads a pass's shader `name`, in the `language` its pass kind says,
/// and, where the pass has them, its GLSL vertex shader `vertex` and the
/// Shadertoy Common code `common`, all as seen from `base_dir`.
pub fn load_pass_shader(
    (name, language): (&str, Language),
    vertex: Option<&str>,
    common: Option<&str>,
    base_dir: &Path,
) -> Result<ShaderSource, SourceError> {
    let source = load_shader(name, base_dir)?;
    let vertex = vertex.map(|vertex| load_shader(vertex, base_dir)).transpose()?;
    let common = common.map(|common| load_shader(common, base_dir)).transpose()?;
    Ok(ShaderSource { companion: Companion::of(vertex, common), ..source }.in_language(language))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_lone_carriage_return_ends_a_line_and_keeps_its_place() {
        let source = ShaderSource::new("a.frag", "#define A 1\rfloat a = A;\r\nfloat b;\r");
        assert_eq!(source.text, "#define A 1\nfloat a = A;\r\nfloat b;\n");
    }

    #[test]
    fn paths_are_shown_without_dot_dot() {
        assert_eq!(tidy(Path::new("presets/../shaders/brightpass.wgsl")), Path::new("shaders/brightpass.wgsl"));
        assert_eq!(tidy(Path::new("./a/./b.wgsl")), Path::new("a/b.wgsl"));
        assert_eq!(tidy(Path::new("../up.wgsl")), Path::new("../up.wgsl"), "nothing to take it out of");
        let resolved = resolve_shader_path("brightpass.wgsl", &project_shader_dir().join("../presets")).expect("found");
        assert!(!resolved.to_string_lossy().contains(".."), "{}", resolved.display());
    }
}
