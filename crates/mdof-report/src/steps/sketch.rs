//! What an element network is: a sketch of the system (masses as blocks, springs as
//! zigzags, dampers as dashpots, the ground hatched, the coordinates as arrows) and the
//! table of its elements, with each stiffness formula worked, so that a student sees where
//! each number comes from. Part of the question.

use super::Context;
use crate::block::{b, m, para, t, table, Block, Figure, Inline};
use crate::math::{exact, frac, int, op, row, short, sup, sym, Math, Op};
use crate::network;
use mdof_analysis::Lumped;
use mdof_input::elements::{Connector, ConnectorKind, Elements, Formula, InertiaKind};
use mdof_input::schema::{Expression, System};
use mdof_model::mechanics::elements::is_rotational;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `elements.masses`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct MassJson {
    /// `mass` or `inertia`.
    pub kind: String,
    /// The coordinate it moves with, and the place as typed (`theta2`, `n*theta2`).
    pub coordinate: String,
    /// The place as typed (`theta2`, `n*theta2`).
    pub at: String,
    /// As typed.
    pub value: String,
    /// The mass's description, as given; null without one.
    pub name: Option<String>,
}

/// A spring's stiffness formula (`elements.springs[].formula`).
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FormulaJson {
    /// `axial`, `torsion` or `bending`.
    pub kind: String,
    /// For bending: `cantilever`, `fixed-guided`, `simply-supported`, `clamped-clamped`.
    pub support: Option<String>,
    /// `E*A/L`, `G*J/L`, `3*EI/L^3`.
    pub formula: String,
    /// The inputs as typed, by name.
    pub inputs: Vec<FormulaInputJson>,
}

/// An input of a stiffness formula.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FormulaInputJson {
    /// An input of the stiffness formula (`E`, `A`, `L`).
    pub name: String,
    /// Its value as typed.
    pub value: String,
}

/// An entry of `elements.springs` or `elements.dampers`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ConnectorJson {
    /// The element's label, as in `newton[].forces[].element`.
    pub element: String,
    /// `ground`, a coordinate, a point (`y - l1*theta`) or a moving ground (`h`), as typed.
    pub from: String,
    /// The other end, as `from`.
    pub to: String,
    /// The stiffness or damping coefficient, exactly (a formula's result).
    pub value: String,
    /// The stiffness formula, for a spring given by one; null otherwise.
    pub formula: Option<FormulaJson>,
    /// The element's description, as given; null without one.
    pub name: Option<String>,
}

/// An entry of `elements.forces`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ForceJson {
    /// The element's label, as in `newton[].forces[].element`.
    pub element: String,
    /// Where it acts: a coordinate or a point, as typed.
    pub at: String,
    /// The force as typed (in t where it depends on it).
    pub force: String,
    /// The force's description, as given; null without one.
    pub name: Option<String>,
}

/// `elements`: the element network as given.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ElementsJson {
    /// The masses and inertias, as given.
    pub masses: Vec<MassJson>,
    /// The springs, as given, with their stiffness (from a formula where given).
    pub springs: Vec<ConnectorJson>,
    /// The dampers, as given.
    pub dampers: Vec<ConnectorJson>,
    /// The applied forces, as given.
    pub forces: Vec<ForceJson>,
    /// The moving grounds (base-motion parameters), in order of use.
    pub base_motions: Vec<String>,
}

fn typed(e: &Expression) -> Math {
    network::typed(e)
}

/// A value as typed: a quantity with its unit, or an expression.
fn value(e: &Expression) -> Math {
    match mdof_input::units::split_quantity(&e.text) {
        Some((n, u)) => Math::Row(vec![
            Math::Literal(e.text[..n].trim().to_string()),
            Math::Unit(e.text[u..].trim().to_string()),
        ]),
        None => typed(e),
    }
}

