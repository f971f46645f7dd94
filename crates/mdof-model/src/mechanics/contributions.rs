//! What each entry of M, C and K is made of: the terms of the energies as written (or, for
//! an element network, the elements), each with its share of every entry, and what it is
//! physically where that can be told (a spring between two ends, a mass moving with a
//! coordinate, a gravity term). A checker names a mistake by them: "the spring k between
//! x2 and x3 is missing from K22". Read from the problem and its linear system; nothing here
//! changes how M, C and K are derived.

use super::system::LinearSystem;
use mdof_algebra::calculus::{partial, try_substitute};
use mdof_algebra::canon::canonical;
use mdof_algebra::parse::{Expr, ExprError, ExprKind};
use mdof_algebra::{print, RatFunc, Var};
use mdof_input::elements::{Connector, ConnectorKind, Elements, End, InertiaKind};
use mdof_input::schema::{Expression, Problem, System};
use std::collections::HashMap;

/// The energy a term belongs to.
#[derive(Copy, Clone, Debug, PartialEq, Eq)]
pub enum Energy {
    /// The kinetic energy T (its Hessian in the velocities is M).
    Kinetic,
    /// The potential energy U (its Hessian in the coordinates is K).
    Potential,
    /// Rayleigh's dissipation function D (its Hessian in the velocities is C).
    Dissipation,
}

impl Energy {
    /// Its letter: T, U or D.
    pub fn letter(self) -> &'static str {
        match self {
            Energy::Kinetic => "T",
            Energy::Potential => "U",
            Energy::Dissipation => "D",
        }
    }
}

/// The two ends of a spring or a damper, as written.
#[derive(Clone, Debug, PartialEq)]
pub enum Ends {
    /// Between two points (a coordinate, `the ground`, a moving ground, `y - a*theta`).
    Between(String, String),
    /// Stretched by a combination of the coordinates that is not the difference of two.
    Stretched(String),
}

/// What a term is physically, where it can be told.
#[derive(Clone, Debug, PartialEq)]
pub enum Element {
    /// A spring of stiffness `value`.
    Spring {
        /// Its stiffness, in the problem-file syntax.
        value: String,
        /// The name the problem gives it, if any.
        name: Option<String>,
        /// What it joins.
        ends: Ends,
    },
    /// A damper of coefficient `value`.
    Damper {
        /// Its coefficient, in the problem-file syntax.
        value: String,
        /// The name the problem gives it, if any.
        name: Option<String>,
        /// What it joins.
        ends: Ends,
    },
    /// A mass (or a moment of inertia) moving with a coordinate or a multiple of one.
    Inertia {
        /// The mass or inertia, in the problem-file syntax.
        value: String,
        /// The name the problem gives it, if any.
        name: Option<String>,
        /// What it moves with (`x1`, `n*theta2`).
        at: String,
        /// A moment of inertia of a rotation.
        rotation: bool,
    },
    /// A weight raised or lowered by the motion (a term of U in the gravity g, or in the
    /// cosine of an angle).
    Gravity,
}

/// One term of an energy: as written, its exact value and what it is.
#[derive(Clone, Debug)]
pub struct Term {
    /// The energy it belongs to.
    pub energy: Energy,
    /// As written in the problem (for an element, the energy it implies: `1/2*k*(x2 - x1)^2`).
    pub text: String,
    /// Exactly, in the coordinates and their velocities.
    pub value: RatFunc,
    /// What it is physically, where that can be told.
    pub element: Option<Element>,
}

/// A term's share of one entry of a matrix.
#[derive(Clone, Debug)]
pub struct Contribution {
    /// The index of the term in [`Contributions::terms`].
    pub term: usize,
    /// Its share of the entry, exactly.
    pub value: RatFunc,
}

