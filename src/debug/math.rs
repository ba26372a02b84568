//! WGSL's math built-ins on both evaluations, with their domain rules: a
//! call outside its domain (the square root or logarithm of a negative
//! number, `pow` of a negative base, `normalize` of a zero vector, `acos` or
//! `asin` beyond ±1, `smoothstep` with edges that meet or cross, `clamp`
//! with its bounds crossed) is a fault, named with the values it got.

use super::DebugError;
use super::machine::Machine;
use super::value::{Lanes, Num, Scalar, Value};
use naga::MathFunction as M;

/// One float function, both ways.
fn unary(num: Num, fun: M) -> Option<Num> {
    let f = |exact: fn(f64) -> f64, gpu: fn(f32) -> f32| Some(num.map(exact, gpu));
    match fun {
        M::Abs => f(f64::abs, f32::abs),
        M::Cos => f(f64::cos, f32::cos),
        M::Cosh => f(f64::cosh, f32::cosh),
        M::Sin => f(f64::sin, f32::sin),
        M::Sinh => f(f64::sinh, f32::sinh),
        M::Tan => f(f64::tan, f32::tan),
        M::Tanh => f(f64::tanh, f32::tanh),
        M::Acos => f(f64::acos, f32::acos),
        M::Asin => f(f64::asin, f32::asin),
        M::Atan => f(f64::atan, f32::atan),
        M::Asinh => f(f64::asinh, f32::asinh),
        M::Acosh => f(f64::acosh, f32::acosh),
        M::Atanh => f(f64::atanh, f32::atanh),
        M::Radians => f(f64::to_radians, f32::to_radians),
        M::Degrees => f(f64::to_degrees, f32::to_degrees),
        M::Ceil => f(f64::ceil, f32::ceil),
        M::Floor => f(f64::floor, f32::floor),
        M::Round => f(f64::round_ties_even, f32::round_ties_even),
        M::Fract => f(|x| x - x.floor(), |x| x - x.floor()),
        M::Trunc => f(f64::trunc, f32::trunc),
        M::Exp => f(f64::exp, f32::exp),
        M::Exp2 => f(f64::exp2, f32::exp2),
        M::Log => f(f64::ln, f32::ln),
        M::Log2 => f(f64::log2, f32::log2),
        M::Sqrt => f(f64::sqrt, f32::sqrt),
        M::InverseSqrt => f(|x| 1.0 / x.sqrt(), |x| 1.0 / x.sqrt()),
        M::Sign => f(sign64, sign32),
        M::Saturate => f(|x| x.clamp(0.0, 1.0), |x| x.clamp(0.0, 1.0)),
        _ => None,
    }
}

fn sign64(x: f64) -> f64 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}
fn sign32(x: f32) -> f32 {
    if x > 0.0 {
        1.0
    } else if x < 0.0 {
        -1.0
    } else {
        0.0
    }
}

/// The domain rule `fun` breaks at `x`, if it does.
fn outside_domain(fun: M, x: f64) -> Option<&'static str> {
    match fun {
        M::Sqrt if x < 0.0 => Some("sqrt of a negative number"),
        M::InverseSqrt if x <= 0.0 => Some("inverseSqrt of a number that is not positive"),
        M::Log | M::Log2 if x < 0.0 => Some("log of a negative number"),
        M::Acos | M::Asin if x.abs() > 1.0 => Some("acos or asin beyond ±1"),
        M::Acosh if x < 1.0 => Some("acosh below 1"),
        M::Atanh if x.abs() >= 1.0 => Some("atanh at or beyond ±1"),
        _ => None,
    }
}

