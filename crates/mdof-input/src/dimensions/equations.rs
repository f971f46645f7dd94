//! The equations of a problem: each parameter's kind (a unit, a bare number, a symbol, an
//! expression), the dimension of every subexpression as a linear form, and the constraints
//! each sum, function argument and value's role puts on the unknowns, with what each says
//! for its message. What each part of a problem must be is in `roles`.

use super::dimension::{q, Dimension};
use super::linear::{energy, time, Lin, Solver};
use crate::schema::*;
use crate::units;
use mdof_algebra::canon::canonical;
use mdof_algebra::parse::{Expr, ExprKind};
use mdof_algebra::poly::Q;
use mdof_algebra::Var;
use std::collections::HashMap;
use std::ops::Range;

#[derive(Clone, Debug)]
enum Unknown {
    Coordinate(String),
    Parameter(String),
    /// A whole value that is a bare number (a matrix entry, a force): SI, whatever it is.
    Value,
}

/// How a parameter's dimension is given.
#[derive(Clone, Debug)]
pub(super) enum Kind {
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
pub(super) fn has_symbols(e: &Expr) -> bool {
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

pub(super) fn unit_of(text: &str) -> Option<units::Unit> {
    units::parse_unit(text.trim()).ok()
}

/// The unit of a value written as a number with a unit (`"2 kg"`).
pub(super) fn quantity_unit(e: &Expression) -> Option<units::Unit> {
    let (_, at) = units::split_quantity(&e.text)?;
    unit_of(e.text[at..].trim_end())
}

pub(super) fn kind(p: &Parameter) -> Kind {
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
pub(super) enum Check {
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
pub(super) enum Role {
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
pub(super) struct Side {
    pub(super) lin: Lin,
    pub(super) span: Range<usize>,
    pub(super) text: String,
    /// Numbers only (with pi and t): a term of a sum so made is in SI units, of the
    /// dimension of the sum.
    pub(super) constant: bool,
}

impl Side {
    pub(super) fn whole(lin: Lin, x: &Expression) -> Side {
        Side {
            lin,
            span: 0..x.text.len(),
            text: x.text.clone(),
            constant: false,
        }
    }
}

#[derive(Clone, Debug)]
pub(super) struct Constraint {
    /// Must be zero in kg, m and s.
    pub(super) lin: Lin,
    /// 0: inside parameter values; 1: inside expressions; 2: the role of a value.
    pub(super) priority: u8,
    pub(super) loc: Loc,
    /// "the potential energy", "entry (1, 2) of the mass matrix", "the value of `k`".
    pub(super) what: String,
    pub(super) check: Check,
}

pub(super) struct Builder<'p> {
    pub(super) problem: &'p Problem,
    unknowns: Vec<Unknown>,
    pub(super) constraints: Vec<Constraint>,
    pub(super) kinds: HashMap<&'p str, Kind>,
    /// The parameters by name (a chain of definitions is read in linear time).
    by_name: HashMap<&'p str, &'p Parameter>,
    /// Each parameter's dimension once worked out (None: it is zero, any dimension).
    pub(super) params: HashMap<String, Option<Lin>>,
    /// The parameters whose unit is set aside (for finding the one at fault).
    freed: Vec<&'p str>,
    /// The unknown of each bare, symbolic or freed parameter.
    pub(super) param_unknowns: HashMap<String, usize>,
    /// Building what fixes the coordinates: the kinetic energy, the mass matrix.
    pub(super) trusted: bool,
}

/// The terms of a sum, through `+`, `-` and unary minus, in order (without recursion:
/// a long sum is a deep tree).
pub(super) fn terms(e: &Expr) -> Vec<&Expr> {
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

pub(super) fn is_bare_number(e: &Expr) -> bool {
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
    pub(super) fn new(problem: &'p Problem, freed: Vec<&'p str>) -> Builder<'p> {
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
        let by_name = problem
            .parameters
            .iter()
            .map(|p| (p.name.as_str(), p))
            .collect();
        Builder {
            by_name,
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
    pub(super) fn constrain(
        &mut self,
        lin: Lin,
        priority: u8,
        loc: &Loc,
        what: &str,
        check: Check,
    ) {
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
    pub(super) fn param(&mut self, name: &str) -> Option<Lin> {
        if let Some(l) = self.params.get(name) {
            return l.clone();
        }
        let p = self.by_name.get(name).copied();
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
    pub(super) fn walk(&mut self, e: &Expr, x: &Expression, what: &str, prio: u8) -> Option<Lin> {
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

    pub(super) fn side(&mut self, t: &Expr, x: &Expression, what: &str, prio: u8) -> Option<Side> {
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
    pub(super) fn sum(
        &mut self,
        sides: Vec<Side>,
        x: &Expression,
        what: &str,
        prio: u8,
    ) -> Option<Side> {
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
    pub(super) fn terms_of(&mut self, x: &Expression, what: &str, prio: u8) -> Vec<Side> {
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
    pub(super) fn role(&mut self, x: &Expression, what: &str, target: Lin, role: Role) {
        let mut sides = self.terms_of(x, what, 1);
        if matches!(role, Role::Force(_)) {
            // a magnitude without a unit (`10*sin(w*t)`) is SI: a force or a moment
            sides.retain(|s| s.lin != Lin::one());
        }
        if let Some(first) = self.sum(sides, x, what, 1) {
            self.role_of(first, x, what, target, role);
        }
    }

    pub(super) fn role_of(
        &mut self,
        value: Side,
        x: &Expression,
        what: &str,
        target: Lin,
        role: Role,
    ) {
        let lin = value.lin.sub(&target);
        let check = Check::Role {
            value,
            target,
            role,
        };
        self.constrain(lin, 2, &x.loc, what, check);
    }

    pub(super) fn solve(&self) -> Result<Solver, usize> {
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
    pub(super) fn show(&self, s: &Solver, lin: &Lin, context: Shown) -> String {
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
pub(super) enum Shown {
    Plain,
    Energy,
    Force,
}
