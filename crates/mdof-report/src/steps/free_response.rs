//! The free response from the initial conditions of `[initial]`: the modal initial
//! values, each mode's motion, x(t) per coordinate (exact where the modes are), its plot
//! and its self-check.

use super::frequencies::omega_exact;
use super::{presentable, s, Context};
use crate::block::{display, m, note, para, t, table, Block, Figure, Inline, Line};
use crate::figures::history::{History, Panel};
use crate::figures::scene::Label;
use crate::math::{
    bound, column, exact, frac, int, named_matrix, number, op, paren, row, short, sub, sym, text,
    transpose, Fence, Math, Op,
};
use crate::note::NoteCode;
use crate::number::sig;
use crate::render::tex::{visible_width, Tex, LINE_WIDTH};
use mdof_algebra::RatFunc;
use mdof_analysis::Lumped;
use mdof_analysis::{FreeResponse, ModalStart, Motion, Unavailable};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `free_response`: the motion from the initial conditions of `[initial]`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FreeResponseJson {
    /// x(0) per coordinate, exactly in SI units.
    pub displacements: Vec<String>,
    /// x'(0) per coordinate, exactly in SI units.
    pub velocities: Vec<String>,
    /// One per mode, in the order of `mode_shapes.modes`; empty without numbers.
    pub modes: Vec<FreeModeJson>,
    /// a_r = q_r(0) and b_r exactly, one per mode in the order of `mode_shapes.exact`, where
    /// every mode is exact (with or without values); null otherwise.
    pub modal_exact: Option<Vec<FreeModalExactJson>>,
    /// x_i(t) per coordinate, exactly (in `t`); null unless every mode is exact and
    /// undamped.
    pub expression: Option<Vec<String>>,
    /// The exact forms are at the parameter values (false: in the parameters).
    pub exact_at_values: bool,
    /// The modal sum at t = 0 against x(0) and x'(0): the largest difference relative to
    /// the largest initial value; null without numbers.
    pub residual: Option<f64>,
}

/// A mode's free-response coefficients, exactly.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FreeModalExactJson {
    /// 1-based.
    pub mode: usize,
    /// a_r = q_r(0).
    pub a: String,
    /// b_r (q'_r(0)/omega_r, or q'_r(0) for a rigid-body mode); null where the mode is
    /// damped or diverges.
    pub b: Option<String>,
}

/// An entry of `free_response.modes`: one mode's motion in numbers.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FreeModeJson {
    /// 1-based.
    pub mode: usize,
    /// `oscillating` (a cos(omega t) + b sin(omega t)), `rigid` (a + b t), `diverging`
    /// (a cosh(s t) + b sinh(s t)) or `damped` (e^(-zeta omega t) (a cos(omega_d t) +
    /// b sin(omega_d t))).
    pub motion: String,
    /// omega (rad/s) for an oscillating or damped mode, the growth rate s (1/s) for a
    /// diverging one, null for a rigid-body mode.
    pub rate: Option<f64>,
    /// The damped frequency omega_d (rad/s) of a damped mode; null otherwise.
    pub damped_rad_per_s: Option<f64>,
    /// a_r at the values, in the unit of the modal coordinate (the coefficient of the cos,
    /// cosh or constant term).
    pub a: f64,
    /// b_r at the values (the coefficient of the sin, sinh or t term).
    pub b: f64,
    /// a_r exactly; null where the mode has no closed form.
    pub a_exact: Option<String>,
    /// b_r exactly; null where the mode has no closed form.
    pub b_exact: Option<String>,
}

fn motion_name(m: &Motion) -> &'static str {
    match m {
        Motion::Oscillating { .. } => "oscillating",
        Motion::Rigid => "rigid",
        Motion::Diverging { .. } => "diverging",
        Motion::Damped { .. } => "damped",
    }
}

