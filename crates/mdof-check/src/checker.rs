//! What every part's check needs: the analysis, the answer file, the solutions to compare
//! with (the problem's, and the student's own for work carried forward), the contributions
//! of each entry of M, C and K; reading a student's expression (with a hint that shows the
//! text to type when it does not parse); and the verification of an eigenvalue or a mode
//! against the system itself — det(K - lambda M) vanishes at it, (K - lambda M) u = 0 —
//! never against one printed form.

use super::answers::{AnswerFile, Item};
use super::compare::{has_decimals, is_number, Scale};
use super::diagnoses::Share;
use super::solution::{ModeRef, Solution};
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::canon::canonical;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::parse::{self, ExprError};
use mdof_algebra::{RatFunc, Var};
use mdof_analysis::Lumped;
use mdof_model::mechanics::contributions::{Contributions, Element, Ends, Energy, Term};
use std::collections::HashMap;

/// An entry that does not parse: the message with its line and column.
#[derive(Clone, Debug)]
pub(crate) struct Invalid {
    /// What is wrong.
    pub(crate) message: String,
    /// The line in the answer file, 1-based.
    pub(crate) line: usize,
    /// The column, 1-based.
    pub(crate) col: usize,
    /// What to write instead, if there is a hint.
    pub(crate) help: Option<String>,
}

impl Invalid {
    /// `line 2, column 5: unknown symbol `Q` (did you mean `M`?)`.
    pub(crate) fn text(&self) -> String {
        let help = self
            .help
            .as_ref()
            .map(|h| format!(" ({h})"))
            .unwrap_or_default();
        format!(
            "line {}, column {}: {}{help}",
            self.line, self.col, self.message
        )
    }
}

/// What an expression of an answer may contain.
#[derive(Copy, Clone, PartialEq, Eq)]
pub(crate) enum Symbols {
    /// Parameters and numbers: matrix entries, frequencies, mode shapes.
    Values,
    /// Also lambda or omega: the frequency equation.
    Polynomial,
    /// Also omega and j, the imaginary unit: receptances and amplitudes.
    Complex,
    /// Also t: a response in time.
    Time,
    /// Also coordinates and their derivatives, and t: equations of motion, Lagrange's steps.
    Motion,
}

/// Everything a part's check needs.
pub(crate) struct Checker<'a> {
    pub(crate) analysis: &'a Lumped,
    pub(crate) file: &'a AnswerFile,
    pub(crate) scale: Scale,
    pub(crate) reference: Solution,
    /// The student's own matrices' solution, when an M, C or K is wrong.
    pub(crate) own: Option<Solution>,
    /// Which of the student's matrices are wrong, as the feedback names them.
    pub(crate) own_label: String,
    pub(crate) lambda: Var,
    pub(crate) omega: Var,
    /// The terms of the energies and what each entry of M, C and K is made of.
    pub(crate) contributions: Option<Contributions>,
}

/// An acceleration and a velocity, for hints.
const MOTION_HINT: &str =
    "a velocity is written `x1'` and an acceleration `x1''`, e.g. `m*x1'' + c*x1' + k*x1 = f1`";

