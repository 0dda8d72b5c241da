//! Parenthesised expressions and variables (spec 3.2–3.4). Precedence from
//! high to low: `^` (right-associative, binding tighter than unary minus,
//! so `(-2^2)` is −4 and `(2^-1)` is ½), unary `+ -`, `* / %` (`%` on
//! operands truncated to integers, C's remainder), `+ -`. Atoms are
//! numbers, variables, calls of the predefined functions with exactly their
//! arity, and nested parentheses.
//!
//! An expression is kept as a tree: `define` stores it, and one that uses
//! `time`, `frame`, `linear` or a variable defined from them varies with
//! time and is re-evaluated per ray (`Expr::eval`). Constant ones are
//! evaluated once, while parsing, with errors for a zero divisor and for
//! results that are not finite (`Expr::eval_checked`). π and the other
//! constants have full precision (glint's choice, 3.4).

use std::collections::HashMap;
use std::sync::Arc;

use super::lexer::{Tok, Token};

/// Deepest nesting of an expression, through variables too: keeps the
/// recursive parser and evaluator far from the end of the stack.
pub const MAX_DEPTH: usize = 200;

/// A message and the byte offset of the token it is about.
#[derive(Clone, Debug, PartialEq)]
pub struct ExprError {
    pub offset: usize,
    pub message: String,
}

