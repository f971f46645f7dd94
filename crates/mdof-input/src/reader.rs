//! Reading TOML values with their spans: strings, tables, counts, numbers, quantities with
//! units, expressions whose symbols are resolved as coordinates or parameters, and errors
//! that point at the value. `problem` and `sections` read a file with these.

use super::schema::{Expression, Loc};
use super::units::{self, KNOWN_UNITS};
use crate::diagnostic::{Diagnostic, Source};
use mdof_algebra::canon::canonical;
use mdof_algebra::parse::{self, parse_decimal, Expr, ExprError};
use mdof_algebra::poly::Q;
use mdof_algebra::{RatFunc, Var};
use std::ops::Range;
use toml::de::{DeTable, DeValue};
use toml::Spanned;

pub(super) type DeItem<'a> = Spanned<DeValue<'a>>;

pub(crate) struct Reader<'s> {
    pub(crate) source: &'s Source,
}

fn edit_distance(a: &str, b: &str) -> usize {
    let (a, b): (Vec<char>, Vec<char>) = (a.chars().collect(), b.chars().collect());
    let mut prev: Vec<usize> = (0..=b.len()).collect();
    for i in 1..=a.len() {
        let mut cur = vec![i; b.len() + 1];
        for j in 1..=b.len() {
            let cost = usize::from(a[i - 1] != b[j - 1]);
            cur[j] = (prev[j] + 1).min(cur[j - 1] + 1).min(prev[j - 1] + cost);
        }
        prev = cur;
    }
    prev[b.len()]
}

/// A known name the unknown one is probably a misspelling of.
pub(super) fn likely_misspelling<'a>(
    name: &str,
    known: impl Iterator<Item = &'a str>,
) -> Option<&'a str> {
    known
        .filter(|k| {
            k.eq_ignore_ascii_case(name)
                || (name.chars().count() >= 3 && edit_distance(k, name) == 1)
        })
        .min_by_key(|k| edit_distance(k, name))
}

/// The known name nearest to `name` (a few edits away), for "did you mean".
pub fn closest<'a>(name: &str, known: impl Iterator<Item = &'a str>) -> Option<&'a str> {
    known
        .map(|k| (edit_distance(k, name), k))
        .filter(|(d, k)| *d <= if name.len() >= 5 { 3 } else { 2 } && *d < k.len().max(name.len()))
        .min()
        .map(|(_, k)| k)
}

pub(super) fn valid_name(name: &str) -> bool {
    let mut chars = name.chars();
    chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_')
}

/// What an expression may refer to.
#[derive(Copy, Clone, PartialEq, Eq)]
pub(super) enum Context {
    Kinetic,
    Potential,
    Dissipation,
    Force,
    Parameter,
    Matrix,
    Equilibrium,
    /// An initial displacement or velocity of `[initial]`: parameters only.
    Initial,
    /// An end of an element: a coordinate or a linear expression of the coordinates.
    ElementEnd,
    /// A mass, stiffness or damping coefficient of an element: parameters only.
    ElementValue,
}

impl Context {
    fn what(self) -> &'static str {
        match self {
            Context::Kinetic => "the kinetic energy",
            Context::Potential => "the potential energy",
            Context::Dissipation => "the dissipation function",
            Context::Force => "a generalised force",
            Context::Parameter => "a parameter value",
            Context::Matrix => "a matrix entry",
            Context::Equilibrium => "the equilibrium position",
            Context::Initial => "an initial condition",
            Context::ElementEnd => "an element's end",
            Context::ElementValue => "an element's value",
        }
    }
}

pub(super) struct Symbols {
    pub(super) coordinates: Vec<String>,
    pub(super) declared: Vec<String>,
    pub(super) implicit: Vec<String>,
    /// Base-motion parameters (`[response] inputs`): their velocities may appear in the
    /// kinetic energy and the dissipation function.
    pub(super) moving: Vec<String>,
    /// The names of `declared` and `implicit`, so that a name is looked up in constant time
    /// (a file may declare tens of thousands).
    pub(super) names: std::collections::HashSet<String>,
}