/// The terms of T, U and D and, for each entry of M, C and K, the terms it is made of.
#[derive(Clone, Debug)]
pub struct Contributions {
    /// Every term of the energies, T's first, then U's, then D's.
    pub terms: Vec<Term>,
    /// For entry (i, j) of M the terms with a share in it (never a zero share).
    pub mass: Vec<Vec<Vec<Contribution>>>,
    /// The same for C.
    pub damping: Vec<Vec<Vec<Contribution>>>,
    /// The same for K.
    pub stiffness: Vec<Vec<Vec<Contribution>>>,
}

/// The contributions of a problem given by energies or by elements, whose sums are its M,
/// C and K; None for a problem given by matrices or a beam, or when the terms do not add up
/// to the matrices derived (they always should).
pub fn contributions(problem: &Problem, system: &LinearSystem) -> Option<Contributions> {
    let terms = match &problem.system {
        System::Energies(e) => {
            let mut terms = split(problem, &e.kinetic, Energy::Kinetic);
            terms.extend(split(problem, &e.potential, Energy::Potential));
            if let Some(d) = &e.dissipation {
                terms.extend(split(problem, d, Energy::Dissipation));
            }
            terms
        }
        System::Elements(el) => {
            let mut terms = element_terms(problem, el);
            if let Some(n) = &system.network {
                // the energies as the worked solution writes them
                let implied = &n.implied;
                let texts = implied
                    .kinetic
                    .iter()
                    .chain(&implied.potential)
                    .chain(&implied.dissipation);
                if implied.kinetic.len() + implied.potential.len() + implied.dissipation.len()
                    == terms.len()
                {
                    for (t, e) in terms.iter_mut().zip(texts) {
                        t.text = e.text.clone();
                    }
                }
            }
            terms
        }
        _ => return None,
    };
    let equilibrium = system
        .derivation
        .as_ref()
        .map(|d| d.equilibrium.clone())
        .unwrap_or_else(|| vec![RatFunc::zero(); problem.coordinates.len()]);
    let point = Point::new(problem, &equilibrium);
    let table = |energy: Energy| point.table(&terms, energy);
    let out = Contributions {
        mass: table(Energy::Kinetic)?,
        damping: table(Energy::Dissipation)?,
        stiffness: table(Energy::Potential)?,
        terms,
    };
    let lin = &system.linear;
    let adds_up = [
        (&out.mass, &lin.mass),
        (&out.damping, &lin.damping),
        (&out.stiffness, &lin.stiffness),
    ]
    .iter()
    .all(|(table, matrix)| {
        (0..matrix.rows()).all(|i| {
            (0..matrix.cols()).all(|j| {
                let sum = table[i][j]
                    .iter()
                    .fold(RatFunc::zero(), |s, c| s.add(&c.value));
                &sum == matrix.get(i, j)
            })
        })
    });
    adds_up.then_some(out)
}

/// The point of linearisation: the equilibrium, every velocity and base motion zero.
struct Point {
    /// Per coordinate: its displacement and velocity symbols.
    coordinates: Vec<(Var, Var)>,
    at: HashMap<Var, RatFunc>,
}

impl Point {
    fn new(problem: &Problem, equilibrium: &[RatFunc]) -> Point {
        let mut at = HashMap::new();
        for (c, q0) in problem.coordinates.iter().zip(equilibrium) {
            at.insert(c.var, q0.clone());
            at.insert(c.velocity, RatFunc::zero());
            at.insert(c.acceleration, RatFunc::zero());
        }
        for (h, v, a) in problem.base_motion() {
            for x in [h, v, a] {
                at.insert(x, RatFunc::zero());
            }
        }
        Point {
            coordinates: problem
                .coordinates
                .iter()
                .map(|c| (c.var, c.velocity))
                .collect(),
            at,
        }
    }