/// The free response in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The free response from the initial conditions of `[initial]`; null otherwise.
    pub free_response: Option<FreeResponseJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let free_response = a.free.as_ref().map(|f| FreeResponseJson {
        displacements: f.x0_exact.iter().map(s).collect(),
        velocities: f.v0_exact.iter().map(s).collect(),
        modes: f
            .modes
            .iter()
            .enumerate()
            .map(|(r, m)| FreeModeJson {
                mode: r + 1,
                motion: motion_name(&m.motion).to_string(),
                rate: match m.motion {
                    Motion::Oscillating { omega } | Motion::Damped { omega, .. } => Some(omega),
                    Motion::Diverging { rate } => Some(rate),
                    Motion::Rigid => None,
                },
                damped_rad_per_s: match m.motion {
                    Motion::Damped { damped, .. } => Some(damped),
                    _ => None,
                },
                a: m.a,
                b: m.b,
                a_exact: m.a_exact.as_ref().map(s),
                b_exact: m.b_exact.as_ref().map(s),
            })
            .collect(),
        modal_exact: f.modal_exact.as_ref().map(|e| {
            e.iter()
                .enumerate()
                .map(|(r, (a, b))| FreeModalExactJson {
                    mode: r + 1,
                    a: s(a),
                    b: b.as_ref().map(s),
                })
                .collect()
        }),
        expression: f.exact.as_ref().map(|x| x.iter().map(s).collect()),
        exact_at_values: f.exact_at_values,
        residual: f.residual,
    });
    Fragment { free_response }
}

fn at_zero(name: &str) -> Math {
    Math::Fenced(Fence::Brace, Box::new(row(vec![sym(name), paren(int(0))])))
}

fn q(r: Math) -> Math {
    sub(sym("q"), r)
}

/// `{phi_r}^T [M] {v} / M_r`.
fn projection(of: &str) -> Math {
    frac(
        row(vec![
            transpose(Math::Fenced(
                Fence::Brace,
                Box::new(sub(sym("phi"), sym("r"))),
            )),
            named_matrix("M"),
            at_zero(of),
        ]),
        sub(sym("M"), sym("r")),
    )
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(f) = &a.free else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(cx.sub(), "Free response".into())];
    let names: Vec<String> = a
        .problem
        .coordinates
        .iter()
        .map(|c| c.name.clone())
        .collect();
    out.push(para(vec![t(
        "The system is released from the initial displacements and velocities (SI units; the coordinates not named start at rest at zero):",
    )]));
    out.push(display(
        Line::eq(at_zero("x"), column(f.x0_exact.iter().map(exact).collect())).then(
            Op::Sep,
            row(vec![
                at_zero("x'"),
                op(Op::Eq),
                column(f.v0_exact.iter().map(exact).collect()),
            ]),
        ),
    ));
    let r = || sym("r");
    out.push(para(vec![
        t("The modes are M-orthogonal, so each modal coordinate of the motion starts from its own initial values, "),
        m(row(vec![
            q(r()),
            paren(int(0)),
            op(Op::Eq),
            projection("x"),
        ])),
        t(" and "),
        m(row(vec![
            sub(sym("q'"), r()),
            paren(int(0)),
            op(Op::Eq),
            projection("x'"),
        ])),
        t(", and each moves on its own: "),
        m(row(vec![
            q(r()),
            paren(sym("t")),
            op(Op::Eq),
            sub(sym("a"), r()),
            text("cos"),
            sub(sym("omega"), r()),
            sym("t"),
            op(Op::Plus),
            sub(sym("b"), r()),
            text("sin"),
            sub(sym("omega"), r()),
            sym("t"),
        ])),
        t(" with "),
        m(row(vec![
            sub(sym("a"), r()),
            op(Op::Eq),
            q(r()),
            paren(int(0)),
        ])),
        t(" and "),
        m(row(vec![
            sub(sym("b"), r()),
            op(Op::Eq),
            frac(row(vec![sub(sym("q'"), r()), paren(int(0))]), sub(sym("omega"), r())),
        ])),
    ]
    .into_iter()
    .chain(motion_remark(&f.modes, f.exact_modes.iter().any(|m| m.1.is_zero())))
    .collect()));
    match &f.unavailable {
        Some(Unavailable::NoValues) if f.modal_exact.is_none() => {
            out.push(note(
                NoteCode::NoValues,
                "free_response.modes",
                "Some parameters have no value and the modes are not all exact, so the free response is not worked out.",
            ));
            return out;
        }
        Some(Unavailable::Damping) => out.push(note(
            NoteCode::DampingCouples,
            "free_response.modes",
            "The damping is not proportional (or a mode is damped at or above critical), so the undamped modes do not uncouple the damped equations and the free response is not written as a sum over them; the damped modes above describe how each part of the motion decays.",
        )),
        Some(Unavailable::Overflow) => out.push(note(
            NoteCode::Overflow,
            "free_response.modes",
            "The modal sums of the free response leave floating point (the products of the mass matrix and the initial values exceed about 1e308 in SI units), so they are not given in numbers and not checked: check the sizes of the masses and the initial values.",
        )),
        _ => {}
    }
    out.extend(modal_table(a, f));
    out.extend(histories(a, f, &names));
    if let Some(res) = f.residual {
        out.push(para(vec![
            t("Check: the sum at "),
            m(row(vec![sym("t"), op(Op::Eq), int(0)])),
            t(" reproduces "),
            m(at_zero("x")),
            t(" and "),
            m(at_zero("x'")),
            t(" to "),
            m(bound(res)),
            t(" of the largest initial value."),
        ]));
    }
    if !f.samples.is_empty() {
        out.push(figure(f, &names, &super::coordinate_units(a), cx));
    }
    out
}

