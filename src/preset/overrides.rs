//! Changing one value of a preset by name, as `--set KEY=VALUE` does: KEY is
//! `PASS.PARAM`, or `camera.*`, `light.*`, `material.*` by their preset names.

use super::Preset;
use crate::shader::ParamValue;

/// Why a setting was refused.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("--set {key}: {reason}")]
pub struct SettingError {
    pub key: String,
    pub reason: String,
}

/// Sets `key` to `value` in `preset`. Parameter names are checked against
/// the shader when the graph is built; everything else is checked here.
pub fn apply_setting(preset: &mut Preset, key: &str, value: &ParamValue) -> Result<(), SettingError> {
    apply(preset, key, value).map_err(|reason| SettingError { key: key.to_string(), reason })
}

fn apply(preset: &mut Preset, key: &str, value: &ParamValue) -> Result<(), String> {
    let (owner, field) =
        key.split_once('.').ok_or_else(|| "the key must be PASS.PARAM, camera.*, light.* or material.*".to_string())?;
    let number = || -> Result<f32, String> {
        let number = value
            .as_number()
            .filter(|_| !matches!(value, ParamValue::Bool(_)))
            .ok_or_else(|| format!("{value} is not a number"))?;
        finite(number as f32)
    };
    let vector3 = || -> Result<[f32; 3], String> {
        match value {
            ParamValue::Vector(values) if values.len() == 3 => {
                Ok([finite(values[0] as f32)?, finite(values[1] as f32)?, finite(values[2] as f32)?])
            }
            _ => Err(format!("{value} is not a three-component vector such as 1,0.5,0.2")),
        }
    };
    let scene = &mut preset.scene;
    match (owner, field) {
        ("camera", "yaw") => scene.camera.yaw = number()?,
        ("camera", "pitch") => scene.camera.pitch = number()?,
        ("camera", "distance") => scene.camera.distance = number()?,
        ("camera", "fov_y") => scene.camera.fov_y = number()?,
        ("camera", "near") => scene.camera.near = number()?,
        ("camera", "far") => scene.camera.far = number()?,
        ("camera", "target") => scene.camera.target = vector3()?,
        ("light", "direction") => scene.light.direction = vector3()?,
        ("light", "ambient") => scene.light.ambient = vector3()?,
        ("light", "diffuse") => scene.light.diffuse = vector3()?,
        ("light", "specular") => scene.light.specular = vector3()?,
        ("material", "ambient") => scene.material.ambient = vector3()?,
        ("material", "diffuse") => scene.material.diffuse = vector3()?,
        ("material", "specular") => scene.material.specular = vector3()?,
        ("material", "shininess") => scene.material.shininess = number()?,
        ("camera" | "light" | "material", _) => return Err(format!("{owner} has no field {field:?}")),
        (pass_name, param) => {
            let names: Vec<String> = preset.passes.iter().map(|pass| pass.name.clone()).collect();
            let pass = preset
                .pass_mut(pass_name)
                .ok_or_else(|| format!("there is no pass {pass_name:?} (the passes: {})", names.join(", ")))?;
            if !value.is_finite() {
                return Err(format!("{value} is not finite"));
            }
            pass.params.insert(param.to_string(), value.clone());
        }
    }
    Ok(())
}

fn finite(value: f32) -> Result<f32, String> {
    if value.is_finite() { Ok(value) } else { Err(format!("{value} is not a finite number")) }
}
