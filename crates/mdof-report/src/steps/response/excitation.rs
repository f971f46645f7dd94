//! The excitation of the forced response: harmonic forces at a forcing frequency, or
//! unit forces and base motions swept over frequency, with the impedance Z(omega), the
//! receptance matrix H = Z^-1 and, for modal damping, the damping matrix it implies.

use super::{complex_math, input_name, name, names_row};
use crate::block::{m, para, t, Block, Line};
use crate::math::{
    exact, frac, indexed, named_matrix, named_vector, number, op, paren, row, sub, sup, sym, text,
    Fence, Math, Op,
};
use mdof_algebra::RatFunc;
use mdof_analysis::Lumped;
use mdof_input::schema::Problem;
use mdof_model::response::{Origin, Response};

pub(super) fn blocks(a: &Lumped, r: &Response) -> Vec<Block> {
    let req = &r.request;
    if req.origin == Origin::Forces {
        let mut out = harmonic_forces(r);
        out.extend(not_harmonic(a, r));
        out.extend(against_natural(r));
        return out;
    }
    let bases: Vec<usize> = (0..req.inputs.len())
        .filter(|&i| req.inputs[i].is_base())
        .collect();
    let mut out = vec![sweep(&a.problem, r, &bases)];
    if !bases.is_empty() {
        out.extend(base_motion(&a.problem, r, &bases));
    }
    if let Some(d) = &req.modal_damping {
        out.push(modal_damping(a, d));
    }
    out
}

/// Harmonic forces in `[forces]`: the forcing frequency, the phasor of each force and the
/// steady state they solve for.
fn harmonic_forces(r: &Response) -> Vec<Block> {
    let mut out = Vec::new();
    let req = &r.request;
    let mut w = vec![sym("Omega")];
    if let Some(f) = &req.forcing {
        if f != &RatFunc::symbol("Omega") {
            w.extend([op(Op::Eq), exact(f)]);
        }
        let at_values = r.omegas_exact.as_ref().and_then(|v| v.first());
        if let Some(v) = at_values.filter(|v| *v != f) {
            w.extend([op(Op::Eq), exact(v)]);
        }
        if let Some(x) = r.omegas.first() {
            if !at_values.is_some_and(RatFunc::is_constant) {
                w.extend([op(Op::Approx), number(*x)]);
            }
            w.push(Math::Unit("rad/s".into()));
        }
    }
    out.push(para(vec![
        t("The forces are harmonic at "),
        m(row(w)),
        t(": each is "),
        m(row(vec![
            sym("f"),
            op(Op::Eq),
            sym("A"),
            text("sin"),
            paren(row(vec![sym("Omega"), sym("t")])),
            op(Op::Plus),
            sym("B"),
            text("cos"),
            paren(row(vec![sym("Omega"), sym("t")])),
            op(Op::Eq),
            text("Im"),
            paren(row(vec![
                sym("F"),
                sup(sym("e"), row(vec![sym("j"), sym("Omega"), sym("t")])),
            ])),
        ])),
        t(" with "),
        m(row(vec![
            sym("F"),
            op(Op::Eq),
            sym("A"),
            op(Op::Plus),
            sym("j"),
            sym("B"),
        ])),
        t(". The steady state is "),
        m(row(vec![
            named_vector("x"),
            op(Op::Eq),
            text("Im"),
            paren(row(vec![
                named_vector("X"),
                sup(sym("e"), row(vec![sym("j"), sym("Omega"), sym("t")])),
            ])),
        ])),
        t(" with "),
        m(row(vec![
            paren(row(vec![
                named_matrix("K"),
                op(Op::Minus),
                sup(sym("Omega"), Math::Int(2)),
                named_matrix("M"),
                op(Op::Plus),
                sym("j"),
                sym("Omega"),
                named_matrix("C"),
            ])),
            named_vector("X"),
            op(Op::Eq),
            named_vector("F"),
        ])),
        t(":"),
    ]));
    let lines: Vec<Line> = req
        .load
        .iter()
        .map(|(i, f)| {
            Line::eq(
                sub(sym("F"), sym(req.inputs[*i].name.clone())),
                complex_math(f),
            )
        })
        .collect();
    out.push(Block::Display(lines));
    out
}

/// The forces that are not harmonic at the forcing frequency, which the steady state
/// leaves out.
fn not_harmonic(a: &Lumped, r: &Response) -> Option<Block> {
    let req = &r.request;
    if req.rest.is_empty() {
        return None;
    }
    let mut items = vec![
        t("Not harmonic at "),
        m(sym("Omega")),
        t(", and left out of the steady state: "),
    ];
    for (k, (c, f)) in req.rest.iter().enumerate() {
        if k > 0 {
            items.push(t(", "));
        }
        items.push(m(row(vec![
            sub(sym("f"), sym(name(&a.problem, *c))),
            op(Op::Eq),
            exact(f),
        ])));
    }
    items.push(t(" (a constant load deflects the equilibrium; a force at another frequency has its own steady state, added to this one)."));
    Some(para(items))
}

