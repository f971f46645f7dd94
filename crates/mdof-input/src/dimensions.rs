//! Dimensional analysis of a problem file. Every quantity has a dimension: exponents of
//! kilogram, metre and second (angles are recorded, but count as pure numbers, rad = 1).
//! A parameter with a unit has its unit's dimension, one defined by an expression its
//! expression's; symbolic parameters, bare numbers and the coordinates are unknowns. The
//! energies, forces, matrices and beam data give linear equations in the unknowns'
//! exponents (T and U are energies, D a power, Q_i an energy per unit of q_i, every term of
//! a sum alike, the argument of sin, cos, tan and exp a pure number), solved exactly over the
//! rationals. A system without a solution is an error naming the parameter or the energy at
//! fault; a bare number that the equations make a dimensioned quantity is a warning, as
//! numbers without units are SI. Numbers inside an expression are dimensionless coefficients.
//! A problem in which no parameter has a unit is not checked.

use super::diagnostic::{printable, Diagnostic, Source};
use super::schema::*;
use super::units::{self, Dims};
use mdof_algebra::canon::canonical;
use mdof_algebra::parse::{Expr, ExprKind};
use mdof_algebra::poly::Q;
use mdof_algebra::print::text;
use mdof_algebra::{RatFunc, Var};
use std::collections::{BTreeMap, HashMap};
use std::fmt::Write as _;
use std::ops::Range;

/// A dimension: the exponents of kilogram, metre, second and radian. Rational, since a
/// square root halves them. Only the first three are checked.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Dimension(pub [Q; 4]);

/// Names of the dimensions met in vibration problems: (kg, m, s), the angle exponent when
/// it matters for the name, the name and the SI unit.
const NAMES: &[([i64; 3], Option<i64>, &str, &str)] = &[
    ([0, 0, 0], Some(1), "an angle", "rad"),
    ([0, 0, 0], None, "a pure number", "1"),
    ([1, 0, 0], None, "a mass", "kg"),
    ([0, 1, 0], None, "a length", "m"),
    ([0, 0, 1], None, "a time", "s"),
    ([1, 1, -2], None, "a force", "N"),
    ([1, 0, -2], None, "a stiffness", "N/m"),
    ([1, 0, -1], None, "a damping coefficient", "N s/m"),
    ([1, 2, -2], Some(-1), "a torsional stiffness", "N m/rad"),
    ([1, 2, -2], None, "a moment or torsional stiffness", "N m"),
    (
        [1, 2, -1],
        Some(-1),
        "a torsional damping coefficient",
        "N m s/rad",
    ),
    ([1, 2, -1], None, "a torsional damping coefficient", "N m s"),
    ([1, 2, 0], None, "a moment of inertia", "kg m^2"),
    ([1, -1, -2], None, "a pressure or modulus", "Pa"),
    ([0, 1, -2], None, "an acceleration", "m/s^2"),
    ([0, 1, -1], None, "a velocity", "m/s"),
    ([0, 0, -1], Some(1), "a speed of rotation", "rad/s"),
    ([0, 0, -1], None, "a frequency", "1/s"),
    ([0, 2, 0], None, "an area", "m^2"),
    ([0, 3, 0], None, "a volume", "m^3"),
    ([0, 4, 0], None, "a second moment of area", "m^4"),
    ([1, 3, -2], None, "a flexural rigidity", "N m^2"),
    ([1, -3, 0], None, "a density", "kg/m^3"),
    ([1, -1, 0], None, "a mass per length", "kg/m"),
    ([-1, 0, 2], None, "a flexibility", "m/N"),
    ([1, 2, -3], None, "a power", "W"),
];

/// A usual multiple of an SI unit, for the warning about a bare number.
const MULTIPLES: &[(&str, &str)] = &[
    ("m", "mm"),
    ("kg", "g"),
    ("N", "kN"),
    ("N/m", "kN/m"),
    ("N s/m", "kN s/m"),
    ("Pa", "GPa"),
    ("m^4", "mm^4"),
    ("m^2", "mm^2"),
    ("s", "ms"),
];

fn q(n: i64) -> Q {
    Q::int(n)
}

impl Dimension {
    /// The dimension of a unit, as exponents of kg, m, s and rad.
    pub(crate) fn of_unit(d: Dims) -> Dimension {
        Dimension(d.map(|x| q(i64::from(x))))
    }

    fn from3(d: &[Q; 3], angle: Q) -> Dimension {
        Dimension([d[0].clone(), d[1].clone(), d[2].clone(), angle])
    }

    /// Mass, length and time are all zero (an angle counts as a pure number).
    pub fn is_dimensionless(&self) -> bool {
        self.0[..3].iter().all(Q::is_zero)
    }

    /// The entry of the table; an entry without an angle exponent names any angle
    /// exponent (angles are pure numbers), but gives the unit only without one.
    fn entry(&self, for_unit: bool) -> Option<(&'static str, &'static str)> {
        NAMES
            .iter()
            .find(|(d, angle, _, _)| {
                d.iter().zip(&self.0).all(|(a, b)| q(*a) == *b)
                    && match angle {
                        Some(a) => q(*a) == self.0[3],
                        None => !for_unit || self.0[3].is_zero(),
                    }
            })
            .map(|(_, _, n, u)| (*n, *u))
    }

    /// "a mass", "a stiffness", or None for a dimension without a usual name.
    pub(crate) fn name(&self) -> Option<&'static str> {
        self.entry(false).map(|e| e.0)
    }

    /// The SI unit: `N/m`, `kg m^2`, `kg m^3/s^2`, `kg^(1/2) m`.
    pub fn si(&self) -> String {
        match self.entry(true) {
            Some((_, u)) => u.to_string(),
            None => self.base_units(),
        }
    }

    /// In base units only: `kg m^3/s^2`.
    fn base_units(&self) -> String {
        let names = ["kg", "m", "s", "rad"];
        let power = |n: &str, e: &Q| {
            if e.is_one() {
                n.to_string()
            } else if e.is_integer() {
                format!("{n}^{e}")
            } else {
                format!("{n}^({e})")
            }
        };
        let top: Vec<String> = names
            .iter()
            .zip(&self.0)
            .filter(|(_, e)| e.is_positive())
            .map(|(n, e)| power(n, e))
            .collect();
        let bottom: Vec<String> = names
            .iter()
            .zip(&self.0)
            .filter(|(_, e)| e.is_negative())
            .map(|(n, e)| power(n, &-e))
            .collect();
        let top = if top.is_empty() {
            "1".to_string()
        } else {
            top.join(" ")
        };
        match bottom.len() {
            0 => top,
            1 => format!("{top}/{}", bottom[0]),
            _ => format!("{top}/({})", bottom.join(" ")),
        }
    }

    /// "a mass (kg)", or "kg m^3/s^2" for a dimension without a name.
    pub(crate) fn describe(&self) -> String {
        match self.name() {
            Some(n) if n == "a pure number" => n.to_string(),
            Some(n) => format!("{n} ({})", self.si()),
            None => self.si(),
        }
    }

    /// As `describe`, for the terms of an energy: J is an energy there, W a power.
    fn describe_energy(&self) -> String {
        let e = energy();
        if self.0[..3] == e.known[..3] {
            return "an energy (J)".into();
        }
        if self.0[..3] == power().known[..3] {
            return "a power (W)".into();
        }
        self.base_units()
    }
}

/// What the user is told that is not an error: a bare number taken as SI.
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct Warning {
    /// What kind of warning it is.
    pub kind: WarningKind,
    /// The message, as printed after `warning: `.
    pub message: String,
    /// The problem-file key it concerns (`parameters.d`).
    pub(crate) key: String,
    /// Where in the file.
    pub(crate) span: Option<Range<usize>>,
}

/// The kinds of warning.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum WarningKind {
    /// A number without a unit is used as a dimensioned quantity, so it is read in SI.
    NoUnit,
}

impl Warning {
    /// `warning: ...` and the `  --> file:line:col` line, as printed on standard error.
    pub fn render(&self, source: &Source) -> String {
        let mut out = format!("warning: {}\n", printable(&self.message));
        if let Some(span) = &self.span {
            let (line, col) = source.line_col(span.start);
            let _ = writeln!(out, "  --> {}:{line}:{col}", printable(&source.path));
        }
        out
    }
}

/// The outcome of a successful check.
#[derive(Debug, Default)]
pub(crate) struct Checked {
    /// The warnings to print, in the order of the file.
    pub(crate) warnings: Vec<Warning>,
    /// Each parameter's dimension where it is known (in the order of `Problem::parameters`).
    pub(crate) dimensions: Vec<Option<Dimension>>,
}

// ---------------------------------------------------------------------------------------
// Linear forms in the unknown dimensions

/// A dimension as a linear form: a known part plus rational multiples of unknowns.
#[derive(Clone, Debug, PartialEq)]
struct Lin {
    known: [Q; 4],
    terms: BTreeMap<usize, Q>,
}