/// What the other kinds of modal motion are, when the problem has them.
fn motion_remark(modes: &[ModalStart], rigid_exact: bool) -> Vec<Inline> {
    let has = |kind: fn(&Motion) -> bool| modes.iter().any(|m| kind(&m.motion));
    let r = || sym("r");
    let (a, b, q, v0) = (
        || sub(sym("a"), sym("r")),
        || sub(sym("b"), sym("r")),
        || sub(sym("q"), sym("r")),
        || row(vec![sub(sym("q'"), sym("r")), paren(int(0))]),
    );
    let st = |f: &str, s: Math| row(vec![text(f), s, sym("t")]);
    let mut out = Vec::new();
    if rigid_exact || has(|m| matches!(m, Motion::Rigid)) {
        out.extend([
            t("; a rigid-body mode moves as "),
            m(row(vec![q(), op(Op::Eq), a(), op(Op::Plus), b(), sym("t")])),
            t(" with "),
            m(row(vec![b(), op(Op::Eq), v0()])),
        ]);
    }
    if has(|m| matches!(m, Motion::Diverging { .. })) {
        let s = || sub(sym("s"), r());
        out.extend([
            t("; an unstable mode grows as "),
            m(row(vec![
                q(),
                op(Op::Eq),
                a(),
                st("cosh", s()),
                op(Op::Plus),
                b(),
                st("sinh", s()),
            ])),
            t(" with "),
            m(row(vec![b(), op(Op::Eq), frac(v0(), s())])),
        ]);
    }
    if has(|m| matches!(m, Motion::Damped { .. })) {
        let wd = || sub(sym("omega"), row(vec![sym("d"), r()]));
        let zw = || row(vec![sub(sym("zeta"), r()), sub(sym("omega"), r())]);
        out.extend([
            t("; with proportional damping each decays as "),
            m(row(vec![
                q(),
                op(Op::Eq),
                crate::math::sup(sym("e"), row(vec![op(Op::Minus), zw(), sym("t")])),
                paren(row(vec![
                    a(),
                    st("cos", wd()),
                    op(Op::Plus),
                    b(),
                    st("sin", wd()),
                ])),
            ])),
            t(" with "),
            m(row(vec![
                b(),
                op(Op::Eq),
                frac(row(vec![v0(), op(Op::Plus), zw(), a()]), wd()),
            ])),
        ]);
    }
    out.push(t("."));
    out
}