/// The forcing frequency against the natural frequencies: near a resonance or clear.
fn against_natural(r: &Response) -> Option<Block> {
    let w = r.omegas.first()?;
    let ratios: Vec<(usize, f64)> = r
        .natural
        .iter()
        .enumerate()
        .filter(|(_, x)| **x > 0.0)
        .map(|(i, x)| (i + 1, w / x))
        .collect();
    if ratios.is_empty() {
        return None;
    }
    let mut items = vec![t("Against the natural frequencies: ")];
    for (k, (i, ratio)) in ratios.iter().enumerate() {
        if k > 0 {
            items.push(t(", "));
        }
        items.push(m(row(vec![
            frac(sym("Omega"), indexed("omega", *i)),
            op(Op::Eq),
            number(*ratio),
        ])));
    }
    let near = ratios
        .iter()
        .any(|(_, x)| (x - 1.0).abs() < mdof_analysis::RESONANCE_BAND);
    items.push(t(if near {
        " — the forcing frequency is within the resonance band of a natural frequency."
    } else {
        " — the forcing frequency is clear of resonance."
    }));
    Some(para(items))
}

/// Unit forces and base motions swept over frequency: the steady state, the impedance and
/// the receptance matrix.
fn sweep(problem: &Problem, r: &Response, bases: &[usize]) -> Block {
    let req = &r.request;
    let forces: Vec<Math> = req
        .inputs
        .iter()
        .filter(|i| !i.is_base())
        .map(|i| sym(i.name.clone()))
        .collect();
    let mut items = Vec::new();
    let no_forces = forces.is_empty();
    if !no_forces {
        items.push(t("A harmonic force "));
        items.push(m(row(vec![
            sym("F"),
            sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
        ])));
        items.push(t(" acts at "));
        items.push(m(names_row(forces)));
        items.push(t(if bases.is_empty() { "" } else { "; " }));
    }
    if !bases.is_empty() {
        items.push(t(match (no_forces, bases.len() > 1) {
            (true, false) => "The base motion ",
            (true, true) => "The base motions ",
            (false, false) => "the base motion ",
            (false, true) => "the base motions ",
        }));
        let names: Vec<Math> = bases.iter().map(|&i| input_name(r, i)).collect();
        items.push(m(names_row(names)));
        items.push(t(if bases.len() == 1 {
            " is harmonic, "
        } else {
            " are harmonic, "
        }));
        for (k, &i) in bases.iter().enumerate() {
            if k > 0 {
                items.push(t(", "));
            }
            let motion = &r.request.inputs[i].name;
            items.push(m(row(vec![
                sym(motion.clone()),
                op(Op::Eq),
                sym(amplitude_name(problem, motion)),
                sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
            ])));
        }
    }
    items.push(t(". The steady state "));
    items.push(m(row(vec![
        named_vector("x"),
        op(Op::Eq),
        named_vector("X"),
        sup(sym("e"), row(vec![sym("j"), sym("omega"), sym("t")])),
    ])));
    items.push(t(" solves "));
    items.push(m(row(vec![
        sym("Z"),
        paren(sym("omega")),
        named_vector("X"),
        op(Op::Eq),
        named_vector("b"),
    ])));
    items.push(t(" with the impedance "));
    items.push(m(row(vec![
        sym("Z"),
        paren(sym("omega")),
        op(Op::Eq),
        named_matrix("K"),
        op(Op::Minus),
        sup(sym("omega"), Math::Int(2)),
        named_matrix("M"),
        op(Op::Plus),
        sym("j"),
        sym("omega"),
        named_matrix("C"),
    ])));
    items.push(t(", so "));
    items.push(m(row(vec![
        named_vector("X"),
        op(Op::Eq),
        sym("H"),
        paren(sym("omega")),
        named_vector("b"),
    ])));
    items.push(t(" with the receptance matrix "));
    items.push(m(row(vec![
        sym("H"),
        op(Op::Eq),
        sup(sym("Z"), Math::Int(-1)),
    ])));
    items.push(t("."));
    para(items)
}