impl Lin {
    fn of(d: [i64; 4]) -> Lin {
        Lin {
            known: d.map(q),
            terms: BTreeMap::new(),
        }
    }
    fn one() -> Lin {
        Lin::of([0, 0, 0, 0])
    }
    fn unknown(u: usize) -> Lin {
        let mut l = Lin::one();
        l.terms.insert(u, Q::one());
        l
    }
    fn known(d: &Dimension) -> Lin {
        Lin {
            known: d.0.clone(),
            terms: BTreeMap::new(),
        }
    }
    fn add(&self, o: &Lin) -> Lin {
        let mut out = self.clone();
        for (a, b) in out.known.iter_mut().zip(&o.known) {
            *a += b;
        }
        for (u, c) in &o.terms {
            let e = out.terms.entry(*u).or_insert_with(Q::zero);
            *e += c;
            if e.is_zero() {
                out.terms.remove(u);
            }
        }
        out
    }
    fn scale(&self, k: &Q) -> Lin {
        if k.is_zero() {
            return Lin::one();
        }
        Lin {
            known: self.known.clone().map(|x| x * k),
            terms: self.terms.iter().map(|(u, c)| (*u, c * k)).collect(),
        }
    }
    fn sub(&self, o: &Lin) -> Lin {
        self.add(&o.scale(&q(-1)))
    }
}

fn energy() -> Lin {
    Lin::of([1, 2, -2, 0])
}
fn power() -> Lin {
    Lin::of([1, 2, -3, 0])
}
fn time() -> Lin {
    Lin::of([0, 0, 1, 0])
}

/// Linear equations in the unknowns, kept in reduced row echelon form; each row is
/// `unknown[pivot] + sum c_j unknown[j] = rhs`, one for kg, m and s alike.
#[derive(Clone, Default)]
struct Solver {
    rows: Vec<(usize, BTreeMap<usize, Q>, [Q; 3])>,
}

impl Solver {
    /// Add `lin = 0`; false (and nothing added) when it contradicts the equations so far.
    fn add(&mut self, lin: &Lin) -> bool {
        let mut coeffs = lin.terms.clone();
        let mut rhs = [-&lin.known[0], -&lin.known[1], -&lin.known[2]];
        for (pivot, row, r) in &self.rows {
            if let Some(c) = coeffs.get(pivot).cloned() {
                for (u, x) in row {
                    let e = coeffs.entry(*u).or_insert_with(Q::zero);
                    *e -= &(&c * x);
                }
                for (a, b) in rhs.iter_mut().zip(r) {
                    *a -= &(&c * b);
                }
            }
        }
        coeffs.retain(|_, c| !c.is_zero());
        let Some((&pivot, lead)) = coeffs.iter().next() else {
            return rhs.iter().all(Q::is_zero);
        };
        let inv = lead.recip();
        let coeffs: BTreeMap<usize, Q> = coeffs.iter().map(|(u, c)| (*u, c * &inv)).collect();
        let rhs = rhs.map(|x| x * &inv);
        for (_, row, r) in &mut self.rows {
            if let Some(c) = row.get(&pivot).cloned() {
                for (u, x) in &coeffs {
                    let e = row.entry(*u).or_insert_with(Q::zero);
                    *e -= &(&c * x);
                }
                row.retain(|_, x| !x.is_zero());
                for (a, b) in r.iter_mut().zip(&rhs) {
                    *a -= &(&c * b);
                }
            }
        }
        self.rows.push((pivot, coeffs, rhs));
        true
    }

    /// The dimension of an unknown, if the equations fix it.
    fn value(&self, u: usize) -> Option<[Q; 3]> {
        self.rows
            .iter()
            .find(|(p, row, _)| *p == u && row.len() == 1)
            .map(|(_, _, r)| r.clone())
    }

    /// The form with every fixed unknown replaced by its dimension.
    fn eval(&self, lin: &Lin) -> Lin {
        let mut out = Lin {
            known: lin.known.clone(),
            terms: BTreeMap::new(),
        };
        for (u, c) in &lin.terms {
            match self.value(*u) {
                Some(v) => {
                    for (a, b) in out.known.iter_mut().zip(&v) {
                        *a += &(c * b);
                    }
                }
                None => {
                    out.terms.insert(*u, c.clone());
                }
            }
        }
        out
    }
}

// ---------------------------------------------------------------------------------------
// The equations of a problem

#[derive(Clone, Debug)]
enum Unknown {
    Coordinate(String),
    Parameter(String),
    /// A whole value that is a bare number (a matrix entry, a force): SI, whatever it is.
    Value,
}

/// How a parameter's dimension is given.
#[derive(Clone, Debug)]
enum Kind {
    /// By a unit, in the value or (for a symbol or a bare number) in `unit = "..."`.
    Unit(Box<Dimension>),
    /// A number without a unit: SI, its dimension found from its use.
    Bare,
    /// No value and no unit: whatever its use requires.
    Symbolic,
    /// An expression of other parameters: its dimension is the expression's.
    Defined,
}

/// Whether an expression names a parameter or a coordinate (pi and the time t are not).
fn has_symbols(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Number(_) => false,
        ExprKind::Symbol(n, _) => n != "pi" && n != "t",
        ExprKind::Neg(a) | ExprKind::Call(_, a) => has_symbols(a),
        ExprKind::Add(a, b)
        | ExprKind::Sub(a, b)
        | ExprKind::Mul(a, b)
        | ExprKind::Div(a, b)
        | ExprKind::Pow(a, b) => has_symbols(a) || has_symbols(b),
    }
}

fn unit_of(text: &str) -> Option<units::Unit> {
    units::parse_unit(text.trim()).ok()
}

/// The unit of a value written as a number with a unit (`"2 kg"`).
fn quantity_unit(e: &Expression) -> Option<units::Unit> {
    let (_, at) = units::split_quantity(&e.text)?;
    unit_of(e.text[at..].trim_end())
}

fn kind(p: &Parameter) -> Kind {
    let unit = p.unit.as_deref().and_then(unit_of);
    match &p.value {
        None => match unit {
            Some(u) => Kind::Unit(Box::new(Dimension::of_unit(u.dims))),
            None => Kind::Symbolic,
        },
        Some(v) if quantity_unit(v).is_some() || !has_symbols(&v.tree) => match unit {
            Some(u) => Kind::Unit(Box::new(Dimension::of_unit(u.dims))),
            None => Kind::Bare,
        },
        Some(_) => Kind::Defined,
    }
}

/// What a constraint says, for its message.
#[derive(Clone, Debug)]
enum Check {
    /// Two terms of one sum have the same dimension.
    Sum { first: Side, other: Side },
    /// The argument of a function, or a base with a non-numeric power, is a pure number.
    Argument { func: String, arg: Side },
    /// A value has the dimension its role requires.
    Role {
        value: Side,
        target: Lin,
        role: Role,
    },
}

