//! The roots of the frequency equation: omega^2 exact (in the parameters and at the values)
//! and numeric, omega in rad/s, Hz and rev/min, and a chart of the frequencies.

use super::{long_form, presentable_root, s, Context};
use crate::block::{m, note, para, prose, t, table, Block, Figure, Line};
use crate::figures;
use crate::math::{
    exact, indexed, number, omega2, omega_squared, op, quantity, row, sym, text, Math, Op,
};
use crate::note::NoteCode;
use crate::render::tex::Tex;
use mdof_algebra::RatFunc;
use mdof_analysis::{Lumped, Mode, StabilityBasis};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An entry of `eigenvalues`: lambda = omega^2 of a mode.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct EigenvalueJson {
    /// omega^2 in the parameters; null when the root has no closed form.
    pub exact: Option<String>,
    /// omega^2 with the parameter values substituted exactly; null without values or closed form.
    pub exact_value: Option<String>,
    /// omega^2 in 1/s^2; null when a parameter has no value.
    pub value: Option<f64>,
    /// lambda = 0: a rigid-body mode (no restoring stiffness).
    pub rigid_body: bool,
    /// How many times the eigenvalue is a root (1 for a simple root; a double root appears
    /// twice in the list, each with multiplicity 2).
    pub multiplicity: usize,
}

/// An entry of `natural_frequencies`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FrequencyJson {
    /// omega in the parameters (`sqrt(k/I)`); null when the root has no closed form or the
    /// mode is unstable.
    pub exact: Option<String>,
    /// Null without values, and for an unstable mode (omega^2 < 0), which does not vibrate.
    pub rad_per_s: Option<f64>,
    /// omega_r / 2 pi, in Hz; null for an unstable mode.
    pub hz: Option<f64>,
    /// The same in rev/min; null for an unstable mode.
    pub rpm: Option<f64>,
    /// sqrt(-omega^2) in 1/s for an unstable mode (it grows as e^(rate t)); null otherwise.
    pub growth_rate: Option<f64>,
    /// When omega^2 is a number times a ratio of monomials: that ratio (`E*I/(L^3*m)`),
    /// so that omega = group_coefficient * sqrt(group); null otherwise.
    pub group: Option<String>,
    /// The coefficient c of a repeated eigenvalue lambda = c * (the group's closed form);
    /// null otherwise.
    pub group_coefficient: Option<f64>,
}

/// `stability`: whether the equilibrium is stable.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct StabilityJson {
    /// Whether the equilibrium is stable; null when it depends on the parameter values.
    pub stable: Option<bool>,
    /// 1-based modes with omega^2 < 0 (they diverge).
    pub unstable_modes: Vec<usize>,
    /// 1-based entries of `damping.modes` that grow (negative damping).
    pub growing_damped_modes: Vec<usize>,
    /// `numbers` (decided at the values), `proven` (K is positive semi-definite for every
    /// positive value of the parameters), `proven_unstable`, or `undecided`.
    pub basis: String,
}

/// omega = sqrt(lambda) exactly, as the closed form a lecturer writes.
pub(crate) fn omega_exact(lambda: &RatFunc) -> Math {
    let root = mdof_algebra::ratfunc::sqrt(lambda);
    if root.vars().iter().all(|v| v.as_kernel().is_none()) || lambda.is_zero() {
        exact(&root)
    } else {
        Math::Root(Box::new(exact(lambda)))
    }
}