/// The amplitude of a base motion by the problem's own name: its upper-case form (`y` is
/// `Y`, `h1` is `H1`), unless that names something else already (a coordinate, a
/// parameter, or the notation of the key: H the receptance, X the response, Z the
/// impedance...), then with a subscript 0 (`h` is `H_0`).
pub(crate) fn amplitude_name(problem: &Problem, motion: &str) -> String {
    const NOTATION: &[&str] = &["H", "X", "Z", "F", "M", "K", "C", "T", "D", "U", "I"];
    let taken = |n: &str| {
        NOTATION.contains(&n)
            || problem.coordinates.iter().any(|c| c.name == n)
            || problem.parameters.iter().any(|p| p.name == n)
    };
    let mut chars = motion.chars();
    let upper: String = chars
        .next()
        .map(|c| c.to_uppercase().chain(chars).collect())
        .unwrap_or_default();
    let candidates = [
        upper.clone(),
        format!("{upper}_0"),
        format!("{upper}_b"),
        format!("{motion}_0"),
    ];
    candidates
        .into_iter()
        .find(|n| *n != motion && !taken(n))
        .unwrap_or_else(|| format!("{motion}_amp"))
}

/// A base motion's forces b(omega) times its amplitude, and each input's b.
fn base_motion(problem: &Problem, r: &Response, bases: &[usize]) -> Vec<Block> {
    let mut out = Vec::new();
    let motion = r.request.inputs[bases[0]].name.clone();
    let amplitude = amplitude_name(problem, &motion);
    let forces: Vec<Math> = bases
        .iter()
        .map(|&i| {
            let n = &r.request.inputs[i].name;
            row(vec![
                sub(named_vector("b"), sym(n.clone())),
                paren(sym("omega")),
                sym(amplitude_name(problem, n)),
            ])
        })
        .collect();
    let mut forces_row = Vec::new();
    for (k, f) in forces.into_iter().enumerate() {
        if k > 0 {
            forces_row.push(op(Op::Plus));
        }
        forces_row.push(f);
    }
    let mut items = vec![
        t("A base motion moves the springs and dampers it is attached to: its terms in the equations of motion are the forces "),
        m(row(forces_row)),
        t(", with "),
        m(row(vec![
            sub(named_vector("b"), sym(motion.clone())),
            op(Op::Eq),
            crate::math::partial("f", sym(motion.clone())),
            op(Op::Plus),
            sym("j"),
            sym("omega"),
            crate::math::partial("f", sym(format!("{motion}'"))),
            op(Op::Minus),
            sup(sym("omega"), Math::Int(2)),
            crate::math::partial("f", sym(format!("{motion}''"))),
        ])),
    ];
    if bases.len() > 1 {
        items.push(t(" (and likewise for the others)"));
    }
    items.push(t(". The ratio "));
    items.push(m(frac(sym("X"), sym(amplitude))));
    items.push(t(" is a transmissibility:"));
    out.push(para(items));
    let lines: Vec<Line> = bases
        .iter()
        .map(|&i| {
            Line::eq(
                sub(named_vector("b"), input_name(r, i)),
                Math::Matrix(
                    Fence::Brace,
                    r.excitations[i]
                        .iter()
                        .map(|c| vec![complex_math(c)])
                        .collect(),
                ),
            )
        })
        .collect();
    out.push(Block::Display(lines));
    out
}

/// Modal damping ratios: c_r = 2 zeta_r omega_r m_r, and the damping matrix they imply.
fn modal_damping(a: &Lumped, d: &mdof_input::response::ModalDamping) -> Block {
    let ratios: Vec<Math> = d
        .ratios
        .iter()
        .map(|q| exact(&RatFunc::constant(q.clone())))
        .collect();
    let mut items = vec![t("The damping is modal: each mode has the damping ratio ")];
    if d.uniform {
        items.push(m(row(vec![
            sub(sym("zeta"), sym("r")),
            op(Op::Eq),
            ratios[0].clone(),
        ])));
    } else {
        items.push(m(row(vec![
            sub(sym("zeta"), sym("r")),
            op(Op::Eq),
            Math::List(Fence::Paren, ratios),
        ])));
    }
    items.push(t(", so "));
    items.push(m(row(vec![
        sub(sym("c"), sym("r")),
        op(Op::Eq),
        Math::Int(2),
        sub(sym("zeta"), sym("r")),
        sub(sym("omega"), sym("r")),
        sub(sym("m"), sym("r")),
    ])));
    if !a.system.linear.damping.is_zero() {
        items.push(t(
            "; these ratios replace the damping matrix of the problem in the response",
        ));
    }
    items.push(t(". The direct route uses the damping matrix they imply, "));
    items.push(m(row(vec![
        named_matrix("C"),
        op(Op::Eq),
        named_matrix("M"),
        named_matrix("Phi"),
        text("diag"),
        paren(frac(
            sub(sym("c"), sym("r")),
            sup(sub(sym("m"), sym("r")), Math::Int(2)),
        )),
        sup(
            named_matrix("Phi"),
            Math::Notation(crate::math::Notation::Transpose),
        ),
        named_matrix("M"),
    ])));
    items.push(t("."));
    para(items)
}