    /// For each entry of the matrix of `energy`, the terms with a share in it.
    fn table(&self, terms: &[Term], energy: Energy) -> Option<Vec<Vec<Vec<Contribution>>>> {
        let by = |i: usize| {
            let (q, v) = self.coordinates[i];
            if energy == Energy::Potential {
                q
            } else {
                v
            }
        };
        let n = self.coordinates.len();
        let mut out = vec![vec![Vec::new(); n]; n];
        for (t, term) in terms.iter().enumerate() {
            if term.energy != energy {
                continue;
            }
            for (i, row) in out.iter_mut().enumerate() {
                let first = partial(&term.value, by(i));
                if first.is_zero() {
                    continue;
                }
                for (j, cell) in row.iter_mut().enumerate() {
                    let share = try_substitute(&partial(&first, by(j)), &self.at)?;
                    if !share.is_zero() {
                        cell.push(Contribution {
                            term: t,
                            value: share,
                        });
                    }
                }
            }
        }
        Some(out)
    }
}

/// An energy as written, split into its terms (the summands of its top level, a constant
/// factor of a sum distributed): each with its text and value; the whole energy as one term
/// when the terms do not add up to it.
fn split(problem: &Problem, e: &Expression, energy: Energy) -> Vec<Term> {
    let mut pieces = Vec::new();
    summands(&e.tree, true, &mut pieces);
    let mut resolve = resolver(problem);
    let mut terms = Vec::new();
    let mut sum = RatFunc::zero();
    for (positive, node) in &pieces {
        let Ok(v) = canonical(node, &mut resolve) else {
            return whole(problem, e, energy);
        };
        let v = if *positive { v } else { v.neg() };
        if v.is_zero() {
            continue;
        }
        sum = sum.add(&v);
        let body = e.text.get(node.span.clone()).unwrap_or_default().trim();
        let text = match (*positive, &node.kind) {
            (true, _) => body.to_string(),
            (false, ExprKind::Add(..) | ExprKind::Sub(..) | ExprKind::Neg(_)) => {
                format!("-({body})")
            }
            (false, _) => format!("-{body}"),
        };
        terms.push(Term {
            energy,
            element: classify(problem, &v, energy),
            text,
            value: v,
        });
    }
    if sum != e.value {
        return whole(problem, e, energy);
    }
    terms
}

fn whole(problem: &Problem, e: &Expression, energy: Energy) -> Vec<Term> {
    if e.value.is_zero() {
        return Vec::new();
    }
    vec![Term {
        energy,
        element: classify(problem, &e.value, energy),
        text: e.text.trim().to_string(),
        value: e.value.clone(),
    }]
}

/// The summands of a tree with their signs: `a + b - c` is (+a, +b, -c); `-(a + b)` and
/// `1/2*(a + b)` are not split (their terms are not as written).
fn summands<'a>(e: &'a Expr, positive: bool, out: &mut Vec<(bool, &'a Expr)>) {
    match &e.kind {
        ExprKind::Add(a, b) => {
            summands(a, positive, out);
            summands(b, positive, out);
        }
        ExprKind::Sub(a, b) => {
            summands(a, positive, out);
            summands(b, !positive, out);
        }
        _ => out.push((positive, e)),
    }
}

/// Names as the problem file means them: coordinates and their rates, parameters (a base
/// motion's rates too), `t` and `pi`.
fn resolver(
    problem: &Problem,
) -> impl FnMut(&str, u32, std::ops::Range<usize>) -> Result<Var, ExprError> + '_ {
    move |name: &str, primes: u32, span| {
        if let Some(c) = problem.coordinates.iter().find(|c| c.name == name) {
            return match primes {
                0 => Ok(c.var),
                1 => Ok(c.velocity),
                2 => Ok(c.acceleration),
                _ => Err(ExprError::new(span, "too many primes")),
            };
        }
        if primes == 0 {
            if let Some(p) = problem.parameters.iter().find(|p| p.name == name) {
                return Ok(p.var);
            }
        }
        Ok(Var::symbol(&format!(
            "{name}{}",
            "'".repeat(primes as usize)
        )))
    }
}