/// omega = C sqrt(group) when omega^2 is a number times a ratio of monomials in the
/// parameters (`96*E*I*(17 - 5*sqrt(11))/(7*L^3*m)`: C = 3.156, group E*I/(L^3*m)).
pub(crate) fn natural_group(lambda: &RatFunc) -> Option<(f64, RatFunc)> {
    use mdof_algebra::poly::{Monomial, Poly, Q};
    let symbolic = |m: &Monomial| -> Monomial {
        Monomial::from_pairs(
            m.pairs()
                .iter()
                .copied()
                .filter(|(v, _)| !v.is_numeric())
                .collect(),
        )
    };
    let (num, den) = (lambda.num(), lambda.den());
    let first = symbolic(&num.terms().first()?.0);
    if first.is_one() || !num.terms().iter().all(|(m, _)| symbolic(m) == first) {
        return None;
    }
    if !den.is_monomial() {
        return None;
    }
    let top = RatFunc::from(Poly::term(first, Q::from_integer(1.into())));
    let bottom = RatFunc::from(Poly::term(
        symbolic(&den.terms()[0].0),
        Q::from_integer(1.into()),
    ));
    let group = top.div(&bottom)?;
    let coefficient = lambda.div(&group)?;
    let c = coefficient.eval_f64(&|_| None)?;
    (c > 0.0).then(|| (c.sqrt(), group))
}

/// omega exactly as a multiple of the root of a group, when omega^2 is a rational square
/// times a group and the group's even powers come out of the root: `4*k/m` is
/// `2*sqrt(k/m)`, `a^2*k/(L^2*m)` is `a/L*sqrt(k/m)`; None when a surd would stay outside.
pub(crate) fn exact_multiple(lambda: &RatFunc) -> Option<Math> {
    use mdof_algebra::poly::{Monomial, Poly, Q};
    let (_, group) = natural_group(lambda)?;
    let coefficient = lambda.div(&group)?;
    let c = mdof_algebra::ratfunc::sqrt(&coefficient);
    if !c.is_constant() {
        return None;
    }
    let one = || Q::from_integer(1.into());
    // a monomial's root part (halved even powers) and what stays under the root
    let halves = |p: &Poly| -> Option<(RatFunc, RatFunc)> {
        let (m, _) = p.terms().first()?;
        let pick = |outside: bool| {
            Monomial::from_pairs(
                m.pairs()
                    .iter()
                    .filter_map(|&(v, e)| match outside {
                        true => (e >= 2).then_some((v, e / 2)),
                        false => (e % 2 == 1).then_some((v, 1)),
                    })
                    .collect(),
            )
        };
        Some((
            RatFunc::from(Poly::term(pick(true), one())),
            RatFunc::from(Poly::term(pick(false), one())),
        ))
    };
    if !group.num().is_monomial() || !group.den().is_monomial() {
        return None;
    }
    let (root_top, rest_top) = halves(group.num())?;
    let (root_bottom, rest_bottom) = halves(group.den())?;
    let outside = c.mul(&root_top).div(&root_bottom)?;
    let inside = rest_top.div(&rest_bottom)?;
    Some(match (outside.is_one(), inside.is_one()) {
        (_, true) => exact(&outside),
        (true, false) => Math::Root(Box::new(exact(&inside))),
        (false, false) => {
            Math::product(vec![exact(&outside), Math::Root(Box::new(exact(&inside)))])
        }
    })
}

/// A short exact number worth showing beside the closed form: `5120*(64 - sqrt(3886))`.
fn short_value(mode: &Mode) -> Option<&RatFunc> {
    let v = mode.eigenvalue.at_values.as_ref()?;
    let short = v.vars().iter().all(|x| x.is_numeric()) && v.num().len() <= 2;
    (short && Some(v) != mode.eigenvalue.symbolic.as_ref()).then_some(v)
}

