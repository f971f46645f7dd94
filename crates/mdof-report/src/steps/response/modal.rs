//! The modal route: the modal equations and each receptance as a sum of modal terms, with
//! Phi^T M Phi, Phi^T C Phi and Phi^T K Phi; for non-proportional damping the complex modes
//! of the state-space form.

use super::{complex_number, frf_name, long, typed};
use crate::block::{m, note, para, prose, t, table, Block, Inline, Line};
use crate::math::{
    exact, frac, named_matrix, named_vector, number, op, paren, row, sub, sup, sym, text, Math, Op,
};
use crate::note::NoteCode;
use crate::steps::{abridged_lines, abridged_rows, presentable, PRESENTABLE_CHARS};
use mdof_input::schema::Problem;
use mdof_model::response::{DampingModel, ExactGap, Response};

pub(super) fn blocks(problem: &Problem, r: &Response) -> Vec<Block> {
    let asked = r.request.method.modal() || r.damping == DampingModel::Modal;
    if !asked {
        return Vec::new();
    }
    let mut out = vec![para(vec![crate::block::b("Modal route.")])];
    if r.damping == DampingModel::General {
        out.extend(complex_modes(r));
        return out;
    }
    out.push(modal_sum());
    match (&r.modal, &r.modal_shapes) {
        (Some(md), Some((_, at_values))) => out.extend(exact_terms(problem, r, md, *at_values)),
        _ => out.extend(numeric_terms(r)),
    }
    out
}

/// `x_r` with the mode's index: `m_r`, `omega_r`.
fn p(x: &str) -> Math {
    sub(sym(x), sym("r"))
}

/// Non-proportional damping: the sum over the complex modes of the state-space form, and
/// their eigenvalues and norms.
fn complex_modes(r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    out.push(para(vec![
        t("The damping is not proportional: "),
        m(crate::math::phi_t("C")),
        t(" has off-diagonal terms, so the modal coordinates "),
        m(row(vec![named_vector("p"), op(Op::Eq), sup(named_matrix("Phi"), Math::Int(-1)), named_vector("x")])),
        t(" of the undamped modes stay coupled through the damping, and the real modes do not give a sum of independent modal terms. The modal route takes the complex modes of the state-space form instead (the damped modes above): for each eigenvalue "),
        m(p("s")),
        t(" with displacement part "),
        m(sub(sym("psi"), sym("r"))),
        t(","),
    ]));
    out.push(Block::Display(vec![Line::eq(
        sym("H"),
        row(vec![
            sym("Sigma"),
            frac(
                row(vec![
                    sub(sym("psi"), sym("r")),
                    sup(
                        sub(sym("psi"), sym("r")),
                        Math::Notation(crate::math::Notation::Transpose),
                    ),
                ]),
                row(vec![
                    p("a"),
                    paren(row(vec![sym("j"), sym("omega"), op(Op::Minus), p("s")])),
                ]),
            ),
        ]),
    )
    .then(
        Op::Gap,
        row(vec![
            p("a"),
            op(Op::Eq),
            sup(
                sub(sym("psi"), sym("r")),
                Math::Notation(crate::math::Notation::Transpose),
            ),
            paren(row(vec![
                Math::Int(2),
                p("s"),
                named_matrix("M"),
                op(Op::Plus),
                named_matrix("C"),
            ])),
            sub(sym("psi"), sym("r")),
        ]),
    )]));
    out.push(prose("summed over all 2n eigenvalues (each conjugate pair contributes a term and its conjugate); the rigid-body modes that the damping does not touch keep their real terms."));
    if let Some(cm) = &r.complex_modes {
        let header = vec![
            vec![m(sub(sym("s"), sym("r")))],
            vec![m(sub(sym("a"), sym("r")))],
        ];
        let rows: Vec<Vec<Vec<Inline>>> = cm
            .poles
            .iter()
            .zip(&cm.norms)
            .filter(|(s, _)| s.im >= 0.0)
            .map(|(s, n)| vec![vec![m(complex_number(*s))], vec![m(complex_number(*n))]])
            .collect();
        out.extend(table(header, abridged_rows(rows)));
    } else if r.real_modes.is_some() {
        out.push(note(
            NoteCode::NoClosedForm,
            "response.frf.modal",
            "The state-space eigenproblem is defective here (a repeated damped eigenvalue), so the modal sum over complex modes does not apply; the direct route gives the receptances.",
        ));
    }
    out
}