impl Checker<'_> {
    /// Whether every parameter of the problem has a value: expected values are then shown
    /// in numbers (a mode `(1, -0.781, 1)`, not its closed form).
    pub(crate) fn valued(&self) -> bool {
        self.analysis
            .problem
            .parameters
            .iter()
            .all(|p| self.scale.numeric.contains_key(&p.var))
    }

    /// The SI unit of a value in the parameters (`kg`, `N/m`), from their dimensions.
    pub(crate) fn unit_of(&self, e: &RatFunc) -> Option<String> {
        use mdof_algebra::poly::Q;
        let e = self.scale.expand(e);
        let mut d = [Q::int(0), Q::int(0), Q::int(0), Q::int(0)];
        let mut add = |m: &mdof_algebra::poly::Monomial, sign: i64| -> Option<()> {
            for (v, power) in m.pairs() {
                let p = self
                    .analysis
                    .problem
                    .parameters
                    .iter()
                    .find(|p| p.var == *v)?;
                let dim = p.dimension.as_ref()?;
                for (k, x) in d.iter_mut().enumerate() {
                    *x = x.clone() + dim.0[k].clone() * Q::int(sign * i64::from(*power));
                }
            }
            Some(())
        };
        add(&e.num().terms().first()?.0, 1)?;
        add(&e.den().terms().first()?.0, -1)?;
        let dim = mdof_input::dimensions::Dimension(d);
        (!dim.is_dimensionless()).then(|| dim.si())
    }

    pub(crate) fn coordinates(&self) -> Vec<String> {
        self.analysis
            .problem
            .coordinates
            .iter()
            .map(|c| c.name.clone())
            .collect()
    }

    /// The reading of an entry that does not parse, at its place in the file; a product
    /// written without `*` (`2M`) is named as such, with the text to type.
    fn invalid(&self, item: &Item, text: &str, offset: usize, e: ExprError) -> Invalid {
        let (span, message, help) = match implicit_product(text) {
            Some((at, fix))
                if e.message.contains("never closed")
                    || e.message.contains("expected")
                    || e.message.contains("multiplication")
                    || e.help.as_deref().is_some_and(|h| h.contains('*')) =>
            {
                (
                    at.clone(),
                    format!("`{}` is a product written without `*`", &text[at]),
                    Some(format!("write `{fix}`")),
                )
            }
            _ => (e.span.clone(), e.message, e.help),
        };
        let shifted = span.start + offset..span.end + offset;
        let (line, col) = self.file.line_col(item.inner(&shifted).start);
        Invalid {
            message,
            line,
            col,
            help,
        }
    }

    /// An expression of an answer, every symbol resolved, or why it is invalid.
    pub(crate) fn parse_text(
        &self,
        item: &Item,
        text: &str,
        offset: usize,
        symbols: Symbols,
    ) -> Result<RatFunc, Invalid> {
        let tree = parse::parse(text).map_err(|e| self.invalid(item, text, offset, e))?;
        let mut resolve = |name: &str, primes: u32, span: std::ops::Range<usize>| {
            self.resolve(name, primes, span, symbols)
        };
        let f = canonical(&tree, &mut resolve).map_err(|e| {
            let (line, col) = self.file.line_col(
                item.inner(&(e.span.start + offset..e.span.end + offset))
                    .start,
            );
            Invalid {
                message: e.message,
                line,
                col,
                help: e.help,
            }
        })?;
        Ok(if symbols == Symbols::Values {
            self.at_values(text, f)
        } else {
            f
        })
    }

    /// A value written with decimals in parameters that all have values
    /// (`0.6622*sqrt(k/m)`, `3.217*m`) is a number: taken at the values, so that it is
    /// judged to the tolerance as a plain number is, not exactly.
    fn at_values(&self, text: &str, f: RatFunc) -> RatFunc {
        if is_number(&f) || !has_decimals(text) {
            return f;
        }
        match try_substitute(&f, &self.analysis.values.exact) {
            Some(v) if is_number(&v) && self.scale.value(&v).is_some() => v,
            _ => f,
        }
    }

    /// A name of an answer: a parameter, a coordinate and its rates where the answer may
    /// hold them, `t`, `lambda`, `omega`, `j`, `pi`; else an error with the names known.
    fn resolve(
        &self,
        name: &str,
        primes: u32,
        span: std::ops::Range<usize>,
        symbols: Symbols,
    ) -> Result<Var, ExprError> {
        let problem = &self.analysis.problem;
        let coords = self.coordinates();
        let params: Vec<&str> = problem.parameters.iter().map(|p| p.name.as_str()).collect();
        let primed = |n: &str| Var::symbol(&format!("{n}{}", "'".repeat(primes as usize)));
        if coords.iter().any(|c| c == name) {
            if symbols != Symbols::Motion {
                return Err(ExprError::new(
                    span,
                    format!("this answer cannot contain the coordinate `{name}`"),
                )
                .with_help("write it in the problem's parameters only"));
            }
            if primes > 2 {
                return Err(
                    ExprError::new(span, format!("`{name}` has more than two primes"))
                        .with_help(MOTION_HINT),
                );
            }
            return Ok(primed(name));
        }
        // a parameter's rates: a base motion h(t) and its velocity h' in the forcing
        if primes > 0 && symbols == Symbols::Motion && params.contains(&name) && primes <= 2 {
            return Ok(primed(name));
        }
        if primes > 0 {
            return Err(ExprError::new(
                span,
                format!("`{name}` is not a coordinate, so it has no time derivative"),
            )
            .with_help(format!("the coordinates are {}", coords.join(", "))));
        }
        let extra: &[&str] = match symbols {
            Symbols::Values => &[],
            Symbols::Polynomial => &["lambda", "omega"],
            Symbols::Complex => &["omega", "j"],
            Symbols::Time | Symbols::Motion => &["t"],
        };
        if name == "pi" || extra.contains(&name) || params.contains(&name) {
            return Ok(Var::symbol(name));
        }
        let mut known: Vec<&str> = params.clone();
        if symbols == Symbols::Motion {
            known.extend(coords.iter().map(String::as_str));
        }
        known.extend(extra);
        let mut help = match super::answers::suggestion(name, &known) {
            Some(s) => format!("did you mean `{s}`? The symbols are {}", known.join(", ")),
            None => format!("the symbols are {}", known.join(", ")),
        };
        if symbols == Symbols::Motion && looks_like_a_rate(name, &coords) {
            help = format!("{MOTION_HINT}; {help}");
        }
        Err(ExprError::new(span, format!("unknown symbol `{name}`")).with_help(help))
    }

    pub(crate) fn parse(&self, item: &Item, symbols: Symbols) -> Result<RatFunc, Invalid> {
        self.parse_text(item, &item.text, 0, symbols)
    }

    /// An equation `lhs = rhs` (or an expression meaning `= 0`) as lhs - rhs.
    pub(crate) fn equation(&self, item: &Item, symbols: Symbols) -> Result<RatFunc, Invalid> {
        let text = &item.text;
        match text.find('=') {
            None => self.parse(item, symbols),
            Some(i) => {
                let (lhs, rhs) = (&text[..i], &text[i + 1..]);
                if let Some(k) = rhs.find('=') {
                    let at = i + 1 + k;
                    let (line, col) = self.file.line_col(item.inner(&(at..at + 1)).start);
                    return Err(Invalid {
                        message: "an equation has one `=`".into(),
                        line,
                        col,
                        help: None,
                    });
                }
                let l = self.parse_text(item, lhs, 0, symbols)?;
                let r = self.parse_text(item, rhs, i + 1, symbols)?;
                Ok(l.sub(&r))
            }
        }
    }

    /// The term `t` of the energies in words: the element it is, else the term as written.
    pub(crate) fn about(&self, t: &Term) -> String {
        about(t)
    }

    /// The contributions to entry (i, j) of M, C or K, in words.
    pub(crate) fn shares(&self, energy: Energy, i: usize, j: usize) -> Vec<Share> {
        let Some(c) = &self.contributions else {
            return Vec::new();
        };
        let table = match energy {
            Energy::Kinetic => &c.mass,
            Energy::Dissipation => &c.damping,
            Energy::Potential => &c.stiffness,
        };
        table[i][j]
            .iter()
            .map(|x| {
                let term = &c.terms[x.term];
                Share {
                    about: about(term),
                    value: self.scale.expand(&x.value),
                    half: term.text.contains("1/2"),
                }
            })
            .collect()
    }

    /// The contributions to the other entries of the same matrix with their share there,
    /// each element once: what a student may add where it does not act.
    pub(crate) fn others(&self, energy: Energy, i: usize, j: usize) -> Vec<Share> {
        let Some(c) = &self.contributions else {
            return Vec::new();
        };
        let table = match energy {
            Energy::Kinetic => &c.mass,
            Energy::Dissipation => &c.damping,
            Energy::Potential => &c.stiffness,
        };
        let here: Vec<usize> = table[i][j].iter().map(|x| x.term).collect();
        let mut out: Vec<Share> = Vec::new();
        for (a, row) in table.iter().enumerate() {
            for (b, cell) in row.iter().enumerate() {
                for x in cell {
                    let term = &c.terms[x.term];
                    if here.contains(&x.term) || out.iter().any(|s| s.about == about(term)) {
                        continue;
                    }
                    // its share on the diagonal, as a student adds it (its magnitude)
                    let value = if a == b { x.value.clone() } else { continue };
                    out.push(Share {
                        about: about(term),
                        value: self.scale.expand(&value),
                        half: term.text.contains("1/2"),
                    });
                }
            }
        }
        out
    }

    /// The system modes whose eigenvalue `v` is: exactly (a root of det(K - lambda M) in
    /// the parameters, or at the values), or in numbers within the tolerance.
    /// For a frequency (`omega`), the tolerance applies to omega = sqrt(lambda) as the
    /// student wrote it, not to its square.
    pub(crate) fn eigen_fit_as(&self, s: &Solution, v: &RatFunc, omega: bool) -> Vec<usize> {
        let sc = &self.scale;
        let size = s.lambda_size();
        let v_expanded = sc.expand(v);
        let exact: Vec<usize> = (0..s.modes.len())
            .filter(|&r| {
                let m = &s.modes[r];
                [&m.lambda, &m.lambda_value]
                    .into_iter()
                    .flatten()
                    .any(|l| sc.expand(l) == v_expanded)
            })
            .collect();
        if !exact.is_empty() {
            return exact;
        }
        if is_number(v) {
            let Some(g) = sc.value(v) else {
                return Vec::new();
            };
            let by_number: Vec<usize> = (0..s.modes.len())
                .filter(|&r| {
                    s.modes[r].lambda_number.is_some_and(|l| {
                        if omega {
                            sc.close(g.max(0.0).sqrt(), l.max(0.0).sqrt(), size.sqrt())
                        } else {
                            sc.close(g, l, size)
                        }
                    })
                })
                .collect();
            if !by_number.is_empty() {
                return by_number;
            }
        }
        // a root of the frequency equation without its closed form
        let root = |p: &RatFunc, v: &RatFunc| {
            let at: HashMap<Var, RatFunc> = [(self.lambda, v.clone())].into_iter().collect();
            try_substitute(&sc.expand(p), &at).is_some_and(|x| x.is_zero())
        };
        let is_root = match (&s.characteristic, &s.valued_characteristic) {
            (Some(p), _) if root(p, &v_expanded) => true,
            (_, Some(p)) if is_number(v) => root(p, v),
            _ => false,
        };
        if !is_root {
            return Vec::new();
        }
        nearest_modes(s, sc.at_point(v))
    }

    /// The system modes whose eigenspace `u` lies in: (K - lambda M) u = 0 exactly with
    /// lambda its Rayleigh quotient (in the parameters, or at the values for numbers), or in
    /// numbers parallel to the mode (any vector of a repeated eigenvalue's eigenspace).
    pub(crate) fn shape_fit(&self, s: &Solution, u: &[RatFunc]) -> Vec<usize> {
        let sc = &self.scale;
        let u: Vec<RatFunc> = u.iter().map(|x| sc.expand(x)).collect();
        if u.len() != s.size() || u.iter().all(RatFunc::is_zero) {
            return Vec::new();
        }
        let numbers = u.iter().all(is_number);
        // a long closed form (a root of a cubic in ten parameters) is verified at the
        // values, or at a point, never by expanding the pencil (its cost has no bound)
        let long = u
            .iter()
            .map(|x| super::compare::text(x).len())
            .sum::<usize>()
            > LONG_FORM;
        if long {
            let g: Option<Vec<f64>> = u
                .iter()
                .map(|x| sc.value(x).or_else(|| sc.at_point(x)))
                .collect();
            let Some(g) = g else { return Vec::new() };
            return (0..s.modes.len())
                .filter(|&r| {
                    let m = &s.modes[r];
                    m.shape_number
                        .as_ref()
                        .or(m.shape_point.as_ref())
                        .is_some_and(|e| parallel(sc, &g, e))
                })
                .collect();
        }
        let exact = |mass: &Matrix, stiffness: &Matrix| -> Option<RatFunc> {
            let (mass, stiffness) = (mass.map(|x| sc.expand(x)), stiffness.map(|x| sc.expand(x)));
            let lambda = stiffness.inner(&u, &u).div(&mass.inner(&u, &u))?;
            let pencil = stiffness.sub(&mass.scale(&lambda));
            pencil
                .mul_vec(&u)
                .iter()
                .all(RatFunc::is_zero)
                .then_some(lambda)
        };
        let lambda = exact(&s.mass, &s.stiffness).or_else(|| {
            if !numbers {
                return None;
            }
            exact(&s.at_values(&s.mass)?, &s.at_values(&s.stiffness)?)
        });
        if let Some(l) = lambda {
            let found = nearest_modes(s, sc.at_point(&l));
            if !found.is_empty() {
                return found;
            }
        }
        if !numbers {
            return Vec::new();
        }
        let Some(g) = u.iter().map(|x| sc.value(x)).collect::<Option<Vec<f64>>>() else {
            return Vec::new();
        };
        (0..s.modes.len())
            .filter(|&r| {
                let m = &s.modes[r];
                m.shape_number.as_ref().is_some_and(|e| parallel(sc, &g, e))
            })
            .collect()
    }

    /// The distance (0 to 1) between a vector and a mode's shape: 1 - |cos| of the angle,
    /// in numbers at the values, else at the point.
    pub(crate) fn shape_distance(&self, m: &ModeRef, u: &[RatFunc]) -> f64 {
        let g: Option<Vec<f64>> = u.iter().map(|x| self.scale.at_point(x)).collect();
        let e = m.shape_number.as_ref().or(m.shape_point.as_ref());
        match (g, e) {
            (Some(g), Some(e)) if g.len() == e.len() => 1.0 - cosine(&g, e).abs(),
            _ => 1.0,
        }
    }
}