fn fail<T>(offset: usize, message: impl Into<String>) -> Result<T, ExprError> {
    Err(ExprError {
        offset,
        message: message.into(),
    })
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Op {
    Add,
    Sub,
    Mul,
    Div,
    Rem,
    Pow,
}

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Func {
    Sin,
    Cos,
    Tan,
    Asin,
    Acos,
    Atan,
    Sqrt,
    Hypot,
    Linear,
}

impl Func {
    fn from_name(name: &str) -> Option<Func> {
        Some(match name {
            "sin" => Func::Sin,
            "cos" => Func::Cos,
            "tan" => Func::Tan,
            "asin" => Func::Asin,
            "acos" => Func::Acos,
            "atan" => Func::Atan,
            "sqrt" => Func::Sqrt,
            "hypot" => Func::Hypot,
            "linear" => Func::Linear,
            _ => return None,
        })
    }

    fn arity(self) -> usize {
        match self {
            Func::Hypot => 2,
            Func::Linear => 4,
            _ => 1,
        }
    }
}

#[derive(Clone, Debug, PartialEq)]
pub enum Expr {
    Num(f64),
    Time,
    Frame,
    /// A time-varying variable: its stored expression (constant ones are
    /// folded into `Num` when defined).
    Var(Arc<Variable>),
    Neg(Box<Expr>),
    /// Operator, operands, and the operator's offset for messages.
    Bin(Op, Box<Expr>, Box<Expr>, usize),
    /// Function, arguments, and the name's offset.
    Call(Func, Vec<Expr>, usize),
}

#[derive(Clone, Debug, PartialEq)]
pub struct Variable {
    pub expr: Expr,
    depth: usize,
}

impl Expr {
    /// Whether the value depends on the time or the frame.
    pub fn varies(&self) -> bool {
        match self {
            Expr::Num(_) => false,
            Expr::Time | Expr::Frame | Expr::Var(_) => true,
            Expr::Neg(a) => a.varies(),
            Expr::Bin(_, a, b, _) => a.varies() || b.varies(),
            Expr::Call(f, args, _) => *f == Func::Linear || args.iter().any(Expr::varies),
        }
    }

    fn depth(&self) -> usize {
        1 + match self {
            Expr::Num(_) | Expr::Time | Expr::Frame => 0,
            Expr::Var(v) => v.depth,
            Expr::Neg(a) => a.depth(),
            Expr::Bin(_, a, b, _) => a.depth().max(b.depth()),
            Expr::Call(_, args, _) => args.iter().map(Expr::depth).max().unwrap_or(0),
        }
    }

    /// The value at `time` and `frame` in IEEE arithmetic, as Rayshade
    /// computes it while rendering (a zero divisor of `%` gives 0).
    pub fn eval(&self, time: f64, frame: f64) -> f64 {
        self.eval_inner(time, frame, false).unwrap_or(f64::NAN)
    }

    /// The value, or an error at the operator or function where a divisor
    /// is zero or a result stops being a finite number.
    pub fn eval_checked(&self, time: f64, frame: f64) -> Result<f64, ExprError> {
        self.eval_inner(time, frame, true)
    }

    fn eval_inner(&self, t: f64, f: f64, check: bool) -> Result<f64, ExprError> {
        let (value, at) = match self {
            Expr::Num(v) => return Ok(*v),
            Expr::Time => return Ok(t),
            Expr::Frame => return Ok(f),
            Expr::Var(v) => return v.expr.eval_inner(t, f, check),
            Expr::Neg(a) => return Ok(-a.eval_inner(t, f, check)?),
            Expr::Bin(op, a, b, at) => {
                let (x, y) = (a.eval_inner(t, f, check)?, b.eval_inner(t, f, check)?);
                let v = match op {
                    Op::Add => x + y,
                    Op::Sub => x - y,
                    Op::Mul => x * y,
                    Op::Div if check && y == 0.0 => return fail(*at, "division by zero"),
                    Op::Div => x / y,
                    Op::Rem => {
                        // C's % on the operands truncated to integers: the
                        // result has the sign of the dividend.
                        let (i, j) = (x as i64, y as i64);
                        if j == 0 {
                            if check {
                                return fail(
                                    *at,
                                    "remainder by zero ('%' with a divisor that truncates to 0)",
                                );
                            }
                            0.0
                        } else {
                            i.wrapping_rem(j) as f64
                        }
                    }
                    Op::Pow => x.powf(y),
                };
                (v, *at)
            }
            Expr::Call(func, args, at) => {
                let mut v = [0.0; 4];
                for (k, a) in args.iter().enumerate().take(4) {
                    v[k] = a.eval_inner(t, f, check)?;
                }
                let r = match func {
                    Func::Sin => v[0].sin(),
                    Func::Cos => v[0].cos(),
                    Func::Tan => v[0].tan(),
                    Func::Asin => v[0].asin(),
                    Func::Acos => v[0].acos(),
                    Func::Atan => v[0].atan(),
                    Func::Sqrt => v[0].sqrt(),
                    Func::Hypot => v[0].hypot(v[1]),
                    Func::Linear => linear(t, v),
                };
                (r, *at)
            }
        };
        if check && !value.is_finite() {
            return fail(at, "the result is not a finite number");
        }
        Ok(value)
    }
}

/// `linear(t0, v0, t1, v1)` at time `t` (3.4).
fn linear(t: f64, [t0, v0, t1, v1]: [f64; 4]) -> f64 {
    if t < t0 || t0 == t1 {
        v0
    } else if t > t1 {
        v1
    } else {
        v0 + (v1 - v0) * (t - t0) / (t1 - t0)
    }
}

/// The variables of a scene: `define`d ones, with the predefined names of
/// 3.4 reserved.
#[derive(Debug, Default)]
pub struct Variables {
    defined: HashMap<String, Expr>,
}

fn predefined(name: &str) -> Option<Expr> {
    Some(match name {
        "pi" => Expr::Num(std::f64::consts::PI),
        "dtor" => Expr::Num(std::f64::consts::PI / 180.0),
        "rtod" => Expr::Num(180.0 / std::f64::consts::PI),
        "time" => Expr::Time,
        "frame" => Expr::Frame,
        _ => return None,
    })
}

impl Variables {
    /// Defines `name` (at `offset`) as `expr`: constants are stored as
    /// their value, others as the expression.
    pub fn define(&mut self, name: &str, expr: Expr, offset: usize) -> Result<(), ExprError> {
        if predefined(name).is_some() || Func::from_name(name).is_some() {
            return fail(
                offset,
                format!("'{name}' is predefined and cannot be redefined"),
            );
        }
        if self.defined.contains_key(name) {
            return fail(
                offset,
                format!("variable '{name}' is already defined (symbol redefined)"),
            );
        }
        let stored = if expr.varies() {
            let depth = expr.depth();
            Expr::Var(Arc::new(Variable { expr, depth }))
        } else {
            Expr::Num(expr.eval_checked(0.0, 0.0)?)
        };
        self.defined.insert(name.to_string(), stored);
        Ok(())
    }

    fn lookup(&self, name: &str) -> Option<Expr> {
        predefined(name).or_else(|| self.defined.get(name).cloned())
    }
}

/// Parses the expression after an opening parenthesis, up to and including
/// the matching `)`; `pos` indexes `toks` (at the token after the `(`).
pub fn parse_paren(toks: &[Token], pos: &mut usize, vars: &Variables) -> Result<Expr, ExprError> {
    let open = toks.get(pos.saturating_sub(1)).map_or(0, |t| t.start);
    let mut p = ExprParser {
        toks,
        pos,
        vars,
        nest: 0,
    };
    let e = p.expr()?;
    p.close()?;
    if e.depth() > MAX_DEPTH {
        return fail(
            open,
            format!(
                "expression nested too deeply (more than {MAX_DEPTH} levels, counting variables)"
            ),
        );
    }
    Ok(e)
}

struct ExprParser<'a, 'b> {
    toks: &'a [Token],
    pos: &'b mut usize,
    vars: &'a Variables,
    nest: usize,
}

impl ExprParser<'_, '_> {
    fn peek(&self) -> &Tok {
        self.toks.get(*self.pos).map_or(&Tok::Eof, |t| &t.tok)
    }

    fn offset(&self) -> usize {
        self.toks
            .get(*self.pos)
            .or(self.toks.last())
            .map_or(0, |t| t.start)
    }

    fn unexpected<T>(&self, expected: &str) -> Result<T, ExprError> {
        let found = match self.toks.get(*self.pos).map(|t| &t.tok) {
            None | Some(Tok::Eof) => "end of input".to_string(),
            Some(Tok::Error(m)) => return fail(self.offset(), m.clone()),
            Some(Tok::Kw(k)) => format!("keyword '{}'", k.name()),
            Some(Tok::Num(v)) => format!("the number {v}"),
            Some(Tok::Ident(s)) | Some(Tok::Path(s)) => format!("'{s}'"),
            Some(t) => format!("'{}'", symbol(t)),
        };
        fail(
            self.offset(),
            format!("expected {expected} in the expression, found {found}"),
        )
    }

    fn deeper(&mut self) -> Result<(), ExprError> {
        self.nest += 1;
        if self.nest > MAX_DEPTH {
            return fail(
                self.offset(),
                format!("expression nested too deeply (more than {MAX_DEPTH} levels)"),
            );
        }
        Ok(())
    }

    fn close(&mut self) -> Result<(), ExprError> {
        if *self.peek() == Tok::RParen {
            *self.pos += 1;
            Ok(())
        } else {
            self.unexpected("an operator or ')'")
        }
    }

    fn expr(&mut self) -> Result<Expr, ExprError> {
        let mut e = self.product()?;
        loop {
            let op = match self.peek() {
                Tok::Plus => Op::Add,
                Tok::Minus => Op::Sub,
                _ => return Ok(e),
            };
            let at = self.offset();
            *self.pos += 1;
            e = Expr::Bin(op, Box::new(e), Box::new(self.product()?), at);
        }
    }

    fn product(&mut self) -> Result<Expr, ExprError> {
        let mut e = self.prefix()?;
        loop {
            let op = match self.peek() {
                Tok::Star => Op::Mul,
                Tok::Slash => Op::Div,
                Tok::Percent => Op::Rem,
                _ => return Ok(e),
            };
            let at = self.offset();
            *self.pos += 1;
            e = Expr::Bin(op, Box::new(e), Box::new(self.prefix()?), at);
        }
    }

    /// Unary signs, then a power; also the exponent of `^`.
    fn prefix(&mut self) -> Result<Expr, ExprError> {
        self.deeper()?;
        let e = match self.peek() {
            Tok::Minus => {
                *self.pos += 1;
                Expr::Neg(Box::new(self.prefix()?))
            }
            Tok::Plus => {
                *self.pos += 1;
                self.prefix()?
            }
            _ => self.power()?,
        };
        self.nest -= 1;
        Ok(e)
    }

    fn power(&mut self) -> Result<Expr, ExprError> {
        let base = self.atom()?;
        if *self.peek() != Tok::Caret {
            return Ok(base);
        }
        let at = self.offset();
        *self.pos += 1;
        let exponent = self.prefix()?;
        Ok(Expr::Bin(Op::Pow, Box::new(base), Box::new(exponent), at))
    }

    fn atom(&mut self) -> Result<Expr, ExprError> {
        let at = self.offset();
        match self.peek().clone() {
            Tok::Num(v) => {
                *self.pos += 1;
                Ok(Expr::Num(v))
            }
            Tok::LParen => {
                *self.pos += 1;
                self.deeper()?;
                let e = self.expr()?;
                self.close()?;
                self.nest -= 1;
                Ok(e)
            }
            Tok::Ident(name) => {
                *self.pos += 1;
                let call = *self.peek() == Tok::LParen;
                match (Func::from_name(&name), call) {
                    (Some(f), true) => {
                        *self.pos += 1;
                        self.call(f, &name, at)
                    }
                    (Some(_), false) => {
                        fail(at, format!("'{name}' is a function: call it as {name}(…)"))
                    }
                    (None, true) if self.vars.lookup(&name).is_some() => {
                        fail(at, format!("'{name}' is a variable, not a function"))
                    }
                    (None, true) => fail(at, format!("undefined function '{name}'")),
                    (None, false) => self
                        .vars
                        .lookup(&name)
                        .map_or_else(|| fail(at, format!("undefined variable '{name}'")), Ok),
                }
            }
            _ => self.unexpected("a number, a name or '('"),
        }
    }

    fn call(&mut self, f: Func, name: &str, at: usize) -> Result<Expr, ExprError> {
        let mut args = Vec::new();
        loop {
            args.push(self.expr()?);
            match self.peek() {
                Tok::Comma => *self.pos += 1,
                Tok::RParen => {
                    *self.pos += 1;
                    break;
                }
                _ => return self.unexpected("',' or ')'"),
            }
        }
        if args.len() != f.arity() {
            let n = f.arity();
            let s = if n == 1 { "" } else { "s" };
            return fail(
                at,
                format!("{name} takes {n} argument{s}, found {}", args.len()),
            );
        }
        Ok(Expr::Call(f, args, at))
    }
}

fn symbol(t: &Tok) -> &'static str {
    match t {
        Tok::LParen => "(",
        Tok::RParen => ")",
        Tok::Comma => ",",
        Tok::Plus => "+",
        Tok::Minus => "-",
        Tok::Star => "*",
        Tok::Slash => "/",
        Tok::Percent => "%",
        Tok::Caret => "^",
        _ => "?",
    }
}

