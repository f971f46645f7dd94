//! Damped free vibration: Phi^T C Phi, the test for proportional damping, the modal
//! damping ratios and damped frequencies, and for non-proportional damping the state-space
//! eigenvalues and complex modes.

use super::{strings, Context};
use crate::block::{m, note, para, prose, t, table, Block, Inline, Line};
use crate::math::{
    bound, frac, indexed, named_matrix, named_vector, number, op, phi_t, row, sub, sym, Fence,
    Math, Op,
};
use crate::note::NoteCode;
use mdof_analysis::{Damping, Lumped};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// A complex number `{re, im}`.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ComplexJson {
    /// The real part (1/s for an eigenvalue s).
    pub re: f64,
    /// The imaginary part (rad/s for an eigenvalue s).
    pub im: f64,
}

/// An entry of `damping.modes`: a damped mode of the state-space form.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct DampedModeJson {
    /// zeta = -Re(s)/|s|; null for an over-damped (real) root.
    pub damping_ratio: Option<f64>,
    /// omega_d = Im(s); null for an over-damped root.
    pub damped_rad_per_s: Option<f64>,
    /// |s|; null for an over-damped root.
    pub undamped_rad_per_s: Option<f64>,
    /// s with Im(s) >= 0 (its conjugate is the other root of the pair).
    pub eigenvalue: ComplexJson,
    /// A real root: the motion does not oscillate.
    pub overdamped: bool,
    /// The displacement part of the complex mode, largest component 1.
    pub shape: Vec<ComplexJson>,
}

/// `damping`: damped free vibration.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct DampingJson {
    /// C M^-1 K = K M^-1 C; null when it cannot be decided without values.
    pub proportional: Option<bool>,
    /// The test was exact (in the parameters, or with the values substituted exactly).
    pub proportional_exact: bool,
    /// Phi^T C Phi with the exact modes; null unless every mode is exact.
    pub modal_damping_matrix_exact: Option<Vec<Vec<String>>>,
    /// Phi^T C Phi with the numeric modes (`mode_shapes.modes`); null without values.
    pub modal_damping_matrix: Option<Vec<Vec<f64>>>,
    /// The largest |(Phi^T C Phi)_ij| / sqrt(c_ii c_jj) off the diagonal.
    pub coupling: Option<f64>,
    /// c_r / (2 m_r omega_r) for each undamped mode (null for rigid-body modes).
    pub modal_damping_ratios: Vec<Option<f64>>,
    /// The damped modes of the state-space form, ascending in |s|, one per conjugate pair.
    pub modes: Vec<DampedModeJson>,
    /// max |(K + s C + s^2 M) x| relative, over the damped modes.
    pub residual: Option<f64>,
}

fn complex(re: f64, im: f64) -> Math {
    if im == 0.0 {
        return number(re);
    }
    let sign = if im < 0.0 { Op::Minus } else { Op::Plus };
    row(vec![number(re), op(sign), number(im.abs()), sym("j")])
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(d) = &a.damping else {
        return Vec::new();
    };
    let mut out = vec![Block::Heading(cx.sub(), "Damping".into())];
    out.extend(modal_matrix(d));
    out.push(proportionality(d));
    let proportional = d.proportional == Some(true);
    if proportional && d.modal.is_some() {
        out.extend(proportional_modes(a, d));
    }
    if !d.modes.is_empty() && !proportional {
        out.extend(state_space(d));
    }
    if let Some(r) = d.residual {
        out.push(residual_check(r));
    }
    if d.modes.iter().any(|md| md.overdamped) {
        out.push(note(
            NoteCode::Overdamped,
            "damping.modes",
            "Some modes are over-damped: their roots are real, so they decay without oscillating and have no damped frequency.",
        ));
    }
    out
}

/// Phi^T C Phi: exactly where it is short, else in numbers.
fn modal_matrix(d: &Damping) -> Vec<Block> {
    let mut out = Vec::new();
    out.push(prose("The modal matrix transforms the damping matrix to"));
    let brief = d
        .modal_exact
        .as_ref()
        .filter(|e| e.to_rows_ref().iter().all(|x| super::presentable(x)));
    if d.modal_exact.is_some() && brief.is_none() {
        out.push(super::long_form(
            &["damping.modal_damping_matrix_exact"],
            "the modal damping matrix",
        ));
    }
    match (brief, &d.modal) {
        (Some(e), _) => out.push(Block::Display(vec![Line::eq(phi_t("C"), super::matrix(e))])),
        (None, Some(c)) => out.push(Block::Display(vec![Line::eq(
            phi_t("C"),
            crate::math::number_grid(Fence::Bracket, c),
        )])),
        (None, None) => {}
    }
    out
}