/// The length (in characters) of a mode's components above which it is verified in numbers.
const LONG_FORM: usize = 400;

/// The modes whose eigenvalue at the point is `x` (all of a repeated one).
fn nearest_modes(s: &Solution, x: Option<f64>) -> Vec<usize> {
    let Some(x) = x else {
        return Vec::new();
    };
    let size = s.lambda_size().max(x.abs()).max(f64::MIN_POSITIVE);
    let near: Vec<(usize, f64)> = s
        .modes
        .iter()
        .enumerate()
        .filter_map(|(r, m)| m.point.map(|p| (r, (p - x).abs() / size)))
        .collect();
    let best = near.iter().map(|(_, d)| *d).fold(f64::INFINITY, f64::min);
    if best > 1e-6 {
        return Vec::new();
    }
    near.into_iter()
        .filter(|(_, d)| *d <= best + 1e-9)
        .map(|(r, _)| r)
        .collect()
}

/// cos of the angle between two vectors.
pub(crate) fn cosine(a: &[f64], b: &[f64]) -> f64 {
    let dot: f64 = a.iter().zip(b).map(|(x, y)| x * y).sum();
    let na: f64 = a.iter().map(|x| x * x).sum::<f64>().sqrt();
    let nb: f64 = b.iter().map(|x| x * x).sum::<f64>().sqrt();
    dot / (na * nb).max(f64::MIN_POSITIVE)
}

