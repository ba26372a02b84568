//! A pass's parameters, read from its WGSL: the struct bound as
//! `@group(1) @binding(0) var<uniform> params: Params` is the one source of
//! truth. Member names, types and byte offsets come from naga; defaults,
//! ranges, widget hints and what a parameter tells the engine from the
//! members' `///` doc comments (`annotations.rs`).

use std::collections::BTreeMap;
use std::fmt;

use super::annotations::parse_annotations;
use super::{ComposedShader, Diagnostic, ParamValue};

/// Why values do not fit a shader's `Params`.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
pub enum ParamError {
    #[error("the shader has no parameter {name:?} (its parameters: {known})")]
    Unknown { name: String, known: String },
    #[error("parameter {name} ({ty}): {reason}")]
    Value { name: String, ty: ParamType, reason: String },
}

/// The scalar kind and component count of a parameter.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct ParamType {
    pub kind: ScalarKind,
    /// 1 for a scalar, 2 to 4 for a vector.
    pub components: u32,
}

/// The scalar types a parameter may have.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum ScalarKind {
    F32,
    I32,
    U32,
}

impl fmt::Display for ParamType {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        let scalar = match self.kind {
            ScalarKind::F32 => "f32",
            ScalarKind::I32 => "i32",
            ScalarKind::U32 => "u32",
        };
        if self.components == 1 { write!(f, "{scalar}") } else { write!(f, "vec{}<{scalar}>", self.components) }
    }
}

/// One member of `Params`.
#[derive(Clone, Debug, PartialEq)]
pub struct ParamInfo {
    pub name: String,
    pub ty: ParamType,
    /// Byte offset in the uniform buffer, from naga's layout.
    pub offset: u32,
    /// From `@default(…)`, else zero.
    pub default: ParamValue,
    /// From `@range(min, max)`: the widget's bounds (values outside are allowed).
    pub range: Option<(f64, f64)>,
    /// `@color`: edit as a colour.
    pub color: bool,
    /// From `@zero_skips_inputs(k, …)`: while this parameter is zero the
    /// pass does not read these inputs (by binding order), so what only
    /// feeds them is skipped.
    pub zero_skips: Vec<usize>,
    /// From `@specialise(NAME)` or `@specialise(NAME, V)`: while this
    /// parameter is V (default 0), pipelines are compiled with the shader's
    /// `override NAME: bool` set to false, so the work it guards is not in them.
    pub specialise: Option<Specialisation>,
    /// `@ramp_levels`: the number of levels of the ramp the engine
    /// generates for a scene pass that reads one.
    pub ramp_levels: bool,
    /// `@zero_skips_outline`: while this parameter is zero the engine skips
    /// the outline draw (`vs_outline`/`fs_outline`).
    pub zero_skips_outline: bool,
    /// The doc comment without its annotations.
    pub doc: String,
}

impl ParamInfo {
    /// A member before its doc comment is read: default zero, no hints.
    pub(super) fn unannotated(name: String, ty: ParamType, offset: u32) -> Self {
        let default = if ty.components == 1 {
            ParamValue::Number(0.0)
        } else {
            ParamValue::Vector(vec![0.0; ty.components as usize])
        };
        Self {
            name,
            ty,
            offset,
            default,
            range: None,
            color: false,
            zero_skips: Vec::new(),
            specialise: None,
            ramp_levels: false,
            zero_skips_outline: false,
            doc: String::new(),
        }
    }
}

/// A parameter's value that switches a term off, and the override constant
/// that compiles the term out.
#[derive(Clone, Debug, PartialEq)]
pub struct Specialisation {
    /// The `override NAME: bool` of the shader.
    pub constant: String,
    /// The parameter's value at which the constant is false.
    pub off_at: f64,
}

/// The reflected `Params` struct of one shader.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct ParamLayout {
    /// Bytes of the uniform buffer (naga's struct span).
    pub size: u32,
    pub params: Vec<ParamInfo>,
}

impl ParamLayout {
    /// The parameter called `name`.
    pub fn get(&self, name: &str) -> Option<&ParamInfo> {
        self.params.iter().find(|param| param.name == name)
    }