/// What a term of an energy is: a spring, damper or inertia when it is 1/2 c (a . q)^2 in
/// the coordinates (velocities for T and D) with c free of them; a gravity term when a
/// term of U is in g or in the cosine of a coordinate.
fn classify(problem: &Problem, f: &RatFunc, energy: Energy) -> Option<Element> {
    let mut names: Vec<(Var, String)> = Vec::new();
    for c in &problem.coordinates {
        let v = if energy == Energy::Potential {
            c.var
        } else {
            c.velocity
        };
        names.push((v, c.name.clone()));
    }
    for (h, v, _) in problem.base_motion() {
        let p = problem.parameters.iter().find(|p| p.var == h)?;
        let x = if energy == Energy::Potential { h } else { v };
        names.push((x, p.name.clone()));
    }
    match rank_one(f, &names) {
        Some((c, combo)) => {
            let value = print::text(&c);
            Some(match energy {
                Energy::Kinetic => Element::Inertia {
                    value,
                    name: None,
                    at: combo_text(&combo),
                    rotation: false,
                },
                Energy::Potential => Element::Spring {
                    value,
                    name: None,
                    ends: ends_of(&combo),
                },
                Energy::Dissipation => Element::Damper {
                    value,
                    name: None,
                    ends: ends_of(&combo),
                },
            })
        }
        None if energy == Energy::Potential => {
            let g = Var::symbol("g");
            let angle = f.vars().iter().any(|k| {
                k.as_kernel()
                    .is_some_and(|k| problem.coordinates.iter().any(|c| k.arg.depends_on(c.var)))
            });
            (f.depends_on(g) || angle).then_some(Element::Gravity)
        }
        None => None,
    }
}

/// f = 1/2 c (a . x)^2 with c and a free of the x's: (c, the combination a . x by name,
/// scaled so that its first coefficient is 1).
fn rank_one(f: &RatFunc, names: &[(Var, String)]) -> Option<(RatFunc, Vec<(RatFunc, String)>)> {
    let vars: Vec<Var> = names.iter().map(|n| n.0).collect();
    let hessian: Vec<Vec<RatFunc>> = vars
        .iter()
        .map(|&a| {
            let da = partial(f, a);
            vars.iter().map(|&b| partial(&da, b)).collect()
        })
        .collect();
    if hessian
        .iter()
        .flatten()
        .any(|h| vars.iter().any(|&v| h.depends_on(v)))
    {
        return None;
    }
    // f must be the quadratic form of its Hessian, nothing else
    let mut form = RatFunc::zero();
    for (a, row) in vars.iter().zip(&hessian) {
        for (b, h) in vars.iter().zip(row) {
            form = form.add(&h.mul(&RatFunc::var(*a)).mul(&RatFunc::var(*b)));
        }
    }
    if form.scale(&mdof_algebra::Q::new(1.into(), 2.into())) != *f {
        return None;
    }
    let p = (0..vars.len()).find(|&k| !hessian[k][k].is_zero())?;
    let c = hessian[p][p].clone();
    let mut combo = Vec::new();
    for (k, name) in names.iter().enumerate() {
        let a = hessian[p][k].div(&c)?;
        // rank one: H_kl = c a_k a_l
        for (hpl, hkl) in hessian[p].iter().zip(&hessian[k]).take(vars.len()) {
            let al = hpl.div(&c)?;
            if *hkl != c.mul(&a).mul(&al) {
                return None;
            }
        }
        if !a.is_zero() {
            combo.push((a, name.1.clone()));
        }
    }
    Some((c, combo))
}

fn combo_text(combo: &[(RatFunc, String)]) -> String {
    let printer = print::Printer::new(print::Style::Text);
    print::linear_combination(&printer, combo)
}