fn line(r: usize, mode: &Mode) -> Line {
    let mut chain: Vec<(Op, Math)> = Vec::new();
    let symbolic = mode
        .eigenvalue
        .symbolic
        .as_ref()
        .filter(|e| presentable_root(e));
    let mut last = symbolic.cloned();
    if let Some(e) = symbolic {
        chain.push((Op::Eq, exact(e)));
    }
    if let Some(v) = short_value(mode).filter(|v| presentable_root(v)) {
        chain.push((Op::Eq, exact(v)));
        last = Some(v.clone());
    } else if symbolic.is_none() {
        if let Some(v) = mode
            .eigenvalue
            .at_values
            .as_ref()
            .filter(|v| presentable_root(v))
        {
            chain.push((Op::Eq, exact(v)));
            last = Some(v.clone());
        }
    }
    if let Some(v) = mode.eigenvalue.numeric {
        let integer = last
            .as_ref()
            .and_then(|e| e.as_constant())
            .is_some_and(|q| q.is_integer());
        if integer {
            // the exact integer is the number: it carries the unit
            if let Some((_, x)) = chain.last_mut().filter(|_| v != 0.0) {
                *x = quantity(x.clone(), "s^-2");
            }
        } else {
            let rational = last.as_ref().is_some_and(|e| e.is_constant());
            let rel = if rational || last.is_none() {
                Op::Eq
            } else {
                Op::Approx
            };
            chain.push((rel, quantity(crate::math::short(v), "s^-2")));
        }
    }
    if chain.is_empty() {
        chain.push((Op::Eq, text("a root without a closed form")));
    }
    if mode.rigid {
        chain.push((Op::Gap, text("(rigid-body mode)")));
    }
    if mode.unstable() {
        chain.push((Op::Gap, text("(unstable: it diverges)")));
    }
    match mode.multiplicity {
        1 => {}
        2 => chain.push((Op::Gap, text("(a double root)"))),
        3 => chain.push((Op::Gap, text("(a triple root)"))),
        k => chain.push((Op::Gap, text(format!("(a root of multiplicity {k})")))),
    }
    Line {
        lhs: omega_squared(r + 1),
        chain,
    }
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let modes = &a.modes;
    let mut out = vec![Block::Heading(cx.sub(), "Natural frequencies".into())];
    if super::large(&a.problem) {
        out.push(super::abridged_note(&[
            "eigenvalues",
            "natural_frequencies",
        ]));
    }
    out.push(Block::Display(super::abridged_lines(
        modes.iter().enumerate().map(|(r, x)| line(r, x)).collect(),
    )));
    let roots: Vec<Line> = modes
        .iter()
        .enumerate()
        .filter_map(|(r, x)| {
            let e = x
                .eigenvalue
                .symbolic
                .as_ref()
                .filter(|e| !e.is_zero() && !x.unstable() && presentable_root(e))?;
            let line = Line::eq(indexed("omega", r + 1), omega_exact(e));
            if let Some(w) = exact_multiple(e) {
                // omega is exactly a multiple of a group's root: that form, no decimals
                let same = Tex { digits: 4 }.math(&w) == Tex { digits: 4 }.math(&omega_exact(e));
                return Some(if same { line } else { line.then(Op::Eq, w) });
            }
            Some(match natural_group(e) {
                // omega = sqrt(group) exactly says it all
                Some((c, g)) if &g != e => line.then(
                    Op::Approx,
                    Math::product(vec![number(c), Math::Root(Box::new(exact(&g)))]),
                ),
                _ => line,
            })
        })
        .collect();
    if !roots.is_empty() {
        out.push(Block::Display(super::abridged_lines(roots)));
    }
    if modes.iter().any(|x| {
        x.eigenvalue
            .symbolic
            .as_ref()
            .is_some_and(|e| !presentable_root(e))
    }) {
        out.push(long_form(
            &["eigenvalues.exact", "natural_frequencies.exact"],
            "some eigenvalues and natural frequencies",
        ));
    }
    out.extend(no_closed_form(a));
    if !a.unproven_order.is_empty() {
        let pairs: Vec<String> = a
            .unproven_order
            .iter()
            .map(|(r, s)| format!("{r} and {s}"))
            .collect();
        out.push(note(
            NoteCode::OrderDependsOnValues,
            "eigenvalues",
            format!(
                "Which of modes {} has the lower frequency depends on the parameter values: the modes are numbered as they come with every parameter equal to 1.",
                pairs.join(", ")
            ),
        ));
    }
    out.extend(stability_blocks(a));
    let header = vec![
        vec![t("Mode")],
        vec![m(sym("omega")), t(" (rad/s)")],
        vec![m(sym("f")), t(" (Hz)")],
        vec![t("rev/min")],
    ];
    let rows: Vec<Vec<Vec<_>>> = modes
        .iter()
        .enumerate()
        .filter_map(|(i, x)| {
            if let Some(rate) = x.growth_rate() {
                return Some(vec![
                    vec![t((i + 1).to_string())],
                    vec![
                        t("unstable, growth rate "),
                        m(quantity(number(rate), "1/s")),
                    ],
                    vec![t("—")],
                    vec![t("—")],
                ]);
            }
            Some(vec![
                vec![t((i + 1).to_string())],
                vec![m(number(x.omega()?))],
                vec![m(number(x.hz()?))],
                vec![m(number(x.rpm()?))],
            ])
        })
        .collect();
    if rows.len() == modes.len() {
        out.extend(table(header, super::abridged_rows(rows)));
        out.extend(figure(a, cx));
    } else {
        out.extend(super::gaps::no_values(a));
    }
    out
}