impl Symbols {
    /// The symbols of the given coordinates, nothing declared yet.
    pub(super) fn new(coordinates: Vec<String>) -> Symbols {
        Symbols {
            coordinates,
            declared: Vec::new(),
            implicit: Vec::new(),
            moving: Vec::new(),
            names: std::collections::HashSet::new(),
        }
    }

    /// A parameter declared under `[parameters]`.
    pub(super) fn declare(&mut self, name: &str) {
        self.declared.push(name.to_string());
        self.names.insert(name.to_string());
    }
}

impl Reader<'_> {
    pub(super) fn err(
        &self,
        message: impl Into<String>,
        span: Range<usize>,
        key: &str,
    ) -> Diagnostic {
        Diagnostic::new(message).at(self.source, span).key(key)
    }

    pub(super) fn loc(&self, key: &str, item: &DeItem) -> Loc {
        let span = item.span();
        let raw = &self.source.text[span.clone()];
        let content_start = match item.get_ref() {
            DeValue::String(s) => {
                let single = (raw.starts_with('"') && !raw.starts_with("\"\"\""))
                    || (raw.starts_with('\'') && !raw.starts_with("'''"));
                (single && raw.len() >= 2 && &raw[1..raw.len() - 1] == s.as_ref())
                    .then_some(span.start + 1)
            }
            _ => None,
        };
        Loc {
            key: key.to_string(),
            span,
            content_start,
        }
    }

    pub(super) fn string<'d>(&self, item: &'d DeItem, key: &str) -> Result<&'d str, Diagnostic> {
        match item.get_ref() {
            DeValue::String(s) => Ok(s.as_ref()),
            other => Err(self
                .err(
                    format!("`{key}` must be a string, not {}", other.type_str()),
                    item.span(),
                    key,
                )
                .help("put the value in double quotes")),
        }
    }

    /// Free text the solution shows (a title, a description): a string without characters
    /// that show nothing or reorder the line (a zero-width space, a right-to-left
    /// override, a control character other than a line break or tab), which every format
    /// would print as they are; refused at the character.
    pub(super) fn text<'d>(&self, item: &'d DeItem, key: &str) -> Result<&'d str, Diagnostic> {
        let s = self.string(item, key)?;
        let hidden = |c: char| {
            crate::diagnostic::invisible(c) || (c.is_control() && !matches!(c, '\n' | '\t' | '\r'))
        };
        let Some(c) = s.chars().find(|&c| hidden(c)) else {
            return Ok(s);
        };
        let span = item.span();
        let at = self
            .source
            .text
            .get(span.clone())
            .and_then(|raw| raw.find(c))
            .map_or(span.clone(), |i| {
                span.start + i..span.start + i + c.len_utf8()
            });
        Err(self
            .err(
                format!(
                    "`{key}` holds an invisible character ({}): the solution would print it as it is",
                    crate::diagnostic::invisible_name(c)
                ),
                at,
                key,
            )
            .help("delete it (text pasted from a word processor often brings one); a character meant to show is written as itself"))
    }

    pub(super) fn table<'d>(
        &self,
        item: &'d DeItem<'d>,
        key: &str,
    ) -> Result<&'d DeTable<'d>, Diagnostic> {
        match item.get_ref() {
            DeValue::Table(t) => Ok(t),
            other => Err(self
                .err(
                    format!("`{key}` must be a table, not {}", other.type_str()),
                    item.span(),
                    key,
                )
                .help(format!(
                    "write it as a section `[{key}]` with `name = value` lines"
                ))),
        }
    }

    pub(super) fn entries<'d>(
        table: &'d DeTable<'d>,
    ) -> Vec<(&'d Spanned<std::borrow::Cow<'d, str>>, &'d DeItem<'d>)> {
        let mut v: Vec<_> = table.iter().collect();
        v.sort_by_key(|(k, _)| k.span().start);
        v
    }

    /// For a value that is neither a number with a unit nor an expression: the error when
    /// it is an expression followed by a unit (`2*k kg`), which a quantity cannot be.
    fn expression_with_unit(&self, s: &str, loc: &Loc, key: &str) -> Option<Diagnostic> {
        let splits = s
            .char_indices()
            .filter(|&(i, c)| c.is_whitespace() && !s[i..].trim_start().is_empty());
        for (i, _) in splits {
            let (expr, unit) = (s[..i].trim(), s[i..].trim());
            if expr.is_empty()
                || !unit.starts_with(|c: char| c.is_alphabetic())
                || units::parse_unit(unit).is_err()
            {
                continue;
            }
            let digits: String = expr
                .chars()
                .take_while(|c| c.is_ascii_digit() || *c == '.')
                .collect();
            let number = match parse_decimal(&digits) {
                Some(_) => digits,
                None => "2".into(),
            };
            return Some(
                self.err(
                    format!(
                        "`{s}` is not a number followed by a unit: write a number (`{number} {unit}`), or an expression without a unit (`{expr}`)"
                    ),
                    loc.inner(&(0..s.len())),
                    key,
                )
                .help("a unit goes after a plain number; an expression of other parameters is worked in SI units from theirs"),
            );
        }
        None
    }

    /// A value that is a number, a quantity with a unit, or an expression.
    pub(super) fn quantity(
        &self,
        item: &DeItem,
        key: &str,
        ctx: Context,
        symbols: &mut Symbols,
    ) -> Result<(Expression, Option<String>), Diagnostic> {
        let loc = self.loc(key, item);
        match item.get_ref() {
            DeValue::Integer(_) | DeValue::Float(_) => Ok((self.number(item, key)?, None)),
            DeValue::String(s) => {
                let s = s.as_ref();
                if let Some((num_end, unit_start)) = units::split_quantity(s) {
                    let number_text = s[..num_end].trim();
                    let unit_text = s[unit_start..].trim_end();
                    let number = parse_decimal(number_text.trim_start_matches('+'))
                        .map(|q| if number_text.starts_with('-') { -q } else { q })
                        .or_else(|| parse_decimal(number_text.trim_start_matches('-')).map(|q| -q));
                    let Some(number) = number else {
                        return Err(self
                            .err(
                                format!("`{number_text}` is not a number"),
                                loc.inner(&(0..num_end)),
                                key,
                            )
                            .help("write numbers as 12, 0.19, 1.5e-3 or 7e7"));
                    };
                    let unit = units::parse_unit(unit_text).map_err(|e| {
                        let r = unit_start + e.span.start..unit_start + e.span.end;
                        self.err(e.message, loc.inner(&r), key)
                            .help(format!("units understood: {KNOWN_UNITS}; or give the SI value as a bare number"))
                    })?;
                    let value = unit.factor.scale(&number);
                    let tree = Expr {
                        kind: parse::ExprKind::Number(number),
                        span: 0..s.len(),
                    };
                    return Ok((
                        Expression {
                            text: s.to_string(),
                            tree,
                            value,
                            loc,
                        },
                        Some(unit_text.to_string()),
                    ));
                }
                self.expression(item, key, ctx, symbols)
                    .map(|e| (e, None))
                    .map_err(|e| self.expression_with_unit(s, &loc, key).unwrap_or(e))
            }
            other => Err(self
                .err(
                    format!(
                        "`{key}` must be a number or a string, not {}",
                        other.type_str()
                    ),
                    item.span(),
                    key,
                )
                .help("write a number (2), a quantity (\"2 kg\") or an expression (\"G*J/L\")")),
        }
    }

    pub(super) fn number(&self, item: &DeItem, key: &str) -> Result<Expression, Diagnostic> {
        let text = match item.get_ref() {
            DeValue::Integer(i) if i.radix() == 10 => i.as_str().replace('_', ""),
            DeValue::Float(f) => f.as_str().replace('_', ""),
            _ => {
                return Err(self
                    .err(
                        format!("`{key}` must be a decimal number"),
                        item.span(),
                        key,
                    )
                    .help("write the number in decimal"))
            }
        };
        let (neg, digits) = match text.strip_prefix('-') {
            Some(d) => (true, d),
            None => (false, text.trim_start_matches('+')),
        };
        let Some(mut q) = parse_decimal(digits) else {
            return Err(self
                .err(format!("`{text}` is not a finite number"), item.span(), key)
                .help("write a finite decimal number"));
        };
        if neg {
            q = -q;
        }
        Ok(Expression {
            text: text.clone(),
            tree: Expr {
                kind: parse::ExprKind::Number(q.clone()),
                span: 0..text.len(),
            },
            value: RatFunc::constant(q),
            loc: self.loc(key, item),
        })
    }

    pub(super) fn expression(
        &self,
        item: &DeItem,
        key: &str,
        ctx: Context,
        symbols: &mut Symbols,
    ) -> Result<Expression, Diagnostic> {
        if matches!(item.get_ref(), DeValue::Integer(_) | DeValue::Float(_)) {
            return self.number(item, key);
        }
        let text = self.string(item, key)?;
        let loc = self.loc(key, item);
        let to_diag = |e: ExprError| {
            let d = self.err(e.message, loc.inner(&e.span), key);
            match e.help {
                Some(h) => d.help(h),
                None => d,
            }
        };
        let tree = parse::parse(text).map_err(to_diag)?;
        let value = mdof_algebra::budget::run(super::expression_budget(), || {
            canonical(&tree, &mut |name, primes, span| {
                resolve_symbol(name, primes, span, ctx, symbols)
            })
        })
        .map_err(|_| {
            self.err(
                "this expression is too large to expand exactly",
                loc.inner(&(0..text.len())),
                key,
            )
            .help("its expansion (powers of sums, huge numbers) exceeds the exact layer's work budget: introduce a parameter for a repeated sub-expression, or lower the powers and the sizes of the numbers")
        })?
        .map_err(to_diag)?;
        Ok(Expression {
            text: text.to_string(),
            tree,
            value,
            loc,
        })
    }

    pub(super) fn known_keys(
        &self,
        table: &DeTable,
        section: &str,
        keys: &[&str],
    ) -> Result<(), Diagnostic> {
        for (k, _) in Self::entries(table) {
            let name = k.get_ref().as_ref();
            if !keys.contains(&name) {
                return Err(self
                    .err(
                        format!("unknown key `{name}` in [{section}]"),
                        k.span(),
                        section,
                    )
                    .help(format!("[{section}] has {}", keys.join(", "))));
            }
        }
        Ok(())
    }

    pub(super) fn count(
        &self,
        item: &DeItem,
        key: &str,
        range: std::ops::RangeInclusive<usize>,
    ) -> Result<usize, Diagnostic> {
        let value = match item.get_ref() {
            DeValue::Integer(i) => i.as_str().parse::<usize>().ok(),
            _ => None,
        };
        value.filter(|v| range.contains(v)).ok_or_else(|| {
            self.err(
                format!(
                    "`{key}` must be a whole number from {} to {}",
                    range.start(),
                    range.end()
                ),
                item.span(),
                key,
            )
            .help("write a whole number without quotes")
        })
    }

    /// A list of exact numbers of length n.
    pub(super) fn vector(
        &self,
        item: &DeItem,
        key: &str,
        n: usize,
        symbols: &mut Symbols,
    ) -> Result<Vec<Q>, Diagnostic> {
        let DeValue::Array(items) = item.get_ref() else {
            return Err(self
                .err(
                    format!("`{key}` must be a list of numbers"),
                    item.span(),
                    key,
                )
                .help(format!(
                    "write {n} numbers, e.g. [{}]",
                    vec!["1"; n].join(", ")
                )));
        };
        if items.len() != n {
            return Err(self
                .err(
                    format!(
                        "`{key}` has {} entries but there are {n} coordinates",
                        items.len()
                    ),
                    item.span(),
                    key,
                )
                .help(format!(
                    "give one entry per coordinate, e.g. [{}]",
                    vec!["1"; n].join(", ")
                )));
        }
        let mut out = Vec::with_capacity(n);
        for (i, x) in items.iter().enumerate() {
            let e = self.expression(x, &format!("{key}[{i}]"), Context::Matrix, symbols)?;
            let Some(q) = e.value.as_constant() else {
                return Err(self
                    .err(format!("`{key}[{i}]` must be a number"), x.span(), key)
                    .help("trial vectors are numbers, e.g. [1, 2, 3]"));
            };
            out.push(q);
        }
        if out.iter().all(|q| q.is_zero()) {
            return Err(self
                .err(format!("`{key}` is all zeros"), item.span(), key)
                .help("a trial vector needs a non-zero component; all ones is the usual start"));
        }
        Ok(out)
    }
}