#[derive(Clone, Debug)]
enum Role {
    Energy(&'static str),
    Force(usize),
    Equilibrium(usize),
    Matrix(&'static str, usize, usize),
    Beam(&'static str),
    /// A value of an element: "a mass", "a stiffness".
    Element(&'static str),
    /// The two ends of a spring or damper move alike.
    ElementEnds,
    Gravity,
    Shift,
    UnitKey(String, String),
}

/// A term as typed, with its dimension and its range in the expression's text.
#[derive(Clone, Debug)]
struct Side {
    lin: Lin,
    span: Range<usize>,
    text: String,
    /// Numbers only (with pi and t): a term of a sum so made is in SI units, of the
    /// dimension of the sum.
    constant: bool,
}

impl Side {
    fn whole(lin: Lin, x: &Expression) -> Side {
        Side {
            lin,
            span: 0..x.text.len(),
            text: x.text.clone(),
            constant: false,
        }
    }
}

#[derive(Clone, Debug)]
struct Constraint {
    /// Must be zero in kg, m and s.
    lin: Lin,
    /// 0: inside parameter values; 1: inside expressions; 2: the role of a value.
    priority: u8,
    loc: Loc,
    /// "the potential energy", "entry (1, 2) of the mass matrix", "the value of `k`".
    what: String,
    check: Check,
}

struct Builder<'p> {
    problem: &'p Problem,
    unknowns: Vec<Unknown>,
    constraints: Vec<Constraint>,
    kinds: HashMap<&'p str, Kind>,
    /// Each parameter's dimension once worked out (None: it is zero, any dimension).
    params: HashMap<String, Option<Lin>>,
    /// The parameters whose unit is set aside (for finding the one at fault).
    freed: Vec<&'p str>,
    /// The unknown of each bare, symbolic or freed parameter.
    param_unknowns: HashMap<String, usize>,
    /// Building what fixes the coordinates: the kinetic energy, the mass matrix.
    trusted: bool,
}

/// The terms of a sum, through `+`, `-` and unary minus, in order (without recursion:
/// a long sum is a deep tree).
fn terms(e: &Expr) -> Vec<&Expr> {
    let mut out = Vec::new();
    let mut stack = vec![e];
    while let Some(e) = stack.pop() {
        match &e.kind {
            ExprKind::Add(a, b) | ExprKind::Sub(a, b) => {
                stack.push(b);
                stack.push(a);
            }
            ExprKind::Neg(a) => stack.push(a),
            _ => out.push(e),
        }
    }
    out
}

fn is_bare_number(e: &Expr) -> bool {
    match &e.kind {
        ExprKind::Number(_) => true,
        ExprKind::Neg(a) => matches!(a.kind, ExprKind::Number(_)),
        _ => false,
    }
}

fn constant(e: &Expr) -> Option<Q> {
    canonical(e, &mut |n, p, _| {
        Ok(Var::symbol(&format!("{n}{}", "'".repeat(p as usize))))
    })
    .ok()?
    .as_constant()
}

impl<'p> Builder<'p> {
    fn new(problem: &'p Problem, freed: Vec<&'p str>) -> Builder<'p> {
        let unknowns = problem
            .coordinates
            .iter()
            .map(|c| Unknown::Coordinate(c.name.clone()))
            .collect();
        let kinds = problem
            .parameters
            .iter()
            .map(|p| (p.name.as_str(), kind(p)))
            .collect();
        Builder {
            problem,
            unknowns,
            constraints: Vec::new(),
            kinds,
            params: HashMap::new(),
            freed,
            param_unknowns: HashMap::new(),
            trusted: false,
        }
    }

    fn fresh(&mut self, u: Unknown) -> usize {
        self.unknowns.push(u);
        self.unknowns.len() - 1
    }

    fn coordinate(&self, name: &str) -> Option<usize> {
        self.problem.coordinates.iter().position(|c| c.name == name)
    }

    /// `priority` 0: inside a parameter value; 1: inside an expression; 2: a value's role.
    /// The kinetic energy and the mass matrix, which fix the coordinates, come first.
    fn constrain(&mut self, lin: Lin, priority: u8, loc: &Loc, what: &str, check: Check) {
        let priority = match (priority, self.trusted) {
            (0, _) => 0,
            (_, true) => 1,
            (p, false) => p + 1,
        };
        self.constraints.push(Constraint {
            lin,
            priority,
            loc: loc.clone(),
            what: what.to_string(),
            check,
        });
    }

    /// A parameter's dimension (None: its value is zero, of any dimension).
    fn param(&mut self, name: &str) -> Option<Lin> {
        if let Some(l) = self.params.get(name) {
            return l.clone();
        }
        let p = self.problem.parameter(name);
        let kind = self.kinds.get(name).cloned().unwrap_or(Kind::Symbolic);
        let freed = self.freed.contains(&name);
        let lin = match (kind, p.and_then(|p| p.value.as_ref())) {
            (Kind::Unit(d), _) if !freed => Some(Lin::known(&d)),
            (Kind::Defined, Some(v)) => {
                // a value of other parameters; the guard against a circle is the reader's
                self.params.insert(name.to_string(), None);
                let what = format!("the value of `{name}`");
                let terms = self.terms_of(v, &what, 0);
                self.sum(terms, v, &what, 0).map(|s| s.lin)
            }
            _ => {
                let u = self.fresh(Unknown::Parameter(name.to_string()));
                self.param_unknowns.insert(name.to_string(), u);
                Some(Lin::unknown(u))
            }
        };
        self.params.insert(name.to_string(), lin.clone());
        lin
    }

    /// The dimension of a subexpression (None: it is zero). Sums inside are checked.
    fn walk(&mut self, e: &Expr, x: &Expression, what: &str, prio: u8) -> Option<Lin> {
        match &e.kind {
            ExprKind::Number(n) => (!n.is_zero()).then(Lin::one),
            ExprKind::Symbol(name, primes) => {
                if let Some(i) = self.coordinate(name) {
                    let rate = time().scale(&q(-i64::from(*primes)));
                    return Some(Lin::unknown(i).add(&rate));
                }
                match name.as_str() {
                    "pi" => Some(Lin::one()),
                    "t" => Some(time()),
                    // a base motion's velocity: its dimension per second
                    _ => self
                        .param(name)
                        .map(|l| l.add(&time().scale(&q(-i64::from(*primes))))),
                }
            }
            ExprKind::Neg(a) => self.walk(a, x, what, prio),
            ExprKind::Add(..) | ExprKind::Sub(..) => {
                let sides = terms(e)
                    .into_iter()
                    .filter_map(|t| self.side(t, x, what, prio))
                    .collect();
                self.sum(sides, x, what, prio).map(|s| s.lin)
            }
            ExprKind::Mul(a, b) => {
                let l = self.walk(a, x, what, prio);
                let r = self.walk(b, x, what, prio);
                Some(l?.add(&r?))
            }
            ExprKind::Div(a, b) => {
                let l = self.walk(a, x, what, prio);
                let r = self.walk(b, x, what, prio);
                Some(l?.sub(&r?))
            }
            ExprKind::Pow(a, b) => {
                let base = self.walk(a, x, what, prio);
                match constant(b) {
                    Some(k) => Some(base?.scale(&k)),
                    None => {
                        // not reached: the reader refuses exponents that are not numbers
                        for (part, s) in [(a, base), (b, self.walk(b, x, what, prio))] {
                            if let Some(lin) = s {
                                self.argument("a power", part, lin, x, what, prio);
                            }
                        }
                        Some(Lin::one())
                    }
                }
            }
            ExprKind::Call(f, a) => {
                let arg = self.walk(a, x, what, prio);
                if f == "sqrt" {
                    return Some(arg?.scale(&Q::new(1.into(), 2.into())));
                }
                let zero_at_zero = f == "sin" || f == "tan";
                match arg {
                    Some(lin) => {
                        self.argument(f, a, lin, x, what, prio);
                        Some(Lin::one())
                    }
                    None => (!zero_at_zero).then(Lin::one),
                }
            }
        }
    }

    /// The argument of a function is a pure number, unless it is numbers alone (with t):
    /// `sin(3*t)` is in SI units.
    fn argument(&mut self, func: &str, a: &Expr, lin: Lin, x: &Expression, what: &str, p: u8) {
        if !has_symbols(a) {
            return;
        }
        let arg = Side {
            lin: lin.clone(),
            span: a.span.clone(),
            text: x.text.get(a.span.clone()).unwrap_or_default().to_string(),
            constant: false,
        };
        let check = Check::Argument {
            func: func.to_string(),
            arg,
        };
        self.constrain(lin, p, &x.loc, what, check);
    }

    fn side(&mut self, t: &Expr, x: &Expression, what: &str, prio: u8) -> Option<Side> {
        let lin = self.walk(t, x, what, prio)?;
        Some(Side {
            lin,
            span: t.span.clone(),
            text: x
                .text
                .get(t.span.clone())
                .unwrap_or_default()
                .trim()
                .to_string(),
            constant: !has_symbols(t),
        })
    }

    /// Every term of a sum has the dimension of the first; that one stands for the sum.
    /// A term of numbers alone (`x - 0.1`) is SI, of the sum's dimension.
    fn sum(&mut self, sides: Vec<Side>, x: &Expression, what: &str, prio: u8) -> Option<Side> {
        if sides.iter().any(|s| !s.constant) {
            let sides = sides.into_iter().filter(|s| !s.constant).collect();
            return self.homogeneous(sides, x, what, prio);
        }
        self.homogeneous(sides, x, what, prio)
    }

    fn homogeneous(
        &mut self,
        sides: Vec<Side>,
        x: &Expression,
        what: &str,
        prio: u8,
    ) -> Option<Side> {
        let mut sides = sides.into_iter();
        let first = sides.next()?;
        for other in sides {
            let lin = other.lin.sub(&first.lin);
            let check = Check::Sum {
                first: first.clone(),
                other,
            };
            self.constrain(lin, prio, &x.loc, what, check);
        }
        Some(first)
    }

    /// The terms of a whole value: a number with a unit has the unit's dimension, a bare
    /// number any (it is SI), an expression its terms' (a zero term has any dimension).
    fn terms_of(&mut self, x: &Expression, what: &str, prio: u8) -> Vec<Side> {
        let whole = |lin: Lin| Side::whole(lin, x);
        if let Some(u) = quantity_unit(x) {
            return vec![whole(Lin::known(&Dimension::of_unit(u.dims)))];
        }
        if !has_symbols(&x.tree) {
            if x.value.is_zero() {
                return Vec::new();
            }
            let u = self.fresh(Unknown::Value);
            return vec![whole(Lin::unknown(u))];
        }
        terms(&x.tree)
            .into_iter()
            .filter_map(|t| self.side(t, x, what, prio))
            .collect()
    }

    /// A whole value has the dimension `target`.
    fn role(&mut self, x: &Expression, what: &str, target: Lin, role: Role) {
        let mut sides = self.terms_of(x, what, 1);
        if matches!(role, Role::Force(_)) {
            // a magnitude without a unit (`10*sin(w*t)`) is SI: a force or a moment
            sides.retain(|s| s.lin != Lin::one());
        }
        if let Some(first) = self.sum(sides, x, what, 1) {
            self.role_of(first, x, what, target, role);
        }
    }

    fn role_of(&mut self, value: Side, x: &Expression, what: &str, target: Lin, role: Role) {
        let lin = value.lin.sub(&target);
        let check = Check::Role {
            value,
            target,
            role,
        };
        self.constrain(lin, 2, &x.loc, what, check);
    }

    fn build(mut self) -> Builder<'p> {
        let problem = self.problem;
        let n = problem.coordinates.len();
        for p in &problem.parameters {
            self.param(&p.name);
            if let (Some(Kind::Defined), Some(v), Some(u)) = (
                self.kinds.get(p.name.as_str()).cloned(),
                &p.value,
                p.unit.as_deref(),
            ) {
                if let Some(unit) = unit_of(u) {
                    if let Some(lin) = self.params.get(&p.name).cloned().flatten() {
                        let value = Side::whole(lin, v);
                        let what = format!("the value of `{}`", p.name);
                        let target = Lin::known(&Dimension::of_unit(unit.dims));
                        let role = Role::UnitKey(p.name.clone(), u.to_string());
                        self.role_of(value, v, &what, target, role);
                    }
                }
            }
        }
        let coordinate = |i: usize| Lin::unknown(i);
        match &problem.system {
            System::Energies(e) => {
                let energies = [
                    (Some(&e.kinetic), "the kinetic energy", energy()),
                    (Some(&e.potential), "the potential energy", energy()),
                    (e.dissipation.as_ref(), "the dissipation function", power()),
                ];
                for (k, (x, what, target)) in energies.into_iter().enumerate() {
                    if let Some(x) = x {
                        self.trusted = k == 0;
                        self.role(x, what, target, Role::Energy(what));
                    }
                }
                self.trusted = false;
            }
            System::Matrices(m) => {
                let stiffness = match m.stiffness_kind {
                    StiffnessKind::Stiffness => ("the stiffness matrix", energy()),
                    StiffnessKind::Flexibility => {
                        ("the flexibility matrix", energy().scale(&q(-1)))
                    }
                };
                let mut list = vec![
                    (
                        &m.mass,
                        "the mass matrix",
                        energy().add(&time().scale(&q(2))),
                    ),
                    (&m.stiffness, stiffness.0, stiffness.1),
                ];
                if let Some(c) = &m.damping {
                    list.push((c, "the damping matrix", energy().add(&time())));
                }
                let flexibility = m.stiffness_kind == StiffnessKind::Flexibility;
                for (k, (mi, name, base)) in list.into_iter().enumerate() {
                    self.trusted = k == 0;
                    let factor = mi.factor.as_ref().map(|f| {
                        let what = format!("the factor of {name}");
                        let sides = self.terms_of(f, &what, 1);
                        (self.sum(sides, f, &what, 1).map(|s| s.lin), f)
                    });
                    for (i, row) in mi.cells.iter().enumerate() {
                        for (j, cell) in row.iter().enumerate() {
                            if i >= n || j >= n {
                                continue;
                            }
                            let coords = coordinate(i).add(&coordinate(j));
                            let target = if flexibility && k == 1 {
                                base.add(&coords)
                            } else {
                                base.sub(&coords)
                            };
                            let what = format!("entry ({}, {}) of {name}", i + 1, j + 1);
                            let role = Role::Matrix(name, i, j);
                            match &factor {
                                None => self.role(cell, &what, target, role),
                                Some((None, _)) => {}
                                Some((Some(f), _)) => {
                                    // the entries are coefficients of the factor
                                    let sides: Vec<Side> = terms(&cell.tree)
                                        .into_iter()
                                        .filter_map(|t| self.side(t, cell, &what, 1))
                                        .collect();
                                    if let Some(first) = self.sum(sides, cell, &what, 1) {
                                        let value = Side {
                                            lin: first.lin.add(f),
                                            ..first
                                        };
                                        self.role_of(value, cell, &what, target, role);
                                    }
                                }
                            }
                        }
                    }
                }
                self.trusted = false;
            }
            System::Elements(el) => self.elements(el),
            System::MatrixFiles(_) => {}
            System::Beam(b) => {
                let length = Lin::of([0, 1, 0, 0]);
                let mass = Lin::of([1, 0, 0, 0]);
                self.role(
                    &b.length,
                    "the beam's length",
                    length.clone(),
                    Role::Beam("a length"),
                );
                let ei = Lin::of([1, 3, -2, 0]);
                self.role(
                    &b.ei,
                    "the beam's EI",
                    ei,
                    Role::Beam("a flexural rigidity (N m^2)"),
                );
                for (i, pm) in b.masses.iter().enumerate() {
                    let what = format!("the position of point mass {}", i + 1);
                    self.role(&pm.at, &what, length.clone(), Role::Beam("a length"));
                    let what = format!("point mass {}", i + 1);
                    self.role(&pm.mass, &what, mass.clone(), Role::Beam("a mass"));
                }
                if let Some(d) = &b.distributed {
                    self.role(&d.mass, "the beam's mass", mass, Role::Beam("a mass"));
                }
            }
        }
        for (i, f) in problem.forces().iter().enumerate() {
            if let Some(f) = f {
                let what = format!("the generalised force on {}", problem.coordinates[i].name);
                let target = energy().sub(&coordinate(i));
                self.role(f, &what, target, Role::Force(i));
            }
        }
        for (i, x) in &problem.equilibrium {
            let what = format!(
                "the equilibrium position of {}",
                problem.coordinates[*i].name
            );
            self.role(x, &what, coordinate(*i), Role::Equilibrium(*i));
        }
        let static_trial = matches!(
            problem.methods.rayleigh.as_ref().map(|r| &r.trial),
            Some(Trial::Static)
        );
        if static_trial || problem.methods.whirling.is_some() {
            if let Some(v) = problem.parameter("g").and_then(|g| g.value.as_ref()) {
                if let Some(lin) = self.param("g") {
                    let value = Side::whole(lin, v);
                    let target = Lin::of([0, 1, -2, 0]);
                    self.role_of(value, v, "`g`", target, Role::Gravity);
                }
            }
        }
        if let Some(s) = problem
            .methods
            .iteration
            .as_ref()
            .and_then(|i| i.shift.as_ref())
        {
            let what = "the shift of matrix iteration";
            self.role(s, what, Lin::of([0, 0, -2, 0]), Role::Shift);
        }
        self
    }

    /// The dimension of a point (an element's end): its terms alike.
    fn point(&mut self, x: &Expression, what: &str) -> Option<Lin> {
        let sides = self.terms_of(x, what, 1);
        self.sum(sides, x, what, 1).map(|s| s.lin)
    }

    /// Elements: each mass m at q makes m q'^2 an energy, each spring's k times its
    /// elongation squared an energy, each damper's c times its rate squared a power, each
    /// force times its point's displacement an energy; a spring's ends move alike, and the
    /// inputs of a stiffness formula are what the formula says.
    fn elements(&mut self, el: &crate::elements::Elements) {
        use crate::elements::{ConnectorKind, End, Formula, InertiaKind};
        self.trusted = true;
        for (i, m) in el.masses.iter().enumerate() {
            let what = format!("mass {} (at `{}`)", i + 1, m.at.text);
            if let Some(d) = self.point(&m.at, &what) {
                let target = energy().add(&time().scale(&q(2))).sub(&d.scale(&q(2)));
                let role = match m.kind {
                    InertiaKind::Mass => Role::Element("a mass"),
                    InertiaKind::Inertia => Role::Element("a moment of inertia"),
                };
                self.role(&m.value, &what, target, role);
            }
        }
        self.trusted = false;
        let pa = Lin::of([1, -1, -2, 0]);
        let length = Lin::of([0, 1, 0, 0]);
        for (kind, list) in [
            (ConnectorKind::Spring, &el.springs),
            (ConnectorKind::Damper, &el.dampers),
        ] {
            for (i, c) in list.iter().enumerate() {
                let name = match kind {
                    ConnectorKind::Spring => format!("spring {}", i + 1),
                    ConnectorKind::Damper => format!("damper {}", i + 1),
                };
                let mut ends: Vec<(Side, Loc)> = Vec::new();
                for end in [&c.from, &c.to] {
                    match end {
                        End::Ground => {}
                        End::Base { name: b, loc, .. } => {
                            if let Some(lin) = self.param(b) {
                                let side = Side {
                                    lin,
                                    span: 0..b.len(),
                                    text: b.clone(),
                                    constant: false,
                                };
                                ends.push((side, loc.clone()));
                            }
                        }
                        End::Point(p) => {
                            let what = format!("an end of {name}");
                            if let Some(lin) = self.point(&p.expr, &what) {
                                ends.push((Side::whole(lin, &p.expr), p.expr.loc.clone()));
                            }
                        }
                    }
                }
                let Some((first, _)) = ends.first().cloned() else {
                    continue;
                };
                if let Some((other, loc)) = ends.get(1).cloned() {
                    let what = format!("the ends of {name}");
                    let check = Check::Role {
                        target: first.lin.clone(),
                        value: other.clone(),
                        role: Role::ElementEnds,
                    };
                    self.constrain(other.lin.sub(&first.lin), 2, &loc, &what, check);
                }
                let d = first.lin;
                let (target, role) = match kind {
                    ConnectorKind::Spring => {
                        (energy().sub(&d.scale(&q(2))), Role::Element("a stiffness"))
                    }
                    ConnectorKind::Damper => (
                        energy().add(&time()).sub(&d.scale(&q(2))),
                        Role::Element("a damping coefficient"),
                    ),
                };
                let vkey = match kind {
                    ConnectorKind::Spring => "stiffness",
                    ConnectorKind::Damper => "damping coefficient",
                };
                let what = format!("the {vkey} of {name}");
                if let Some(typed) = &c.typed {
                    self.role(typed, &what, target, role);
                } else if let Some(f) = &c.formula {
                    let inputs: Vec<(&Expression, Lin, &'static str)> = match f {
                        Formula::Axial { e, a, l } => vec![
                            (e, pa.clone(), "a modulus (Pa)"),
                            (a, length.scale(&q(2)), "an area (m^2)"),
                            (l, length.clone(), "a length"),
                        ],
                        Formula::Torsion { g, j, l } => vec![
                            (g, pa.clone(), "a modulus (Pa)"),
                            (j, length.scale(&q(4)), "a second moment of area (m^4)"),
                            (l, length.clone(), "a length"),
                        ],
                        Formula::Bending { ei, l, .. } => vec![
                            (ei, Lin::of([1, 3, -2, 0]), "a flexural rigidity (N m^2)"),
                            (l, length.clone(), "a length"),
                        ],
                    };
                    let (formula, names) = f.inputs();
                    for ((x, dim, role), (input, _)) in inputs.iter().zip(names) {
                        let what = format!("{input} of {name}'s {formula} formula");
                        self.role(x, &what, dim.clone(), Role::Element(role));
                    }
                    // the formula's result is a stiffness for the spring's ends
                    let result = match f {
                        Formula::Axial { .. } => pa.add(&length),
                        Formula::Torsion { .. } => pa.add(&length.scale(&q(3))),
                        Formula::Bending { .. } => Lin::of([1, 0, -2, 0]),
                    };
                    let (x, _, _) = inputs[0];
                    let value = Side {
                        lin: result,
                        span: 0..x.text.len(),
                        text: f.text(),
                        constant: false,
                    };
                    self.role_of(value, x, &what, target, role);
                }
            }
        }
        for (i, f) in el.forces.iter().enumerate() {
            let what = format!("force {} (at `{}`)", i + 1, f.at.expr.text);
            if let Some(d) = self.point(&f.at.expr, &what) {
                let mut sides = self.terms_of(&f.force, &what, 1);
                // a magnitude without a unit (`10*sin(w*t)`) is SI: a force or a moment
                sides.retain(|s| s.lin != Lin::one());
                if let Some(first) = self.sum(sides, &f.force, &what, 1) {
                    let target = energy().sub(&d);
                    self.role_of(
                        first,
                        &f.force,
                        &what,
                        target,
                        Role::Element("a force or a moment"),
                    );
                }
            }
        }
    }

    fn solve(&self) -> Result<Solver, usize> {
        let mut s = Solver::default();
        for (i, c) in self.constraints.iter().enumerate() {
            if !s.add(&c.lin) {
                return Err(i);
            }
        }
        Ok(s)
    }

    /// The name of an unknown, for a dimension written in terms of it.
    fn unknown_name(&self, u: usize) -> String {
        match &self.unknowns[u] {
            Unknown::Coordinate(n) | Unknown::Parameter(n) => format!("dim({n})"),
            Unknown::Value => "dim(a bare number)".into(),
        }
    }

    /// A dimension as far as the equations fix it: `a mass (kg)`, or in terms of unknowns.
    fn show(&self, s: &Solver, lin: &Lin, context: Shown) -> String {
        let lin = s.eval(lin);
        let known = Dimension(lin.known.clone());
        if lin.terms.is_empty() {
            return match context {
                Shown::Energy => known.describe_energy(),
                Shown::Force if known.0[..3] == energy().known[..3] => "a moment (N m)".into(),
                _ => known.describe(),
            };
        }
        let mut parts: Vec<String> = lin
            .terms
            .iter()
            .map(|(u, c)| {
                let n = self.unknown_name(*u);
                if c.is_one() {
                    n
                } else if c.is_integer() {
                    format!("{n}^{c}")
                } else {
                    format!("{n}^({c})")
                }
            })
            .collect();
        if !known.0.iter().all(Q::is_zero) {
            parts.push(known.si());
        }
        parts.join(" ")
    }
}

/// How a dimension is named: in an energy J is an energy, in a force N m a moment.
#[derive(Copy, Clone, PartialEq, Eq)]
enum Shown {
    Plain,
    Energy,
    Force,
}

// ---------------------------------------------------------------------------------------
// The check

/// Check the dimensions of a problem: the dimension of each parameter where it is known,
/// and the warnings (bare numbers read as SI), or the diagnostic of what is inconsistent.
pub(crate) fn check(problem: &Problem) -> Result<Checked, Diagnostic> {
    let with_unit = |p: &Parameter| matches!(kind(p), Kind::Unit(_));
    let beam_units = match &problem.system {
        System::Beam(b) => {
            b.masses.iter().any(|m| quantity_unit(&m.mass).is_some())
                || b.distributed
                    .as_ref()
                    .is_some_and(|d| quantity_unit(&d.mass).is_some())
        }
        System::Elements(el) => el.values().any(|e| quantity_unit(e).is_some()),
        _ => false,
    };
    if !problem.parameters.iter().any(with_unit) && !beam_units {
        return Ok(Checked {
            warnings: Vec::new(),
            dimensions: vec![None; problem.parameters.len()],
        });
    }
    let mut b = Builder::new(problem, Vec::new()).build();
    match b.solve() {
        Ok(s) => {
            initial_values(problem, &mut b, &s)?;
            Ok(outcome(problem, &b, &s))
        }
        Err(_) => Err(diagnose(problem, &b)),
    }
}

/// Each initial value of `[initial]` has its coordinate's dimension (a velocity that per
/// second), where both are known: `"2 deg"` is refused for a coordinate that is a length.
fn initial_values(problem: &Problem, b: &mut Builder, s: &Solver) -> Result<(), Diagnostic> {
    let Some(spec) = &problem.initial else {
        return Ok(());
    };
    let lists = [(&spec.displacements, 0), (&spec.velocities, -1)];
    for (list, per_second) in lists {
        for (i, x) in list {
            let Some(coordinate) = s.value(*i) else {
                continue;
            };
            let what = format!("the initial value of `{}`", problem.coordinates[*i].name);
            let typed = match quantity_unit(x) {
                Some(u) => Dimension::of_unit(u.dims),
                None if !has_symbols(&x.tree) => continue, // a bare number is SI
                None => match b.walk(&x.tree, x, &what, 2).map(|l| s.eval(&l)) {
                    Some(l) if l.terms.is_empty() => Dimension(l.known),
                    _ => continue,
                },
            };
            let mut expected = coordinate.clone();
            expected[2] += &q(per_second);
            if typed.0[..3] != expected[..] {
                return Err(initial_mismatch(
                    problem,
                    *i,
                    x,
                    &typed,
                    &coordinate,
                    per_second,
                ));
            }
        }
    }
    Ok(())
}

fn initial_mismatch(
    problem: &Problem,
    i: usize,
    x: &Expression,
    typed: &Dimension,
    coordinate: &[Q; 3],
    per_second: i64,
) -> Diagnostic {
    let name = &problem.coordinates[i].name;
    let own = if per_second == 0 {
        "displacement"
    } else {
        "velocity"
    };
    let length = [q(0), q(1), q(0)];
    let angle = [q(0), q(0), q(0)];
    let (is, expected, units) = match per_second {
        0 if *coordinate == length => ("a length", "a length", "m or mm (`10 mm`)"),
        0 if *coordinate == angle => (
            "an angle",
            "an angle",
            "rad or deg (`2 deg`), or a bare number of radians",
        ),
        _ if *coordinate == length => ("a length", "a velocity", "m/s (`0.5 m/s`)"),
        _ if *coordinate == angle => ("an angle", "a rate of rotation", "rad/s (`3 rad/s`)"),
        _ => ("", "", ""),
    };
    let mut wanted = Dimension::from3(coordinate, Q::zero());
    wanted.0[2] += &q(per_second);
    let (is, expected, units) = if is.is_empty() {
        let c = Dimension::from3(coordinate, Q::zero()).describe();
        let si = wanted.si();
        (c, wanted.describe(), si)
    } else {
        (is.to_string(), expected.to_string(), units.to_string())
    };
    Diagnostic::new(format!(
        "`{}` is {}, but `{name}` is {is}, so its initial {own} must be {expected}",
        x.text.trim(),
        typed.describe()
    ))
    .at(&problem.source, x.loc.span.clone())
    .key(x.loc.key.clone())
    .help(format!(
        "the energies (or elements) make `{name}` {is}: write its initial {own} in {units}"
    ))
}

fn outcome(problem: &Problem, b: &Builder, s: &Solver) -> Checked {
    let mut warnings = Vec::new();
    let mut dimensions = Vec::new();
    for p in &problem.parameters {
        let lin = b.params.get(&p.name).cloned().flatten();
        let d = lin.map(|l| s.eval(&l)).filter(|l| l.terms.is_empty());
        let d = d.map(|l| Dimension(l.known));
        if let (Kind::Bare, Some(d), Some(v)) = (kind(p), &d, &p.value) {
            if !d.is_dimensionless() && !p.implicit {
                warnings.push(no_unit(p, v, d));
            }
        }
        if let (Some(v), Some(u)) = (&p.value, p.unit.as_deref()) {
            let in_value = quantity_unit(v).is_some();
            if let Some(unit) = unit_of(u).filter(|u| !in_value && !u.factor.is_one()) {
                if !has_symbols(&v.tree) {
                    warnings.push(unit_not_applied(p, v, u, &unit));
                }
            }
        }
        dimensions.push(d);
    }
    Checked {
        warnings,
        dimensions,
    }
}

fn value_text(v: &Expression) -> String {
    if is_bare_number(&v.tree) {
        v.text.trim().to_string()
    } else {
        text(&v.value)
    }
}

fn no_unit(p: &Parameter, v: &Expression, d: &Dimension) -> Warning {
    let si = d.si();
    let shown = value_text(v);
    let what = match d.name() {
        Some(n) => n.to_string(),
        None => format!("a quantity in {si}"),
    };
    let fix = match MULTIPLES.iter().find(|(u, _)| *u == si) {
        Some((_, m)) if is_bare_number(&v.tree) => {
            format!("write `{shown} {m}` if that was meant")
        }
        _ => format!("write the unit (`{shown} {si}`) to say so"),
    };
    Warning {
        kind: WarningKind::NoUnit,
        message: format!(
            "`{} = {}` has no unit; it is used as {what}, so it is read as {shown} {si} — {fix}",
            p.name,
            v.text.trim()
        ),
        key: v.loc.key.clone(),
        span: Some(v.loc.span.clone()),
    }
}

fn unit_not_applied(p: &Parameter, v: &Expression, u: &str, unit: &units::Unit) -> Warning {
    let si = Dimension::of_unit(unit.dims).si();
    let shown = value_text(v);
    Warning {
        kind: WarningKind::NoUnit,
        message: format!(
            "`{} = {}` has no unit in its value, so it is read as {shown} {si}; `unit = \"{u}\"` names the unit but does not convert — write value = \"{shown} {u}\" if that was meant",
            p.name,
            v.text.trim()
        ),
        key: v.loc.key.clone(),
        span: Some(v.loc.span.clone()),
    }
}

// ---------------------------------------------------------------------------------------
// What is wrong

/// The dimensions of the coordinates that are neither lengths nor pure numbers (angles).
fn odd_coordinates(b: &Builder, s: &Solver) -> usize {
    (0..b.problem.coordinates.len())
        .filter(|&i| {
            s.value(i).is_some_and(|v| {
                let d = Dimension::from3(&v, Q::zero());
                !d.is_dimensionless() && d.name() != Some("a length")
            })
        })
        .count()
}

/// A parameter whose unit, set aside, leaves the problem consistent with a named dimension.
struct Suspect<'p> {
    param: &'p Parameter,
    expected: Dimension,
    /// Others of the same unit that are wrong as well.
    also: Vec<&'p str>,
}

