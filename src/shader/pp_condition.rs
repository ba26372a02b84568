//! The integer expression of an `#if` or `#elif` line, after `defined` has
//! been answered and macros expanded (`preprocess.rs`): C's operators on
//! 64-bit integers, a name that is still a name reading 0, as C's
//! preprocessor reads it. An expression that is no expression (or divides
//! by zero, or nests deeper than `MAX_DEPTH`) has no value; the caller takes
//! that branch as not taken and leaves the complaint to naga.

use super::tokens::{Token, TokenKind};

/// The deepest brackets and unary operators may nest in one condition.
const MAX_DEPTH: usize = 64;

/// The value of `tokens`, or `None` where they are no expression.
pub(crate) fn evaluate_condition(tokens: &[Token]) -> Option<i64> {
    let mut reader = Reader { tokens, next: 0, depth: 0 };
    let value = reader.conditional()?;
    (reader.next == tokens.len()).then_some(value)
}

struct Reader<'a> {
    tokens: &'a [Token],
    next: usize,
    depth: usize,
}

/// Binary operators from the loosest binding to the tightest.
const LEVELS: [&[&str]; 10] = [
    &["||"],
    &["&&"],
    &["|"],
    &["^"],
    &["&"],
    &["==", "!="],
    &["<", ">", "<=", ">="],
    &["<<", ">>"],
    &["+", "-"],
    &["*", "/", "%"],
];

impl Reader<'_> {
    fn peek(&self) -> Option<&str> {
        self.tokens.get(self.next).map(|token| token.text.as_str())
    }

    fn take(&mut self, text: &str) -> bool {
        let found = self.peek() == Some(text);
        self.next += usize::from(found);
        found
    }

    fn deeper(&mut self) -> Option<()> {
        self.depth += 1;
        (self.depth <= MAX_DEPTH).then_some(())
    }

    fn conditional(&mut self) -> Option<i64> {
        self.deeper()?;
        let condition = self.binary(0)?;
        let value = if self.take("?") {
            let then = self.conditional()?;
            self.take(":").then_some(())?;
            let otherwise = self.conditional()?;
            if condition != 0 { then } else { otherwise }
        } else {
            condition
        };
        self.depth -= 1;
        Some(value)
    }

    /// The operators of `LEVELS[level]` and tighter, left to right.
    fn binary(&mut self, level: usize) -> Option<i64> {
        if level == LEVELS.len() {
            return self.unary();
        }
        let mut value = self.binary(level + 1)?;
        while let Some(operator) = self.peek().filter(|operator| LEVELS[level].contains(operator)) {
            let operator = operator.to_string();
            self.next += 1;
            let right = self.binary(level + 1)?;
            value = apply(&operator, value, right)?;
        }
        Some(value)
    }

    fn unary(&mut self) -> Option<i64> {
        self.deeper()?;
        let token = self.tokens.get(self.next)?;
        self.next += 1;
        let value = match token.text.as_str() {
            "(" => {
                let inner = self.conditional()?;
                self.take(")").then_some(inner)?
            }
            "!" => i64::from(self.unary()? == 0),
            "-" => self.unary()?.wrapping_neg(),
            "+" => self.unary()?,
            "~" => !self.unary()?,
            _ if token.kind == TokenKind::Number => integer(&token.text)?,
            // A name no macro defines reads 0.
            _ if token.kind == TokenKind::Identifier => 0,
            _ => return None,
        };
        self.depth -= 1;
        Some(value)
    }
}

fn apply(operator: &str, left: i64, right: i64) -> Option<i64> {
    Some(match operator {
        "||" => i64::from(left != 0 || right != 0),
        "&&" => i64::from(left != 0 && right != 0),
        "|" => left | right,
        "^" => left ^ right,
        "&" => left & right,
        "==" => i64::from(left == right),
        "!=" => i64::from(left != right),
        "<" => i64::from(left < right),
        ">" => i64::from(left > right),
        "<=" => i64::from(left <= right),
        ">=" => i64::from(left >= right),
        "<<" => left.wrapping_shl(right as u32),
        ">>" => left.wrapping_shr(right as u32),
        "+" => left.wrapping_add(right),
        "-" => left.wrapping_sub(right),
        "*" => left.wrapping_mul(right),
        "/" => left.checked_div(right)?,
        "%" => left.checked_rem(right)?,
        _ => return None,
    })
}

/// A C integer literal: decimal, `0x` hexadecimal or `0` octal, with `u`/`U` allowed after it.
fn integer(text: &str) -> Option<i64> {
    let digits = text.trim_end_matches(['u', 'U', 'l', 'L']);
    let (digits, radix) = match digits.strip_prefix("0x").or_else(|| digits.strip_prefix("0X")) {
        Some(hex) => (hex, 16),
        None if digits.len() > 1 && digits.starts_with('0') => (&digits[1..], 8),
        None => (digits, 10),
    };
    i64::from_str_radix(digits, radix).ok()
}

#[cfg(test)]
mod tests {
    use super::super::tokens::tokens;
    use super::*;

    fn value(text: &str) -> Option<i64> {
        evaluate_condition(&tokens(text, 0))
    }

    #[test]
    fn conditions_follow_c() {
        assert_eq!(value("1 + 2 * 3 == 7 && !0"), Some(1));
        assert_eq!(value("(0x10 >> 2) % 3 ? 5 : 6"), Some(5));
        assert_eq!(value("UNDEFINED_NAME || 0"), Some(0));
        assert_eq!(value("-1 < 0"), Some(1));
        assert_eq!(value("1 / 0"), None);
        assert_eq!(value("1 +"), None);
        assert_eq!(value(&format!("{}1{}", "(".repeat(10_000), ")".repeat(10_000))), None, "too deep, not a crash");
    }
}
