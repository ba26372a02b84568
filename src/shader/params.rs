//! A pass's parameters, read from its WGSL: the struct bound as
//! `@group(1) @binding(0) var<uniform> params: Params` is the one source of
//! truth. Member names, types and byte offsets come from naga; defaults,
//! ranges and widget hints from the members' `///` doc comments:
//! `/// @range(0, 1) @default(0.7)`, `/// @color`.

use std::collections::BTreeMap;
use std::fmt;

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::{SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

/// A parameter's value as a preset stores it.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamValue {
    /// `true`/`false`, for bool-like `u32` members (1/0).
    Bool(bool),
    Number(f64),
    /// Two to four components.
    Vector(Vec<f64>),
}

impl fmt::Display for ParamValue {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            ParamValue::Bool(value) => write!(f, "{value}"),
            ParamValue::Number(value) => write!(f, "{value}"),
            ParamValue::Vector(values) => {
                let parts: Vec<String> = values.iter().map(f64::to_string).collect();
                write!(f, "{}", parts.join(","))
            }
        }
    }
}

impl ParamValue {
    /// Parses the command line's form: a number, `true`/`false`, or `1,0.5,0.2`.
    pub fn parse(text: &str) -> Result<Self, String> {
        let text = text.trim();
        match text {
            "true" => return Ok(ParamValue::Bool(true)),
            "false" => return Ok(ParamValue::Bool(false)),
            _ => {}
        }
        let numbers: Result<Vec<f64>, _> = text.split(',').map(|part| part.trim().parse::<f64>()).collect();
        match numbers {
            Ok(numbers) if numbers.len() == 1 => Ok(ParamValue::Number(numbers[0])),
            Ok(numbers) if (2..=4).contains(&numbers.len()) => Ok(ParamValue::Vector(numbers)),
            Ok(numbers) => Err(format!("{text:?} has {} components; a vector has 2 to 4", numbers.len())),
            Err(_) => Err(format!("{text:?} is not a number, true/false, or a comma-separated vector")),
        }
    }

    /// True when every number in it is finite.
    pub fn is_finite(&self) -> bool {
        match self {
            ParamValue::Bool(_) => true,
            ParamValue::Number(value) => value.is_finite(),
            ParamValue::Vector(values) => values.iter().all(|v| v.is_finite()),
        }
    }

    /// The value as one number, where it is one (a bool is 1 or 0).
    pub fn as_number(&self) -> Option<f64> {
        match self {
            ParamValue::Bool(value) => Some(f64::from(u8::from(*value))),
            ParamValue::Number(value) => Some(*value),
            ParamValue::Vector(_) => None,
        }
    }
}

impl Serialize for ParamValue {
    fn serialize<S: Serializer>(&self, serializer: S) -> Result<S::Ok, S::Error> {
        match self {
            ParamValue::Bool(value) => serializer.serialize_bool(*value),
            ParamValue::Number(value) => serializer.serialize_f64(*value),
            ParamValue::Vector(values) => {
                let mut seq = serializer.serialize_seq(Some(values.len()))?;
                for value in values {
                    seq.serialize_element(value)?;
                }
                seq.end()
            }
        }
    }
}