fn suspects(problem: &Problem) -> Vec<(usize, Suspect<'_>)> {
    let units: Vec<(&Parameter, Dimension)> = problem
        .parameters
        .iter()
        .filter_map(|p| match kind(p) {
            Kind::Unit(d) => Some((p, *d)),
            _ => None,
        })
        .collect();
    // one parameter at a time, then every parameter of one dimension together
    let mut sets: Vec<Vec<&Parameter>> = units.iter().map(|(p, _)| vec![*p]).collect();
    let mut groups: Vec<(Dimension, Vec<&Parameter>)> = Vec::new();
    for (p, d) in &units {
        match groups.iter_mut().find(|(g, _)| g == d) {
            Some((_, v)) => v.push(p),
            None => groups.push((d.clone(), vec![p])),
        }
    }
    let singles = sets.len();
    sets.extend(groups.into_iter().filter(|(_, v)| v.len() > 1).map(|g| g.1));
    let mut out = Vec::new();
    for (n, set) in sets.into_iter().enumerate() {
        if n == singles && !out.is_empty() {
            break; // a single parameter explains it: no need for groups
        }
        let names: Vec<&str> = set.iter().map(|p| p.name.as_str()).collect();
        let b = Builder::new(problem, names).build();
        let Ok(s) = b.solve() else { continue };
        let wrong: Vec<(&Parameter, Dimension)> = set
            .iter()
            .filter_map(|p| {
                let v = s.value(*b.param_unknowns.get(&p.name)?)?;
                let given = units.iter().find(|(u, _)| u.name == p.name)?.1.clone();
                let found = Dimension::from3(&v, Q::zero());
                (found.0[..3] != given.0[..3]).then_some((*p, found))
            })
            .collect();
        let Some((param, expected)) = wrong.first().cloned() else {
            continue;
        };
        if expected.name().is_none() {
            continue;
        }
        let also = wrong[1..].iter().map(|(p, _)| p.name.as_str()).collect();
        out.push((
            odd_coordinates(&b, &s),
            Suspect {
                param,
                expected,
                also,
            },
        ));
    }
    out
}

