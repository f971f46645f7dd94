//! Mode shapes: each eigenvalue substituted into (K - lambda M) X = 0, the unit component
//! and the solved shape, the normalised mode exactly and numerically, the modal matrix and
//! a figure of the modes.

use super::{list, matrix, nodes, Context};
use crate::block::{b, m, note, para, prose, t, Block, Figure, Inline, Line};
use crate::figures::{End, Ends, Kind, Leg, ModeShapes, ModeTrace};
use crate::math::{
    exact, grid, indexed, named_matrix, named_vector, number, number_tuple, op, row, short, sub,
    sup, sym, tuple, Fence, Math, Op,
};
use crate::note::NoteCode;
use crate::render::tex::{visible_width, Tex, LINE_WIDTH};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_analysis::{Lumped, Mode};
use mdof_input::schema::Normalisation;
use mdof_input::schema::{Support, System};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `mode_shapes`: the mode shapes, numeric and exact.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ModeShapesJson {
    /// `max` (largest component 1), `first` (first non-zero component 1) or `mass` (u^T M u = 1).
    pub normalisation: String,
    /// The numeric modes, one list per mode; null when a parameter has no value.
    pub modes: Option<Vec<Vec<f64>>>,
    /// Each mode exactly in the parameters, normalised; null where it has no closed form.
    pub exact: Vec<Option<Vec<String>>>,
    /// Each mode exactly at the parameter values; null without values or closed form.
    pub exact_value: Vec<Option<Vec<String>>>,
    /// The exact solution of (K - lambda M) X = 0 with its first non-zero component 1,
    /// before normalisation; null where there is none.
    pub unit: Vec<Option<Vec<String>>>,
    /// The nodes of each numeric mode (a chain, or a bar in bounce and pitch); null where
    /// nodes are not defined simply or there are no numbers.
    pub nodes: Vec<Option<Vec<nodes::NodeJson>>>,
    /// For a model given by files: each output coordinate's row of the modal matrix (one
    /// value per mode); null otherwise.
    pub at_outputs: Option<Vec<ModeRowJson>>,
}

/// An entry of `mode_shapes.at_outputs`: one output coordinate across the modes.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ModeRowJson {
    /// The output coordinate.
    pub coordinate: String,
    /// The component of each mode at the coordinate, in the order of the modes.
    pub values: Vec<f64>,
}

pub(super) fn normalisation_rule(n: Normalisation) -> &'static str {
    match n {
        Normalisation::Max => "scaled so that the largest component is 1 in magnitude",
        Normalisation::First => "scaled so that the first component is 1",
        Normalisation::Mass => "scaled so that its modal mass is 1",
    }
}

fn fits(f: &RatFunc) -> bool {
    visible_width(&Tex { digits: 4 }.math(&exact(f))) <= LINE_WIDTH
}

fn first_unit(v: &[RatFunc]) -> Option<Vec<RatFunc>> {
    let first = v.iter().find(|x| !x.is_zero())?;
    v.iter().map(|x| x.div(first)).collect()
}

fn mode_label(r: usize) -> Math {
    Math::Fenced(
        Fence::Brace,
        Box::new(sup(
            sym("X"),
            Math::Fenced(Fence::Paren, Box::new(Math::Int(r as i64 + 1))),
        )),
    )
}

/// Whether two modes belong to the same eigenvalue.
fn same_eigenvalue(a: &Mode, b: &Mode) -> bool {
    match (&a.eigenvalue.symbolic, &b.eigenvalue.symbolic) {
        (Some(x), Some(y)) => x == y,
        _ => {
            a.multiplicity > 1
                && a.multiplicity == b.multiplicity
                && a.eigenvalue.numeric.is_some()
                && {
                    let (x, y) = (
                        a.eigenvalue.numeric.unwrap_or(0.0),
                        b.eigenvalue.numeric.unwrap_or(0.0),
                    );
                    (x - y).abs() <= 1e-9 * x.abs().max(y.abs()).max(1.0)
                }
        }
    }
}