    /// The value of `name`: the one in `values`, else the shader's default.
    pub(crate) fn value_of<'a>(
        &'a self,
        name: &str,
        values: &'a BTreeMap<String, ParamValue>,
    ) -> Option<&'a ParamValue> {
        values.get(name).or_else(|| self.get(name).map(|param| &param.default))
    }

    /// The override constants `values` switch off (sorted): the key of the
    /// pipeline variant they need, empty for the general one.
    pub(crate) fn switched_off(&self, values: &BTreeMap<String, ParamValue>) -> Vec<String> {
        let mut constants: Vec<String> = self
            .params
            .iter()
            .filter_map(|param| {
                let specialisation = param.specialise.as_ref()?;
                let value = self.value_of(&param.name, values)?.as_number()?;
                (value == specialisation.off_at).then(|| specialisation.constant.clone())
            })
            .collect();
        constants.sort();
        constants.dedup();
        constants
    }

    /// The number of ramp levels `values` ask for (the `@ramp_levels`
    /// parameter's value, else its default), where the shader has one.
    pub fn ramp_levels(&self, values: &BTreeMap<String, ParamValue>) -> Option<f64> {
        let param = self.params.iter().find(|param| param.ramp_levels)?;
        self.value_of(&param.name, values)?.as_number()
    }

    /// Whether `values` switch the outline draw off (a `@zero_skips_outline`
    /// parameter at zero).
    pub(crate) fn outline_skipped(&self, values: &BTreeMap<String, ParamValue>) -> bool {
        self.params.iter().filter(|param| param.zero_skips_outline).any(|param| {
            self.value_of(&param.name, values).and_then(ParamValue::as_number).is_some_and(|value| value <= 0.0)
        })
    }

    /// The inputs (by binding order) that `values` switch off: those of the
    /// `@zero_skips_inputs` parameters that are zero.
    pub(crate) fn unread_inputs(&self, values: &BTreeMap<String, ParamValue>) -> Vec<usize> {
        self.params
            .iter()
            .filter(|param| self.value_of(&param.name, values).and_then(ParamValue::as_number) == Some(0.0))
            .flat_map(|param| param.zero_skips.iter().copied())
            .collect()
    }

    /// Packs `values` (by name; missing ones take their defaults) into the
    /// uniform buffer's bytes.
    pub(crate) fn pack(&self, values: &BTreeMap<String, ParamValue>) -> Result<Vec<u8>, ParamError> {
        if let Some(unknown) = values.keys().find(|name| self.get(name).is_none()) {
            let known: Vec<&str> = self.params.iter().map(|param| param.name.as_str()).collect();
            return Err(ParamError::Unknown {
                name: unknown.clone(),
                known: if known.is_empty() { "none".to_string() } else { known.join(", ") },
            });
        }
        let mut bytes = vec![0u8; self.size.max(16).next_multiple_of(16) as usize];
        for param in &self.params {
            let value = values.get(&param.name).unwrap_or(&param.default);
            let components = components_of(value, param.ty).map_err(|reason| ParamError::Value {
                name: param.name.clone(),
                ty: param.ty,
                reason,
            })?;
            for (i, component) in components.iter().enumerate() {
                let at = param.offset as usize + 4 * i;
                let word = match param.ty.kind {
                    ScalarKind::F32 => (*component as f32).to_le_bytes(),
                    ScalarKind::I32 => (*component as i32).to_le_bytes(),
                    ScalarKind::U32 => (*component as u32).to_le_bytes(),
                };
                bytes[at..at + 4].copy_from_slice(&word);
            }
        }
        Ok(bytes)
    }
}

/// The components `value` gives a member of type `ty`, checked.
pub(super) fn components_of(value: &ParamValue, ty: ParamType) -> Result<Vec<f64>, String> {
    let components = match value {
        ParamValue::Vector(values) => values.clone(),
        ParamValue::Name(name) => return Err(format!("{name} is a name; the shader wants {ty}")),
        other => vec![other.as_number().unwrap_or_default()],
    };
    if components.len() != ty.components as usize {
        return Err(format!("{value} has {} components, the shader wants {}", components.len(), ty.components));
    }
    if ty.kind != ScalarKind::F32 {
        if let Some(bad) = components.iter().find(|c| c.fract() != 0.0 || !c.is_finite()) {
            return Err(format!("{bad} is not a whole number"));
        }
        if ty.kind == ScalarKind::U32 && components.iter().any(|c| *c < 0.0 || *c > f64::from(u32::MAX)) {
            return Err(format!("{value} is outside 0…{}", u32::MAX));
        }
        if ty.kind == ScalarKind::I32 && components.iter().any(|c| *c < f64::from(i32::MIN) || *c > f64::from(i32::MAX))
        {
            return Err(format!("{value} is outside the range of i32"));
        }
    } else if let Some(bad) = components.iter().find(|c| !c.is_finite()) {
        return Err(format!("{bad} is not a finite number"));
    }
    Ok(components)
}