fn diagnose(problem: &Problem, full: &Builder) -> Diagnostic {
    let mut found = suspects(problem);
    // fewest coordinates of odd dimension first, then the order of the file
    found.sort_by_key(|(odd, _)| *odd);
    if let Some((odd, s)) = found.first() {
        let others: Vec<&str> = found
            .iter()
            .skip(1)
            .filter(|(o, _)| o == odd)
            .map(|(_, s)| s.param.name.as_str())
            .collect();
        return wrong_unit(problem, s, &others);
    }
    inconsistent(problem, full)
}

fn param_dimension(p: &Parameter) -> Dimension {
    match kind(p) {
        Kind::Unit(d) => *d,
        _ => Dimension::of_unit([0; 4]),
    }
}

fn wrong_unit(problem: &Problem, s: &Suspect, others: &[&str]) -> Diagnostic {
    let p = s.param;
    let given = param_dimension(p);
    let what = match given.name() {
        Some(n) => n.to_string(),
        None => format!("a quantity in {}", given.si()),
    };
    let typed = match &p.value {
        Some(v) => v.text.trim().to_string(),
        None => p.unit.clone().unwrap_or_default(),
    };
    let expected = s.expected.name().unwrap_or("another dimension");
    let message = format!(
        "`{}` is {what} (`{typed}`) but {}, where {expected} is expected",
        p.name,
        usage(problem, &p.name)
    );
    let si = s.expected.si();
    let units = match MULTIPLES.iter().find(|(u, _)| *u == si) {
        Some((_, m)) => format!("{si} or {m}"),
        None => si,
    };
    let mut help = format!(
        "write `{}` in {units}, or correct the term where it is used",
        p.name
    );
    if !s.also.is_empty() {
        let _ = write!(help, "; `{}` too", s.also.join("`, `"));
    }
    if !others.is_empty() {
        let _ = write!(
            help,
            "; if `{}` is right, check `{}`",
            p.name,
            others.join("`, `")
        );
    }
    let (span, key) = match (&p.value, &p.loc) {
        (Some(v), _) => (v.loc.span.clone(), v.loc.key.clone()),
        (None, Some(l)) => (l.span.clone(), l.key.clone()),
        (None, None) => (0..0, format!("parameters.{}", p.name)),
    };
    Diagnostic::new(message)
        .at(&problem.source, span)
        .key(key)
        .help(help)
}