impl<'de> Deserialize<'de> for ParamValue {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ValueVisitor;
        impl<'de> Visitor<'de> for ValueVisitor {
            type Value = ParamValue;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number, true/false, or a list of 2 to 4 numbers")
            }
            fn visit_bool<E: de::Error>(self, value: bool) -> Result<ParamValue, E> {
                Ok(ParamValue::Bool(value))
            }
            fn visit_i64<E: de::Error>(self, value: i64) -> Result<ParamValue, E> {
                Ok(ParamValue::Number(value as f64))
            }
            fn visit_u64<E: de::Error>(self, value: u64) -> Result<ParamValue, E> {
                Ok(ParamValue::Number(value as f64))
            }
            fn visit_f64<E: de::Error>(self, value: f64) -> Result<ParamValue, E> {
                Ok(ParamValue::Number(value))
            }
            fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<ParamValue, A::Error> {
                let mut values = Vec::new();
                while let Some(value) = seq.next_element::<f64>()? {
                    values.push(value);
                }
                if !(2..=4).contains(&values.len()) {
                    return Err(de::Error::invalid_length(values.len(), &"2 to 4 components"));
                }
                Ok(ParamValue::Vector(values))
            }
        }
        deserializer.deserialize_any(ValueVisitor)
    }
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
    /// The doc comment without its annotations.
    pub doc: String,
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
    pub fn value_of<'a>(&'a self, name: &str, values: &'a BTreeMap<String, ParamValue>) -> Option<&'a ParamValue> {
        values.get(name).or_else(|| self.get(name).map(|param| &param.default))
    }

    /// The override constants `values` switch off (sorted): the key of the
    /// pipeline variant they need, empty for the general one.
    pub fn switched_off(&self, values: &BTreeMap<String, ParamValue>) -> Vec<String> {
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

    /// Packs `values` (by name; missing ones take their defaults) into the
    /// uniform buffer's bytes. `pass` names the pass in errors.
    pub fn pack(&self, pass: &str, values: &BTreeMap<String, ParamValue>) -> Result<Vec<u8>, String> {
        if let Some(unknown) = values.keys().find(|name| self.get(name).is_none()) {
            let known: Vec<&str> = self.params.iter().map(|param| param.name.as_str()).collect();
            return Err(format!(
                "pass {pass}: the shader has no parameter {unknown:?} (its parameters: {})",
                if known.is_empty() { "none".to_string() } else { known.join(", ") }
            ));
        }
        let mut bytes = vec![0u8; self.size.max(16).next_multiple_of(16) as usize];
        for param in &self.params {
            let value = values.get(&param.name).unwrap_or(&param.default);
            let components = components_of(value, param.ty)
                .map_err(|reason| format!("pass {pass}: parameter {} ({}): {reason}", param.name, param.ty))?;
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
fn components_of(value: &ParamValue, ty: ParamType) -> Result<Vec<f64>, String> {
    let components = match value {
        ParamValue::Vector(values) => values.clone(),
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
/// `source` is used to place errors on the member's line.
pub fn reflect_params(module: &naga::Module, source: &str, path: &str) -> Result<ParamLayout, super::Diagnostic> {
    let Some((_, global)) = module.global_variables.iter().find(|(_, global)| {
        global.space == naga::AddressSpace::Uniform
            && global.binding.as_ref().is_some_and(|binding| binding.group == 1 && binding.binding == 0)
    }) else {
        return Ok(ParamLayout::default());
    };
    let struct_span = module.types.get_span(global.ty);
    let naga::TypeInner::Struct { members, span } = &module.types[global.ty].inner else {
        return Err(super::Diagnostic::at(
            path,
            source,
            Some(struct_span),
            "the uniform at @group(1) @binding(0) must be a struct of parameters".to_string(),
        ));
    };
    let mut params = Vec::with_capacity(members.len());
    for (index, member) in members.iter().enumerate() {
        let name = member.name.clone().unwrap_or_else(|| format!("member{index}"));
        let member_span = member_span(source, struct_span, &name);
        let ty = param_type(&module.types[member.ty].inner).ok_or_else(|| {
            super::Diagnostic::at(
                path,
                source,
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
        let annotations = parse_annotations(&docs, ty).map_err(|reason| {
            super::Diagnostic::at(path, source, member_span, format!("parameter {name}: {reason}"))
        })?;
        if let Some(specialisation) = &annotations.specialise {
            let declared = module.overrides.iter().any(|(_, constant)| {
                constant.name.as_deref() == Some(specialisation.constant.as_str())
                    && matches!(module.types[constant.ty].inner, naga::TypeInner::Scalar(naga::Scalar::BOOL))
            });
            if !declared {
                return Err(super::Diagnostic::at(
                    path,
                    source,
                    member_span,
                    format!(
                        "parameter {name}: @specialise({0}) needs `override {0}: bool = true;` in the shader",
                        specialisation.constant
                    ),
                ));
            }
        }
        params.push(ParamInfo {
            name,
            ty,
            offset: member.offset,
            default: annotations.default,
            range: annotations.range,
            color: annotations.color,
            zero_skips: annotations.zero_skips,
            specialise: annotations.specialise,
            doc: annotations.doc,
        });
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

/// The span of the line that declares member `name` inside the struct.
fn member_span(source: &str, struct_span: naga::Span, name: &str) -> Option<naga::Span> {
    let range = struct_span.to_range()?;
    let body = source.get(range.clone())?;
    let mut offset = range.start;
    for line in body.split_inclusive('\n') {
        let trimmed = line.trim_start();
        if !trimmed.starts_with("//")
            && trimmed.starts_with(name)
            && trimmed[name.len()..].trim_start().starts_with(':')
        {
            let start = offset + (line.len() - trimmed.len());
            return Some(naga::Span::new(start as u32, (start + name.len()) as u32));
        }
        offset += line.len();
    }
    Some(struct_span)
}

struct Annotations {
    default: ParamValue,
    range: Option<(f64, f64)>,
    color: bool,
    zero_skips: Vec<usize>,
    specialise: Option<Specialisation>,
    doc: String,
}

/// Reads `@default(…)`, `@range(a, b)` and `@color` out of doc-comment lines.
fn parse_annotations(lines: &[String], ty: ParamType) -> Result<Annotations, String> {
    let zero = if ty.components == 1 {
        ParamValue::Number(0.0)
    } else {
        ParamValue::Vector(vec![0.0; ty.components as usize])
    };
    let mut annotations = Annotations {
        default: zero,
        range: None,
        color: false,
        zero_skips: Vec::new(),
        specialise: None,
        doc: String::new(),
    };
    let mut prose = Vec::new();
    for line in lines {
        let mut rest = line.trim_start_matches('/').trim().to_string();
        while let Some(at) = rest.find('@') {
            let (before, tail) = rest.split_at(at);
            let before = before.to_string();
            let tail = &tail[1..];
            let name_end = tail.find(|c: char| !c.is_ascii_alphanumeric() && c != '_').unwrap_or(tail.len());
            let name = &tail[..name_end];
            let mut after = &tail[name_end..];
            let mut arguments = None;
            if let Some(inner) = after.strip_prefix('(') {
                let close = inner.find(')').ok_or_else(|| format!("@{name}( has no closing parenthesis"))?;
                arguments = Some(inner[..close].to_string());
                after = &inner[close + 1..];
            }
            match (name, arguments) {
                ("color", None) => annotations.color = true,
                ("default", Some(text)) => {
                    let value = ParamValue::parse(&text).map_err(|reason| format!("@default: {reason}"))?;
                    components_of(&value, ty).map_err(|reason| format!("@default: {reason}"))?;
                    annotations.default = value;
                }
                ("range", Some(text)) => {
                    let bounds: Vec<f64> = text
                        .split(',')
                        .map(|part| part.trim().parse::<f64>())
                        .collect::<Result<_, _>>()
                        .map_err(|_| format!("@range({text}) needs two numbers"))?;
                    match bounds[..] {
                        [low, high] if low < high => annotations.range = Some((low, high)),
                        _ => return Err(format!("@range({text}) needs two numbers, the first below the second")),
                    }
                }
                ("zero_skips_inputs", Some(text)) => {
                    annotations.zero_skips = text
                        .split(',')
                        .map(|part| part.trim().parse::<usize>())
                        .collect::<Result<_, _>>()
                        .map_err(|_| format!("@zero_skips_inputs({text}) needs input indices (0, 1, …)"))?;
                }
                ("specialise", Some(text)) => {
                    let parts: Vec<&str> = text.split(',').map(str::trim).collect();
                    let constant = parts[0];
                    let off_at = match parts[1..] {
                        [] => Some(0.0),
                        [value] => value.parse::<f64>().ok(),
                        _ => None,
                    };
                    let valid_name = !constant.is_empty()
                        && constant.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
                        && !constant.starts_with(|c: char| c.is_ascii_digit());
                    match off_at {
                        Some(off_at) if valid_name => {
                            annotations.specialise = Some(Specialisation { constant: constant.to_string(), off_at });
                        }
                        _ => {
                            return Err(format!("@specialise({text}) needs a constant's name and optionally a number"));
                        }
                    }
                }
                (other, _) => {
                    return Err(format!(
                        "unknown annotation @{other} (known: @default(…), @range(a, b), @color, @zero_skips_inputs(k, …), @specialise(NAME[, V]))"
                    ));
                }
            }
            rest = format!("{before}{after}");
        }
        let rest = rest.trim();
        if !rest.is_empty() {
            prose.push(rest.to_string());
        }
    }
    annotations.doc = prose.join(" ");
    Ok(annotations)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn layout_of(source: &str) -> Result<ParamLayout, super::super::Diagnostic> {
        let (module, _) = super::super::validate_wgsl("test.wgsl", source).expect("valid");
        reflect_params(&module, source, "test.wgsl")
    }

    const SHADER: &str = "struct Params {\n    /// How bright.\n    /// @range(0, 2) @default(0.7)\n    gain: f32,\n    /// @color @default(1, 0.5, 0.25)\n    tint: vec3<f32>,\n    count: u32,\n}\n@group(1) @binding(0) var<uniform> params: Params;\n@fragment fn fs_main() -> @location(0) vec4<f32> { return vec4<f32>(params.tint * params.gain, f32(params.count)); }\n";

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
        let bytes = layout.pack("p", &values).expect("packs");
        assert_eq!(f32::from_le_bytes(bytes[0..4].try_into().expect("4 bytes")), 0.7);
        assert_eq!(f32::from_le_bytes(bytes[20..24].try_into().expect("4 bytes")), 0.5);
        assert_eq!(u32::from_le_bytes(bytes[28..32].try_into().expect("4 bytes")), 3);
        values.insert("gian".to_string(), ParamValue::Number(1.0));
        let error = layout.pack("bright", &values).expect_err("unknown");
        assert!(error.contains("bright") && error.contains("gian"), "{error}");
    }

    #[test]
    fn an_unsupported_member_type_is_reported_at_its_line() {
        let source = "struct Params {\n    gain: f32,\n    matrix: mat4x4<f32>,\n}\n@group(1) @binding(0) var<uniform> params: Params;\n@fragment fn fs_main() -> @location(0) vec4<f32> { return params.matrix[0] * params.gain; }\n";
        let error = layout_of(source).expect_err("unsupported");
        assert_eq!(error.line, Some(3), "{}", error.render());
    }

    #[test]
    fn command_line_values_parse() {
        assert_eq!(ParamValue::parse("0.5"), Ok(ParamValue::Number(0.5)));
        assert_eq!(ParamValue::parse("true"), Ok(ParamValue::Bool(true)));
        assert_eq!(ParamValue::parse("1,0.5,0.2"), Ok(ParamValue::Vector(vec![1.0, 0.5, 0.2])));
        assert!(ParamValue::parse("abc").is_err());
    }
}