#[cfg(test)]
mod tests {
    use super::super::lexer::tokenize;
    use super::*;

    fn parse(text: &str, vars: &Variables) -> Result<Expr, ExprError> {
        let toks = tokenize(text);
        assert_eq!(toks[0].tok, Tok::LParen, "{text}");
        let mut pos = 1;
        let e = parse_paren(&toks, &mut pos, vars)?;
        assert_eq!(toks[pos].tok, Tok::Eof, "{text}: tokens left");
        Ok(e)
    }

    fn value(text: &str) -> f64 {
        parse(text, &Variables::default())
            .unwrap()
            .eval_checked(0.0, 0.0)
            .unwrap()
    }

    fn error(text: &str) -> ExprError {
        let vars = Variables::default();
        match parse(text, &vars) {
            Ok(e) => e.eval_checked(0.0, 0.0).unwrap_err(),
            Err(e) => e,
        }
    }

    #[test]
    fn power_binds_tighter_than_unary_minus_and_is_right_associative() {
        assert_eq!(value("(-2^2)"), -4.0);
        assert!((value("(-4.5^0.5)") + 4.5f64.sqrt()).abs() < 1e-15);
        assert_eq!(value("(2^-1)"), 0.5);
        assert_eq!(value("(2^3^2)"), 512.0);
        assert_eq!(value("(2^-1^2)"), 0.5);
        assert_eq!(value("(- - 3)"), 3.0);
    }