/// The note for roots without a closed form in the parameters, when the frequency equation
/// was factored (else its own note says why there are none): what they leave null.
fn no_closed_form(a: &Lumped) -> Option<Block> {
    let modes = &a.modes;
    let factored = a
        .frequency_equation
        .symbolic
        .as_ref()
        .is_some_and(|e| e.factored.is_some());
    if !factored || modes.iter().all(|x| x.eigenvalue.symbolic.is_some()) {
        return None;
    }
    let message = if modes.iter().all(|x| x.eigenvalue.at_values.is_some()) {
        "Some roots of the frequency equation have no closed form in the parameters: they, their modes and what is built from them are given exactly only at the parameter values."
    } else if modes.iter().all(|x| x.eigenvalue.numeric.is_some()) {
        "Some roots of the frequency equation have no closed form: they are found numerically."
    } else {
        // without a value for every parameter nothing is found numerically either
        "Some roots of the frequency equation have no closed form: they can be found only numerically, once every parameter has a value."
    };
    let mut paths = vec!["eigenvalues"];
    paths.extend(super::gaps::from_closed_forms(a));
    Some(crate::block::remark(
        NoteCode::NoClosedForm,
        &paths,
        message,
    ))
}

/// Whether the equilibrium is stable, and why.
fn stability_blocks(a: &Lumped) -> Vec<Block> {
    let s = &a.stability;
    match (s.basis, s.stable) {
        (StabilityBasis::Numbers, Some(true)) => vec![para(if a.modes.iter().any(|m| m.rigid) {
            vec![
                t("Every "),
                m(omega2()),
                t(" is zero or positive: the equilibrium is stable (neutrally so in the rigid-body modes)."),
            ]
        } else {
            vec![t("Every "), m(omega2()), t(" is positive: the equilibrium is stable.")]
        })],
        (StabilityBasis::Numbers, _) | (StabilityBasis::ProvenUnstable, _) => {
            let mut out = Vec::new();
            for r in &s.unstable_modes {
                if let Some(rate) = a.modes[r - 1].growth_rate() {
                    out.push(para(vec![
                        t(format!("Mode {r} has a negative ")),
                        m(omega2()),
                        t(": it does not oscillate but grows as "),
                        m(Math::Sup(
                            Box::new(sym("e")),
                            Box::new(row(vec![sym("sigma"), sym("t")])),
                        )),
                        t(" with the growth rate "),
                        m(row(vec![
                            sym("sigma"),
                            op(Op::Eq),
                            Math::Root(Box::new(row(vec![op(Op::Minus), omega_squared(*r)]))),
                            op(Op::Eq),
                            quantity(number(rate), "1/s"),
                        ])),
                        t("."),
                    ]));
                }
            }
            if !s.growing_damped_modes.is_empty() {
                out.push(prose("The damping is negative: some damped modes grow (see the damping)."));
            }
            out.push(crate::block::remark(
                NoteCode::Unstable,
                &["stability", "natural_frequencies"],
                "The equilibrium is unstable: a disturbance grows instead of oscillating, so the unstable modes have no natural frequency.",
            ));
            out
        }
        (StabilityBasis::Proven, _) => vec![prose(if s.definite {
            "K is positive definite for every positive value of the parameters, so the equilibrium is stable and there is no rigid-body mode."
        } else {
            "K is positive semi-definite for every positive value of the parameters, so the equilibrium is stable."
        })],
        (StabilityBasis::Undecided, _) => vec![note(
            NoteCode::NoValues,
            "stability.stable",
            "Whether the equilibrium is stable depends on the parameter values: give them values to decide it.",
        )],
    }
}