fn coefficient(exact_value: Option<&RatFunc>, value: Option<f64>) -> Math {
    match (exact_value.filter(|e| presentable(e)), value) {
        (Some(e), _) => exact(e),
        (None, Some(v)) => number(v),
        (None, None) => text("—"),
    }
}

fn modal_table(a: &Lumped, f: &FreeResponse) -> Option<Block> {
    let count = f
        .modes
        .len()
        .max(f.modal_exact.as_ref().map_or(0, Vec::len));
    if count == 0 {
        return None;
    }
    let header = vec![
        vec![t("Mode")],
        vec![m(sub(sym("omega"), sym("r"))), t(" (rad/s)")],
        vec![m(sub(sym("a"), sym("r")))],
        vec![m(sub(sym("b"), sym("r")))],
    ];
    let rows = (0..count)
        .map(|r| {
            let numeric = f.modes.get(r);
            let ex = f.modal_exact.as_ref().map(|e| &e[r]);
            let rate: Vec<Inline> = match numeric.map(|n| &n.motion) {
                Some(Motion::Oscillating { omega }) => vec![m(number(*omega))],
                Some(Motion::Damped { omega, damped, .. }) => vec![
                    m(number(*omega)),
                    t(" (damped "),
                    m(number(*damped)),
                    t(")"),
                ],
                Some(Motion::Diverging { rate }) => {
                    vec![t("unstable, s = "), m(number(*rate)), t(" 1/s")]
                }
                Some(Motion::Rigid) => vec![t("0 (rigid-body mode)")],
                None => match a.modes.get(r).and_then(|m| m.eigenvalue.symbolic.as_ref()) {
                    Some(l) if l.is_zero() => vec![t("0 (rigid-body mode)")],
                    Some(l) => vec![m(omega_exact(l))],
                    None => vec![t("—")],
                },
            };
            vec![
                vec![t((r + 1).to_string())],
                rate,
                vec![m(coefficient(ex.map(|e| &e.0), numeric.map(|n| n.a)))],
                vec![m(coefficient(
                    ex.and_then(|e| e.1.as_ref()),
                    numeric.map(|n| n.b),
                ))],
            ]
        })
        .collect();
    table(header, rows)
}

/// x_i(t) per coordinate: exactly where it is short enough, and in numbers.
fn histories(a: &Lumped, f: &FreeResponse, names: &[String]) -> Vec<Block> {
    let mut lines = Vec::new();
    let solution = a.solution.as_ref();
    for (i, name) in names.iter().enumerate() {
        let mut line = Line::just(row(vec![sym(name), paren(sym("t"))]));
        if let Some(e) = f.exact.as_ref().map(|x| &x[i]).filter(|e| presentable(e)) {
            line = line.then(Op::Eq, by_mode(f, i).unwrap_or_else(|| exact(e)));
        }
        if let Some(sol) = solution.filter(|_| !f.modes.is_empty()) {
            let terms = numeric_terms(f, sol, i);
            let rel = if line.chain.is_empty() {
                Op::Eq
            } else {
                Op::Approx
            };
            line = line.then(rel, terms);
        }
        if !line.chain.is_empty() {
            lines.extend(broken(line));
        }
    }
    if lines.is_empty() {
        return Vec::new();
    }
    let lead = if f.exact.is_some() {
        "Summed over the modes, the motion of each coordinate is:"
    } else {
        "Summed over the modes, the motion of each coordinate is (in numbers):"
    };
    vec![para(vec![t(lead)]), Block::Display(lines)]
}

