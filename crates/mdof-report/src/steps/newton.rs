//! Newton's second law, mass by mass, for an element network: the free-body diagram in
//! words and symbols (each element's force, its sign and why), the law `m q'' = sum F`,
//! and the equation rearranged.

use super::Context;
use crate::block::{b, m, para, t, Block, Inline, Line};
use crate::math::{exact, op, paren, row, sym, Math, Op};
use crate::network;
use mdof_analysis::Lumped;
use mdof_input::elements::{ConnectorKind, Elements, InertiaKind};
use mdof_input::schema::System;
use mdof_model::mechanics::elements::{is_rotational, Combo};
use mdof_model::mechanics::newton::{ForceTerm, NewtonEquation, Source};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `newton[].forces`: one element's force on the coordinate.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct NewtonForceJson {
    /// The element: its symbol (`k2`) or its kind and number (`spring 3`).
    pub element: String,
    /// Its force (or moment) on the coordinate, signed: `k2*(x2 - x1)`, `-k1*x1`.
    pub force: String,
}

/// An entry of `newton`: Newton's second law for one coordinate.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct NewtonJson {
    /// The coordinate whose equation this is.
    pub coordinate: String,
    /// The forces of each element on this coordinate, signed.
    pub forces: Vec<NewtonForceJson>,
    /// Newton's second law, `m1*x1'' = -k1*x1 + k2*(x2 - x1) + f1`; rearranged, it is the
    /// coordinate's entry of `equations_of_motion`.
    pub equation: String,
}

/// A combination of names as a formula.
pub(crate) fn combo(c: &Combo) -> Math {
    Math::Combination(c.0.iter().map(|(k, n)| (k.clone(), sym(n))).collect())
}

/// The deformation as the factor of a product: `x1`, `(x2 - x1)`.
fn factor(f: &ForceTerm) -> Math {
    if f.deformation.is_single() {
        combo(&f.deformation)
    } else {
        paren(combo(&f.deformation))
    }
}

/// The sum of the forces as a formula.
pub(crate) fn sum(forces: &[ForceTerm]) -> Math {
    if forces.is_empty() {
        return Math::Int(0);
    }
    Math::Combination(
        forces
            .iter()
            .map(|f| match &f.applied {
                Some(v) if v.num().is_monomial() && v.den().is_one() => {
                    (f.coefficient.clone(), exact(v))
                }
                Some(v) => (f.coefficient.clone(), paren(exact(v))),
                None => (f.coefficient.clone(), factor(f)),
            })
            .collect(),
    )
}

/// One force term as a formula.
fn force_math(f: &ForceTerm) -> Math {
    sum(std::slice::from_ref(f))
}

fn inertia_math(eq: &NewtonEquation, q: &str) -> Math {
    Math::Combination(vec![(eq.mass.clone(), sym(format!("{q}''")))])
}

/// Why each force has its sign, in words: one bullet per element.
fn bullet(a: &Lumped, el: &Elements, eq: &NewtonEquation, f: &ForceTerm) -> Vec<Inline> {
    let p = &a.problem;
    let i = eq.coordinate;
    let q = &p.coordinates[i].name;
    let coordinate_turns = el.rotational[i];
    let mut out = Vec::new();
    let lever_clause = |out: &mut Vec<Inline>, what: &str, torque: bool| {
        out.push(t("; a unit "));
        out.push(m(sym(q)));
        out.push(t(format!(" moves {what} by ")));
        out.push(m(exact(&f.lever)));
        let word = match (coordinate_turns, torque) {
            (true, false) => ", so its moment on ",
            (true, true) => ", so its torque on ",
            (false, _) => ", so its force on ",
        };
        out.push(t(word));
        out.push(m(sym(q)));
        out.push(t(" is "));
    };
    match f.source {
        Source::Spring(k) | Source::Damper(k) => {
            let (kind, c) = match f.source {
                Source::Spring(_) => (ConnectorKind::Spring, &el.springs[k]),
                _ => (ConnectorKind::Damper, &el.dampers[k]),
            };
            let label = network::connector(&a.problem, el, kind, k);
            let turns = is_rotational(c, &a.problem, el);
            let (state, verb, direction) = match (kind, turns, f.compressed) {
                (ConnectorKind::Spring, false, false) => ("is stretched by ", "pulls", " towards "),
                (ConnectorKind::Spring, false, true) => {
                    ("is compressed by ", "pushes", " away from ")
                }
                (ConnectorKind::Spring, true, _) => ("is twisted by ", "turns", " towards "),
                (ConnectorKind::Damper, false, false) => ("extends at ", "drags", " towards "),
                (ConnectorKind::Damper, false, true) => ("closes at ", "pushes", " away from "),
                (ConnectorKind::Damper, true, _) => ("twists at ", "drags", " towards "),
            };
            let direct = f.lever.is_one() || f.lever.neg().is_one();
            out.extend(label.inline());
            out.push(t(format!(" {state}")));
            out.push(m(combo(&f.deformation)));
            out.push(t(format!(" and {verb} ")));
            if direct {
                out.extend(network::body(el, i));
            } else {
                out.push(t("its end"));
            }
            out.push(t(direction));
            out.extend(network::other_end(p, el, c, i));
            if direct {
                out.push(t(": "));
            } else {
                let magnitude = Math::Combination(vec![(c.value.clone(), factor(f))]);
                out.push(t(" with "));
                out.push(m(magnitude));
                lever_clause(&mut out, "that end", turns);
            }
            out.push(m(force_math(f)));
        }
        Source::Force(k) => {
            let label = network::force(el, k);
            out.push(t("the applied force"));
            if let Some(n) = &label.name {
                out.push(t(format!(" ({n})")));
            }
            if f.lever.is_one() {
                out.push(t(": "));
            } else {
                out.push(t(" acts at "));
                out.push(m(network::typed(&el.forces[k].at.expr)));
                lever_clause(&mut out, "that point", false);
            }
            out.push(m(force_math(f)));
        }
    }
    out.push(t(";"));
    out
}