/// The classical modal sum: the modal equations and each receptance as a sum of terms.
fn modal_sum() -> Block {
    para(vec![
        t("With "),
        m(row(vec![
            named_vector("x"),
            op(Op::Eq),
            named_matrix("Phi"),
            named_vector("p"),
        ])),
        t(" the modal equations are "),
        m(row(vec![
            p("m"),
            sub(sym("p''"), sym("r")),
            op(Op::Plus),
            p("c"),
            sub(sym("p'"), sym("r")),
            op(Op::Plus),
            p("k"),
            p("p"),
            op(Op::Eq),
            sup(
                sub(sym("phi"), sym("r")),
                Math::Notation(crate::math::Notation::Transpose),
            ),
            named_vector("b"),
            sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
        ])),
        t(" with "),
        m(row(vec![
            p("m"),
            op(Op::Eq),
            crate::math::phi_t("M").diag_entry(),
        ])),
        t(", "),
        m(row(vec![
            p("c"),
            op(Op::Eq),
            crate::math::phi_t("C").diag_entry(),
        ])),
        t(", "),
        m(row(vec![
            p("k"),
            op(Op::Eq),
            crate::math::phi_t("K").diag_entry(),
        ])),
        t(", so each receptance is a sum of modal terms, "),
        m(row(vec![
            sub(sym("H"), sym("kl")),
            op(Op::Eq),
            sym("Sigma"),
            frac(
                row(vec![
                    sub(sup(sym("phi"), paren(sym("r"))), sym("k")),
                    sub(sup(sym("phi"), paren(sym("r"))), sym("l")),
                ]),
                row(vec![
                    p("k"),
                    op(Op::Minus),
                    sup(sym("omega"), Math::Int(2)),
                    p("m"),
                    op(Op::Plus),
                    sym("j"),
                    sym("omega"),
                    p("c"),
                ]),
            ),
            op(Op::Eq),
            sym("Sigma"),
            frac(
                row(vec![
                    sub(sup(sym("phi"), paren(sym("r"))), sym("k")),
                    sub(sup(sym("phi"), paren(sym("r"))), sym("l")),
                ]),
                row(vec![
                    p("m"),
                    paren(row(vec![
                        sup(p("omega"), Math::Int(2)),
                        op(Op::Minus),
                        sup(sym("omega"), Math::Int(2)),
                        op(Op::Plus),
                        Math::Int(2),
                        sym("j"),
                        p("zeta"),
                        p("omega"),
                        sym("omega"),
                    ])),
                ]),
            ),
        ])),
        t("."),
    ])
}

/// With exact modes: Phi^T M Phi, Phi^T C Phi and Phi^T K Phi, and each receptance's modal
/// sum in closed form, checked against the direct closed form.
fn exact_terms(
    problem: &Problem,
    r: &Response,
    md: &mdof_model::response::closed::Modal,
    at_values: bool,
) -> Vec<Block> {
    let mut out = Vec::new();
    let lines = vec![
        Line::eq(
            crate::math::phi_t("M"),
            crate::math::diag(md.mass.iter().map(exact).collect()),
        ),
        Line::eq(
            crate::math::phi_t("C"),
            crate::math::diag(md.damping.iter().map(exact).collect()),
        ),
        Line::eq(
            crate::math::phi_t("K"),
            crate::math::diag(md.stiffness.iter().map(exact).collect()),
        ),
    ];
    let fits = md
        .mass
        .iter()
        .chain(&md.damping)
        .chain(&md.stiffness)
        .all(presentable);
    if fits {
        if at_values {
            out.push(prose("With the exact modes at the parameter values:"));
        }
        out.push(Block::Display(lines));
    }
    let mut terms = Vec::new();
    let mut too_long = false;
    for (k, f) in r.frf.iter().enumerate() {
        let (oi, i) = (k / r.request.inputs.len(), k % r.request.inputs.len());
        let form = &md.frf[oi][i];
        let s = form.text();
        if s.len() > PRESENTABLE_CHARS {
            too_long = true;
            continue;
        }
        let mut line = Line::eq(frf_name(problem, r, f.output, f.input), typed(&s));
        if at_values {
            line = line.then(Op::Gap, text("(at the values)"));
        }
        terms.push(line);
    }
    if !terms.is_empty() {
        out.push(prose(
            "Mode by mode (one term per mode that the pair sees):",
        ));
        out.push(Block::Display(abridged_lines(terms)));
    }
    if too_long {
        out.push(long(&["response.frf.exact"], "some modal sums"));
    }
    match r.modal_verified {
        Some(true) => out.push(prose(
            "The modal sum is the direct closed form exactly (checked by cross-multiplying).",
        )),
        Some(false) => out.push(prose(
            "The modal sum differs from the direct closed form: the modes are not exact here.",
        )),
        None => {}
    }
    out
}

/// Without exact modes: why, and the modal masses, damping and stiffnesses in numbers.
fn numeric_terms(r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    match r.modal_gap {
        Some(ExactGap::TooLarge) => {}
        Some(ExactGap::NoModes) => out.push(note(
            NoteCode::NoClosedForm,
            if r.frf.iter().any(|f| f.h.symbolic.is_none()) {
                "response.frf.exact"
            } else {
                "response.modal.mass_exact"
            },
            "Not every mode has a closed form, so the modal terms are given in numbers.",
        )),
        _ => {}
    }
    if let Some(rm) = &r.real_modes {
        let header = vec![
            vec![t("Mode")],
            vec![m(p("m"))],
            vec![m(p("c"))],
            vec![m(p("k"))],
            vec![m(p("zeta"))],
        ];
        let rows: Vec<Vec<Vec<Inline>>> = (0..rm.mass.len())
            .map(|k| {
                vec![
                    vec![t((k + 1).to_string())],
                    vec![m(number(rm.mass[k]))],
                    vec![m(number(rm.damping[k]))],
                    vec![m(number(rm.stiffness[k]))],
                    r.ratios
                        .get(k)
                        .copied()
                        .flatten()
                        .map_or(vec![t("—")], |z| vec![m(number(z))]),
                ]
            })
            .collect();
        out.extend(table(header, abridged_rows(rows)));
    }
    out
}

trait DiagEntry {
    fn diag_entry(self) -> Math;
}

impl DiagEntry for Math {
    /// `(Phi^T M Phi)_rr`.
    fn diag_entry(self) -> Math {
        sub(paren(self), sym("rr"))
    }
}
