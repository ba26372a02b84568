//! A scene pass at one pixel: the triangle covering it and its barycentric
//! coordinates (from the G-buffer the f64 references use), `vs_main` run at
//! the triangle's three vertices, their outputs interpolated there (flat
//! integers from the first vertex), and `fs_main` given the result.

use super::DebugError;
use super::machine::Machine;
use super::value::{Num, Scalar, Value};

/// The mesh a scene pass drew and which triangle covers each texel.
#[derive(Clone, Debug, Default)]
pub struct SceneGeometry {
    pub positions: Vec<[f32; 3]>,
    pub normals: Vec<[f32; 3]>,
    pub uvs: Vec<[f32; 2]>,
    /// Three per triangle.
    pub indices: Vec<u32>,
    /// Per texel, row-major: the triangle covering it and its barycentric coordinates.
    pub coverage: Vec<Option<(usize, [f64; 3])>>,
    /// The colour the pass clears to, left where no triangle covers a texel.
    pub background: [f32; 4],
    /// Per texel, row-major, where the pass draws an outline: whether the
    /// outline shows there (`fs_outline`'s colour) rather than the surface
    /// or the background; empty where it draws none.
    pub outlined: Vec<bool>,
}

fn floats<const N: usize>(values: [f32; N]) -> Value {
    Value::Vector(values.iter().map(|&v| Scalar::Float(Num::both(v))).collect())
}

/// The value of vertex input `location` (0 position, 1 normal, 2 uv) of vertex `index`.
fn attribute(geometry: &SceneGeometry, location: u32, index: usize) -> Option<Value> {
    match location {
        0 => geometry.positions.get(index).map(|&v| floats(v)),
        1 => geometry.normals.get(index).map(|&v| floats(v)),
        2 => geometry.uvs.get(index).map(|&v| floats(v)),
        _ => None,
    }
}

/// `vs_main`'s arguments for vertex `index`: its inputs by location, in a
/// struct where the shader takes one.
pub(super) fn vertex_arguments(
    machine: &Machine,
    entry: &naga::EntryPoint,
    geometry: &SceneGeometry,
    index: usize,
    span: naga::Span,
) -> Result<Vec<Value>, DebugError> {
    let by_binding = |binding: &Option<naga::Binding>| match binding {
        Some(naga::Binding::Location { location, .. }) => attribute(geometry, *location, index)
            .ok_or_else(|| machine.unsupported(format!("a vertex input at @location({location})"), span)),
        _ => Err(machine.unsupported("a vertex input other than position, normal and uv", span)),
    };
    entry
        .function
        .arguments
        .iter()
        .map(|argument| match &machine.module.types[argument.ty].inner {
            naga::TypeInner::Struct { members, .. } if argument.binding.is_none() => {
                Ok(Value::Composite(members.iter().map(|m| by_binding(&m.binding)).collect::<Result<_, _>>()?))
            }
            _ => by_binding(&argument.binding),
        })
        .collect()
}

/// The three vertices' `outputs` interpolated with `barycentric`: floats
/// blended, anything else taken from the first vertex.
pub(super) fn interpolate(outputs: &[Value; 3], barycentric: [f64; 3]) -> Value {
    match &outputs[0] {
        Value::Composite(members) => Value::Composite(
            (0..members.len())
                .map(|m| {
                    let parts = outputs.clone().map(|output| match output {
                        Value::Composite(mut members) => members.swap_remove(m),
                        other => other,
                    });
                    interpolate(&parts, barycentric)
                })
                .collect(),
        ),
        Value::Vector(first) => Value::Vector(
            (0..first.len())
                .map(|c| match first[c] {
                    Scalar::Float(_) => {
                        let mut blended = Num { exact: 0.0, gpu: 0.0 };
                        for (output, weight) in outputs.iter().zip(barycentric) {
                            if let Some(Scalar::Float(num)) = output.components().and_then(|v| v.get(c)) {
                                blended.exact += weight * num.exact;
                                blended.gpu += weight as f32 * num.gpu;
                            }
                        }
                        Scalar::Float(blended)
                    }
                    flat => flat,
                })
                .collect(),
        ),
        other => other.clone(),
    }
}

/// `fs_main`'s arguments made from `vs_main`'s interpolated output, matched
/// by location (and the position by its built-in), whether each stage keeps
/// them in a struct (as WGSL's scene passes do) or one argument to each (as
/// naga's GLSL frontend makes them); `None` where an argument has no match.
pub(super) fn fragment_arguments(
    module: &naga::Module,
    vertex: &naga::EntryPoint,
    interpolated: Value,
    fragment: &naga::EntryPoint,
) -> Option<Vec<Value>> {
    let result = vertex.function.result.as_ref()?;
    let outputs: Vec<(naga::Binding, Value)> = match (&result.binding, &module.types[result.ty].inner, interpolated) {
        (Some(binding), _, value) => vec![(binding.clone(), value)],
        (None, naga::TypeInner::Struct { members, .. }, Value::Composite(values)) => {
            members.iter().zip(values).filter_map(|(member, value)| Some((member.binding.clone()?, value))).collect()
        }
        _ => return None,
    };
    let same_place = |a: &naga::Binding, b: &naga::Binding| match (a, b) {
        (naga::Binding::Location { location: a, .. }, naga::Binding::Location { location: b, .. }) => a == b,
        (
            naga::Binding::BuiltIn(naga::BuiltIn::Position { .. }),
            naga::Binding::BuiltIn(naga::BuiltIn::Position { .. }),
        ) => true,
        _ => false,
    };
    let output_at = |binding: &naga::Binding| {
        outputs.iter().find(|(output, _)| same_place(output, binding)).map(|(_, value)| value.clone())
    };
    fragment
        .function
        .arguments
        .iter()
        .map(|argument| match (&argument.binding, &module.types[argument.ty].inner) {
            (Some(binding), _) => output_at(binding),
            (None, naga::TypeInner::Struct { members, .. }) => members
                .iter()
                .map(|member| output_at(member.binding.as_ref()?))
                .collect::<Option<Vec<_>>>()
                .map(Value::Composite),
            _ => None,
        })
        .collect()
}