/// Whether g is a multiple of e, component by component within the tolerance.
fn parallel(sc: &Scale, g: &[f64], e: &[f64]) -> bool {
    let ee: f64 = e.iter().map(|x| x * x).sum();
    if ee == 0.0 || g.len() != e.len() {
        return false;
    }
    let k = g.iter().zip(e).map(|(a, b)| a * b).sum::<f64>() / ee;
    let size = g.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    k != 0.0 && g.iter().zip(e).all(|(a, b)| sc.close(*a, k * b, size))
}

/// A term of the energies in words: `the spring k between x1 and x2`, `the mass 2*M at x1`,
/// `the gravity term -m*g*L*cos(theta1) of U`, `the term ... of T`.
pub(crate) fn about(t: &Term) -> String {
    let ends = |e: &Ends| match e {
        Ends::Between(a, b) => format!(" between {a} and {b}"),
        Ends::Stretched(c) => format!(" (stretched by {c})"),
    };
    let named = |kind: &str, value: &str, name: &Option<String>| match name {
        Some(n) => format!("the {kind} `{n}` ({value})"),
        None => format!("the {kind} {value}"),
    };
    match &t.element {
        Some(Element::Spring {
            value,
            name,
            ends: e,
        }) => {
            format!("{}{}", named("spring", value, name), ends(e))
        }
        Some(Element::Damper {
            value,
            name,
            ends: e,
        }) => {
            format!("{}{}", named("damper", value, name), ends(e))
        }
        Some(Element::Inertia {
            value,
            name,
            at,
            rotation,
        }) => {
            let kind = if *rotation { "inertia" } else { "mass" };
            format!(
                "{} moving with {}",
                named(kind, value, name),
                at.trim_end_matches('\'')
            )
        }
        Some(Element::Gravity) => format!("the gravity term `{}` of U", t.text),
        None => format!("the term `{}` of {}", t.text, t.energy.letter()),
    }
}