/// The ends of a spring stretched by a combination: two names with coefficients 1 and -1,
/// one name alone (to the ground), or the combination itself.
fn ends_of(combo: &[(RatFunc, String)]) -> Ends {
    let one = RatFunc::one();
    match combo {
        [(a, x)] if *a == one || *a == one.neg() => Ends::Between(x.clone(), "the ground".into()),
        [(a, x), (b, y)] if *a == b.neg() && (*a == one || *a == one.neg()) => {
            Ends::Between(x.clone(), y.clone())
        }
        _ => Ends::Stretched(combo_text(combo)),
    }
}

/// The terms an element network implies: one per mass, spring and damper.
fn element_terms(problem: &Problem, el: &Elements) -> Vec<Term> {
    let names: Vec<String> = problem.coordinates.iter().map(|c| c.name.clone()).collect();
    let coordinates: Vec<(Var, Var)> = problem
        .coordinates
        .iter()
        .map(|c| (c.var, c.velocity))
        .collect();
    let mut terms = Vec::new();
    for m in &el.masses {
        let (_, v) = coordinates[m.coordinate];
        let rate = m.ratio.mul(&RatFunc::var(v));
        let value = m
            .value
            .value
            .mul(&rate)
            .mul(&rate)
            .scale(&mdof_algebra::Q::new(1.into(), 2.into()));
        terms.push(Term {
            energy: Energy::Kinetic,
            text: format!("1/2*{}*({})^2", paren(&m.value.text), print::text(&rate)),
            value,
            element: Some(Element::Inertia {
                value: m.value.text.trim().to_string(),
                name: m.name.clone(),
                at: m.at.text.trim().to_string(),
                rotation: m.kind == InertiaKind::Inertia,
            }),
        });
    }
    for c in el.connectors() {
        terms.push(connector_term(c, &names, &coordinates));
    }
    terms
}

fn paren(s: &str) -> String {
    let s = s.trim();
    if s.contains(['+', '-', '/']) {
        format!("({s})")
    } else {
        s.to_string()
    }
}

fn end_text(e: &End) -> String {
    match e {
        End::Ground => "the ground".into(),
        End::Base { name, .. } => name.clone(),
        End::Point(p) => p.expr.text.trim().to_string(),
    }
}