fn mentions(e: &Expr, name: &str) -> bool {
    match &e.kind {
        ExprKind::Number(_) => false,
        ExprKind::Symbol(n, _) => n == name,
        ExprKind::Neg(a) | ExprKind::Call(_, a) => mentions(a, name),
        ExprKind::Add(a, b)
        | ExprKind::Sub(a, b)
        | ExprKind::Mul(a, b)
        | ExprKind::Div(a, b)
        | ExprKind::Pow(a, b) => mentions(a, name) || mentions(b, name),
    }
}

fn exact(e: &Expr) -> Option<RatFunc> {
    canonical(e, &mut |n, p, _| {
        Ok(Var::symbol(&format!("{n}{}", "'".repeat(p as usize))))
    })
    .ok()
}

/// Where a parameter is used, in words: "it multiplies `x1'^2/2` in the kinetic energy".
fn usage(problem: &Problem, name: &str) -> String {
    let in_term = |x: &Expression, what: &str| -> Option<String> {
        let t = terms(&x.tree).into_iter().find(|t| mentions(t, name))?;
        let typed = x.text.get(t.span.clone()).unwrap_or_default().trim();
        let v = RatFunc::symbol(name);
        let rest = exact(t)
            .and_then(|value| value.div(&v))
            .filter(|r| !r.depends_on(Var::symbol(name)));
        Some(match rest {
            Some(r) if r.is_one() => format!("it is a term of {what}"),
            Some(r) => format!("it multiplies `{}` in {what}", text(&r)),
            None => format!("it is in the term `{typed}` of {what}"),
        })
    };
    let direct = |x: &Expression| mentions(&x.tree, name);
    match &problem.system {
        System::Energies(e) => {
            let energies = [
                (Some(&e.kinetic), "the kinetic energy"),
                (Some(&e.potential), "the potential energy"),
                (e.dissipation.as_ref(), "the dissipation function"),
            ];
            for (x, what) in energies {
                if let Some(u) = x.and_then(|x| in_term(x, what)) {
                    return u;
                }
            }
        }
        System::Matrices(m) => {
            let mut list = vec![
                (&m.mass, "the mass matrix"),
                (
                    &m.stiffness,
                    match m.stiffness_kind {
                        StiffnessKind::Stiffness => "the stiffness matrix",
                        StiffnessKind::Flexibility => "the flexibility matrix",
                    },
                ),
            ];
            if let Some(c) = &m.damping {
                list.push((c, "the damping matrix"));
            }
            for (mi, what) in list {
                if mi.factor.as_ref().is_some_and(direct) {
                    return format!("it is in the factor of {what}");
                }
                for (i, row) in mi.cells.iter().enumerate() {
                    for (j, c) in row.iter().enumerate() {
                        if direct(c) {
                            return format!("it is in entry ({}, {}) of {what}", i + 1, j + 1);
                        }
                    }
                }
            }
        }
        System::Elements(el) => {
            if let Some(u) = el.usage(name) {
                return u;
            }
        }
        System::MatrixFiles(_) => {}
        System::Beam(b) => {
            if direct(&b.length) {
                return "it is the beam's length".into();
            }
            if direct(&b.ei) {
                return "it is in the beam's EI".into();
            }
            for (i, m) in b.masses.iter().enumerate() {
                if direct(&m.at) {
                    return format!("it is in the position of point mass {}", i + 1);
                }
                if direct(&m.mass) {
                    return format!("it is in point mass {}", i + 1);
                }
            }
            if b.distributed.as_ref().is_some_and(|d| direct(&d.mass)) {
                return "it is in the beam's mass".into();
            }
        }
    }
    for (i, f) in problem.forces().iter().enumerate() {
        if let Some(f) = f.as_ref().filter(|f| direct(f)) {
            return format!(
                "it is in the generalised force on {} (`{}`)",
                problem.coordinates[i].name, f.text
            );
        }
    }
    for (i, x) in &problem.equilibrium {
        if direct(x) {
            return format!(
                "it is in the equilibrium position of {}",
                problem.coordinates[*i].name
            );
        }
    }
    for p in &problem.parameters {
        if let Some(v) = p.value.as_ref().filter(|v| direct(v)) {
            return format!("it is used in `{} = {}`", p.name, v.text.trim());
        }
    }
    if name == "g" {
        return "it is the acceleration of gravity of the static deflection".into();
    }
    "it is used".into()
}