/// M and K with the parameter values substituted exactly, when they all have one.
pub(crate) fn valued_matrices(a: &Lumped) -> Option<(Matrix, Matrix)> {
    if !a.numeric {
        return None;
    }
    let values = a.problem.exact_values();
    let at = |m: &Matrix| m.map(|x| mdof_algebra::calculus::substitute(x, &values));
    Some((at(&a.system.linear.mass), at(&a.system.linear.stiffness)))
}

fn mode_blocks(
    r: usize,
    mode: &Mode,
    (mass, stiffness): (&Matrix, &Matrix),
    at_values: Option<&(Matrix, Matrix)>,
    repeat: usize,
) -> Vec<Block> {
    let mut out = Vec::new();
    let label = indexed("lambda", r + 1);
    // the closed form in the parameters where it is short enough to work with by hand,
    // else the exact value at the parameter values
    let symbolic = mode
        .eigenvalue
        .symbolic
        .as_ref()
        .filter(|e| fits(e) || mode.eigenvalue.at_values.is_none());
    let (lambda, shape, unit) = match (symbolic, &mode.eigenvalue.at_values) {
        (Some(e), _) => (
            Some(e.clone()),
            mode.shape.symbolic.clone().or(mode.shape.at_values.clone()),
            mode.unit_shape.clone(),
        ),
        (None, Some(v)) => {
            let shape = mode.shape.at_values.clone();
            let unit = shape.as_deref().and_then(first_unit);
            (Some(v.clone()), shape, unit)
        }
        (None, None) => (None, None, None),
    };
    let (mass, stiffness) = match (symbolic, at_values) {
        (None, Some((mv, kv))) => (mv, kv),
        _ => (mass, stiffness),
    };
    let numeric = mode.shape.numeric.as_deref().map(number_tuple);
    let heading = b(format!("Mode {}.", r + 1));
    let Some(l) = lambda else {
        match (mode.eigenvalue.numeric, numeric) {
            (Some(v), Some(n)) => {
                out.push(para(vec![
                    heading,
                    t(" With the numeric root "),
                    m(row(vec![label, op(Op::Approx), number(v)])),
                    t(", the mode shape is found numerically:"),
                ]));
                out.push(Block::Display(vec![Line::eq(mode_label(r), n)]));
            }
            _ => out.push(para(vec![
                heading,
                t(" This root has no closed form and the parameters have no values, so its mode shape is not given."),
            ])),
        }
        return out;
    };
    out.push(para(vec![heading, t(" With")]));
    out.push(Block::Display(vec![Line::eq(label.clone(), exact(&l))]));
    let pencil = stiffness.sub(&mass.scale(&l));
    out.push(Block::Display(vec![Line::eq(
        row(vec![
            named_matrix("K"),
            op(Op::Minus),
            label,
            named_matrix("M"),
        ]),
        matrix(&pencil),
    )]));
    if let Some(u) = &unit {
        let k = u.iter().position(|x| !x.is_zero()).unwrap_or(0);
        if repeat == 0 {
            out.push(para(vec![
                t("Setting "),
                m(row(vec![indexed("X", k + 1), op(Op::Eq), Math::Int(1)])),
                t(" and solving the remaining rows gives"),
            ]));
        } else {
            out.push(para(vec![
                t("The eigenvalue is repeated, so these equations have more than one independent solution: one M-orthogonal to the mode above (by Gram-Schmidt), with "),
                m(row(vec![indexed("X", k + 1), op(Op::Eq), Math::Int(1)])),
                t(", is"),
            ]));
        }
        out.push(Block::Display(vec![Line::eq(named_vector("X"), tuple(u))]));
    }
    match (&shape, numeric) {
        (Some(x), Some(n)) => {
            out.push(para(vec![t("and normalised")]));
            // integers need no decimals; other rationals equal theirs; surds approximate
            let line = Line::eq(mode_label(r), tuple(x));
            let integers = x
                .iter()
                .all(|e| e.as_constant().is_some_and(|q| q.is_integer()));
            let rational = x.iter().all(RatFunc::is_constant);
            out.push(Block::Display(vec![match (integers, rational) {
                (true, _) => line,
                (false, true) => line.then(Op::Eq, n),
                (false, false) => line.then(Op::Approx, n),
            }]));
        }
        (Some(x), None) => {
            out.push(para(vec![t("and normalised")]));
            out.push(Block::Display(vec![Line::eq(mode_label(r), tuple(x))]));
        }
        (None, Some(n)) => {
            out.push(para(vec![t("and normalised (numerically)")]));
            out.push(Block::Display(vec![Line::eq(mode_label(r), n)]));
        }
        (None, None) => {}
    }
    out
}

