//! `#if` expressions: C integer constant expressions over macro-expanded
//! tokens, evaluated in signed 64-bit arithmetic that wraps on overflow.
//!
//! Operators, loosest first: `?:`, `||`, `&&`, `|`, `^`, `&`, `== !=`,
//! `< > <= >=`, `<< >>`, `+ -`, `* / %`, unary `+ - ! ~`, parentheses, and
//! `defined NAME` / `defined(NAME)` (normally replaced before expansion;
//! handled here too when an expansion produces it). Integers are decimal,
//! hex (`0x`) or octal (leading `0`), with C's `u`/`l` suffixes accepted and
//! ignored. Identifiers left after expansion are 0. As in C, the operand
//! that `&&`, `||` or `?:` skips is parsed but not evaluated, so `0 && 1/0`
//! is not a division by zero.

use super::pp_lex::Kind;
use super::pp_token::{Origin, PpError, Tok};

/// Parentheses and unary operators nested deeper than this are refused,
/// so that no input can exhaust the stack.
const MAX_DEPTH: usize = 256;

/// Evaluates `toks`; `what` names the directive (`#if`, `#elif`) in
/// messages and `end` is the place just after the directive's last token.
pub(super) fn evaluate(
    toks: &[Tok],
    what: &str,
    end: Origin,
    is_defined: &dyn Fn(&str) -> bool,
) -> Result<i64, PpError> {
    if toks.is_empty() {
        return Err(PpError::new(end, format!("{what} with no expression")));
    }
    let mut p = Parser {
        toks,
        pos: 0,
        what,
        end,
        is_defined,
        depth: 0,
    };
    let value = p.conditional(true)?;
    match p.toks.get(p.pos) {
        None => Ok(value),
        Some(t) => Err(p.unexpected(t)),
    }
}

struct Parser<'a> {
    toks: &'a [Tok],
    pos: usize,
    what: &'a str,
    end: Origin,
    is_defined: &'a dyn Fn(&str) -> bool,
    depth: usize,
}

/// Binary operators and their precedence (higher binds tighter).
fn binary_precedence(op: &str) -> Option<u8> {
    Some(match op {
        "||" => 1,
        "&&" => 2,
        "|" => 3,
        "^" => 4,
        "&" => 5,
        "==" | "!=" => 6,
        "<" | ">" | "<=" | ">=" => 7,
        "<<" | ">>" => 8,
        "+" | "-" => 9,
        "*" | "/" | "%" => 10,
        _ => return None,
    })
}

