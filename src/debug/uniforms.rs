//! A uniform buffer's bytes read as the shader's type says (struct member
//! offsets, vector and matrix layouts, array strides), as the GPU read them.

use super::value::{Num, Scalar, Value};
use naga::{ScalarKind, TypeInner};

fn word(bytes: &[u8], at: usize) -> [u8; 4] {
    let mut word = [0; 4];
    if let Some(slice) = bytes.get(at..at + 4) {
        word.copy_from_slice(slice);
    }
    word
}

fn scalar(bytes: &[u8], at: usize, scalar: naga::Scalar) -> Option<Scalar> {
    let word = word(bytes, at);
    Some(match (scalar.kind, scalar.width) {
        (ScalarKind::Float, 4) => Scalar::Float(Num::both(f32::from_le_bytes(word))),
        (ScalarKind::Sint, 4) => Scalar::Sint(i32::from_le_bytes(word)),
        (ScalarKind::Uint, 4) => Scalar::Uint(u32::from_le_bytes(word)),
        (ScalarKind::Bool, _) => Scalar::Bool(u32::from_le_bytes(word) != 0),
        _ => return None,
    })
}

/// The value of type `ty` at byte `at` of `bytes`; `None` for a type a
/// uniform cannot hold here (f16, runtime-sized arrays).
pub(crate) fn decode(module: &naga::Module, ty: naga::Handle<naga::Type>, bytes: &[u8], at: usize) -> Option<Value> {
    Some(match &module.types[ty].inner {
        TypeInner::Scalar(kind) => Value::scalar(scalar(bytes, at, *kind)?),
        TypeInner::Vector { size, scalar: kind } => {
            Value::Vector((0..*size as usize).map(|i| scalar(bytes, at + 4 * i, *kind)).collect::<Option<_>>()?)
        }
        TypeInner::Matrix { columns, rows, .. } => {
            // A column of two floats takes 8 bytes, of three or four 16.
            let stride = if *rows as usize == 2 { 8 } else { 16 };
            Value::Matrix(
                (0..*columns as usize)
                    .map(|c| {
                        (0..*rows as usize)
                            .map(|r| Num::both(f32::from_le_bytes(word(bytes, at + c * stride + 4 * r))))
                            .collect()
                    })
                    .collect(),
            )
        }
        TypeInner::Struct { members, .. } => Value::Composite(
            members.iter().map(|m| decode(module, m.ty, bytes, at + m.offset as usize)).collect::<Option<_>>()?,
        ),
        TypeInner::Array { base, size: naga::ArraySize::Constant(count), stride } => Value::Composite(
            (0..count.get() as usize)
                .map(|i| decode(module, *base, bytes, at + i * *stride as usize))
                .collect::<Option<_>>()?,
        ),
        _ => return None,
    })
}