/// The test for proportional damping, C M^-1 K = K M^-1 C, and what it means.
fn proportionality(d: &Damping) -> Block {
    let test = row(vec![
        named_matrix("C"),
        crate::math::sup(named_matrix("M"), Math::Int(-1)),
        named_matrix("K"),
        op(Op::Eq),
        named_matrix("K"),
        crate::math::sup(named_matrix("M"), Math::Int(-1)),
        named_matrix("C"),
    ]);
    match d.proportional {
        Some(true) => para(vec![
            t("The test for proportional damping, "),
            m(test),
            t(if d.proportional_exact {
                ", holds exactly: the damping is proportional, "
            } else {
                ", holds (to rounding): the damping is proportional, "
            }),
            m(phi_t("C")),
            t(" is diagonal and the real modes uncouple the damped equations."),
        ]),
        Some(false) => {
            let mut items = vec![
                t("The test for proportional damping, "),
                m(test),
                t(", fails: the damping is not proportional. "),
            ];
            if let Some(c) = d.coupling {
                items.push(m(phi_t("C")));
                items.push(t(" has off-diagonal terms (the largest is "));
                items.push(m(number(c)));
                items.push(t(" of the geometric mean of its diagonal), "));
            }
            items.push(t("so the real modes do not uncouple the equations: the damped modes come from the state-space form below."));
            para(items)
        }
        None => note(
            NoteCode::NoValues,
            "damping.proportional",
            "Whether the damping is proportional depends on the parameter values.",
        ),
    }
}

/// Proportional damping: each mode's damping ratio and damped natural frequency.
fn proportional_modes(a: &Lumped, d: &Damping) -> Vec<Block> {
    let mut out = Vec::new();
    out.push(para(vec![
        t("Each mode then has its damping ratio "),
        m(row(vec![
            sub(sym("zeta"), sym("r")),
            op(Op::Eq),
            frac(
                sub(sym("c"), sym("r")),
                row(vec![
                    Math::Int(2),
                    sub(sym("m"), sym("r")),
                    sub(sym("omega"), sym("r")),
                ]),
            ),
        ])),
        t(" and damped natural frequency "),
        m(row(vec![
            sub(sym("omega"), sym("d")),
            op(Op::Eq),
            sub(sym("omega"), sym("r")),
            Math::Root(Box::new(row(vec![
                Math::Int(1),
                op(Op::Minus),
                crate::math::sup(sub(sym("zeta"), sym("r")), Math::Int(2)),
            ]))),
        ])),
        t(":"),
    ]));
    let header = vec![
        vec![t("Mode")],
        vec![m(sub(sym("omega"), sym("r"))), t(" (rad/s)")],
        vec![m(sub(sym("zeta"), sym("r")))],
        vec![m(sub(sym("omega"), sym("d"))), t(" (rad/s)")],
    ];
    let rows = a
        .modes
        .iter()
        .zip(&d.ratios)
        .enumerate()
        .filter_map(|(r, (mode, z))| {
            let w = mode.omega()?;
            let z = (*z)?;
            let damped: Vec<Inline> = if z < 1.0 {
                vec![m(number(w * (1.0 - z * z).sqrt()))]
            } else {
                vec![t("over-damped")]
            };
            Some(vec![
                vec![t((r + 1).to_string())],
                vec![m(number(w))],
                vec![m(number(z))],
                damped,
            ])
        })
        .collect();
    out.extend(table(header, super::abridged_rows(rows)));
    out
}