    #[test]
    fn arithmetic_precedence_and_remainder() {
        assert_eq!(value("(20 + 22)"), 42.0);
        assert_eq!(value("(7^2 - 7)"), 42.0);
        assert_eq!(value("(1 + 2 * 3)"), 7.0);
        assert_eq!(value("(10 - 4 - 3)"), 3.0);
        assert_eq!(value("(8 / 4 / 2)"), 1.0);
        assert_eq!(value("(7.9 % 3)"), 1.0);
        assert_eq!(value("(-7 % 3)"), -1.0);
        assert_eq!(value("(2 * 7 % 4)"), 2.0);
        assert_eq!(value("((1 + 2) * 3)"), 9.0);
    }

    #[test]
    fn constants_and_functions() {
        assert_eq!(value("(pi)"), std::f64::consts::PI);
        assert!((value("(180 * dtor)") - std::f64::consts::PI).abs() < 1e-15);
        assert!((value("(rtod * pi)") - 180.0).abs() < 1e-12);
        assert_eq!(value("(pi/2)"), std::f64::consts::FRAC_PI_2);
        assert_eq!(value("(hypot(3, 4))"), 5.0);
        assert_eq!(value("(sqrt(16) + cos(0))"), 5.0);
    }

    #[test]
    fn errors_point_at_their_token() {
        // Offsets are bytes from the start of the text.
        assert_eq!(
            error("(1 / 0)"),
            ExprError {
                offset: 3,
                message: "division by zero".into()
            }
        );
        assert_eq!(error("(1 % 0.5)").offset, 3);
        assert_eq!(error("(sqrt(-1))").offset, 1);
        assert_eq!(error("(10^400)").offset, 3);
        assert_eq!(
            error("(sin(1, 2))").message,
            "sin takes 1 argument, found 2"
        );
        assert_eq!(
            error("(hypot(1))").message,
            "hypot takes 2 arguments, found 1"
        );
        assert_eq!(
            error("(sin)").message,
            "'sin' is a function: call it as sin(…)"
        );
        assert_eq!(
            error("(pi(2))").message,
            "'pi' is a variable, not a function"
        );
        assert_eq!(
            error("(x + 1)"),
            ExprError {
                offset: 1,
                message: "undefined variable 'x'".into()
            }
        );
        assert_eq!(error("(1 + )").offset, 5);
        assert_eq!(
            error("(1 2)").message,
            "expected an operator or ')' in the expression, found the number 2"
        );
        assert_eq!(
            error("(a/b)").message,
            "expected a number, a name or '(' in the expression, found 'a/b'"
        );
    }