/// Modes worked in full in the keys: all, or the first few of a large problem.
fn worked(a: &Lumped) -> usize {
    if super::large(&a.problem) {
        3
    } else {
        a.modes.len()
    }
}

/// Where each mode has its nodes, in words.
fn nodes_blocks(a: &Lumped) -> Vec<Block> {
    let layout = nodes::layout(a);
    if layout == nodes::Layout::Other {
        return Vec::new();
    }
    let geometry = nodes::geometry(a, layout);
    let mut items = Vec::new();
    for (r, mode) in a.modes.iter().enumerate().take(worked(a)) {
        let Some(list) = nodes::nodes(layout, &geometry, mode) else {
            continue;
        };
        let mut line = vec![b(format!("Mode {}:", r + 1)), t(" ")];
        let words: Vec<Vec<Inline>> = list
            .iter()
            .map(|n| node_words(a, layout, &geometry, n))
            .collect();
        if words.is_empty() {
            line.push(t("no node."));
        } else {
            for (k, w) in words.into_iter().enumerate() {
                if k > 0 {
                    line.push(t("; "));
                }
                line.extend(w);
            }
            line.push(t("."));
        }
        items.push(line);
    }
    if items.is_empty() {
        return Vec::new();
    }
    let intro = match layout {
        nodes::Layout::BounceAndPitch {
            translation,
            rotation,
        } => {
            let names = super::coordinates(&a.problem);
            vec![
                t("The nodes, the points of the body that do not move: where its displacement "),
                m(row(vec![
                    sym(&names[translation]),
                    op(Op::Plus),
                    sym(&geometry.letter),
                    sym(&names[rotation]),
                ])),
                t(" vanishes, "),
                m(sym(&geometry.letter)),
                t(format!(
                    " measured from {}:",
                    geometry.from.as_deref().unwrap_or("the point whose displacement is y")
                )),
            ]
        }
        _ if worked(a) < a.modes.len() => vec![t(
            "The nodes of these modes, where the displacement changes sign between neighbouring coordinates:",
        )],
        _ => vec![t(
            "The nodes, where the displacement changes sign between neighbouring coordinates:",
        )],
    };
    vec![para(intro), Block::Bullets(items)]
}

/// A coordinate's amplitude by its upper-case name: `y` is Y, `theta` is Theta.
fn upper(name: &str) -> String {
    let mut chars = name.chars();
    chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default()
}

/// A distance with the problem's unit of length, if it has units.
fn length(x: f64, unit: Option<&str>) -> Math {
    match unit {
        Some(u) => crate::math::quantity(number(x), u),
        None => number(x),
    }
}

/// The diagonal mass of coordinate i, when M is diagonal (a chain's masses by name).
fn own_mass(a: &Lumped, i: usize) -> Option<Math> {
    let mass = &a.system.linear.mass;
    let n = mass.rows();
    let diagonal = (0..n).all(|r| (0..n).all(|c| r == c || mass.get(r, c).is_zero()));
    diagonal.then(|| exact(mass.get(i, i)))
}