/// The formula, its inputs, and its value: `k = E A/L = (210 GPa)(80 mm^2)/(0.25 m) = ...`.
fn formula_math(a: &Lumped, c: &Connector, f: &Formula, rotational: bool) -> Math {
    let (_, inputs) = f.inputs();
    let symbolic = match f {
        Formula::Axial { .. } => frac(row(vec![sym("E"), sym("A")]), sym("L")),
        Formula::Torsion { .. } => frac(row(vec![sym("G"), sym("J")]), sym("L")),
        Formula::Bending { support, .. } => frac(
            row(vec![int(support.coefficient() as usize), sym("EI")]),
            sup(sym("L"), int(3)),
        ),
    };
    let at = |k: usize| inputs.get(k).map(|(_, e)| value(e)).unwrap_or(Math::Int(0));
    // an input in brackets unless it is one symbol
    let simple = |k: usize| {
        inputs.get(k).is_some_and(|(_, e)| {
            let t = e.text.trim();
            t.chars().all(|c| c.is_ascii_alphanumeric() || c == '_')
        })
    };
    let paren = |x: Math| Math::Fenced(crate::math::Fence::Paren, Box::new(x));
    let at = |k: usize| if simple(k) { at(k) } else { paren(at(k)) };
    let substituted = match f {
        Formula::Axial { .. } | Formula::Torsion { .. } => frac(row(vec![at(0), at(1)]), at(2)),
        Formula::Bending { support, .. } => frac(
            row(vec![int(support.coefficient() as usize), at(0)]),
            sup(at(1), int(3)),
        ),
    };
    let mut items = vec![symbolic, op(Op::Eq), substituted];
    let values = a.problem.exact_values();
    let exact_value = mdof_algebra::calculus::substitute(&c.value, &values);
    match exact_value.eval_f64(&|_| None) {
        Some(x) => {
            let unit = if rotational { "N m/rad" } else { "N/m" };
            items.extend([
                op(Op::Eq),
                Math::Row(vec![short(x), Math::Unit(unit.into())]),
            ]);
        }
        None => items.extend([op(Op::Eq), exact(&c.value)]),
    }
    row(items)
}

/// An end as typed, compactly: `ground`, `h (moving)`, `x1`, `y - l1 theta`.
fn end(e: &mdof_input::elements::End) -> Vec<Inline> {
    use mdof_input::elements::End;
    match e {
        End::Ground => vec![t("ground")],
        End::Base { name, .. } => vec![m(sym(name)), t(" (moving)")],
        End::Point(p) => vec![m(typed(&p.expr))],
    }
}

fn ends(c: &Connector) -> Vec<Inline> {
    let mut out = end(&c.from);
    out.push(t(" to "));
    out.extend(end(&c.to));
    out
}

fn rows(a: &Lumped, el: &Elements) -> Vec<Vec<Vec<Inline>>> {
    let mut rows = Vec::new();
    for x in &el.masses {
        let what = match x.kind {
            InertiaKind::Mass => "mass",
            InertiaKind::Inertia => "inertia",
        };
        rows.push(vec![
            vec![t(what)],
            vec![t("at "), m(typed(&x.at))],
            vec![m(value(&x.value))],
            vec![t(x.name.clone().unwrap_or_default())],
        ]);
    }
    for (kind, list) in [
        (ConnectorKind::Spring, &el.springs),
        (ConnectorKind::Damper, &el.dampers),
    ] {
        for (k, c) in list.iter().enumerate() {
            let label = network::connector(&a.problem, el, kind, k);
            let rotational = is_rotational(c, &a.problem, el);
            let letter = match kind {
                ConnectorKind::Spring => "k",
                ConnectorKind::Damper => "c",
            };
            let v = match (&c.typed, &c.formula) {
                (Some(e), _) => vec![m(value(e))],
                (None, Some(f)) => vec![m(row(vec![
                    sym(letter),
                    op(Op::Eq),
                    formula_math(a, c, f, rotational),
                ]))],
                (None, None) => vec![m(exact(&c.value))],
            };
            // the description has its own column
            let first = match &label.math {
                Math::Text(_) => vec![t(label.text.clone())],
                symbol => vec![t(format!("{} ", label.kind)), m(symbol.clone())],
            };
            // a description that names the element is not repeated
            let description = match &label.math {
                Math::Text(_) => String::new(),
                _ => c.name.clone().unwrap_or_default(),
            };
            rows.push(vec![first, ends(c), v, vec![t(description)]]);
        }
    }
    for f in &el.forces {
        rows.push(vec![
            vec![t("force")],
            vec![t("at "), m(typed(&f.at.expr))],
            vec![m(typed(&f.force))],
            vec![t(f.name.clone().unwrap_or_default())],
        ]);
    }
    rows
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    if let System::Beam(spec) = &a.problem.system {
        return beam_figure(a, spec, cx).into_iter().collect();
    }
    let System::Elements(el) = &a.problem.system else {
        return Vec::new();
    };
    let mut out = Vec::new();
    if let Some(f) = figure(a, el, cx) {
        out.push(f);
    }
    out.push(para(vec![
        b("Elements."),
        t(" Each end is the ground, a coordinate or a point of a body; a spring's elongation is the displacement of its second end less that of its first."),
    ]));
    let header = vec![
        vec![t("Element")],
        vec![t("Between")],
        vec![t("Value")],
        vec![t("Description")],
    ];
    out.extend(table(header, super::abridged_rows(rows(a, el))));
    out
}

