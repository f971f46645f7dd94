//! The expression language of problem files: numbers (`2`, `0.19`, `1/2`, `7e7`),
//! symbols, `+ - * / ^` (also `**`), parentheses, functions `sin cos tan sqrt exp`,
//! and `'` / `''` after a name for its time derivatives. Parsing yields a tree with byte
//! spans so that errors point into the source.

use crate::poly::Q;
use num_bigint::BigInt;
use num_traits::Zero;
use std::ops::Range;

/// What an expression node is.
#[derive(Clone, Debug, PartialEq)]
pub enum ExprKind {
    /// An exact number as typed (`0.19` is 19/100).
    Number(Q),
    /// A name with the number of time derivatives (primes) after it.
    Symbol(String, u32),
    /// `-a`.
    Neg(Box<Expr>),
    /// `a + b`.
    Add(Box<Expr>, Box<Expr>),
    /// `a - b`.
    Sub(Box<Expr>, Box<Expr>),
    /// `a * b`.
    Mul(Box<Expr>, Box<Expr>),
    /// `a / b`.
    Div(Box<Expr>, Box<Expr>),
    /// `a ^ b` (also `a ** b`).
    Pow(Box<Expr>, Box<Expr>),
    /// A function of one argument: `sin(a)`.
    Call(String, Box<Expr>),
}

/// An expression tree node with the bytes of the source it came from.
#[derive(Clone, Debug, PartialEq)]
pub struct Expr {
    /// The node.
    pub kind: ExprKind,
    /// The bytes of the source text it was parsed from.
    pub span: Range<usize>,
}

/// An error at a byte range of the expression text.
#[derive(Clone, Debug, PartialEq)]
pub struct ExprError {
    /// The bytes of the expression text at fault.
    pub span: Range<usize>,
    /// What is wrong.
    pub message: String,
    /// How to put it right, when there is a hint.
    pub help: Option<String>,
}

impl ExprError {
    /// An error at `span` with `message`.
    pub fn new(span: Range<usize>, message: impl Into<String>) -> Self {
        ExprError {
            span,
            message: message.into(),
            help: None,
        }
    }
    /// The same error with a hint.
    pub fn with_help(mut self, help: impl Into<String>) -> Self {
        self.help = Some(help.into());
        self
    }
}

/// `message (at bytes a..b)`, then the help on its own line.
impl std::fmt::Display for ExprError {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        write!(
            f,
            "{} (at bytes {}..{})",
            self.message, self.span.start, self.span.end
        )?;
        if let Some(help) = &self.help {
            write!(f, "\nhelp: {help}")?;
        }
        Ok(())
    }
}

impl std::error::Error for ExprError {}

/// The functions the language knows.
pub const FUNCTIONS: &[&str] = &["sin", "cos", "tan", "sqrt", "exp"];

/// The longest expression accepted, in bytes.
pub const MAX_LENGTH: usize = 10_000;
/// The deepest nesting of parentheses, functions and powers accepted.
pub const MAX_DEPTH: usize = 100;

/// Parses an expression; an error with the span of the first problem.
pub fn parse(text: &str) -> Result<Expr, ExprError> {
    if text.len() > MAX_LENGTH {
        return Err(ExprError::new(
            0..text.len().min(1),
            format!("this expression is longer than {MAX_LENGTH} characters"),
        )
        .with_help("introduce parameters for repeated parts, or give the matrices instead"));
    }
    let mut p = Parser {
        src: text,
        bytes: text.as_bytes(),
        pos: 0,
        depth: 0,
    };
    p.skip_ws();
    if p.pos >= p.bytes.len() {
        return Err(ExprError::new(0..text.len(), "empty expression")
            .with_help("write an expression such as `1/2*m*x'^2`, or \"0\""));
    }
    let e = p.expr()?;
    p.skip_ws();
    if p.pos < p.bytes.len() {
        let c = p.peek_char();
        let help = if c.is_ascii_alphanumeric() || c == '(' {
            "write `*` for multiplication, e.g. `2*x` rather than `2x` or `2 x`"
        } else {
            "check for a missing operator or an unbalanced parenthesis"
        };
        return Err(
            ExprError::new(p.pos..p.pos + c.len_utf8(), format!("unexpected `{c}`"))
                .with_help(help),
        );
    }
    Ok(e)
}

struct Parser<'a> {
    src: &'a str,
    bytes: &'a [u8],
    pos: usize,
    depth: usize,
}