/// One node in words: its place along the beam or shaft, between which masses of a chain,
/// or its distance on a rigid body from its named point.
fn node_words(
    a: &Lumped,
    layout: nodes::Layout,
    geometry: &nodes::Geometry,
    n: &nodes::NodeJson,
) -> Vec<Inline> {
    let names = super::coordinates(&a.problem);
    let unit = n.unit.as_deref();
    let from = n.from.as_deref().unwrap_or("the first coordinate");
    match (n.after, n.fraction, n.position) {
        (Some(i), Some(0.0), at) => {
            let mut w = vec![m(sym(&names[i - 1])), t(" does not move")];
            if let Some(x) = at {
                w.extend([t(" ("), m(length(x, unit)), t(format!(" from {from})"))]);
            }
            w
        }
        (Some(i), Some(_), Some(x)) => vec![
            t("between "),
            m(sym(&names[i - 1])),
            t(" and "),
            m(sym(&names[i])),
            t(", "),
            m(length(x, unit)),
            t(format!(" from {from}")),
        ],
        (Some(i), Some(f), None) => {
            let mut w = vec![
                t("between "),
                m(sym(&names[i - 1])),
                t(" and "),
                m(sym(&names[i])),
            ];
            if let (Some(p), Some(q)) = (own_mass(a, i - 1), own_mass(a, i)) {
                let what = if nodes::is_angle(&names[i - 1]) {
                    "discs"
                } else {
                    "masses"
                };
                w.extend([t(format!(" (the {what} ")), m(p), t(" and "), m(q), t(")")]);
            }
            w.extend([
                t(", "),
                m(short(f)),
                t(" of the way from "),
                m(sym(&names[i - 1])),
            ]);
            w
        }
        (_, _, Some(x)) => {
            let nodes::Layout::BounceAndPitch {
                translation,
                rotation,
            } = layout
            else {
                return vec![m(length(x, unit)), t(format!(" from {from}"))];
            };
            if x == 0.0 {
                return vec![t(format!("at {from}: the body turns about it"))];
            }
            let side = if x > 0.0 { "raises" } else { "lowers" };
            vec![
                m(length(x.abs(), unit)),
                t(format!(" from {from}, on the side a positive ")),
                m(sym(&names[rotation])),
                t(format!(" {side} (")),
                m(row(vec![
                    sym(&geometry.letter),
                    op(Op::Eq),
                    crate::math::frac(
                        row(vec![op(Op::Minus), sym(upper(&names[translation]))]),
                        sym(upper(&names[rotation])),
                    ),
                    op(Op::Eq),
                    length(x, unit),
                ])),
                t(")"),
            ]
        }
        _ => vec![t("none: the body moves without turning")],
    }
}

fn modal_matrix(modes: &[Mode]) -> Option<Math> {
    let n = modes.len();
    if n == 0 {
        return None;
    }
    let numeric: Option<Vec<&Vec<f64>>> = modes.iter().map(|x| x.shape.numeric.as_ref()).collect();
    if let Some(nm) = numeric {
        return Some(grid(Fence::Bracket, n, n, |i, j| short(nm[j][i])));
    }
    let exact_modes: Option<Vec<&Vec<RatFunc>>> = modes.iter().map(|x| x.shape.exact()).collect();
    exact_modes.map(|e| grid(Fence::Bracket, n, n, |i, j| exact(&e[j][i])))
}