fn resolve_symbol(
    name: &str,
    primes: u32,
    span: Range<usize>,
    ctx: Context,
    symbols: &mut Symbols,
) -> Result<Var, ExprError> {
    let is_coordinate = symbols.coordinates.iter().any(|c| c == name);
    if is_coordinate {
        let allowed = match ctx {
            Context::Kinetic => primes <= 1,
            Context::Dissipation => primes <= 1,
            Context::Potential | Context::ElementEnd => primes == 0,
            _ => false,
        };
        if !allowed {
            let (message, help) = match (ctx, primes) {
                (Context::ElementEnd, _) => (
                    format!("an element's end contains the velocity {name}{}", "'".repeat(primes as usize)),
                    "an end is a displacement: a coordinate or a linear expression such as y - l1*theta, without primes".to_string(),
                ),
                (Context::Potential, _) => (
                    format!("the potential energy contains the velocity {name}{}", "'".repeat(primes as usize)),
                    "the potential energy depends on positions only; velocity terms belong in the kinetic energy or the dissipation function".to_string(),
                ),
                (Context::Kinetic | Context::Dissipation, _) => (
                    format!("{} contains an acceleration {name}{}", ctx.what(), "'".repeat(primes as usize)),
                    "energies depend on coordinates and velocities (x and x') only".to_string(),
                ),
                _ => (
                    format!("{} cannot depend on the coordinate `{name}`", ctx.what()),
                    match ctx {
                        Context::Force => "generalised forces here are applied loads; put spring-like terms in the potential energy and damping in the dissipation function".into(),
                        _ => format!("write {} in terms of parameters only", ctx.what()),
                    },
                ),
            };
            return Err(ExprError::new(span, message).with_help(help));
        }
        let full = format!("{name}{}", "'".repeat(primes as usize));
        return Ok(Var::symbol(&full));
    }
    let moving_rate = primes == 1
        && matches!(
            ctx,
            Context::Kinetic | Context::Dissipation | Context::Force
        );
    if moving_rate && symbols.moving.iter().any(|m| m == name) {
        return Ok(Var::symbol(&format!("{name}'")));
    }
    if primes > 0 {
        let help = if symbols.declared.iter().any(|d| d == name) && primes == 1 {
            format!("a base motion's velocity {name}' may appear in the kinetic energy, the dissipation function and [forces] when `{name}` is listed under [response] inputs; the coordinates are {}", symbols.coordinates.join(", "))
        } else {
            format!("the coordinates are {}", symbols.coordinates.join(", "))
        };
        return Err(ExprError::new(
            span,
            format!("`{name}` is not a coordinate, so it has no time derivative"),
        )
        .with_help(help));
    }
    if name == "pi" {
        return Ok(Var::symbol("pi"));
    }
    if name == "j" {
        return Err(ExprError::new(span, "`j` is the imaginary unit")
            .with_help("j is reserved for the closed forms of the forced response; name the quantity otherwise"));
    }
    if name == "t" {
        if matches!(ctx, Context::Force) {
            return Ok(Var::symbol("t"));
        }
        return Err(
            ExprError::new(span, format!("{} cannot depend on the time t", ctx.what()))
                .with_help("time enters through generalised forces in [forces]"),
        );
    }
    if symbols.names.contains(name) {
        return Ok(Var::symbol(name));
    }
    let known = symbols
        .declared
        .iter()
        .chain(symbols.coordinates.iter())
        .map(String::as_str);
    let lenient = matches!(ctx, Context::Parameter | Context::Force);
    if lenient {
        if let Some(m) = likely_misspelling(name, known) {
            return Err(
                ExprError::new(span, format!("unknown symbol `{name}`")).with_help(format!(
                    "did you mean `{m}`? Otherwise declare `{name}` under [parameters]"
                )),
            );
        }
        symbols.implicit.push(name.to_string());
        symbols.names.insert(name.to_string());
        return Ok(Var::symbol(name));
    }
    let suggestion = closest(name, known)
        .map(|m| format!("did you mean `{m}`? "))
        .unwrap_or_default();
    Err(ExprError::new(span, format!("unknown symbol `{name}` in {}", ctx.what())).with_help(format!(
        "{suggestion}declare it under [parameters] (`{name} = {{}}` keeps it symbolic), or list it in coordinates"
    )))
}