impl Parser<'_> {
    fn peek(&self) -> Option<&Tok> {
        self.toks.get(self.pos)
    }

    fn peek_punct(&self) -> Option<&str> {
        self.peek()
            .filter(|t| t.kind == Kind::Punct)
            .map(|t| t.text.as_str())
    }

    fn eat(&mut self, punct: &str) -> bool {
        let found = self.peek().is_some_and(|t| t.is(punct));
        if found {
            self.pos += 1;
        }
        found
    }

    fn unexpected(&self, t: &Tok) -> PpError {
        PpError::new(
            t.at,
            format!(
                "unexpected '{}' in {} expression",
                t.text.as_str(),
                self.what
            ),
        )
    }

    fn missing(&self, what: &str) -> PpError {
        match self.peek() {
            Some(t) => PpError::new(
                t.at,
                format!(
                    "expected {what} in {} expression, found '{}'",
                    self.what,
                    t.text.as_str()
                ),
            ),
            None => PpError::new(
                self.end,
                format!("expected {what} at the end of the {} expression", self.what),
            ),
        }
    }

    fn enter(&mut self) -> Result<(), PpError> {
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            let at = self.peek().map_or(self.end, |t| t.at);
            return Err(PpError::new(
                at,
                format!("{} expression nested too deeply", self.what),
            ));
        }
        Ok(())
    }

    fn conditional(&mut self, eval: bool) -> Result<i64, PpError> {
        let c = self.binary(1, eval)?;
        if !self.eat("?") {
            return Ok(c);
        }
        self.enter()?;
        let yes = self.conditional(eval && c != 0)?;
        if !self.eat(":") {
            return Err(self.missing("':'"));
        }
        let no = self.conditional(eval && c == 0)?;
        self.depth -= 1;
        Ok(if c != 0 { yes } else { no })
    }

    fn binary(&mut self, min: u8, eval: bool) -> Result<i64, PpError> {
        let mut lhs = self.unary(eval)?;
        while let Some(op) = self.peek_punct() {
            let Some(prec) = binary_precedence(op).filter(|&p| p >= min) else {
                break;
            };
            let op = op.to_string();
            let op_at = self.toks[self.pos].at;
            self.pos += 1;
            let rhs_eval = match op.as_str() {
                "&&" => eval && lhs != 0,
                "||" => eval && lhs == 0,
                _ => eval,
            };
            let rhs = self.binary(prec + 1, rhs_eval)?;
            lhs = self.apply(&op, lhs, rhs, eval, op_at)?;
        }
        Ok(lhs)
    }

    fn apply(&self, op: &str, a: i64, b: i64, eval: bool, at: Origin) -> Result<i64, PpError> {
        let v = match op {
            "||" => (a != 0 || b != 0) as i64,
            "&&" => (a != 0 && b != 0) as i64,
            "|" => a | b,
            "^" => a ^ b,
            "&" => a & b,
            "==" => (a == b) as i64,
            "!=" => (a != b) as i64,
            "<" => (a < b) as i64,
            ">" => (a > b) as i64,
            "<=" => (a <= b) as i64,
            ">=" => (a >= b) as i64,
            "<<" => match u32::try_from(b) {
                Ok(n) if n < 64 => a.wrapping_shl(n),
                _ => 0,
            },
            ">>" => match u32::try_from(b) {
                Ok(n) if n < 64 => a >> n,
                _ => a >> 63,
            },
            "+" => a.wrapping_add(b),
            "-" => a.wrapping_sub(b),
            "*" => a.wrapping_mul(b),
            "/" | "%" if b == 0 => {
                if eval {
                    return Err(PpError::new(
                        at,
                        format!("division by zero in {}", self.what),
                    ));
                }
                0
            }
            "/" => a.wrapping_div(b),
            "%" => a.wrapping_rem(b),
            _ => 0,
        };
        Ok(v)
    }

    fn unary(&mut self, eval: bool) -> Result<i64, PpError> {
        let Some(op) = self
            .peek_punct()
            .filter(|op| matches!(*op, "+" | "-" | "!" | "~"))
        else {
            return self.primary(eval);
        };
        let op = op.to_string();
        self.enter()?;
        self.pos += 1;
        let v = self.unary(eval)?;
        self.depth -= 1;
        Ok(match op.as_str() {
            "-" => v.wrapping_neg(),
            "!" => (v == 0) as i64,
            "~" => !v,
            _ => v,
        })
    }

    fn primary(&mut self, eval: bool) -> Result<i64, PpError> {
        let Some(t) = self.peek() else {
            return Err(self.missing("a value"));
        };
        match t.kind {
            Kind::Number => {
                let v = parse_integer(t, self.what)?;
                self.pos += 1;
                Ok(v)
            }
            Kind::Ident if t.text.as_str() == "defined" => {
                self.pos += 1;
                let paren = self.eat("(");
                let name = match self.peek() {
                    Some(n) if n.kind == Kind::Ident => n.text.as_str().to_string(),
                    _ => return Err(self.missing("a macro name after 'defined'")),
                };
                self.pos += 1;
                if paren && !self.eat(")") {
                    return Err(self.missing("')'"));
                }
                Ok((self.is_defined)(&name) as i64)
            }
            Kind::Ident => {
                self.pos += 1;
                Ok(0)
            }
            Kind::Punct if t.is("(") => {
                self.enter()?;
                self.pos += 1;
                let v = self.conditional(eval)?;
                if !self.eat(")") {
                    return Err(self.missing("')'"));
                }
                self.depth -= 1;
                Ok(v)
            }
            _ => Err(self.unexpected(t)),
        }
    }
}

/// A C integer constant: decimal, `0x` hex or `0` octal, suffixes ignored.
fn parse_integer(t: &Tok, what: &str) -> Result<i64, PpError> {
    let s = t.text.as_str();
    let digits = s.trim_end_matches(['u', 'U', 'l', 'L']);
    let (body, radix) = if let Some(hex) = digits
        .strip_prefix("0x")
        .or_else(|| digits.strip_prefix("0X"))
    {
        (hex, 16)
    } else if let Some(octal) = digits.strip_prefix('0').filter(|o| !o.is_empty()) {
        (octal, 8)
    } else {
        (digits, 10)
    };
    // `from_str_radix` would take a sign; C digits have none.
    let parsed = match body.as_bytes().first() {
        Some(b'+' | b'-') | None => None,
        _ => Some(u64::from_str_radix(body, radix)),
    };
    let too_large = || {
        PpError::new(
            t.at,
            format!("integer constant '{s}' is too large for {what}"),
        )
    };
    match parsed {
        Some(Ok(v)) => i64::try_from(v).map_err(|_| too_large()),
        Some(Err(e)) if *e.kind() == std::num::IntErrorKind::PosOverflow => Err(too_large()),
        _ => Err(PpError::new(
            t.at,
            format!("invalid integer constant '{s}' in {what}"),
        )),
    }
}