/// The modes as numbers to draw: numeric, or exact numbers (surds included).
fn traces(a: &Lumped) -> Option<Vec<ModeTrace>> {
    a.modes
        .iter()
        .enumerate()
        .map(|(r, x)| {
            let shape = x.shape.numeric.clone().or_else(|| {
                x.shape
                    .symbolic
                    .as_ref()
                    .and_then(|s| s.iter().map(|c| c.eval_f64(&|_| None)).collect())
            })?;
            Some(ModeTrace {
                label: format!("Mode {}", r + 1),
                hz: if x.rigid { Some(0.0) } else { x.hz() },
                shape,
            })
        })
        .collect::<Option<Vec<_>>>()
        .filter(|t| !t.is_empty())
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    if super::one_degree::applies(a) {
        return Vec::new();
    }
    let mut out = vec![Block::Heading(cx.sub(), "Mode shapes".into())];
    out.push(para(vec![
        t("Each eigenvalue is substituted back into "),
        m(row(vec![
            Math::Fenced(
                Fence::Paren,
                Box::new(row(vec![
                    named_matrix("K"),
                    op(Op::Minus),
                    sub(sym("lambda"), sym("r")),
                    named_matrix("M"),
                ])),
            ),
            named_vector("X"),
            op(Op::Eq),
            Math::Int(0),
        ])),
        t("; one component is set to 1 and the others solved for; the mode is then "),
        t(normalisation_rule(a.normalisation())),
        t(", with its first non-zero component positive."),
    ]));
    out.extend(worked_modes(a));
    let depends = a.solution.is_none()
        && a.normalisation() == Normalisation::Max
        && a.modes.iter().any(|m| {
            m.shape
                .symbolic
                .as_ref()
                .is_some_and(|s| s.iter().any(|c| !c.vars().iter().all(|v| v.is_numeric())))
        });
    if depends {
        out.push(note(
            NoteCode::NormalisationDependsOnValues,
            "mode_shapes.normalisation",
            "The component set to 1 in a mode in the parameters is the largest when every parameter is 1; for other values another component may be larger.",
        ));
    }
    if a.modes.iter().any(|m| m.multiplicity > 1) {
        out.push(note(
            NoteCode::RepeatedEigenvalue,
            "mode_shapes.exact",
            "A repeated eigenvalue has a space of modes: the modes given for it are one M-orthogonal basis of that space.",
        ));
    }
    out.extend(nodes_blocks(a));
    let long: Vec<String> = a
        .modes
        .iter()
        .enumerate()
        .filter(|(_, x)| {
            x.eigenvalue.at_values.is_some()
                && x.eigenvalue.symbolic.as_ref().is_some_and(|e| !fits(e))
        })
        .map(|(r, _)| (r + 1).to_string())
        .collect();
    if !long.is_empty() {
        out.push(note(
            NoteCode::LongForm,
            "mode_shapes.exact",
            format!(
                "The closed form of mode {} in the parameters is too long to work by hand here, so the mode is worked at the parameter values; its closed form is in {}.",
                long.join(", "),
                super::IN_FULL
            ),
        ));
    }
    if a.checks.symbolic_shapes_degenerate {
        let mut paths = vec!["mode_shapes.exact"];
        paths.extend(super::gaps::from_exact_shapes(a));
        out.push(crate::block::remark(
            NoteCode::DegenerateAtValues,
            &paths,
            "A mode shape in the parameters does not hold at the given values (a denominator vanishes there); that mode is given at the values instead.",
        ));
    }
    // modes whose exact components are numbers are given in numbers already
    let numbers_already = !a.modes.is_empty()
        && a.modes.iter().all(|m| {
            m.shape
                .symbolic
                .as_ref()
                .is_some_and(|s| s.iter().all(|x| x.as_constant().is_some()))
        });
    if a.solution.is_none() {
        out.push(note(
            NoteCode::NoValues,
            "mode_shapes.modes",
            if numbers_already {
                "Some parameters have no value: the mode shapes are the exact numbers above, but what depends on the parameters (the modal masses, the numeric checks) is not given in numbers."
            } else {
                "Some parameters have no value, so the mode shapes are not given in numbers."
            },
        ));
    }
    if let Some(phi) = modal_matrix(&a.modes) {
        out.push(para(vec![t("The modal matrix (columns are the modes) is")]));
        out.push(Block::Display(vec![Line::eq(named_matrix("Phi"), phi)]));
    }
    out.extend(figure(a, cx));
    out
}

/// Each mode worked (all, or the first few of a large problem), with what a repeated
/// eigenvalue means.
fn worked_modes(a: &Lumped) -> Vec<Block> {
    let lin = &a.system.linear;
    let mut out = Vec::new();
    let valued = valued_matrices(a);
    let worked = worked(a);
    if worked < a.modes.len() {
        out.push(super::abridged_note(&[
            "mode_shapes.modes",
            "mode_shapes.exact",
        ]));
        out.push(prose(format!(
            "The first {worked} modes are worked below; the others are found the same way and are in the modal matrix."
        )));
    }
    for (r, mode) in a.modes.iter().enumerate().take(worked) {
        let repeat = (0..r)
            .filter(|&s| same_eigenvalue(&a.modes[s], mode))
            .count();
        out.extend(mode_blocks(
            r,
            mode,
            (&lin.mass, &lin.stiffness),
            valued.as_ref(),
            repeat,
        ));
        if mode.multiplicity > 1 && repeat + 1 == mode.multiplicity {
            let first = r + 1 - mode.multiplicity;
            out.push(para(vec![
                t(format!(
                    "The eigenvalue of modes {} to {} is a root of multiplicity {}: its modes span a {}-dimensional space, and any combination of them is also a mode; the ones above are one M-orthogonal choice.",
                    first + 1,
                    r + 1,
                    mode.multiplicity,
                    mode.multiplicity
                )),
            ]));
        }
    }
    out
}

