//! A parameter's value as presets, the command line and the editor hold it:
//! a number, a switch, a vector of 2 to 4 numbers, or a name (an effect's
//! method), by name. What it means
//! to a shader (its type and bytes) is `ParamLayout`'s business.

use std::fmt;

use serde::de::{self, Deserializer, SeqAccess, Visitor};
use serde::ser::{SerializeSeq, Serializer};
use serde::{Deserialize, Serialize};

/// Why a command-line value did not parse.
#[derive(Clone, Debug, PartialEq, Eq, thiserror::Error)]
#[error("{0}")]
pub struct ValueSyntaxError(String);

/// A parameter's value as a preset stores it.
#[derive(Clone, Debug, PartialEq)]
pub enum ParamValue {
    /// `true`/`false`, for bool-like `u32` members (1/0).
    Bool(bool),
    Number(f64),
    /// Two to four components.
    Vector(Vec<f64>),
    /// A word such as `dual`: a choice among an effect's named options. No
    /// shader member takes one.
    Name(String),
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
            ParamValue::Name(name) => write!(f, "{name}"),
        }
    }
}

impl ParamValue {
    /// Parses the command line's form: a number, `true`/`false`, `1,0.5,0.2`,
    /// or a name (`dual`: a letter, then letters, digits, `-` and `_`).
    pub fn parse(text: &str) -> Result<Self, ValueSyntaxError> {
        let text = text.trim();
        match text {
            "true" => return Ok(ParamValue::Bool(true)),
            "false" => return Ok(ParamValue::Bool(false)),
            _ if is_name(text) => return Ok(ParamValue::Name(text.to_string())),
            _ => {}
        }
        let numbers: Result<Vec<f64>, _> = text.split(',').map(|part| part.trim().parse::<f64>()).collect();
        match numbers {
            Ok(numbers) if numbers.len() == 1 => Ok(ParamValue::Number(numbers[0])),
            Ok(numbers) if (2..=4).contains(&numbers.len()) => Ok(ParamValue::Vector(numbers)),
            Ok(numbers) => {
                Err(ValueSyntaxError(format!("{text:?} has {} components; a vector has 2 to 4", numbers.len())))
            }
            Err(_) => Err(ValueSyntaxError(format!(
                "{text:?} is not a number, true/false, a comma-separated vector or a name"
            ))),
        }
    }

    /// True when every number in it is finite.
    pub fn is_finite(&self) -> bool {
        match self {
            ParamValue::Bool(_) | ParamValue::Name(_) => true,
            ParamValue::Number(value) => value.is_finite(),
            ParamValue::Vector(values) => values.iter().all(|v| v.is_finite()),
        }
    }

    /// The value as one number, where it is one (a bool is 1 or 0).
    pub fn as_number(&self) -> Option<f64> {
        match self {
            ParamValue::Bool(value) => Some(f64::from(u8::from(*value))),
            ParamValue::Number(value) => Some(*value),
            ParamValue::Vector(_) | ParamValue::Name(_) => None,
        }
    }
}

/// Whether `text` reads as a name: a letter, then letters, digits, `-` and `_`.
fn is_name(text: &str) -> bool {
    let mut chars = text.chars();
    chars.next().is_some_and(|first| first.is_ascii_alphabetic())
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '-' || c == '_')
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
            ParamValue::Name(name) => serializer.serialize_str(name),
        }
    }
}

impl<'de> Deserialize<'de> for ParamValue {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        struct ValueVisitor;
        impl<'de> Visitor<'de> for ValueVisitor {
            type Value = ParamValue;
            fn expecting(&self, f: &mut fmt::Formatter) -> fmt::Result {
                f.write_str("a number, true/false, a list of 2 to 4 numbers, or a name")
            }
            fn visit_str<E: de::Error>(self, value: &str) -> Result<ParamValue, E> {
                if is_name(value) {
                    Ok(ParamValue::Name(value.to_string()))
                } else {
                    Err(E::custom(format!("{value:?} is not a name (a letter, then letters, digits, - and _)")))
                }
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn command_line_values_parse() {
        assert_eq!(ParamValue::parse("0.5"), Ok(ParamValue::Number(0.5)));
        assert_eq!(ParamValue::parse("true"), Ok(ParamValue::Bool(true)));
        assert_eq!(ParamValue::parse("1,0.5,0.2"), Ok(ParamValue::Vector(vec![1.0, 0.5, 0.2])));
        assert_eq!(ParamValue::parse("gaussian-mip"), Ok(ParamValue::Name("gaussian-mip".into())));
        assert!(ParamValue::parse("1,a").is_err());
        assert!(ParamValue::parse("-x").is_err());
    }
}