fn smoothstep(low: f64, high: f64, x: f64) -> f64 {
    let t = ((x - low) / (high - low)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

fn smoothstep32(low: f32, high: f32, x: f32) -> f32 {
    let t = ((x - low) / (high - low)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// The determinant of a square matrix (given by columns), by cofactors
/// along the first column, both ways.
fn determinant(columns: &[Vec<Num>]) -> Num {
    if let [only] = columns {
        return only[0];
    }
    let mut sum = Num::both(0.0);
    for row in 0..columns.len() {
        let minor: Vec<Vec<Num>> = columns[1..]
            .iter()
            .map(|column| column.iter().enumerate().filter(|(r, _)| *r != row).map(|(_, &num)| num).collect())
            .collect();
        let term = columns[0][row].zip(determinant(&minor), |a, b| a * b, |a, b| a * b);
        sum = if row % 2 == 0 {
            sum.zip(term, |a, b| a + b, |a, b| a + b)
        } else {
            sum.zip(term, |a, b| a - b, |a, b| a - b)
        };
    }
    sum
}

/// A vector of floats as a value.
/// One float as a scalar's lanes.
fn float(num: Num) -> Lanes<Scalar> {
    Lanes::new(&[Scalar::Float(num)])
}

fn floats(nums: Lanes<Num>) -> Lanes<Scalar> {
    nums.iter().map(|&num| Scalar::Float(num)).collect()
}

impl Machine<'_> {
    /// `fun` of `args` (one to four of them).
    pub(super) fn math(&mut self, fun: M, args: &[&Value], span: naga::Span) -> Result<Value, DebugError> {
        if let Value::Matrix(columns) = args[0] {
            return self.matrix_math(fun, columns, span);
        }
        let mut components: [&[Scalar]; 4] = [&[]; 4];
        for (slot, arg) in components.iter_mut().zip(args) {
            *slot = arg.components().ok_or_else(|| self.unsupported("a math built-in on a non-vector", span))?;
        }
        self.vector_math(fun, &components[..args.len()], span).map(Value::Vector)
    }

    /// `fun` of scalars and vectors, given by their components.
    pub(super) fn vector_math(
        &mut self,
        fun: M,
        args: &[&[Scalar]],
        span: naga::Span,
    ) -> Result<Lanes<Scalar>, DebugError> {
        let is_float = args[0].iter().all(|s| matches!(s, Scalar::Float(_)));
        if !is_float {
            return self.integer_math(fun, args, span);
        }
        let nums = |components: &[Scalar]| components.iter().map(|s| s.to_num()).collect::<Lanes<Num>>();
        let a = nums(args[0]);
        let mut others = [Lanes::default(); 3];
        for (other, arg) in others.iter_mut().zip(&args[1..]) {
            *other = nums(arg);
        }
        if args.len() == 1 && unary(Num::both(0.0), fun).is_some() {
            let mut out = Lanes::default();
            for &x in a.iter() {
                if let Some(rule) = outside_domain(fun, x.exact) {
                    self.fault("domain", format!("{rule}: {}({})", format!("{fun:?}").to_lowercase(), x.exact), span);
                }
                out.push(unary(x, fun).unwrap_or(x));
            }
            return Ok(floats(out));
        }
        match fun {
            M::Min | M::Max | M::Atan2 | M::Pow | M::Step => Ok(floats(self.two_argument(fun, &a, &others[0], span))),
            M::Clamp | M::Mix | M::SmoothStep | M::Fma => Ok(floats(self.three_argument(fun, &a, &others, span))),
            _ => self.geometric(fun, &a, &others, span),
        }
    }

    /// min, max, atan2, pow, step, component by component.
    fn two_argument(&mut self, fun: M, a: &[Num], b: &[Num], span: naga::Span) -> Lanes<Num> {
        let at = |side: &[Num], k: usize| if side.len() == 1 { side[0] } else { side[k] };
        (0..a.len().max(b.len()))
            .map(|k| {
                let (x, y) = (at(a, k), at(b, k));
                match fun {
                    M::Min => x.zip(y, f64::min, f32::min),
                    M::Max => x.zip(y, f64::max, f32::max),
                    M::Atan2 => x.zip(y, f64::atan2, f32::atan2),
                    M::Step => x.zip(y, |e, v| f64::from(u8::from(v >= e)), |e, v| f32::from(u8::from(v >= e))),
                    _ => {
                        if x.exact < 0.0 || (x.exact == 0.0 && y.exact <= 0.0) {
                            let message =
                                format!("pow of a negative base (or 0 to a power ≤ 0): pow({}, {})", x.exact, y.exact);
                            self.fault("domain", message, span);
                        }
                        // The GPU lane as GPUs compute pow, exp2(y · log2 x): a negative
                        // base is NaN there (Mesa, in OpenGL and Vulkan alike; Shadertoy's
                        // ANGLE through HLSL), where f32::powf would give (−0.5)³ = −0.125.
                        x.zip(y, f64::powf, |base, power| (power * base.log2()).exp2())
                    }
                }
            })
            .collect()
    }

    /// clamp, mix, smoothstep, fma, component by component.
    fn three_argument(&mut self, fun: M, a: &[Num], others: &[Lanes<Num>; 3], span: naga::Span) -> Lanes<Num> {
        let at = |side: &[Num], k: usize| if side.len() == 1 { side[0] } else { side[k] };
        let length = a.len().max(others[0].len()).max(others[1].len());
        (0..length)
            .map(|k| {
                let (x, y, z) = (at(a, k), at(&others[0], k), at(&others[1], k));
                match fun {
                    M::Clamp => {
                        if y.exact > z.exact {
                            let message = format!("clamp with its low bound {} above its high {}", y.exact, z.exact);
                            self.fault("domain", message, span);
                        }
                        Num { exact: x.exact.max(y.exact).min(z.exact), gpu: x.gpu.max(y.gpu).min(z.gpu) }
                    }
                    M::Mix => Num {
                        exact: x.exact * (1.0 - z.exact) + y.exact * z.exact,
                        gpu: x.gpu * (1.0 - z.gpu) + y.gpu * z.gpu,
                    },
                    M::SmoothStep => {
                        if x.exact >= y.exact {
                            let message = format!(
                                "smoothstep with edges that meet or cross: smoothstep({}, {}, …)",
                                x.exact, y.exact
                            );
                            self.fault("domain", message, span);
                        }
                        Num { exact: smoothstep(x.exact, y.exact, z.exact), gpu: smoothstep32(x.gpu, y.gpu, z.gpu) }
                    }
                    _ => Num { exact: x.exact * y.exact + z.exact, gpu: x.gpu.mul_add(y.gpu, z.gpu) },
                }
            })
            .collect()
    }

    /// dot, length, distance, normalize, cross, reflect, faceForward.
    fn geometric(
        &mut self,
        fun: M,
        a: &[Num],
        others: &[Lanes<Num>; 3],
        span: naga::Span,
    ) -> Result<Lanes<Scalar>, DebugError> {
        let dot = |x: &[Num], y: &[Num]| {
            x.iter().zip(y).fold(Num::both(0.0), |s, (p, q)| Num {
                exact: s.exact + p.exact * q.exact,
                gpu: s.gpu + p.gpu * q.gpu,
            })
        };
        Ok(match fun {
            M::Dot => float(dot(a, &others[0])),
            M::Length => float(dot(a, a).map(f64::sqrt, f32::sqrt)),
            M::Distance => {
                let difference: Lanes<Num> =
                    a.iter().zip(&others[0]).map(|(x, y)| x.zip(*y, |p, q| p - q, |p, q| p - q)).collect();
                float(dot(&difference, &difference).map(f64::sqrt, f32::sqrt))
            }
            M::Normalize => {
                let length = dot(a, a).map(f64::sqrt, f32::sqrt);
                if length.exact == 0.0 || length.gpu == 0.0 {
                    self.fault("domain", "normalize of a zero vector".to_string(), span);
                }
                floats(a.iter().map(|x| x.zip(length, |p, l| p / l, |p, l| p / l)).collect())
            }
            M::Cross if a.len() == 3 => {
                let b = &others[0];
                let product = |x: Num, y: Num| x.zip(y, |p, q| p * q, |p, q| p * q);
                let term =
                    |i: usize, j: usize| product(a[i], b[j]).zip(product(a[j], b[i]), |p, q| p - q, |p, q| p - q);
                floats(Lanes::new(&[term(1, 2), term(2, 0), term(0, 1)]))
            }
            M::Reflect => {
                let d = dot(&others[0], a);
                floats(
                    a.iter()
                        .zip(&others[0])
                        .map(|(i, n)| Num {
                            exact: i.exact - 2.0 * d.exact * n.exact,
                            gpu: i.gpu - 2.0 * d.gpu * n.gpu,
                        })
                        .collect(),
                )
            }
            M::FaceForward => {
                let d = dot(&others[1], &others[0]);
                floats(a.iter().map(|n| if d.gpu < 0.0 { *n } else { n.map(|x| -x, |x| -x) }).collect())
            }
            _ => return Err(self.unsupported(format!("the built-in {}", format!("{fun:?}").to_lowercase()), span)),
        })
    }

    /// transpose and determinant.
    fn matrix_math(&self, fun: M, columns: &[Lanes<Num>], span: naga::Span) -> Result<Value, DebugError> {
        match fun {
            M::Transpose => {
                let rows = columns.first().map_or(0, |column| column.len());
                Ok(Value::Matrix((0..rows).map(|r| columns.iter().map(|column| column[r]).collect()).collect()))
            }
            M::Determinant if columns.iter().all(|column| column.len() == columns.len()) => {
                let square: Vec<Vec<Num>> = columns.iter().map(|column| column.to_vec()).collect();
                Ok(Value::float(determinant(&square)))
            }
            _ => Err(self.unsupported(format!("the built-in {} on a matrix", format!("{fun:?}").to_lowercase()), span)),
        }
    }

    fn integer_math(&mut self, fun: M, args: &[&[Scalar]], span: naga::Span) -> Result<Lanes<Scalar>, DebugError> {
        let name = || format!("{fun:?}").to_lowercase();
        let a = args[0];
        let b = args.get(1).copied();
        let c = args.get(2).copied();
        let pick = |side: Option<&[Scalar]>, k: usize| side.map(|s| if s.len() == 1 { s[0] } else { s[k] });
        if fun == M::Dot {
            // WGSL's integer dot wraps, as its + and * do.
            let b = b.unwrap_or_default();
            let sints: Option<Vec<(i32, i32)>> = a
                .iter()
                .zip(b)
                .map(|pair| if let (Scalar::Sint(x), Scalar::Sint(y)) = pair { Some((*x, *y)) } else { None })
                .collect();
            let uints: Option<Vec<(u32, u32)>> = a
                .iter()
                .zip(b)
                .map(|pair| if let (Scalar::Uint(x), Scalar::Uint(y)) = pair { Some((*x, *y)) } else { None })
                .collect();
            return match (sints, uints) {
                (Some(pairs), _) if !pairs.is_empty() => Ok(Lanes::new(&[Scalar::Sint(
                    pairs.iter().fold(0_i32, |sum, (x, y)| sum.wrapping_add(x.wrapping_mul(*y))),
                )])),
                (_, Some(pairs)) if !pairs.is_empty() => Ok(Lanes::new(&[Scalar::Uint(
                    pairs.iter().fold(0_u32, |sum, (x, y)| sum.wrapping_add(x.wrapping_mul(*y))),
                )])),
                _ => Err(self.unsupported("the built-in dot on these operands", span)),
            };
        }
        let mut out = Lanes::default();
        for (k, &x) in a.iter().enumerate() {
            out.push(match (fun, x, pick(b, k), pick(c, k)) {
                (M::Abs, Scalar::Sint(v), _, _) => Scalar::Sint(v.wrapping_abs()),
                (M::Abs, Scalar::Uint(v), _, _) => Scalar::Uint(v),
                (M::Min, Scalar::Sint(v), Some(Scalar::Sint(w)), _) => Scalar::Sint(v.min(w)),
                (M::Min, Scalar::Uint(v), Some(Scalar::Uint(w)), _) => Scalar::Uint(v.min(w)),
                (M::Max, Scalar::Sint(v), Some(Scalar::Sint(w)), _) => Scalar::Sint(v.max(w)),
                (M::Max, Scalar::Uint(v), Some(Scalar::Uint(w)), _) => Scalar::Uint(v.max(w)),
                (M::Clamp, Scalar::Sint(v), Some(Scalar::Sint(lo)), Some(Scalar::Sint(hi))) => {
                    Scalar::Sint(v.max(lo).min(hi))
                }
                (M::Clamp, Scalar::Uint(v), Some(Scalar::Uint(lo)), Some(Scalar::Uint(hi))) => {
                    Scalar::Uint(v.max(lo).min(hi))
                }
                (M::Sign, Scalar::Sint(v), _, _) => Scalar::Sint(v.signum()),
                (M::CountOneBits, Scalar::Uint(v), _, _) => Scalar::Uint(v.count_ones()),
                (M::CountOneBits, Scalar::Sint(v), _, _) => Scalar::Sint(v.count_ones() as i32),
                (M::ReverseBits, Scalar::Uint(v), _, _) => Scalar::Uint(v.reverse_bits()),
                (M::ReverseBits, Scalar::Sint(v), _, _) => Scalar::Sint(v.reverse_bits()),
                _ => return Err(self.unsupported(format!("the built-in {} on integers", name()), span)),
            });
        }
        Ok(out)
    }
}