fn heading(a: &Lumped, el: &Elements, i: usize) -> Vec<Inline> {
    let p = &a.problem;
    let q = &p.coordinates[i].name;
    let masses: Vec<&mdof_input::elements::InertiaElement> =
        el.masses.iter().filter(|x| x.coordinate == i).collect();
    let kind = match masses.first().map(|x| x.kind) {
        Some(InertiaKind::Inertia) => "Inertia",
        _ => "Mass",
    };
    let mut out = vec![b(kind), t(" "), m(network::body_math(el, i))];
    out.push(t(if el.rotational[i] {
        ", turned by "
    } else {
        ", displaced by "
    }));
    out.push(m(sym(q)));
    out.push(t(" (free-body diagram):"));
    out
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let (System::Elements(el), Some(net)) = (&a.problem.system, &a.system.network) else {
        return Vec::new();
    };
    let p = &a.problem;
    let mut out = vec![
        Block::Heading(cx.sub(), "Newton's second law".into()),
        para(vec![t(
            "Each coordinate is measured from the static equilibrium (where gravity and the springs' static forces balance), positive in its own direction. The free-body diagram of each mass shows the force of every element attached to it, with its sign; Newton's second law, mass times acceleration equals the sum of the forces (moment of inertia times angular acceleration equals the sum of the moments), gives its equation of motion.",
        )]),
    ];
    if super::large(&a.problem) {
        out.push(super::abridged_note(&["newton"]));
    }
    for k in crate::math::abridged(net.newton.len())
        .into_iter()
        .flatten()
    {
        let eq = &net.newton[k];
        let i = eq.coordinate;
        let q = &p.coordinates[i].name;
        out.push(para(heading(a, el, i)));
        let mut bullets: Vec<Vec<Inline>> = Vec::new();
        for (mass, share) in &eq.inertia {
            let x = &el.masses[*mass];
            if !x.ratio.is_one() {
                bullets.push(vec![
                    m(exact(&x.value.value)),
                    t(" turns with "),
                    m(network::typed(&x.at)),
                    t(": through the ratio its inertia referred to "),
                    m(sym(q)),
                    t(" is "),
                    m(exact(share)),
                    t(";"),
                ]);
            }
        }
        for f in &eq.forces {
            bullets.push(bullet(a, el, eq, f));
        }
        if let Some(last) = bullets.last_mut() {
            if let Some(crate::block::Inline::Text(s)) = last.last_mut() {
                if s == ";" {
                    *s = ".".into();
                }
            }
        }
        if bullets.is_empty() {
            out.push(para(vec![t("No element acts on it: it moves freely.")]));
        } else {
            out.push(Block::Bullets(bullets));
        }
        let rearranged = Math::Combination(
            eq.rearranged
                .terms
                .iter()
                .map(|(c, n)| (c.clone(), sym(n)))
                .collect(),
        );
        out.push(para(vec![t(
            "Newton's second law, rearranged with the unknowns on the left:",
        )]));
        out.push(Block::Display(vec![
            Line::eq(inertia_math(eq, q), sum(&eq.forces)),
            Line::just(row(vec![
                op(Op::Implies),
                rearranged,
                op(Op::Eq),
                exact(&eq.rearranged.rhs),
            ])),
        ]));
    }
    out
}

/// Newton's second law in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// Newton's second law per coordinate, in the order of `coordinates`, for `[elements]`
    /// input; null otherwise.
    pub newton: Option<Vec<NewtonJson>>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let (System::Elements(el), Some(net)) = (&a.problem.system, &a.system.network) else {
        return Fragment::default();
    };
    let newton = Some(
        net.newton
            .iter()
            .map(|eq| NewtonJson {
                coordinate: a.problem.coordinates[eq.coordinate].name.clone(),
                forces: eq
                    .forces
                    .iter()
                    .map(|f| NewtonForceJson {
                        element: match f.source {
                            Source::Spring(k) => {
                                network::connector(&a.problem, el, ConnectorKind::Spring, k).text
                            }
                            Source::Damper(k) => {
                                network::connector(&a.problem, el, ConnectorKind::Damper, k).text
                            }
                            Source::Force(k) => network::force(el, k).text,
                        },
                        force: f.text.clone(),
                    })
                    .collect(),
                equation: eq.law.clone(),
            })
            .collect(),
    );
    Fragment { newton }
}