/// Reads the `Params` struct of `module`: the type of its uniform at
/// `@group(1) @binding(0)`. A shader without one has no parameters.
/// `shader` is what `module` was parsed from: errors go on the member's line.
pub fn reflect_params(module: &naga::Module, shader: &ComposedShader) -> Result<ParamLayout, Diagnostic> {
    let Some((_, global)) = module.global_variables.iter().find(|(_, global)| {
        global.space == naga::AddressSpace::Uniform
            && global.binding.as_ref().is_some_and(|binding| binding.group == 1 && binding.binding == 0)
    }) else {
        return Ok(ParamLayout::default());
    };
    let struct_span = module.types.get_span(global.ty);
    let naga::TypeInner::Struct { members, span } = &module.types[global.ty].inner else {
        return Err(shader.diagnostic(
            Some(struct_span),
            "the uniform at @group(1) @binding(0) must be a struct of parameters".to_string(),
        ));
    };
    let mut params = Vec::with_capacity(members.len());
    for (index, member) in members.iter().enumerate() {
        let name = member.name.clone().unwrap_or_else(|| format!("member{index}"));
        let member_span = shader.member_span(struct_span, &name);
        let ty = param_type(&module.types[member.ty].inner).ok_or_else(|| {
            shader.diagnostic(
                member_span,
                format!(
                    "parameter {name} has a type a parameter cannot have; use f32, i32, u32 or a vector of 2 to 4 of them"
                ),
            )
        })?;
        let docs = module
            .doc_comments
            .as_ref()
            .and_then(|docs| docs.struct_members.get(&(global.ty, index)))
            .cloned()
            .unwrap_or_default();
        let mut info = ParamInfo::unannotated(name, ty, member.offset);
        parse_annotations(&docs, &mut info)
            .map_err(|reason| shader.diagnostic(member_span, format!("parameter {}: {reason}", info.name)))?;
        let name = &info.name;
        if let Some(specialisation) = &info.specialise {
            let declared = module.overrides.iter().any(|(_, constant)| {
                constant.name.as_deref() == Some(specialisation.constant.as_str())
                    && matches!(module.types[constant.ty].inner, naga::TypeInner::Scalar(naga::Scalar::BOOL))
            });
            if !declared {
                return Err(shader.diagnostic(
                    member_span,
                    format!(
                        "parameter {name}: @specialise({0}) needs `override {0}: bool = true;` in the shader",
                        specialisation.constant
                    ),
                ));
            }
        }
        params.push(info);
    }
    Ok(ParamLayout { size: *span, params })
}

fn param_type(inner: &naga::TypeInner) -> Option<ParamType> {
    let (scalar, components) = match inner {
        naga::TypeInner::Scalar(scalar) => (*scalar, 1),
        naga::TypeInner::Vector { size, scalar } => (*scalar, *size as u32),
        _ => return None,
    };
    let kind = match (scalar.kind, scalar.width) {
        (naga::ScalarKind::Float, 4) => ScalarKind::F32,
        (naga::ScalarKind::Sint, 4) => ScalarKind::I32,
        (naga::ScalarKind::Uint, 4) => ScalarKind::U32,
        _ => return None,
    };
    Some(ParamType { kind, components })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout_of(source: &str) -> Result<ParamLayout, Diagnostic> {
        let root = super::super::ShaderSource::new("test.wgsl", source);
        let composed = ComposedShader::compose(&root).expect("composes");
        let (module, _) = super::super::validate(&composed).expect("valid");
        reflect_params(&module, &composed)
    }

    const SHADER: &str = r#"struct Params {
    /// How bright.
    /// @range(0, 2) @default(0.7)
    gain: f32,
    /// @color @default(1, 0.5, 0.25)
    tint: vec3<f32>,
    count: u32,
}
@group(1) @binding(0) var<uniform> params: Params;
@fragment fn fs_main() -> @location(0) vec4<f32> { return vec4<f32>(params.tint * params.gain, f32(params.count)); }
"#;

    #[test]
    fn members_offsets_and_annotations_are_reflected() {
        let layout = layout_of(SHADER).expect("reflects");
        assert_eq!(layout.params.len(), 3);
        let gain = layout.get("gain").expect("gain");
        assert_eq!((gain.offset, gain.range, gain.default.clone()), (0, Some((0.0, 2.0)), ParamValue::Number(0.7)));
        assert_eq!(gain.doc, "How bright.");
        let tint = layout.get("tint").expect("tint");
        assert_eq!(tint.offset, 16, "vec3 aligns to 16 bytes");
        assert!(tint.color);
        assert_eq!(layout.get("count").expect("count").offset, 28);
        assert_eq!(layout.size, 32);
    }

    #[test]
    fn packing_uses_values_then_defaults_and_rejects_unknown_names() {
        let layout = layout_of(SHADER).expect("reflects");
        let mut values = BTreeMap::new();
        values.insert("count".to_string(), ParamValue::Number(3.0));
        let bytes = layout.pack(&values).expect("packs");
        assert_eq!(f32::from_le_bytes(bytes[0..4].try_into().expect("4 bytes")), 0.7);
        assert_eq!(f32::from_le_bytes(bytes[20..24].try_into().expect("4 bytes")), 0.5);
        assert_eq!(u32::from_le_bytes(bytes[28..32].try_into().expect("4 bytes")), 3);
        values.insert("gian".to_string(), ParamValue::Number(1.0));
        let error = layout.pack(&values).expect_err("unknown").to_string();
        assert!(error.contains("gian") && !error.contains("pass"), "{error}");
    }

    #[test]
    fn an_unsupported_member_type_is_reported_at_its_line() {
        let source = r#"struct Params {
    gain: f32,
    matrix: mat4x4<f32>,
}
@group(1) @binding(0) var<uniform> params: Params;
@fragment fn fs_main() -> @location(0) vec4<f32> { return params.matrix[0] * params.gain; }
"#;
        let error = layout_of(source).expect_err("unsupported");
        assert_eq!(error.line, Some(3), "{}", error.render());
    }
}
