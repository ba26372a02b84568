//! WGSL's operators on both evaluations: arithmetic component by component
//! (a scalar against a vector is broadcast), the matrix products,
//! comparisons, logic and bits. Integer arithmetic wraps, as WGSL's does; a
//! division by zero is a fault, and gives what WGSL says it gives.

use super::DebugError;
use super::machine::Machine;
use super::value::{Lanes, Num, Scalar, Value};
use naga::BinaryOperator as B;

impl Machine<'_> {
    pub(super) fn unary(
        &mut self,
        op: naga::UnaryOperator,
        value: &Value,
        span: naga::Span,
    ) -> Result<Value, DebugError> {
        use naga::UnaryOperator as U;
        if let (U::Negate, Value::Matrix(columns)) = (op, value) {
            return Ok(Value::Matrix(
                columns.iter().map(|c| c.iter().map(|n| n.map(|x| -x, |x| -x)).collect()).collect(),
            ));
        }
        let components = value.components().ok_or_else(|| self.unsupported("this unary operator", span))?;
        let out = components
            .iter()
            .map(|&scalar| match (op, scalar) {
                (U::Negate, Scalar::Float(num)) => Ok(Scalar::Float(num.map(|x| -x, |x| -x))),
                (U::Negate, Scalar::Sint(v)) => Ok(Scalar::Sint(v.wrapping_neg())),
                (U::LogicalNot, Scalar::Bool(v)) => Ok(Scalar::Bool(!v)),
                (U::BitwiseNot, Scalar::Sint(v)) => Ok(Scalar::Sint(!v)),
                (U::BitwiseNot, Scalar::Uint(v)) => Ok(Scalar::Uint(!v)),
                _ => Err(self.unsupported("this unary operator on this type", span)),
            })
            .collect::<Result<Lanes<_>, _>>()?;
        Ok(Value::Vector(out))
    }

    pub(super) fn binary(&mut self, op: B, left: &Value, right: &Value, span: naga::Span) -> Result<Value, DebugError> {
        match (left, right) {
            (Value::Matrix(_), _) | (_, Value::Matrix(_)) => return self.matrix_binary(op, left, right, span),
            _ => {}
        }
        let (Some(a), Some(b)) = (left.components(), right.components()) else {
            return Err(self.unsupported("this operator on composites", span));
        };
        let length = a.len().max(b.len());
        let pick = |side: &[Scalar], i: usize| if side.len() == 1 { side[0] } else { side[i] };
        if a.len() != b.len() && a.len() != 1 && b.len() != 1 {
            return Err(self.unsupported("an operator on vectors of different sizes", span));
        }
        let mut out = Lanes::default();
        for i in 0..length {
            out.push(self.scalar_binary(op, pick(a, i), pick(b, i), span)?);
        }
        Ok(Value::Vector(out))
    }

    #[inline(always)]
    pub(super) fn scalar_binary(
        &mut self,
        op: B,
        a: Scalar,
        b: Scalar,
        span: naga::Span,
    ) -> Result<Scalar, DebugError> {
        use Scalar::{Bool, Float, Sint, Uint};
        Ok(match (a, b) {
            (Float(x), Float(y)) => match op {
                B::Add => Float(x.zip(y, |a, b| a + b, |a, b| a + b)),
                B::Subtract => Float(x.zip(y, |a, b| a - b, |a, b| a - b)),
                B::Multiply => Float(x.zip(y, |a, b| a * b, |a, b| a * b)),
                B::Divide => {
                    if y.exact == 0.0 || y.gpu == 0.0 {
                        self.fault("division by zero", format!("{} / {}", x.exact, y.exact), span);
                    }
                    Float(x.zip(y, |a, b| a / b, |a, b| a / b))
                }
                // WGSL's float remainder truncates, as Rust's does.
                B::Modulo => Float(x.zip(y, |a, b| a % b, |a, b| a % b)),
                B::Equal => Bool(x.gpu == y.gpu),
                B::NotEqual => Bool(x.gpu != y.gpu),
                B::Less => Bool(x.gpu < y.gpu),
                B::LessEqual => Bool(x.gpu <= y.gpu),
                B::Greater => Bool(x.gpu > y.gpu),
                B::GreaterEqual => Bool(x.gpu >= y.gpu),
                _ => return Err(self.unsupported("this operator on floats", span)),
            },
            (Sint(x), Sint(y)) => match op {
                B::Add => Sint(x.wrapping_add(y)),
                B::Subtract => Sint(x.wrapping_sub(y)),
                B::Multiply => Sint(x.wrapping_mul(y)),
                B::Divide | B::Modulo => {
                    if y == 0 {
                        self.fault("division by zero", format!("{x} / 0 (WGSL gives {x})"), span);
                        return Ok(Sint(if op == B::Divide { x } else { 0 }));
                    }
                    Sint(if op == B::Divide { x.wrapping_div(y) } else { x.wrapping_rem(y) })
                }
                B::And => Sint(x & y),
                B::InclusiveOr => Sint(x | y),
                B::ExclusiveOr => Sint(x ^ y),
                _ => {
                    Scalar::Bool(compare(op, x.cmp(&y)).ok_or_else(|| self.unsupported("this operator on i32", span))?)
                }
            },
            (Uint(x), Uint(y)) => match op {
                B::Add => Uint(x.wrapping_add(y)),
                B::Subtract => Uint(x.wrapping_sub(y)),
                B::Multiply => Uint(x.wrapping_mul(y)),
                B::Divide | B::Modulo => {
                    if y == 0 {
                        self.fault("division by zero", format!("{x} / 0 (WGSL gives {x})"), span);
                        return Ok(Uint(if op == B::Divide { x } else { 0 }));
                    }
                    Uint(if op == B::Divide { x / y } else { x % y })
                }
                B::And => Uint(x & y),
                B::InclusiveOr => Uint(x | y),
                B::ExclusiveOr => Uint(x ^ y),
                B::ShiftLeft => Uint(x.wrapping_shl(y)),
                B::ShiftRight => Uint(x.wrapping_shr(y)),
                _ => {
                    Scalar::Bool(compare(op, x.cmp(&y)).ok_or_else(|| self.unsupported("this operator on u32", span))?)
                }
            },
            (Sint(x), Uint(y)) => match op {
                B::ShiftLeft => Sint(x.wrapping_shl(y)),
                B::ShiftRight => Sint(x.wrapping_shr(y)),
                _ => return Err(self.unsupported("this operator on i32 and u32", span)),
            },
            (Bool(x), Bool(y)) => Bool(match op {
                B::LogicalAnd | B::And => x && y,
                B::LogicalOr | B::InclusiveOr => x || y,
                B::Equal => x == y,
                B::NotEqual | B::ExclusiveOr => x != y,
                _ => return Err(self.unsupported("this operator on bools", span)),
            }),
            _ => return Err(self.unsupported("an operator on mixed types", span)),
        })
    }

    /// The matrix products and sums: matrix × vector, vector × matrix,
    /// matrix × matrix, matrix × scalar, matrix ± matrix.
    fn matrix_binary(&mut self, op: B, left: &Value, right: &Value, span: naga::Span) -> Result<Value, DebugError> {
        let floats = |value: &Value| value.components().map(|c| c.iter().map(|s| s.to_num()).collect::<Lanes<Num>>());
        let dot = |a: &[Num], b: &[Num]| {
            a.iter().zip(b).fold(Num::both(0.0), |sum, (x, y)| Num {
                exact: sum.exact + x.exact * y.exact,
                gpu: sum.gpu + x.gpu * y.gpu,
            })
        };
        let row = |columns: &[Lanes<Num>], r: usize| columns.iter().map(|c| c[r]).collect::<Lanes<Num>>();
        let vector = |nums: Lanes<Num>| Value::Vector(nums.iter().map(|&num| Scalar::Float(num)).collect());
        Ok(match (op, left, right) {
            (B::Multiply, Value::Matrix(m), other) if floats(other).is_some_and(|v| v.len() == m.len()) => {
                let v = floats(other).unwrap_or_default();
                vector((0..m[0].len()).map(|r| dot(&row(m, r), &v)).collect())
            }
            (B::Multiply, other, Value::Matrix(m)) if floats(other).is_some_and(|v| v.len() == m[0].len()) => {
                let v = floats(other).unwrap_or_default();
                vector(m.iter().map(|column| dot(&v, column)).collect())
            }
            (B::Multiply, Value::Matrix(a), Value::Matrix(b)) => Value::Matrix(
                b.iter().map(|column| (0..a[0].len()).map(|r| dot(&row(a, r), column)).collect()).collect(),
            ),
            (B::Multiply, Value::Matrix(m), scalar) | (B::Multiply, scalar, Value::Matrix(m))
                if floats(scalar).is_some_and(|s| s.len() == 1) =>
            {
                let s = floats(scalar).unwrap_or_default()[0];
                Value::Matrix(
                    m.iter().map(|c| c.iter().map(|n| n.zip(s, |a, b| a * b, |a, b| a * b)).collect()).collect(),
                )
            }
            (B::Add | B::Subtract, Value::Matrix(a), Value::Matrix(b)) => {
                let sign = if op == B::Add { 1.0 } else { -1.0 };
                Value::Matrix(
                    a.iter()
                        .zip(b)
                        .map(|(x, y)| {
                            x.iter()
                                .zip(y)
                                .map(|(p, q)| p.zip(*q, |a, b| a + sign * b, |a, b| a + sign as f32 * b))
                                .collect()
                        })
                        .collect(),
                )
            }
            _ => return Err(self.unsupported("this operator on matrices", span)),
        })
    }
}

fn compare(op: B, ordering: std::cmp::Ordering) -> Option<bool> {
    use std::cmp::Ordering::{Equal, Greater, Less};
    Some(match op {
        B::Equal => ordering == Equal,
        B::NotEqual => ordering != Equal,
        B::Less => ordering == Less,
        B::LessEqual => ordering != Greater,
        B::Greater => ordering == Greater,
        B::GreaterEqual => ordering != Less,
        _ => return None,
    })
}