/// The figure of the modes.
fn figure(a: &Lumped, cx: &Context) -> Option<Block> {
    let traces = traces(a)?;
    let names = super::coordinates(&a.problem);
    let (kind, ends) = kind(a);
    let caption = match &kind {
        Kind::Chain => "Mode shapes: the displacement of each coordinate, scaled to the largest.",
        Kind::Points => "Mode shapes: the displacement of each coordinate on its stem, scaled to the largest; not joined, as the coordinates are not neighbours along a line.",
        Kind::Beam { .. } => "Mode shapes: the beam's deflected line through its masses at their stations, scaled to the largest deflection.",
        Kind::Shaft => "Mode shapes: each disc turned by its rotation (the spoke upright at rest), the largest by 60 degrees.",
        Kind::Body { legs, .. } if legs.iter().any(|l| l.wheel.is_some()) => "Mode shapes: the body displaced (dashed at rest) on its suspension springs, the wheels on their tyres, body and wheels to one scale, the largest displacement the same in each mode, the body's node ringed.",
        Kind::Body { legs, .. } if !legs.is_empty() => "Mode shapes: the body displaced (dashed at rest) on its springs, scaled to the largest displacement, its node ringed.",
        Kind::Body { .. } => "Mode shapes: the body displaced (dashed at rest), scaled to the largest displacement, its node ringed.",
    };
    let chart = ModeShapes {
        coordinates: &names,
        modes: &traces,
        kind,
        ends,
        ..Default::default()
    };
    Some(Block::Figure(Figure {
        name: format!("{}-modes", cx.figure_prefix),
        caption: caption.into(),
        scene: chart.scene(),
    }))
}

/// What the mode-shape figure draws: a rigid body in bounce and pitch as the body, a
/// beam's deflected line, a shaft's discs turned, a chain's masses; and what holds the
/// ends.
fn kind(a: &Lumped) -> (Kind, Ends) {
    let value = |v| a.values.get(v);
    let number = |f: &RatFunc| f.eval_f64(&|v| Some(value(v).unwrap_or(1.0)));
    let units = super::coordinate_units(a);
    match (&a.problem.system, super::nodes::layout(a)) {
        (
            _,
            nodes::Layout::BounceAndPitch {
                translation,
                rotation,
            },
        ) => {
            let legs = body_legs(a, translation, rotation);
            let extent = body_extent(a, translation, rotation, &legs);
            (
                Kind::Body {
                    translation,
                    rotation,
                    extent,
                    legs,
                },
                Ends::FREE,
            )
        }

        (System::Beam(spec), _) => {
            let Some(model) = a.system.beam.as_ref() else {
                return (Kind::Chain, Ends::FREE);
            };
            let stations: Option<Vec<f64>> = model.stations.iter().map(|s| number(&s.at)).collect();
            let length = number(&model.length);
            let ends = match spec.support {
                Support::Cantilever => Ends {
                    left: End::Clamped,
                    right: End::Free,
                },
                Support::SimplySupported => Ends {
                    left: End::Supported,
                    right: End::Supported,
                },
                Support::ClampedClamped => Ends::CLAMPED,
            };
            match (stations, length) {
                (Some(stations), Some(length)) if length > 0.0 => {
                    (Kind::Beam { stations, length }, ends)
                }
                _ => (Kind::Chain, ends),
            }
        }
        (_, nodes::Layout::Chain) => {
            let kind = if units.iter().all(|u| *u == Some("rad")) {
                Kind::Shaft
            } else {
                Kind::Chain
            };
            (kind, chain_ends(a, &number))
        }
        _ => match body_on_wheels(a) {
            Some((translation, rotation, legs)) => {
                let extent = body_extent(a, translation, rotation, &legs);
                (
                    Kind::Body {
                        translation,
                        rotation,
                        extent,
                        legs,
                    },
                    Ends::FREE,
                )
            }
            None => (Kind::Points, Ends::FREE),
        },
    }
}

