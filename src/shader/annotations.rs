//! The annotations in a `Params` member's `///` doc comment: widget hints
//! (`@default(…)`, `@range(a, b)`, `@color`) and what the parameter tells the
//! engine (`@zero_skips_inputs(k, …)`, `@specialise(NAME[, V])`,
//! `@ramp_levels`, `@zero_skips_outline`). The engine knows parameters only
//! through these, never by name.

use super::params::components_of;
use super::{ParamInfo, ParamValue, Specialisation};

const KNOWN: &str = "@default(…), @range(a, b), @color, @zero_skips_inputs(k, …), @specialise(NAME[, V]), @ramp_levels, @zero_skips_outline";

/// Reads the annotations out of a member's doc-comment lines into `info`.
pub(super) fn parse_annotations(lines: &[String], info: &mut ParamInfo) -> Result<(), String> {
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
            apply(info, name, arguments)?;
            rest = format!("{before}{after}");
        }
        let rest = rest.trim();
        if !rest.is_empty() {
            prose.push(rest.to_string());
        }
    }
    info.doc = prose.join(" ");
    Ok(())
}

/// Takes one annotation `@name(arguments)` into `info`.
fn apply(info: &mut ParamInfo, name: &str, arguments: Option<String>) -> Result<(), String> {
    match (name, arguments) {
        ("color", None) => info.color = true,
        ("ramp_levels", None) => info.ramp_levels = true,
        ("zero_skips_outline", None) => info.zero_skips_outline = true,
        ("default", Some(text)) => {
            let value = ParamValue::parse(&text).map_err(|reason| format!("@default: {reason}"))?;
            components_of(&value, info.ty).map_err(|reason| format!("@default: {reason}"))?;
            info.default = value;
        }
        ("range", Some(text)) => {
            let bounds: Vec<f64> = text
                .split(',')
                .map(|part| part.trim().parse::<f64>())
                .collect::<Result<_, _>>()
                .map_err(|_| format!("@range({text}) needs two numbers"))?;
            match bounds[..] {
                [low, high] if low < high => info.range = Some((low, high)),
                _ => return Err(format!("@range({text}) needs two numbers, the first below the second")),
            }
        }
        ("zero_skips_inputs", Some(text)) => {
            info.zero_skips = text
                .split(',')
                .map(|part| part.trim().parse::<usize>())
                .collect::<Result<_, _>>()
                .map_err(|_| format!("@zero_skips_inputs({text}) needs input indices (0, 1, …)"))?;
        }
        ("specialise", Some(text)) => info.specialise = Some(specialisation(&text)?),
        (other, _) => return Err(format!("unknown annotation @{other} (known: {KNOWN})")),
    }
    Ok(())
}

/// `@specialise(NAME)` or `@specialise(NAME, V)`.
fn specialisation(text: &str) -> Result<Specialisation, String> {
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
        Some(off_at) if valid_name => Ok(Specialisation { constant: constant.to_string(), off_at }),
        _ => Err(format!("@specialise({text}) needs a constant's name and optionally a number")),
    }
}