/// A line wider than the display as several: each relation on its own row, aligned at it,
/// and each sum broken at + and - into rows indented under it, as the layout breaks a long
/// polynomial (`render::tex::Tex::layout`); a line that fits is kept whole.
fn broken(line: Line) -> Vec<Line> {
    let tex = Tex { digits: 6 };
    let width = |m: &Math| visible_width(&tex.math(m));
    let whole = width(&line.lhs)
        + line
            .chain
            .iter()
            .map(|(o, x)| width(&Math::Op(*o)) + 1 + width(x))
            .sum::<usize>();
    if whole <= LINE_WIDTH {
        return vec![line];
    }
    let lead = width(&line.lhs) + 3;
    let mut out = Vec::new();
    let mut lhs = Some(line.lhs);
    for (relation, side) in line.chain {
        let items = summands(&side);
        let mut rows: Vec<Vec<Math>> = vec![Vec::new()];
        let mut used = lead;
        for (k, term) in items.into_iter().enumerate() {
            let w = term.iter().map(|x| width(x) + 1).sum::<usize>();
            if k > 0 && used + w > LINE_WIDTH {
                rows.push(Vec::new());
                used = lead + 4;
            }
            used += w;
            if let Some(r) = rows.last_mut() {
                r.extend(term);
            }
        }
        for (k, mut items) in rows.into_iter().enumerate() {
            let left = lhs.take().unwrap_or_else(|| row(Vec::new()));
            // a continuation row is indented, its sign an operator, not part of the term
            let chain = match items.first() {
                Some(Math::Op(sign)) if k > 0 => {
                    let sign = *sign;
                    items.remove(0);
                    vec![(Op::Gap, row(Vec::new())), (sign, joined(items))]
                }
                _ => vec![(relation, joined(items))],
            };
            out.push(Line { lhs: left, chain });
        }
    }
    out
}

/// Items as one formula: a single one as it is (a long exact sum the layout breaks itself).
fn joined(mut items: Vec<Math>) -> Math {
    match items.len() {
        1 => items.remove(0),
        _ => row(items),
    }
}

/// The terms of a sum, each with the sign before it (none before the first): a
/// combination's terms, or a row's items between its top-level `+` and `-`; anything else is
/// one term.
fn summands(m: &Math) -> Vec<Vec<Math>> {
    match m {
        Math::Combination(terms) => terms
            .iter()
            .filter(|(c, _)| !c.is_zero())
            .enumerate()
            .map(|(k, (c, x))| {
                let negative = c.num().is_monomial() && c.num().leading_coeff().is_negative();
                match (k, negative) {
                    (0, _) => vec![Math::Combination(vec![(c.clone(), x.clone())])],
                    (_, true) => vec![op(Op::Minus), Math::Combination(vec![(c.neg(), x.clone())])],
                    (_, false) => vec![
                        op(Op::Plus),
                        Math::Combination(vec![(c.clone(), x.clone())]),
                    ],
                }
            })
            .collect(),
        Math::Row(items) => {
            let mut out: Vec<Vec<Math>> = Vec::new();
            for x in items {
                match out.last_mut() {
                    Some(term) if !matches!(x, Math::Op(Op::Plus | Op::Minus)) => {
                        term.push(x.clone())
                    }
                    _ => out.push(vec![x.clone()]),
                }
            }
            out
        }
        other => vec![vec![other.clone()]],
    }
}

/// x_i(t) exactly as a sum over the modes in their order (`cos(10 t)/200 +
/// cos(10 sqrt(3) t)/200`): a frequency in numbers as it is, one in the parameters by its
/// name omega_r (defined in the natural frequencies above), a rigid-body mode as a + b t.
fn by_mode(f: &FreeResponse, i: usize) -> Option<Math> {
    let modal = f.modal_exact.as_ref()?;
    let mut terms = Vec::new();
    for (r, ((phi, lambda), (a, b))) in f.exact_modes.iter().zip(modal).enumerate() {
        let b = b.as_ref()?;
        if lambda.is_zero() {
            terms.push((phi[i].mul(a), row(Vec::new())));
            terms.push((phi[i].mul(b), sym("t")));
            continue;
        }
        let omega = if lambda.is_constant() {
            exact(&mdof_algebra::elementary::sqrt(lambda))
        } else {
            sub(sym("omega"), int(r + 1))
        };
        let arg = || paren(row(vec![omega.clone(), sym("t")]));
        terms.push((phi[i].mul(a), row(vec![text("cos"), arg()])));
        terms.push((phi[i].mul(b), row(vec![text("sin"), arg()])));
    }
    Some(Math::Combination(terms))
}