/// A product written without `*` (`2M`, `2 x`, `k(x1`): where, and the text to type.
pub(crate) fn implicit_product(text: &str) -> Option<(std::ops::Range<usize>, String)> {
    let b = text.as_bytes();
    for i in 1..b.len() {
        let (p, c) = (b[i - 1], b[i]);
        // a digit then a letter, not an exponent (7e7, 1.5e-3)
        let exponent = (c == b'e' || c == b'E')
            && b.get(i + 1)
                .is_some_and(|n| n.is_ascii_digit() || *n == b'-' || *n == b'+');
        let in_name = {
            let mut k = i - 1;
            while k > 0 && b[k].is_ascii_digit() {
                k -= 1;
            }
            b[k].is_ascii_alphabetic() || b[k] == b'_'
        };
        if p.is_ascii_digit() && c.is_ascii_alphabetic() && !exponent && !in_name {
            let start = (0..i)
                .rev()
                .take_while(|&k| b[k].is_ascii_digit() || b[k] == b'.')
                .last()
                .unwrap_or(i - 1);
            let end = (i..b.len())
                .take_while(|&k| b[k].is_ascii_alphanumeric() || b[k] == b'_')
                .last()
                .map_or(i + 1, |k| k + 1);
            return Some((start..end, format!("{}*{}", &text[start..i], &text[i..end])));
        }
    }
    None
}

/// A name that looks like a rate written another way (`x1dot`, `ddx1`, `x1_dd`).
fn looks_like_a_rate(name: &str, coords: &[String]) -> bool {
    coords
        .iter()
        .any(|c| name != c && name.contains(c.as_str()))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_product_without_a_star_is_found() {
        assert_eq!(
            implicit_product("sqrt(k/2M)").map(|x| x.1),
            Some("2*M".into())
        );
        assert_eq!(implicit_product("2x + 1").map(|x| x.1), Some("2*x".into()));
        assert_eq!(implicit_product("7e7*x"), None);
        assert_eq!(implicit_product("k1 + k2"), None);
        assert_eq!(implicit_product("0.5m"), Some((0..4, "0.5*m".into())));
    }
}