/// No parameter's unit explains the inconsistency: the first equation, in order of trust
/// (inside parameter values, inside expressions, then the roles: the kinetic energy first,
/// which fixes the coordinates), that contradicts those before it.
fn inconsistent(problem: &Problem, b: &Builder) -> Diagnostic {
    let mut order: Vec<&Constraint> = b.constraints.iter().collect();
    order.sort_by_key(|c| c.priority);
    let mut s = Solver::default();
    let mut failed = None;
    for c in order {
        if !s.add(&c.lin) && failed.is_none() {
            failed = Some(c);
        }
    }
    let Some(c) = failed else {
        return Diagnostic::new("the dimensions of the problem are inconsistent")
            .in_file(&problem.source)
            .help("check the units of the parameters");
    };
    let at = |side: &Side| c.loc.inner(&side.span);
    let shown = if c.what.contains("energy") || c.what.contains("dissipation") {
        Shown::Energy
    } else if c.what.contains("force") {
        Shown::Force
    } else {
        Shown::Plain
    };
    let (message, span, help) = match &c.check {
        Check::Sum { first, other } => (
            format!(
                "{} is not homogeneous: `{}` is {} but `{}` is {}",
                c.what,
                first.text,
                b.show(&s, &first.lin, shown),
                other.text,
                b.show(&s, &other.lin, shown)
            ),
            at(other),
            if shown == Shown::Energy {
                "every term of an energy has the same dimension, J (W in the dissipation function); check the units of the parameters in these terms and the powers of the coordinates".to_string()
            } else {
                "every term of a sum has the same dimension; check the units of the parameters in these terms".to_string()
            },
        ),
        Check::Argument { func, arg } => (
            format!(
                "the argument of {func} in {} must be a pure number (or an angle), but `{}` is {}",
                c.what,
                arg.text,
                b.show(&s, &arg.lin, Shown::Plain)
            ),
            at(arg),
            "sin, cos, tan and exp take angles (in rad) or pure numbers; check the units of the parameters inside".to_string(),
        ),
        Check::Role {
            value,
            target,
            role,
        } => {
            let expected = b.show(&s, target, shown);
            let found = b.show(&s, &value.lin, shown);
            let (message, help) =
                role_message(problem, &s, role, &c.what, value, &found, &expected);
            (message, at(value), help)
        }
    };
    Diagnostic::new(message)
        .at(&problem.source, span)
        .key(c.loc.key.clone())
        .help(help)
}

/// The coordinates' dimensions as far as they are fixed: "with x1 a length".
fn with_coordinates(problem: &Problem, s: &Solver, which: &[usize]) -> String {
    let parts: Vec<String> = which
        .iter()
        .filter_map(|&i| {
            let v = s.value(i)?;
            let d = Dimension::from3(&v, Q::zero());
            let what = if d.is_dimensionless() {
                "an angle or a pure number".to_string()
            } else if d.name().is_some() {
                d.describe()
            } else {
                format!("in {}", d.si())
            };
            Some(format!("{} {what}", problem.coordinates[i].name))
        })
        .collect();
    if parts.is_empty() {
        String::new()
    } else {
        format!(", with {}", parts.join(" and "))
    }
}