/// sum_r phi_ir q_r(t) with the numbers combined per mode.
fn numeric_terms(
    f: &FreeResponse,
    sol: &mdof_model::modal::eigen::ModalSolution,
    i: usize,
) -> Math {
    let scale = f
        .modes
        .iter()
        .enumerate()
        .map(|(r, s)| {
            (sol.modes[r][i] * s.a)
                .abs()
                .max((sol.modes[r][i] * s.b).abs())
        })
        .fold(0.0, f64::max);
    let mut items: Vec<Math> = Vec::new();
    let push = |c: f64, factor: Vec<Math>, items: &mut Vec<Math>| {
        if c.abs() <= 1e-12 * scale || c == 0.0 {
            return;
        }
        if !items.is_empty() {
            items.push(op(if c < 0.0 { Op::Minus } else { Op::Plus }));
            items.push(number(c.abs()));
        } else {
            items.push(number(c));
        }
        items.extend(factor);
    };
    let t = || sym("t");
    for (r, s) in f.modes.iter().enumerate() {
        let phi = sol.modes[r][i];
        let (ca, cb) = (phi * s.a, phi * s.b);
        match s.motion {
            Motion::Oscillating { omega } => {
                let arg = || paren(row(vec![short(omega), t()]));
                push(ca, vec![text("cos"), arg()], &mut items);
                push(cb, vec![text("sin"), arg()], &mut items);
            }
            Motion::Rigid => {
                push(ca, Vec::new(), &mut items);
                push(cb, vec![t()], &mut items);
            }
            Motion::Diverging { rate } => {
                let arg = || paren(row(vec![short(rate), t()]));
                push(ca, vec![text("cosh"), arg()], &mut items);
                push(cb, vec![text("sinh"), arg()], &mut items);
            }
            Motion::Damped {
                omega,
                zeta,
                damped,
            } => {
                let decay = || {
                    crate::math::sup(sym("e"), row(vec![op(Op::Minus), short(zeta * omega), t()]))
                };
                let arg = || paren(row(vec![short(damped), t()]));
                push(ca, vec![decay(), text("cos"), arg()], &mut items);
                push(cb, vec![decay(), text("sin"), arg()], &mut items);
            }
        }
    }
    if items.is_empty() {
        return int(0);
    }
    row(items)
}

/// The free response plotted: a panel per unit (the translations, then the rotations),
/// over three periods of the slowest mode or one period of a beat.
fn figure(f: &FreeResponse, names: &[String], units: &[Option<&str>], cx: &Context) -> Block {
    let series_points: Vec<Vec<(f64, f64)>> = (0..names.len())
        .map(|i| f.samples.iter().map(|(t, x)| (*t, x[i])).collect())
        .collect();
    let mut kinds: Vec<Option<&str>> = Vec::new();
    for u in units.iter().take(names.len()) {
        if !kinds.contains(u) {
            kinds.push(*u);
        }
    }
    // translations above rotations
    kinds.sort_by_key(|u| *u == Some("rad"));
    let panels = kinds
        .iter()
        .map(|kind| Panel {
            series: (0..names.len())
                .filter(|&i| units.get(i).copied().flatten() == *kind)
                .map(|i| (series_points[i].as_slice(), Label::symbol(names[i].clone())))
                .collect(),
            y_label: match kind {
                Some("rad") => "rotation (rad)".to_string(),
                Some(u) => format!("displacement ({u})"),
                None => "displacement".to_string(),
            },
        })
        .collect();
    let chart = History { panels };
    let span = f.samples.last().map_or(0.0, |s| s.0);
    let caption = match f.beat {
        Some(beat) => format!(
            "The free response: each coordinate against time, over one period of the beat of its two closest frequencies ({} s).",
            sig(beat, 3)
        ),
        None => format!(
            "The free response: each coordinate against time, over three periods of the slowest mode ({} s).",
            sig(span, 3)
        ),
    };
    Block::Figure(Figure {
        name: format!("{}-free-response", cx.figure_prefix),
        caption,
        scene: chart.scene(),
    })
}