/// A beam's sketch: its supports and its lumped masses at their stations.
fn beam_figure(a: &Lumped, spec: &mdof_input::schema::BeamSpec, cx: &Context) -> Option<Block> {
    let model = a.system.beam.as_ref()?;
    let value = |v| a.values.get(v);
    let stations: Vec<(f64, String)> = model
        .stations
        .iter()
        .map(|st| {
            let at = st
                .at
                .eval_f64(&|v| Some(value(v).unwrap_or(1.0)))
                .unwrap_or(0.0);
            (at, super::s(&st.mass()))
        })
        .collect();
    let sketch = crate::figures::sketch::beam(&a.problem, spec, &stations, &value)?;
    Some(Block::Figure(Figure {
        name: format!("{}-sketch", cx.figure_prefix),
        caption: "The beam: its supports, the lumped masses at their stations, the coordinates as arrows.".into(),
        scene: sketch,
    }))
}

fn figure(a: &Lumped, el: &Elements, cx: &Context) -> Option<Block> {
    let sketch = crate::figures::sketch::of(&a.problem, el, &|v| a.values.get(v))?;
    Some(Block::Figure(Figure {
        name: format!("{}-sketch", cx.figure_prefix),
        caption: format!(
            "The system: {}, the ground hatched, the coordinates as arrows.",
            if el.dampers.is_empty() {
                "masses and springs"
            } else {
                "masses, springs and dampers"
            }
        ),
        scene: sketch,
    }))
}

/// The element network in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The element network as given, for `[elements]` input; null otherwise.
    pub elements: Option<ElementsJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let System::Elements(el) = &a.problem.system else {
        return Fragment::default();
    };
    let p = &a.problem;
    let connectors = |kind: ConnectorKind, list: &[Connector]| -> Vec<ConnectorJson> {
        list.iter()
            .enumerate()
            .map(|(k, c)| ConnectorJson {
                element: network::connector(&a.problem, el, kind, k).text,
                from: network::end_text(&c.from),
                to: network::end_text(&c.to),
                value: super::s(&c.value),
                formula: c.formula.as_ref().map(|f| {
                    let (kind, inputs) = f.inputs();
                    FormulaJson {
                        kind: kind.into(),
                        support: match f {
                            Formula::Bending { support, .. } => Some(support.key().into()),
                            _ => None,
                        },
                        formula: f.text(),
                        inputs: inputs
                            .into_iter()
                            .map(|(n, e)| FormulaInputJson {
                                name: n.into(),
                                value: e.text.clone(),
                            })
                            .collect(),
                    }
                }),
                name: c.name.clone(),
            })
            .collect()
    };
    let elements = Some(ElementsJson {
        masses: el
            .masses
            .iter()
            .map(|x| MassJson {
                kind: match x.kind {
                    InertiaKind::Mass => "mass".into(),
                    InertiaKind::Inertia => "inertia".into(),
                },
                coordinate: p.coordinates[x.coordinate].name.clone(),
                at: x.at.text.clone(),
                value: x.value.text.clone(),
                name: x.name.clone(),
            })
            .collect(),
        springs: connectors(ConnectorKind::Spring, &el.springs),
        dampers: connectors(ConnectorKind::Damper, &el.dampers),
        forces: el
            .forces
            .iter()
            .enumerate()
            .map(|(k, f)| ForceJson {
                element: network::force(el, k).text,
                at: f.at.expr.text.clone(),
                force: f.force.text.clone(),
                name: f.name.clone(),
            })
            .collect(),
        base_motions: el.base_motions().into_iter().map(|b| b.0).collect(),
    });
    Fragment { elements }
}