impl Parser<'_> {
    fn skip_ws(&mut self) {
        while self.pos < self.bytes.len() && (self.bytes[self.pos] as char).is_whitespace() {
            self.pos += 1;
        }
    }
    fn peek(&self) -> Option<u8> {
        self.bytes.get(self.pos).copied()
    }
    fn peek_char(&self) -> char {
        self.src[self.pos..].chars().next().unwrap_or(' ')
    }
    fn eat(&mut self, c: u8) -> bool {
        self.skip_ws();
        if self.peek() == Some(c) {
            self.pos += 1;
            true
        } else {
            false
        }
    }
    fn node(kind: ExprKind, span: Range<usize>) -> Expr {
        Expr { kind, span }
    }

    fn expr(&mut self) -> Result<Expr, ExprError> {
        let mut lhs = self.term()?;
        loop {
            self.skip_ws();
            let op = match self.peek() {
                Some(b'+') => b'+',
                Some(b'-') => b'-',
                _ => return Ok(lhs),
            };
            self.pos += 1;
            let rhs = self.term()?;
            let span = lhs.span.start..rhs.span.end;
            let kind = if op == b'+' {
                ExprKind::Add(Box::new(lhs), Box::new(rhs))
            } else {
                ExprKind::Sub(Box::new(lhs), Box::new(rhs))
            };
            lhs = Self::node(kind, span);
        }
    }

    fn term(&mut self) -> Result<Expr, ExprError> {
        let mut lhs = self.unary()?;
        loop {
            self.skip_ws();
            let op = match (self.peek(), self.bytes.get(self.pos + 1)) {
                (Some(b'*'), Some(b'*')) => return Ok(lhs),
                (Some(b'*'), _) => b'*',
                (Some(b'/'), _) => b'/',
                _ => return Ok(lhs),
            };
            self.pos += 1;
            let rhs = self.unary()?;
            let span = lhs.span.start..rhs.span.end;
            let kind = if op == b'*' {
                ExprKind::Mul(Box::new(lhs), Box::new(rhs))
            } else {
                ExprKind::Div(Box::new(lhs), Box::new(rhs))
            };
            lhs = Self::node(kind, span);
        }
    }

    fn unary(&mut self) -> Result<Expr, ExprError> {
        self.skip_ws();
        let start = self.pos;
        self.depth += 1;
        if self.depth > MAX_DEPTH {
            return Err(ExprError::new(
                start..start + 1,
                format!("this expression is nested more than {MAX_DEPTH} levels deep"),
            )
            .with_help("simplify the expression or split it with parameters"));
        }
        let result = self.unary_inner(start);
        self.depth -= 1;
        result
    }

    fn unary_inner(&mut self, start: usize) -> Result<Expr, ExprError> {
        if self.eat(b'-') {
            let inner = self.unary()?;
            let span = start..inner.span.end;
            return Ok(Self::node(ExprKind::Neg(Box::new(inner)), span));
        }
        if self.eat(b'+') {
            return self.unary();
        }
        self.power()
    }

    fn power(&mut self) -> Result<Expr, ExprError> {
        let base = self.primary()?;
        self.skip_ws();
        let is_pow = match (self.peek(), self.bytes.get(self.pos + 1)) {
            (Some(b'^'), _) => {
                self.pos += 1;
                true
            }
            (Some(b'*'), Some(b'*')) => {
                self.pos += 2;
                true
            }
            _ => false,
        };
        if !is_pow {
            return Ok(base);
        }
        let exponent = self.unary()?;
        let span = base.span.start..exponent.span.end;
        Ok(Self::node(
            ExprKind::Pow(Box::new(base), Box::new(exponent)),
            span,
        ))
    }

    fn primary(&mut self) -> Result<Expr, ExprError> {
        self.skip_ws();
        let start = self.pos;
        let Some(c) = self.peek() else {
            return Err(ExprError::new(
                start..start,
                "the expression ends where a value was expected",
            )
            .with_help("complete the expression after the last operator"));
        };
        if c == b'(' {
            self.pos += 1;
            let inner = self.expr()?;
            if !self.eat(b')') {
                return Err(
                    ExprError::new(start..start + 1, "this parenthesis is never closed")
                        .with_help("add the matching `)`"),
                );
            }
            return Ok(Expr {
                kind: inner.kind,
                span: start..self.pos,
            });
        }
        if c.is_ascii_digit() || c == b'.' {
            return self.number();
        }
        if c.is_ascii_alphabetic() || c == b'_' {
            while self
                .peek()
                .is_some_and(|c| c.is_ascii_alphanumeric() || c == b'_')
            {
                self.pos += 1;
            }
            let name = self.src[start..self.pos].to_string();
            let mut primes = 0;
            while self.peek() == Some(b'\'') {
                primes += 1;
                self.pos += 1;
            }
            let name_end = self.pos;
            self.skip_ws();
            if self.peek() == Some(b'(') && primes == 0 {
                if !FUNCTIONS.contains(&name.as_str()) {
                    return Err(ExprError::new(
                        start..name_end,
                        format!("unknown function `{name}`"),
                    )
                    .with_help(format!(
                        "the functions are {}; for a product write `{name}*(...)`",
                        FUNCTIONS.join(", ")
                    )));
                }
                let open = self.pos;
                self.pos += 1;
                let arg = self.expr()?;
                if !self.eat(b')') {
                    return Err(
                        ExprError::new(open..open + 1, "this parenthesis is never closed")
                            .with_help("add the matching `)`"),
                    );
                }
                return Ok(Self::node(
                    ExprKind::Call(name, Box::new(arg)),
                    start..self.pos,
                ));
            }
            self.pos = name_end;
            return Ok(Self::node(ExprKind::Symbol(name, primes), start..name_end));
        }
        let ch = self.peek_char();
        Err(
            ExprError::new(start..start + ch.len_utf8(), format!("unexpected `{ch}`"))
                .with_help("an expression is built from numbers, names, + - * / ^ and parentheses"),
        )
    }

    fn number(&mut self) -> Result<Expr, ExprError> {
        let start = self.pos;
        while self.peek().is_some_and(|c| c.is_ascii_digit() || c == b'.') {
            self.pos += 1;
        }
        if matches!(self.peek(), Some(b'e') | Some(b'E')) {
            let save = self.pos;
            self.pos += 1;
            if matches!(self.peek(), Some(b'+') | Some(b'-')) {
                self.pos += 1;
            }
            if self.peek().is_some_and(|c| c.is_ascii_digit()) {
                while self.peek().is_some_and(|c| c.is_ascii_digit()) {
                    self.pos += 1;
                }
            } else {
                self.pos = save;
            }
        }
        let text = &self.src[start..self.pos];
        let value = parse_decimal(text).ok_or_else(|| {
            ExprError::new(start..self.pos, format!("`{text}` is not a number"))
                .with_help("write numbers as 12, 0.19, 1.5e-3 or 7e7")
        })?;
        Ok(Self::node(ExprKind::Number(value), start..self.pos))
    }
}