fn connector_term(c: &Connector, names: &[String], coordinates: &[(Var, Var)]) -> Term {
    let spring = c.kind == ConnectorKind::Spring;
    let by = |i: usize| {
        if spring {
            coordinates[i].0
        } else {
            coordinates[i].1
        }
    };
    let elongation = (0..names.len()).fold(RatFunc::zero(), |s, i| {
        s.add(&c.coefficient(i).mul(&RatFunc::var(by(i))))
    });
    let value = c
        .value
        .mul(&elongation)
        .mul(&elongation)
        .scale(&mdof_algebra::Q::new(1.into(), 2.into()));
    let shown = c
        .typed
        .as_ref()
        .map(|t| t.text.trim().to_string())
        .unwrap_or_else(|| print::text(&c.value));
    let ends = Ends::Between(end_text(&c.from), end_text(&c.to));
    let element = if spring {
        Element::Spring {
            value: shown.clone(),
            name: c.name.clone(),
            ends,
        }
    } else {
        Element::Damper {
            value: shown.clone(),
            name: c.name.clone(),
            ends,
        }
    };
    let combo: Vec<(RatFunc, String)> = names
        .iter()
        .enumerate()
        .map(|(i, n)| {
            (
                c.coefficient(i),
                if spring { n.clone() } else { format!("{n}'") },
            )
        })
        .filter(|(a, _)| !a.is_zero())
        .collect();
    Term {
        energy: if spring {
            Energy::Potential
        } else {
            Energy::Dissipation
        },
        text: format!("1/2*{}*({})^2", paren(&shown), combo_text(&combo)),
        value,
        element: Some(element),
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::mechanics::system::linear_system;

    fn of(text: &str) -> Contributions {
        let p: Problem = text.parse().expect("a problem");
        let s = linear_system(&p).expect("derived");
        contributions(&p, &s).expect("contributions")
    }

    fn shares(
        c: &Contributions,
        m: &[Vec<Vec<Contribution>>],
        i: usize,
        j: usize,
    ) -> Vec<(String, String)> {
        m[i][j]
            .iter()
            .map(|x| (c.terms[x.term].text.clone(), print::text(&x.value)))
            .collect()
    }

    #[test]
    fn energies_split_into_their_terms_as_written() {
        let c = of(r#"title = "t"
coordinates = ["y", "theta"]
[parameters]
m = {}
I = {}
k1 = {}
k2 = {}
a = {}
b = {}
[energies]
kinetic = "1/2*m*y'^2 + 1/2*I*theta'^2"
potential = "1/2*k1*(y - a*theta)^2 + 1/2*k2*(y + b*theta)^2"
"#);
        assert_eq!(
            shares(&c, &c.stiffness, 0, 1),
            [
                ("1/2*k1*(y - a*theta)^2".to_string(), "-a*k1".to_string()),
                ("1/2*k2*(y + b*theta)^2".to_string(), "b*k2".to_string())
            ]
        );
        assert_eq!(
            c.terms[2].element,
            Some(Element::Spring {
                value: "k1".into(),
                name: None,
                ends: Ends::Stretched("y - a*theta".into())
            })
        );
        assert_eq!(
            shares(&c, &c.mass, 1, 1),
            [("1/2*I*theta'^2".to_string(), "I".to_string())]
        );
    }

    #[test]
    fn a_spring_between_two_coordinates_and_a_gravity_term_are_told() {
        let c = of(r#"title = "t"
coordinates = ["x1", "x2"]
[parameters]
m = {}
k = {}
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x2 - x1)^2"
"#);
        assert_eq!(
            c.terms[3].element,
            Some(Element::Spring {
                value: "k".into(),
                name: None,
                ends: Ends::Between("x1".into(), "x2".into())
            })
        );
        let p = of(r#"title = "t"
coordinates = ["theta1", "theta2"]
[parameters]
m = {}
L = {}
g = {}
[energies]
kinetic = "1/2*m*L^2*theta1'^2 + 1/2*m*L^2*theta2'^2"
potential = "-m*g*L*cos(theta1) - m*g*(L*cos(theta1) + L*cos(theta2))"
"#);
        assert_eq!(
            shares(&p, &p.stiffness, 0, 0),
            [
                ("-m*g*L*cos(theta1)".to_string(), "L*g*m".to_string()),
                (
                    "-m*g*(L*cos(theta1) + L*cos(theta2))".to_string(),
                    "L*g*m".to_string()
                )
            ]
        );
        assert_eq!(p.terms[2].element, Some(Element::Gravity));
    }

    #[test]
    fn an_element_network_names_its_springs_and_ends() {
        let c = of(r#"title = "t"
coordinates = ["x1", "x2"]
[parameters]
m = {}
k = {}
[elements]
masses = [{ at = "x1", mass = "m" }, { at = "x2", mass = "2*m" }]
springs = [{ from = "ground", to = "x1", k = "k" }, { from = "x1", to = "x2", k = "2*k", name = "coupling" }]
"#);
        assert_eq!(
            shares(&c, &c.stiffness, 0, 0),
            [
                ("1/2*k*x1^2".to_string(), "k".to_string()),
                ("1/2*2*k*(x2 - x1)^2".to_string(), "2*k".to_string())
            ]
        );
        assert_eq!(
            c.terms[3].element,
            Some(Element::Spring {
                value: "2*k".into(),
                name: Some("coupling".into()),
                ends: Ends::Between("x1".into(), "x2".into())
            })
        );
        assert_eq!(shares(&c, &c.mass, 1, 1)[0].1, "2*m");
    }
}
