//! The exported folder as the host reads it: `params.json` (what shaderlab
//! wrote for a host: each pass's kind, target, inputs and files, and the
//! values of the uniform blocks) and the byte images of those blocks.

use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

use anyhow::Context as _;
use serde::Deserialize;

/// `params.json`.
#[derive(Debug, Deserialize)]
pub struct Export {
    pub output: String,
    pub background: [f64; 4],
    pub frame: Block,
    pub passes: Vec<Pass>,
    pub mesh: Option<MeshInfo>,
    /// Where it was read from.
    #[serde(skip)]
    pub dir: PathBuf,
}

/// A uniform block: its size and its members' values.
#[derive(Debug, Deserialize)]
pub struct Block {
    pub size: u32,
    pub members: Vec<Member>,
}

#[derive(Debug, Deserialize)]
pub struct Member {
    pub name: String,
    #[serde(rename = "type")]
    pub ty: String,
    pub offset: u32,
    pub value: serde_json::Value,
}

/// One pass that runs a shader.
#[derive(Debug, Deserialize)]
pub struct Pass {
    pub pass: String,
    /// `scene`, `filter` or `compute`.
    pub kind: String,
    pub size: [u32; 2],
    pub format: String,
    /// The format its target is drawn through: `rgba8unorm` for a pass
    /// stored as the site's canvas, whose `rgba8unormsrgb` texture keeps the
    /// codes the shader writes (an export from before this field: its `format`).
    #[serde(default)]
    pub drawn_format: Option<String>,
    pub inputs: Vec<Input>,
    pub workgroup_size: Option<[u32; 3]>,
    pub outline: Option<bool>,
    pub ramp: Option<Vec<f64>>,
    pub keeps_discarded_texels: bool,
    pub files: BTreeMap<String, Vec<String>>,
    pub params_size: u32,
    pub params: Vec<Member>,
    pub override_constants: BTreeMap<String, f64>,
}

#[derive(Debug, Deserialize)]
pub struct Input {
    pub pass: String,
    pub previous_frame: bool,
    /// `linear`, `nearest` or `mipmap`.
    pub filter: String,
    /// `clamp` or `repeat`.
    pub wrap: String,
}

/// `mesh.bin`: the vertices (32 bytes each), then the u32 indices.
#[derive(Debug, Deserialize)]
pub struct MeshInfo {
    pub file: String,
    pub vertices: u32,
    pub indices: u32,
    pub indices_at: u32,
}

impl Export {
    pub fn read(dir: &Path) -> anyhow::Result<Self> {
        let path = dir.join("params.json");
        let text = std::fs::read_to_string(&path).with_context(|| format!("reading {}", path.display()))?;
        let mut export: Export = serde_json::from_str(&text).with_context(|| format!("reading {}", path.display()))?;
        export.dir = dir.to_path_buf();
        Ok(export)
    }

    /// The `Frame` block's bytes for a pass of `size` (its `resolution`).
    pub fn frame_bytes(&self, size: [u32; 2]) -> Vec<u8> {
        let mut bytes = block_bytes(self.frame.size, &self.frame.members);
        let resolution = self.frame.members.iter().find(|member| member.name == "resolution");
        let at = resolution.map_or(usize::MAX, |member| member.offset as usize);
        if let Some(slot) = bytes.get_mut(at..at.saturating_add(8)) {
            slot[..4].copy_from_slice(&(size[0] as f32).to_le_bytes());
            slot[4..].copy_from_slice(&(size[1] as f32).to_le_bytes());
        }
        bytes
    }

    /// The texture format of `pass` and the one it is drawn through.
    pub fn formats_of(pass: &Pass) -> anyhow::Result<(wgpu::TextureFormat, wgpu::TextureFormat)> {
        let format = crate::textures::format_named(&pass.format)?;
        let drawn = pass.drawn_format.as_deref().map_or(Ok(format), crate::textures::format_named)?;
        Ok((format, drawn))
    }

    /// The WGSL file of `pass`.
    pub fn wgsl_of(&self, pass: &Pass) -> anyhow::Result<PathBuf> {
        let file = pass.files.get("wgsl").and_then(|files| files.first());
        let file = file.with_context(|| format!("pass {} has no WGSL file (export with --as wgsl)", pass.pass))?;
        Ok(self.dir.join(file))
    }
}

/// A block of `size` bytes (at least 16) holding `members`, each at its offset.
pub fn block_bytes(size: u32, members: &[Member]) -> Vec<u8> {
    let mut bytes = vec![0u8; size.max(16) as usize];
    for member in members {
        let values: Vec<&serde_json::Value> = match &member.value {
            serde_json::Value::Array(values) => values.iter().collect(),
            value => vec![value],
        };
        for (index, value) in values.into_iter().enumerate() {
            let word = if member.ty.contains("u32") {
                (value.as_f64().unwrap_or(0.0) as u32).to_le_bytes()
            } else if member.ty.contains("i32") {
                (value.as_f64().unwrap_or(0.0) as i32).to_le_bytes()
            } else {
                (value.as_f64().unwrap_or(0.0) as f32).to_le_bytes()
            };
            let at = member.offset as usize + 4 * index;
            if let Some(slot) = bytes.get_mut(at..at + 4) {
                slot.copy_from_slice(&word);
            }
        }
    }
    bytes
}