    #[test]
    fn time_varying_expressions_are_detected_through_variables() {
        let mut vars = Variables::default();
        vars.define("speed", parse("(2 * 3)", &vars).unwrap(), 0)
            .unwrap();
        vars.define("x", parse("(speed * time)", &vars).unwrap(), 0)
            .unwrap();
        vars.define("y", parse("(linear(0, 1, 2, 3))", &vars).unwrap(), 0)
            .unwrap();
        let speed = parse("(speed + 1)", &vars).unwrap();
        assert!(!speed.varies());
        assert_eq!(speed.eval(5.0, 0.0), 7.0);
        let x = parse("(x + frame)", &vars).unwrap();
        assert!(x.varies());
        assert_eq!(x.eval(2.0, 3.0), 15.0);
        let y = parse("(y)", &vars).unwrap();
        assert!(y.varies());
        assert_eq!([-1.0, 1.0, 5.0].map(|t| y.eval(t, 0.0)), [1.0, 2.0, 3.0]);
        assert!(vars
            .define("x", Expr::Num(1.0), 7)
            .unwrap_err()
            .message
            .contains("already defined"));
        assert!(vars.define("pi", Expr::Num(1.0), 7).is_err());
        assert!(vars.define("sin", Expr::Num(1.0), 7).is_err());
    }

    #[test]
    fn deep_nesting_is_refused_not_overflowed() {
        let deep = format!("({}1{})", "(".repeat(10_000), ")".repeat(10_000));
        assert!(error(&deep).message.contains("nested too deeply"));
        let signs = format!("({}1)", "-".repeat(10_000));
        assert!(error(&signs).message.contains("nested too deeply"));
        let mut vars = Variables::default();
        vars.define("v0", parse("(time)", &vars).unwrap(), 0)
            .unwrap();
        let mut refused = false;
        for i in 1..1000 {
            match parse(&format!("(v{} + 1)", i - 1), &vars) {
                Ok(e) => vars.define(&format!("v{i}"), e, 0).unwrap(),
                Err(e) => {
                    assert!(e.message.contains("nested too deeply"));
                    refused = true;
                    break;
                }
            }
        }
        assert!(refused);
    }
}