/// The natural frequencies against the operating speed.
fn figure(a: &Lumped, cx: &Context) -> Option<Block> {
    let freqs: Vec<f64> = a.modes.iter().map(Mode::hz).collect::<Option<_>>()?;
    let operating = a
        .speed
        .as_ref()
        .map(|s| s.rad_per_s / (2.0 * std::f64::consts::PI));
    let caption = if operating.is_some() {
        "Natural frequencies (blue) and the operating speed (red) with its resonance band."
    } else {
        "Natural frequencies."
    };
    let chart = figures::Frequencies {
        hz: &freqs,
        operating,
        ..Default::default()
    };
    Some(Block::Figure(Figure {
        name: format!("{}-frequencies", cx.figure_prefix),
        caption: caption.into(),
        scene: chart.scene(),
    }))
}

/// The eigenvalues and natural frequencies in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// One per mode, in ascending order.
    pub eigenvalues: Vec<EigenvalueJson>,
    /// omega_r of each mode, ascending: exactly and in rad/s, Hz and rpm.
    pub natural_frequencies: Vec<FrequencyJson>,
    /// Whether the equilibrium is stable, and which modes are not.
    pub stability: Option<StabilityJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let text = crate::render::text::Text { digits: 6 };
    let eigenvalues = a
        .modes
        .iter()
        .map(|x| EigenvalueJson {
            exact: x.eigenvalue.symbolic.as_ref().map(s),
            exact_value: x.eigenvalue.at_values.as_ref().map(s),
            value: x.eigenvalue.numeric,
            rigid_body: x.rigid,
            multiplicity: x.multiplicity,
        })
        .collect();
    let natural_frequencies = a
        .modes
        .iter()
        .map(|x| FrequencyJson {
            exact: x
                .eigenvalue
                .symbolic
                .as_ref()
                .filter(|_| !x.unstable())
                .map(|e| text.math(&omega_exact(e))),
            rad_per_s: x.omega(),
            hz: x.hz(),
            rpm: x.rpm(),
            growth_rate: x.growth_rate(),
            group: x
                .eigenvalue
                .symbolic
                .as_ref()
                .and_then(natural_group)
                .map(|(_, g)| s(&g)),
            group_coefficient: x
                .eigenvalue
                .symbolic
                .as_ref()
                .and_then(natural_group)
                .map(|(c, _)| c),
        })
        .collect();
    let stability = stability_json(&a.stability);
    Fragment {
        eigenvalues,
        natural_frequencies,
        stability,
    }
}

pub(super) fn stability_json(s: &mdof_analysis::Stability) -> Option<StabilityJson> {
    Some(StabilityJson {
        stable: s.stable,
        unstable_modes: s.unstable_modes.clone(),
        growing_damped_modes: s.growing_damped_modes.clone(),
        basis: match s.basis {
            StabilityBasis::Numbers => "numbers",
            StabilityBasis::Proven => "proven",
            StabilityBasis::ProvenUnstable => "proven_unstable",
            StabilityBasis::Undecided => "undecided",
        }
        .to_string(),
    })
}