/// What holds a chain's ends: an end coordinate whose row of K sums to more than zero
/// is tied to the ground (a spring to a wall), drawn clamped at zero.
fn chain_ends(a: &Lumped, number: &dyn Fn(&RatFunc) -> Option<f64>) -> Ends {
    let k = &a.system.linear.stiffness;
    let n = k.rows();
    let held = |i: usize| {
        let row: Option<Vec<f64>> = (0..n).map(|j| number(k.get(i, j))).collect();
        row.is_some_and(|r| {
            let scale = r.iter().fold(0.0f64, |m, x| m.max(x.abs()));
            r.iter().sum::<f64>() > 1e-9 * scale
        })
    };
    let end = |i: usize| if held(i) { End::Clamped } else { End::Free };
    if n == 0 {
        return Ends::FREE;
    }
    Ends {
        left: end(0),
        right: end(n - 1),
    }
}

/// The ends of a rigid body, x from the reference point of its translation: the points
/// its legs stand at, else those of a uniform bar of the same mass and moment of inertia
/// (half-length sqrt(3) times the radius of gyration), centred on it.
fn body_extent(a: &Lumped, t: usize, r: usize, legs: &[Leg]) -> (f64, f64) {
    let value = |v| a.values.get(v);
    let number = |f: &RatFunc| f.eval_f64(&|v| Some(value(v).unwrap_or(1.0)));
    let (lo, hi) = legs
        .iter()
        .fold((0.0f64, 0.0f64), |(lo, hi), l| (lo.min(l.at), hi.max(l.at)));
    if hi - lo > 0.0 {
        return (lo, hi);
    }
    let mass = &a.system.linear.mass;
    let (mt, mr) = (number(mass.get(t, t)), number(mass.get(r, r)));
    let gyration = match (mt, mr) {
        (Some(mt), Some(mr)) if mt > 0.0 && mr > 0.0 => (mr / mt).sqrt(),
        _ => 1.0,
    };
    let half = 3f64.sqrt() * gyration;
    (-half, half)
}

/// x along the body of a point `c_t t + c_r theta` (its displacement is c_t (t + x theta)),
/// at the values (1 for a parameter without one); None off the body.
fn on_body(coefficients: &[RatFunc], t: usize, r: usize, a: &Lumped) -> Option<f64> {
    let number = |f: &RatFunc| f.eval_f64(&|v| Some(a.values.get(v).unwrap_or(1.0)));
    let (ct, cr) = (number(coefficients.get(t)?)?, number(coefficients.get(r)?)?);
    let others = coefficients
        .iter()
        .enumerate()
        .any(|(i, c)| i != t && i != r && !c.is_zero());
    (ct.abs() > 1e-12 && !others).then(|| cr / ct)
}

/// The one coordinate a point is (its coefficient on the others zero), if it is one.
fn single(coefficients: &[RatFunc]) -> Option<usize> {
    let mut it = coefficients
        .iter()
        .enumerate()
        .filter(|(_, c)| !c.is_zero());
    let (i, _) = it.next()?;
    it.next().is_none().then_some(i)
}

/// What a rigid body stands on: an element network's springs and dampers from a point
/// of the body to the ground or to a wheel; the squared stretches `(y - a theta)^2` of
/// the potential energy as typed. Left to right, one leg a point.
fn body_legs(a: &Lumped, t: usize, r: usize) -> Vec<Leg> {
    use mdof_input::elements::End as At;
    let mut legs: Vec<Leg> = Vec::new();
    match &a.problem.system {
        System::Elements(el) => {
            for c in el.connectors() {
                for (here, there) in [(&c.from, &c.to), (&c.to, &c.from)] {
                    let At::Point(p) = here else { continue };
                    let Some(x) = on_body(&p.coefficients, t, r, a) else {
                        continue;
                    };
                    let wheel = match there {
                        At::Point(q) => match single(&q.coefficients) {
                            Some(w) if w != t && w != r => Some(w),
                            _ => continue,
                        },
                        _ => None,
                    };
                    legs.push(Leg { at: x, wheel });
                }
            }
        }
        System::Energies(e) => {
            let mut squares = Vec::new();
            squared(&e.potential.tree, &mut squares);
            let coordinates = &a.problem.coordinates;
            for base in squares {
                let coefficients: Vec<RatFunc> = coordinates
                    .iter()
                    .map(|c| mdof_algebra::calculus::partial(&base, c.var))
                    .collect();
                if let Some(x) = on_body(&coefficients, t, r, a) {
                    legs.push(Leg { at: x, wheel: None });
                }
            }
        }
        _ => {}
    }
    legs.sort_by(|p, q| p.at.total_cmp(&q.at));
    legs.dedup_by(|q, p| {
        let same = (q.at - p.at).abs() < 1e-9;
        if same && p.wheel.is_none() {
            p.wheel = q.wheel;
        }
        same
    });
    legs
}