#[cfg(test)]
mod tests {
    use super::super::pp_lex;
    use super::super::pp_token::Spelling;
    use super::*;
    use std::sync::Arc;

    fn eval(text: &str) -> Result<i64, String> {
        let buf: Arc<str> = Arc::from(text);
        let line = pp_lex::scan_line(text, 0, true).unwrap();
        let toks: Vec<Tok> = line
            .tokens
            .iter()
            .map(|&(l, space)| Tok {
                kind: l.kind,
                text: Spelling::new(buf.clone(), l.start, l.end),
                space,
                hide: None,
                at: Origin {
                    unit: 0,
                    src: l.start,
                },
                expanded: false,
            })
            .collect();
        let end = Origin {
            unit: 0,
            src: text.len(),
        };
        evaluate(&toks, "#if", end, &|n| n == "D")
            .map_err(|e| format!("{}: {}", e.at.src, e.message))
    }

    #[test]
    fn arithmetic_precedence_and_integers() {
        assert_eq!(eval("1 + 2 * 3"), Ok(7));
        assert_eq!(eval("(1 + 2) * 3"), Ok(9));
        assert_eq!(eval("7 / 2 + 7 % 2"), Ok(4));
        assert_eq!(eval("-7 / 2"), Ok(-3));
        assert_eq!(eval("1 << 4 >> 2"), Ok(4));
        assert_eq!(eval("0x1F + 010 + 3u + 4UL"), Ok(31 + 8 + 7));
        assert_eq!(eval("1 < 2 == 1"), Ok(1));
        assert_eq!(eval("6 & 3 | 8 ^ 1"), Ok(2 | 9));
        // 1 + (-1) + 2 + 1
        assert_eq!(eval("!0 + ~0 + -(-2) + +1"), Ok(3));
        assert_eq!(eval("1 ? 2 : 3"), Ok(2));
        assert_eq!(eval("0 ? 2 : 1 ? 4 : 5"), Ok(4));
        assert_eq!(eval("2 || 0 && 0"), Ok(1));
        assert_eq!(eval("defined D + defined(E) + defined ( D )"), Ok(2));
        assert_eq!(eval("UNKNOWN + 1"), Ok(1));
        assert_eq!(eval("9223372036854775807 + 1"), Ok(i64::MIN));
        assert_eq!(eval("1 << 64"), Ok(0));
    }

    #[test]
    fn short_circuit_skips_errors_in_unevaluated_operands() {
        assert_eq!(eval("0 && 1 / 0"), Ok(0));
        assert_eq!(eval("1 || 1 % 0"), Ok(1));
        assert_eq!(eval("1 ? 2 : 1 / 0"), Ok(2));
        assert_eq!(eval("0 ? 1 / 0 : 3"), Ok(3));
    }

    #[test]
    fn malformed_expressions_point_at_the_culprit() {
        assert_eq!(eval("4 / 0"), Err("2: division by zero in #if".into()));
        assert_eq!(
            eval("1 % (2 - 2)"),
            Err("2: division by zero in #if".into())
        );
        assert_eq!(
            eval("1 +"),
            Err("3: expected a value at the end of the #if expression".into())
        );
        assert_eq!(
            eval("1 2"),
            Err("2: unexpected '2' in #if expression".into())
        );
        assert_eq!(
            eval("(1"),
            Err("2: expected ')' at the end of the #if expression".into())
        );
        assert_eq!(
            eval("1 ? 2"),
            Err("5: expected ':' at the end of the #if expression".into())
        );
        assert_eq!(
            eval("1.5"),
            Err("0: invalid integer constant '1.5' in #if".into())
        );
        assert_eq!(
            eval("08"),
            Err("0: invalid integer constant '08' in #if".into())
        );
        assert_eq!(
            eval("0x"),
            Err("0: invalid integer constant '0x' in #if".into())
        );
        assert_eq!(
            eval("1e+5"),
            Err("0: invalid integer constant '1e+5' in #if".into())
        );
        assert_eq!(
            eval("99999999999999999999"),
            Err("0: integer constant '99999999999999999999' is too large for #if".into())
        );
        assert_eq!(
            eval("\"s\""),
            Err("0: unexpected '\"s\"' in #if expression".into())
        );
        assert_eq!(
            eval("1 = 1"),
            Err("2: unexpected '=' in #if expression".into())
        );
        assert_eq!(
            eval("defined"),
            Err("7: expected a macro name after 'defined' at the end of the #if expression".into())
        );
        let deep = format!("{}1{}", "(".repeat(300), ")".repeat(300));
        assert_eq!(
            eval(&deep).unwrap_err(),
            "256: #if expression nested too deeply"
        );
        assert_eq!(
            eval(&"-".repeat(100_000)).map_err(|e| e.contains("too deeply")),
            Err(true)
        );
    }
}