/// Non-proportional damping: the state-space form, its eigenvalues and the complex mode
/// shapes.
fn state_space(d: &Damping) -> Vec<Block> {
    let mut out = Vec::new();
    out.push(para(vec![
        t("With "),
        m(row(vec![
            named_vector("y"),
            op(Op::Eq),
            Math::List(Fence::Paren, vec![named_vector("x"), named_vector("x'")]),
        ])),
        t(", the equations become "),
        m(row(vec![
            named_vector("y'"),
            op(Op::Eq),
            named_matrix("A"),
            named_vector("y"),
        ])),
        t(" with "),
        m(row(vec![
            named_matrix("A"),
            op(Op::Eq),
            Math::Matrix(
                Fence::Bracket,
                vec![
                    vec![Math::Int(0), sym("I")],
                    vec![
                        row(vec![
                            op(Op::Minus),
                            crate::math::sup(sym("M"), Math::Int(-1)),
                            sym("K"),
                        ]),
                        row(vec![
                            op(Op::Minus),
                            crate::math::sup(sym("M"), Math::Int(-1)),
                            sym("C"),
                        ]),
                    ],
                ],
            ),
        ])),
        t("; its eigenvalues "),
        m(row(vec![
            sym("s"),
            op(Op::Eq),
            op(Op::Minus),
            sym("zeta"),
            sym("omega"),
            op(Op::PlusMinus),
            sym("j"),
            sub(sym("omega"), sym("d")),
        ])),
        t(" give the damped modes:"),
    ]));
    let header = vec![
        vec![t("Mode")],
        vec![m(sym("s"))],
        vec![
            m(row(vec![
                sym("omega"),
                op(Op::Eq),
                Math::Fenced(Fence::Bar, Box::new(sym("s"))),
            ])),
            t(" (rad/s)"),
        ],
        vec![m(sym("zeta"))],
        vec![m(sub(sym("omega"), sym("d"))), t(" (rad/s)")],
    ];
    let rows = d
        .modes
        .iter()
        .enumerate()
        .map(|(i, md)| {
            let (w, z, wd): (Vec<Inline>, Vec<Inline>, Vec<Inline>) = if md.overdamped {
                (vec![t("—")], vec![t("over-damped")], vec![t("—")])
            } else {
                (
                    vec![m(number(md.undamped))],
                    vec![m(number(md.ratio))],
                    vec![m(number(md.damped))],
                )
            };
            vec![
                vec![t((i + 1).to_string())],
                vec![m(complex(md.re, md.im))],
                w,
                z,
                wd,
            ]
        })
        .collect();
    out.extend(table(header, super::abridged_rows(rows)));
    out.push(prose("The complex mode shapes (displacements, largest component 1; each conjugate pair has conjugate shapes):"));
    out.push(Block::Display(
        d.modes
            .iter()
            .enumerate()
            .map(|(i, md)| {
                Line::eq(
                    indexed("X", i + 1),
                    Math::List(
                        Fence::Paren,
                        md.shape.iter().map(|(re, im)| complex(*re, *im)).collect(),
                    ),
                )
            })
            .collect(),
    ));
    out
}

/// The check of the damped modes: their residual.
fn residual_check(r: f64) -> Block {
    para(vec![
        t("Check: each damped mode satisfies "),
        m(row(vec![
            Math::Fenced(
                Fence::Paren,
                Box::new(row(vec![
                    named_matrix("K"),
                    op(Op::Plus),
                    sym("s"),
                    named_matrix("C"),
                    op(Op::Plus),
                    crate::math::sup(sym("s"), Math::Int(2)),
                    named_matrix("M"),
                ])),
            ),
            named_vector("X"),
            op(Op::Eq),
            Math::Int(0),
        ])),
        t(" to a relative residual "),
        m(bound(r)),
        t("."),
    ])
}

/// Damped free vibration in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// Damped free vibration, when the damping is not zero; null otherwise.
    pub damping: Option<DampingJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let damping = a.damping.as_ref().map(|d| DampingJson {
        proportional: d.proportional,
        proportional_exact: d.proportional_exact,
        modal_damping_matrix_exact: d.modal_exact.as_ref().map(strings),
        modal_damping_matrix: d.modal.clone(),
        coupling: d.coupling,
        modal_damping_ratios: d.ratios.clone(),
        modes: d
            .modes
            .iter()
            .map(|md| DampedModeJson {
                damping_ratio: (!md.overdamped).then_some(md.ratio),
                damped_rad_per_s: (!md.overdamped).then_some(md.damped),
                undamped_rad_per_s: (!md.overdamped).then_some(md.undamped),
                eigenvalue: ComplexJson {
                    re: md.re,
                    im: md.im,
                },
                overdamped: md.overdamped,
                shape: md
                    .shape
                    .iter()
                    .map(|(re, im)| ComplexJson { re: *re, im: *im })
                    .collect(),
            })
            .collect(),
        residual: d.residual,
    });
    Fragment { damping }
}
