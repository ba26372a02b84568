//! The editor's structural edits of a preset — enable, rename, remove, move,
//! add a pass — as plain functions on a `Preset`, each refusing what would
//! leave the graph inconsistent with the reason. The workbench applies one to
//! a copy, rebuilds, and keeps the result only if it builds.

use crate::preset::{PassDesc, Preset};

/// Why an edit was refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct Refusal(pub String);

impl From<crate::graph::GraphError> for Refusal {
    fn from(error: crate::graph::GraphError) -> Self {
        Refusal(error.to_string())
    }
}

/// Enables or disables pass `name`.
pub(crate) fn set_enabled(preset: &mut Preset, name: &str, enabled: bool) -> Result<(), Refusal> {
    preset.pass_mut(name).ok_or_else(|| Refusal("no such pass".into()))?.enabled = enabled;
    Ok(())
}

/// Renames pass `old` to `new` and every reference to it; renaming a pass to
/// its own name changes nothing.
pub fn rename(preset: &mut Preset, old: &str, new: &str) -> Result<(), Refusal> {
    if old == new {
        return Ok(());
    }
    if new.is_empty() || new.contains(|c: char| !(c.is_alphanumeric() || c == '_' || c == '-')) {
        return Err(Refusal("a pass name is letters, digits, _ and -".into()));
    }
    if preset.pass(new).is_some() {
        return Err(Refusal(format!("a pass called {new} exists already")));
    }
    for pass in &mut preset.passes {
        if pass.name == old {
            pass.name = new.to_string();
        }
        for input in &mut pass.inputs {
            if input == old {
                *input = new.to_string();
            }
        }
    }
    if preset.output == old {
        preset.output = new.to_string();
    }
    Ok(())
}

/// Removes pass `name`; refused while another pass reads it.
pub fn remove(preset: &mut Preset, name: &str) -> Result<(), Refusal> {
    if preset.output == name {
        return Err(Refusal(format!("{name} is the preset's output")));
    }
    if let Some(reader) = preset.passes.iter().find(|pass| pass.inputs.iter().any(|input| input == name)) {
        return Err(Refusal(format!("{} reads it", reader.name)));
    }
    preset.passes.retain(|pass| pass.name != name);
    Ok(())
}

/// Moves pass `name` one place up or down in the list; a pass stays after
/// the passes it reads.
pub(crate) fn move_pass(preset: &mut Preset, name: &str, up: bool) -> Result<(), Refusal> {
    let index =
        preset.passes.iter().position(|pass| pass.name == name).ok_or_else(|| Refusal("no such pass".into()))?;
    let other = if up { index.checked_sub(1) } else { Some(index + 1).filter(|&i| i < preset.passes.len()) };
    let other = other.ok_or_else(|| Refusal("it is already at the end".into()))?;
    let reads = |reader: usize, read: usize| preset.passes[reader].inputs.contains(&preset.passes[read].name);
    if (up && reads(index, other)) || (!up && reads(other, index)) {
        return Err(Refusal("a pass stays after the passes it reads".into()));
    }
    preset.passes.swap(index, other);
    Ok(())
}

/// A name for a new pass running `shader`: its file stem and the first free number.
pub(crate) fn free_name(preset: &Preset, shader: &str) -> String {
    let stem = std::path::Path::new(shader)
        .file_stem()
        .map(|s| s.to_string_lossy().into_owned())
        .unwrap_or_else(|| "pass".into());
    (1..).map(|n| format!("{stem}{n}")).find(|name| preset.pass(name).is_none()).unwrap_or(stem)
}

/// Adds filter pass `name` running `shader` over `input`, right after it.
pub(crate) fn add_filter(preset: &mut Preset, name: &str, shader: &str, input: &str) -> Result<(), Refusal> {
    let at = preset.passes.iter().position(|pass| pass.name == input).map_or(preset.passes.len(), |i| i + 1);
    preset.passes.insert(
        at,
        PassDesc { filter: Some(shader.to_string()), inputs: vec![input.to_string()], ..PassDesc::named(name) },
    );
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::preset::parse_preset;

    fn preset() -> Preset {
        let text = r#"Preset(version: 1, name: "t", passes: [
            (name: "original", scene: "phong.wgsl"),
            (name: "bright", filter: "brightpass.wgsl", inputs: ["original"]),
        ], output: "bright")"#;
        parse_preset(text, std::path::Path::new("t.ron")).expect("parses")
    }

    #[test]
    fn renaming_follows_every_reference_and_its_own_name_is_no_change() {
        let mut preset = preset();
        rename(&mut preset, "bright", "bright").expect("its own name");
        rename(&mut preset, "original", "scene").expect("renames");
        assert_eq!(preset.passes[1].inputs, ["scene"]);
        assert!(rename(&mut preset, "scene", "bright").is_err(), "taken");
        assert!(rename(&mut preset, "scene", "a b").is_err(), "not a name");
    }

    #[test]
    fn a_pass_that_is_read_stays() {
        let mut preset = preset();
        assert!(remove(&mut preset, "original").is_err());
        assert!(move_pass(&mut preset, "bright", true).is_err(), "bright reads original");
        let name = free_name(&preset, "copy.wgsl");
        add_filter(&mut preset, &name, "copy.wgsl", "original").expect("adds");
        assert_eq!(preset.passes[1].name, "copy1");
        remove(&mut preset, "copy1").expect("nobody reads it");
    }
}