/// An exact rational from a decimal literal: `0.19` is 19/100, `7e7` is 70000000.
pub fn parse_decimal(text: &str) -> Option<Q> {
    let (mantissa, exponent) = match text.find(['e', 'E']) {
        Some(i) => (&text[..i], text[i + 1..].parse::<i32>().ok()?),
        None => (text, 0),
    };
    let (int_part, frac_part) = match mantissa.find('.') {
        Some(i) => (&mantissa[..i], &mantissa[i + 1..]),
        None => (mantissa, ""),
    };
    if int_part.is_empty() && frac_part.is_empty() {
        return None;
    }
    if !int_part
        .bytes()
        .chain(frac_part.bytes())
        .all(|c| c.is_ascii_digit())
    {
        return None;
    }
    let scale = exponent - frac_part.len() as i32;
    // a decimal of up to 18 digits and a power of ten that fit machine integers (every
    // number of a problem file but the rare long one): no big integers
    if let Some(q) = small_decimal(int_part, frac_part, scale) {
        return Some(q);
    }
    let digits = format!("{int_part}{frac_part}");
    let n: BigInt = if digits.is_empty() {
        BigInt::zero()
    } else {
        digits.parse().ok()?
    };
    if scale.unsigned_abs() > 4000 {
        return None;
    }
    let ten = BigInt::from(10);
    Some(if scale >= 0 {
        Q::from_integer(n * num_traits::pow(ten, scale as usize))
    } else {
        Q::new(n, num_traits::pow(ten, (-scale) as usize))
    })
}

/// The decimal of digits `int_part` and `frac_part` times 10^scale, in machine integers:
/// None where the digits or the power of ten do not fit (then by big integers).
fn small_decimal(int_part: &str, frac_part: &str, scale: i32) -> Option<Q> {
    if int_part.len() + frac_part.len() > 18 || scale.unsigned_abs() > 18 {
        return None;
    }
    let n = int_part
        .bytes()
        .chain(frac_part.bytes())
        .fold(0i128, |n, c| n * 10 + i128::from(c - b'0'));
    let power = 10i128.pow(scale.unsigned_abs());
    if scale >= 0 {
        Q::small(n * power, 1)
    } else {
        Q::small(n, power)
    }
}