/// The bases of the squares (`(...)^2`) of an energy as typed, each as a value.
fn squared(tree: &mdof_algebra::parse::Expr, out: &mut Vec<RatFunc>) {
    use mdof_algebra::parse::ExprKind as K;
    match &tree.kind {
        K::Pow(base, power) => {
            if matches!(&power.kind, K::Number(q) if *q == mdof_algebra::poly::q_int(2)) {
                let value = mdof_algebra::canon::canonical(base, &mut |n, _, _| {
                    Ok(mdof_algebra::Var::symbol(n))
                });
                if let Ok(v) = value {
                    out.push(v);
                }
            }
            squared(base, out);
        }
        K::Neg(x) | K::Call(_, x) => squared(x, out),
        K::Add(x, y) | K::Sub(x, y) | K::Mul(x, y) | K::Div(x, y) => {
            squared(x, out);
            squared(y, out);
        }
        K::Number(_) | K::Symbol(..) => {}
    }
}

/// A body on wheels (a half car): an element network with one rotation, the translation
/// its points share, and every other coordinate a wheel, a translation joined to a point
/// of the body. None for anything else.
fn body_on_wheels(a: &Lumped) -> Option<(usize, usize, Vec<Leg>)> {
    let coordinates = &a.problem.coordinates;
    let angles: Vec<usize> = (0..coordinates.len())
        .filter(|&i| nodes::is_angle(&coordinates[i].name))
        .collect();
    let [r] = angles.as_slice() else {
        return None;
    };
    let System::Elements(el) = &a.problem.system else {
        return None;
    };
    // the translation of the body: the other coordinate of a point that turns with it
    let t = el.connectors().find_map(|c| {
        [&c.from, &c.to].into_iter().find_map(|e| match e {
            mdof_input::elements::End::Point(p)
                if p.coefficients.get(*r).is_some_and(|c| !c.is_zero()) =>
            {
                p.coefficients
                    .iter()
                    .enumerate()
                    .find(|(i, c)| *i != *r && !c.is_zero())
                    .map(|(i, _)| i)
            }
            _ => None,
        })
    })?;
    let legs = body_legs(a, t, *r);
    let wheels: Vec<usize> = legs.iter().filter_map(|l| l.wheel).collect();
    let every = (0..coordinates.len()).all(|i| i == t || i == *r || wheels.contains(&i));
    (coordinates.len() > 2 && every).then_some((t, *r, legs))
}

/// The mode shapes in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The mode shapes: in numbers, exactly in the parameters and at the values, and their
    /// nodes.
    pub mode_shapes: Option<ModeShapesJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let all_numeric = !a.modes.is_empty() && a.modes.iter().all(|x| x.shape.numeric.is_some());
    let mode_shapes = Some(ModeShapesJson {
        normalisation: a.normalisation().name().to_string(),
        modes: all_numeric.then(|| {
            a.modes
                .iter()
                .filter_map(|x| x.shape.numeric.clone())
                .collect()
        }),
        exact: a
            .modes
            .iter()
            .map(|x| x.shape.symbolic.as_deref().map(list))
            .collect(),
        exact_value: a
            .modes
            .iter()
            .map(|x| x.shape.at_values.as_deref().map(list))
            .collect(),
        unit: a
            .modes
            .iter()
            .map(|x| x.unit_shape.as_deref().map(list))
            .collect(),
        nodes: {
            // the layout once (it reads all of K), not once per mode
            let layout = nodes::layout(a);
            let geometry = nodes::geometry(a, layout);
            a.modes
                .iter()
                .map(|x| nodes::nodes(layout, &geometry, x))
                .collect()
        },
        at_outputs: None,
    });
    Fragment { mode_shapes }
}