fn role_message(
    problem: &Problem,
    s: &Solver,
    role: &Role,
    what: &str,
    value: &Side,
    found: &str,
    expected: &str,
) -> (String, String) {
    let coordinates = |which: &[usize]| with_coordinates(problem, s, which);
    match role {
        Role::Energy(name) => {
            let which: Vec<usize> = (0..problem.coordinates.len())
                .filter(|i| value.lin.terms.contains_key(i))
                .collect();
            let mut help = "T and U are energies (J) and D a power (W), the kinetic energy fixing the coordinates' dimensions: check the units of the parameters in this term".to_string();
            let odd: Vec<&str> = which
                .iter()
                .filter(|&&i| {
                    s.value(i).is_some_and(|v| {
                        let d = Dimension::from3(&v, Q::zero());
                        !d.is_dimensionless() && d.name() != Some("a length")
                    })
                })
                .map(|&i| problem.coordinates[i].name.as_str())
                .collect();
            if !odd.is_empty() {
                let _ = write!(
                    help,
                    ", and the kinetic energy, from which `{}` is neither a length nor an angle",
                    odd.join("`, `")
                );
            }
            (
                format!(
                    "{name} is not {expected}: `{}` is {found}{}",
                    value.text,
                    coordinates(&which)
                ),
                help,
            )
        }
        Role::Force(i) => (
            format!("{what} is {found}, but {expected} is expected{}", coordinates(&[*i])),
            "a generalised force Q_i has the dimension of energy / dim(q_i): a force (N) on a length, a moment (N m) on an angle".into(),
        ),
        Role::Equilibrium(i) => (
            format!(
                "{what} is {found}, but {expected} is expected, the dimension of {}",
                problem.coordinates[*i].name
            ),
            "the equilibrium position of a coordinate has the coordinate's dimension".into(),
        ),
        Role::Matrix(name, i, j) => {
            let ratio = match *name {
                "the stiffness matrix" => "K_ij/M_ij is 1/s^2",
                "the damping matrix" => "C_ij/M_ij is 1/s",
                "the flexibility matrix" => "the flexibility matrix is the inverse of K",
                _ => "M_ij q_j'' is a force or a moment",
            };
            let which = if i == j { vec![*i] } else { vec![*i, *j] };
            (
                format!(
                    "{what} is {found}, but {expected} is expected: {ratio}{}",
                    coordinates(&which)
                ),
                "M holds masses or moments of inertia, K stiffnesses and C damping coefficients for the same pair of coordinates: check the units of the parameters in the entry and the factor".into(),
            )
        }
        Role::Beam(role) => (
            format!("{what} is {found}, where {role} is expected"),
            "a beam has a length (m), EI (N m^2), positions (m) and masses (kg)".into(),
        ),
        Role::Element(role) => (
            format!(
                "{what} is {found}, where {} is expected{}",
                if expected.starts_with(role) { expected.to_string() } else { format!("{role} ({expected})") },
                coordinates(&(0..problem.coordinates.len()).filter(|i| value.lin.terms.contains_key(i)).collect::<Vec<_>>())
            ),
            "the masses fix the coordinates' dimensions; masses are in kg (inertias in kg m^2), stiffnesses in N/m (N m/rad for a shaft), damping coefficients in N s/m, forces in N (moments in N m), the inputs of E A/L, G J/L and EI/L^3 in Pa, m^2, m^4, N m^2 and m: check the units of the parameters".into(),
        ),
        Role::ElementEnds => (
            format!("{what} do not move alike: `{}` is {found} but the other end is {expected}", value.text),
            "a spring or damper joins two displacements (m) or two angles (rad); a point of a rigid body is y + a*theta with a lever arm a in m".into(),
        ),
        Role::Gravity => (
            format!("`g` is {found}, but the static deflection uses it as the acceleration of gravity (m/s^2)"),
            "write g = \"9.81 m/s^2\"".into(),
        ),
        Role::Shift => (
            format!("{what} is {found}, where a value of omega^2 (1/s^2) is expected"),
            "the shift s iterates (K + s M)^-1 M, so it is in 1/s^2".into(),
        ),
        Role::UnitKey(name, unit) => (
            format!("`{name}` has `unit = \"{unit}\"` but its value `{}` is {found}", value.text),
            format!("its unit must be that of its value ({expected}); correct the unit or the value"),
        ),
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn problem(toml: &str) -> Result<Problem, Diagnostic> {
        toml.parse()
    }

    const SPRINGS: &str = r#"coordinates = ["x1", "x2"]
[parameters]
m1 = "2 kg"
m2 = "1 kg"
k1 = "1 kN/m"
k2 = "500 N/m"
k3 = "1 kN/m"
[energies]
kinetic = "1/2*m1*x1'^2 + 1/2*m2*x2'^2"
potential = "1/2*k1*x1^2 + 1/2*k2*(x1 - x2)^2 + 1/2*k3*x2^2"
"#;

    fn error(toml: &str) -> Diagnostic {
        problem(toml).expect_err("a dimension error")
    }

    #[test]
    fn names_and_units_of_dimensions() {
        let d = Dimension::of_unit(units::parse_unit("kN/m").unwrap().dims);
        assert_eq!(d.describe(), "a stiffness (N/m)");
        let d = Dimension::of_unit(units::parse_unit("rpm").unwrap().dims);
        assert_eq!(d.describe(), "a speed of rotation (rad/s)");
        let d = Dimension::of_unit([1, 3, -2, 0]);
        assert_eq!(d.name(), Some("a flexural rigidity"));
        let d = Dimension::of_unit([1, 3, -2, 1]);
        assert_eq!(d.si(), "kg m^3 rad/s^2");
        let d = Dimension([Q::new(1.into(), 2.into()), q(1), q(-1), q(0)]);
        assert_eq!(d.si(), "kg^(1/2) m/s");
        assert_eq!(Dimension::of_unit([0, -1, -2, 0]).si(), "1/(m s^2)");
        assert!(Dimension::of_unit([0, 0, 0, 1]).is_dimensionless());
    }

    #[test]
    fn the_solver_finds_what_the_equations_fix() {
        let mut s = Solver::default();
        // u0 + u1 = m ; u0 - u1 = s
        let a = Lin::unknown(0)
            .add(&Lin::unknown(1))
            .sub(&Lin::of([0, 1, 0, 0]));
        let b = Lin::unknown(0)
            .sub(&Lin::unknown(1))
            .sub(&Lin::of([0, 0, 1, 0]));
        assert!(s.add(&a));
        assert_eq!(s.value(0), None);
        assert!(s.add(&b));
        let half = Q::new(1.into(), 2.into());
        assert_eq!(s.value(0), Some([Q::zero(), half.clone(), half.clone()]));
        assert_eq!(s.value(1), Some([Q::zero(), half.clone(), -half]));
        // 2 u0 = m s contradicts nothing; 2 u0 = kg does
        let c = Lin::unknown(0).scale(&q(2)).sub(&Lin::of([0, 1, 1, 0]));
        assert!(s.add(&c));
        let d = Lin::unknown(0).scale(&q(2)).sub(&Lin::of([1, 0, 0, 0]));
        assert!(!s.add(&d));
    }

    #[test]
    fn a_consistent_problem_gives_every_parameter_its_dimension() {
        let p = problem(SPRINGS).unwrap();
        assert!(p.warnings.is_empty());
        let k1 = p.parameter("k1").unwrap();
        assert_eq!(
            k1.dimension.as_ref().unwrap().describe(),
            "a stiffness (N/m)"
        );
    }

    #[test]
    fn a_mass_in_kilonewtons_is_refused() {
        let e = error(&SPRINGS.replace("m1 = \"2 kg\"", "m1 = \"2 kN\""));
        assert_eq!(
            e.message,
            "`m1` is a force (`2 kN`) but it multiplies `x1'^2/2` in the kinetic energy, where a mass is expected"
        );
        assert_eq!(e.key.as_deref(), Some("parameters.m1"));
    }

    #[test]
    fn a_stiffness_in_rpm_is_refused() {
        let e = error(&SPRINGS.replace("k1 = \"1 kN/m\"", "k1 = \"35 rpm\""));
        assert!(
            e.message
                .starts_with("`k1` is a speed of rotation (`35 rpm`)"),
            "{}",
            e.message
        );
        assert!(
            e.message.ends_with("where a stiffness is expected"),
            "{}",
            e.message
        );
        assert_eq!(e.key.as_deref(), Some("parameters.k1"));
    }

    #[test]
    fn two_masses_in_newtons_are_named_together() {
        let e = error(
            &SPRINGS
                .replace("m1 = \"2 kg\"", "m1 = \"2 N\"")
                .replace("m2 = \"1 kg\"", "m2 = \"1 N\""),
        );
        assert!(e.message.starts_with("`m1` is a force"), "{}", e.message);
        assert!(
            e.help.as_deref().unwrap().contains("`m2` too"),
            "{:?}",
            e.help
        );
    }

    #[test]
    fn an_inhomogeneous_potential_names_its_terms() {
        let toml = r#"coordinates = ["x"]
[parameters]
m = "1 kg"
k = "100 N/m"
g = "9.81 m/s^2"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + m*g*x^2"
"#;
        let e = error(toml);
        assert_eq!(e.key.as_deref(), Some("energies.potential"));
        assert_eq!(
            e.message,
            "the potential energy is not homogeneous: `1/2*k*x^2` is an energy (J) but `m*g*x^2` is kg m^3/s^2"
        );
        // m*g*x is an energy
        assert!(problem(&toml.replace("m*g*x^2", "m*g*x")).is_ok());
    }

    #[test]
    fn angles_in_functions_are_pure_numbers() {
        let toml = r#"coordinates = ["x"]
[parameters]
m = "1 kg"
k = "100 N/m"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + k*cos(x)"
"#;
        let e = error(toml);
        assert_eq!(e.key.as_deref(), Some("energies.potential"));
    }

    #[test]
    fn a_bare_number_used_as_a_length_is_a_warning() {
        let toml = r#"coordinates = ["theta"]
[parameters]
I = "0.19 kg m^2"
G = "80 GPa"
d = "25"
L = "0.8 m"
J = "pi*d^4/32"
k = "G*J/L"
[energies]
kinetic = "1/2*I*theta'^2"
potential = "1/2*k*theta^2"
"#;
        let p = problem(toml).unwrap();
        assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
        assert_eq!(
            p.warnings[0].message,
            "`d = 25` has no unit; it is used as a length, so it is read as 25 m — write `25 mm` if that was meant"
        );
        assert_eq!(p.warnings[0].key, "parameters.d");
        let j = p.parameter("J").unwrap().dimension.clone().unwrap();
        assert_eq!(j.describe(), "a second moment of area (m^4)");
        assert!(p.warnings[0]
            .render(&p.source)
            .ends_with("  --> problem.toml:5:5\n"));
    }

    #[test]
    fn symbols_take_the_dimension_their_use_requires() {
        let toml = r#"coordinates = ["x"]
[parameters]
m = {}
k = "100 N/m"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2"
"#;
        let p = problem(toml).unwrap();
        assert!(p.warnings.is_empty());
        assert_eq!(
            p.parameter("m").unwrap().dimension.as_ref().unwrap().name(),
            Some("a mass")
        );
    }

    #[test]
    fn nothing_is_checked_without_units() {
        let toml = r#"coordinates = ["x"]
[parameters]
m = 2
k = 3
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + k*x^3"
"#;
        let p = problem(toml).unwrap();
        assert!(p.warnings.is_empty());
    }
}
