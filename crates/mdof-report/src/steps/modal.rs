//! Orthogonality and modal coordinates: Phi^T M Phi and Phi^T K Phi (exact where the modes
//! are), the modal forces Phi^T f and the uncoupled modal equations.

use super::{list, long_form, presentable, s, Context};
use crate::block::{m, note, para, t, Block, Line};
use crate::math::{
    diag, exact, named_matrix, named_vector, op, phi_t, row, short, sub, sym, Math, Op,
};
use crate::note::NoteCode;
use crate::render::text::Text;
use mdof_algebra::{Poly, RatFunc, Q};
use mdof_analysis::Lumped;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// `modal_forces`: Phi^T f.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ModalForcesJson {
    /// Phi^T f with the exact modes, in the parameters; null unless every mode is exact.
    pub exact: Option<Vec<String>>,
    /// Phi^T f with Phi the numeric modes (`mode_shapes.modes`), at the parameter values: a
    /// number in N (or the unit of the coordinate's force) where every parameter of f has a
    /// value, else an expression with full-precision coefficients in what has none (a force
    /// amplitude left symbolic, a base motion `h`, the time `t`); null without numeric modes.
    pub values: Option<Vec<ValueJson>>,
}

/// A value: a number in SI, or, where it must stay an expression (in the time `t`, or in an
/// input without a value), that expression with every parameter value substituted.
#[derive(Deserialize, Serialize, JsonSchema, Clone, Debug, PartialEq)]
#[serde(untagged)]
pub enum ValueJson {
    /// In SI units.
    Number(f64),
    /// In the problem-file syntax, naming no parameter that has a value.
    Expression(String),
}

/// Phi_r^T f at the values, with the numeric mode `shape`: a number, or an expression in
/// what has no value, its coefficients at full precision (`0.6139990234*h1 - 2.5*h2`).
fn modal_force_value(a: &Lumped, shape: &[f64], forces: &[RatFunc]) -> ValueJson {
    let valued: Vec<RatFunc> = forces
        .iter()
        .map(|f| mdof_algebra::calculus::substitute(f, &a.values.exact))
        .collect();
    let numbers: Option<Vec<f64>> = valued.iter().map(|f| f.eval_f64(&|_| None)).collect();
    if let Some(n) = numbers {
        return ValueJson::Number(shape.iter().zip(&n).map(|(u, f)| u * f).sum());
    }
    if valued.iter().any(|f| f.den().as_constant().is_none()) {
        // a force with a denominator in what has no value: each coordinate's force scaled
        let parts: Vec<String> = shape
            .iter()
            .zip(&valued)
            .filter(|(u, f)| **u != 0.0 && !f.is_zero())
            .map(|(u, f)| format!("({u})*({})", mdof_algebra::print::text(f)))
            .collect();
        return ValueJson::Expression(parts.join(" + "));
    }
    let pieces: Vec<(bool, String)> = combined_terms(shape, &valued)
        .iter()
        .map(|(mono, c)| {
            let name = mdof_algebra::print::text(mono);
            let body = match (name.as_str(), c.abs()) {
                ("1", m) => m.to_string(),
                (n, 1.0) => n.to_string(),
                (n, m) => format!("{m}*{n}"),
            };
            (*c < 0.0, body)
        })
        .collect();
    if pieces.is_empty() {
        return ValueJson::Number(0.0);
    }
    ValueJson::Expression(crate::render::joined(pieces))
}

/// Phi_r^T f as one coefficient per monomial of what has no value, summed over the
/// coordinates in numbers (`44840*h1 + 12404*h2`), the zero ones left out; the forces'
/// denominators numbers.
fn combined_terms(shape: &[f64], valued: &[RatFunc]) -> Vec<(RatFunc, f64)> {
    let mut terms: Vec<(String, RatFunc, f64)> = Vec::new();
    for (u, f) in shape.iter().zip(valued) {
        let den = f.den().as_constant().and_then(|d| d.to_f64());
        for (mono, q) in f.num().terms() {
            let (Some(d), Some(q)) = (den, q.to_f64()) else {
                continue;
            };
            let m = RatFunc::new(Poly::term(mono.clone(), Q::one()), Poly::one());
            let name = mdof_algebra::print::text(&m);
            match terms.iter_mut().find(|(n, ..)| *n == name) {
                Some((_, _, c)) => *c += u * q / d,
                None => terms.push((name, m, u * q / d)),
            }
        }
    }
    terms
        .into_iter()
        .filter(|(.., c)| *c != 0.0)
        .map(|(_, m, c)| (m, c))
        .collect()
}

/// `orthogonality_residual`: the largest off-diagonals of Phi^T M Phi and Phi^T K Phi.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct ResidualJson {
    /// The largest off-diagonal of Phi^T M Phi, relative to its diagonal.
    pub mass: f64,
    /// The same for Phi^T K Phi.
    pub stiffness: f64,
}

/// A modal coefficient: exact where the modes are, else a number.
#[derive(Clone)]
enum Coefficient {
    Exact(RatFunc),
    Number(f64),
    /// Too long to print, with no values to give instead: named (`M_2`), the JSON has it.
    Named(&'static str, usize),
}

impl Coefficient {
    fn math(&self) -> Math {
        match self {
            Coefficient::Exact(f) => exact(f),
            Coefficient::Number(x) => short(*x),
            Coefficient::Named(letter, r) => sub(sym(*letter), Math::Int(*r as i64 + 1)),
        }
    }
    /// Whether it is written with a minus sign (a negative number, or a monomial with a
    /// negative coefficient), and its magnitude.
    fn signed(&self) -> (bool, Coefficient) {
        match self {
            Coefficient::Exact(f)
                if f.num().is_monomial() && f.num().leading_coeff().is_negative() =>
            {
                (true, Coefficient::Exact(f.neg()))
            }
            Coefficient::Number(x) if *x < 0.0 => (true, Coefficient::Number(-x)),
            c => (false, c.clone()),
        }
    }
    fn is_zero(&self) -> bool {
        match self {
            Coefficient::Exact(f) => f.is_zero(),
            Coefficient::Number(x) => *x == 0.0,
            Coefficient::Named(..) => false,
        }
    }
}

/// Phi_r^T f with a numeric mode, at the values: one number where every parameter of f
/// has a value (`6.13999`, never `0.613999*F` with F valued), else the forces with the
/// values substituted, scaled by the mode's components.
fn valued_force(a: &Lumped, shape: &[f64], forces: &[RatFunc]) -> Math {
    if let ValueJson::Number(x) = modal_force_value(a, shape, forces) {
        return short(x);
    }
    let valued: Vec<RatFunc> = forces
        .iter()
        .map(|f| mdof_algebra::calculus::substitute(f, &a.values.exact))
        .collect();
    if valued.iter().any(|f| f.den().as_constant().is_none()) {
        return numeric_force(shape, &valued);
    }
    // one number per monomial of what has no value: `44840 h1 + 12404 h2`
    let mut items = Vec::new();
    for (mono, c) in combined_terms(shape, &valued) {
        match (items.is_empty(), c < 0.0) {
            (true, true) => items.push(op(Op::Minus)),
            (true, false) => {}
            (false, true) => items.push(op(Op::Minus)),
            (false, false) => items.push(op(Op::Plus)),
        }
        items.push(match mono.is_one() {
            true => short(c.abs()),
            false if c.abs() == 1.0 => exact(&mono),
            false => Math::product(vec![short(c.abs()), exact(&mono)]),
        });
    }
    if items.is_empty() {
        Math::Int(0)
    } else {
        row(items)
    }
}

/// Phi^T f with numeric modes: `0.7071 f1 + 0.5 f2` (exactly 0 where f is; `f1`, not
/// `1 f1`, for a component of 1).
fn numeric_force(shape: &[f64], forces: &[RatFunc]) -> Math {
    let mut items = Vec::new();
    for (phi, f) in shape.iter().zip(forces) {
        if f.is_zero() || *phi == 0.0 {
            continue;
        }
        let negative = *phi < 0.0;
        if !items.is_empty() {
            items.push(op(if negative { Op::Minus } else { Op::Plus }));
        } else if negative {
            items.push(op(Op::Minus));
        }
        // a component of 1 is no coefficient: `F`, not `1F`
        let unit = (phi.abs() - 1.0).abs() <= 1e-12;
        let body = if f.num().len() > 1 && (negative || !unit) {
            crate::math::paren(exact(f))
        } else {
            exact(f)
        };
        if unit {
            items.push(body);
        } else {
            items.push(Math::product(vec![short(phi.abs()), body]));
        }
    }
    if items.is_empty() {
        Math::Int(0)
    } else {
        row(items)
    }
}

struct Modal {
    mass: Vec<Coefficient>,
    stiffness: Vec<Coefficient>,
    forces: Vec<Math>,
    exact: bool,
}

fn modal(a: &Lumped) -> Option<Modal> {
    let forces_vec = &a.system.linear.forces;
    if let Some(e) = &a.exact_modal {
        let forces = a
            .modes
            .iter()
            .filter_map(|x| x.shape.symbolic.as_ref())
            .map(|shape| {
                exact(
                    &shape
                        .iter()
                        .zip(forces_vec)
                        .fold(RatFunc::zero(), |acc, (u, f)| acc.add(&u.mul(f))),
                )
            })
            .collect();
        return Some(Modal {
            mass: e
                .modal_mass
                .iter()
                .cloned()
                .map(Coefficient::Exact)
                .collect(),
            stiffness: e
                .modal_stiffness
                .iter()
                .cloned()
                .map(Coefficient::Exact)
                .collect(),
            forces,
            exact: e.orthogonal,
        });
    }
    let sol = a.solution.as_ref()?;
    Some(Modal {
        mass: sol
            .modal_mass
            .iter()
            .map(|x| Coefficient::Number(*x))
            .collect(),
        stiffness: sol
            .modal_stiffness
            .iter()
            .map(|x| Coefficient::Number(*x))
            .collect(),
        forces: a
            .modes
            .iter()
            .filter_map(|x| x.shape.numeric.as_deref())
            .map(|shape| valued_force(a, shape, forces_vec))
            .collect(),
        exact: false,
    })
}

/// `M_r p_r'' + K_r p_r = F_r`.
fn equation(
    r: usize,
    mass: &Coefficient,
    damping: Option<&Coefficient>,
    stiffness: &Coefficient,
    force: &Math,
) -> Line {
    let p = |suffix: &str| sym(format!("p{}{suffix}", r + 1));
    let term = |c: &Coefficient, x: Math| match c {
        Coefficient::Exact(f) => Math::Combination(vec![(f.clone(), x)]),
        Coefficient::Number(_) | Coefficient::Named(..) => Math::product(vec![c.math(), x]),
    };
    let mut lhs = vec![term(mass, p("''"))];
    for (c, x) in [(damping, p("'")), (Some(stiffness), p(""))] {
        let Some(c) = c.filter(|c| !c.is_zero()) else {
            continue;
        };
        // a negative coefficient (an unstable mode's stiffness) is written `- k*p1`
        let (minus, c) = c.signed();
        lhs.push(op(if minus { Op::Minus } else { Op::Plus }));
        lhs.push(term(&c, x));
    }
    Line::eq(row(lhs), force.clone())
}

/// The modal damping coefficients, where the damping is proportional: exact where the
/// modes are and the forms are short, else in numbers.
fn modal_damping(a: &Lumped, n: usize) -> Option<Vec<Coefficient>> {
    let d = a
        .damping
        .as_ref()
        .filter(|d| d.proportional == Some(true))?;
    match (&d.modal_exact, &d.modal) {
        (Some(e), _) if (0..n).all(|r| presentable(e.get(r, r))) => Some(
            (0..n)
                .map(|r| Coefficient::Exact(e.get(r, r).clone()))
                .collect(),
        ),
        (_, Some(c)) => Some((0..n).map(|r| Coefficient::Number(c[r][r])).collect()),
        _ => None,
    }
}

/// Closed forms too long for the keys give way to the numbers, where there are numbers.
fn presentable_modal(a: &Lumped, mut md: Modal) -> (Modal, bool) {
    let mut long = false;
    let numeric = a.solution.as_ref();
    for (list, values, letter) in [
        (&mut md.mass, numeric.map(|s| &s.modal_mass), "M"),
        (&mut md.stiffness, numeric.map(|s| &s.modal_stiffness), "K"),
    ] {
        for (r, c) in list.iter_mut().enumerate() {
            if let Coefficient::Exact(f) = c {
                if !presentable(f) {
                    long = true;
                    *c = match values {
                        Some(v) => Coefficient::Number(v[r]),
                        None => Coefficient::Named(letter, r),
                    };
                }
            }
        }
    }
    (md, long)
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    if super::one_degree::applies(a) {
        return Vec::new();
    }
    let Some(md) = modal(a) else {
        return vec![note(
            NoteCode::NoValues,
            "modal_mass",
            "Without exact mode shapes or parameter values there are no modal masses or modal equations.",
        )];
    };
    let (md, long) = presentable_modal(a, md);
    let mut out = vec![Block::Heading(
        cx.sub(),
        "Orthogonality and modal coordinates".into(),
    )];
    let named = md
        .mass
        .iter()
        .chain(&md.stiffness)
        .any(|c| matches!(c, Coefficient::Named(..)));
    let paths = [
        "modal_mass_exact",
        "modal_stiffness_exact",
        "modal_equations",
    ];
    if named {
        out.push(crate::block::remark(
            NoteCode::LongForm,
            &paths,
            format!("Some modal masses and stiffnesses are too long to print here and there are no parameter values to give them at: they are written M_r and K_r, and in full in {}.", super::IN_FULL),
        ));
    } else if long {
        out.push(long_form(
            &paths,
            "the modal masses, stiffnesses and equations",
        ));
    }
    out.push(Block::Display(vec![
        Line::eq(
            phi_t("M"),
            diag(md.mass.iter().map(Coefficient::math).collect()),
        ),
        Line::eq(
            phi_t("K"),
            diag(md.stiffness.iter().map(Coefficient::math).collect()),
        ),
    ]));
    let damped = !a.system.linear.damping.is_zero();
    let modal_damping = modal_damping(a, md.mass.len());
    out.push(para(vec![
        t(if md.exact {
            "The off-diagonal terms vanish exactly, and "
        } else {
            "The off-diagonal terms vanish (to rounding), and "
        }),
        m(row(vec![
            crate::math::omega_squared_r(),
            op(Op::Eq),
            Math::Frac(
                Box::new(sub(sym("K"), crate::math::ix("rr"))),
                Box::new(sub(sym("M"), crate::math::ix("rr"))),
            ),
        ])),
        t(" for every mode. With "),
        m(row(vec![
            named_vector("x"),
            op(Op::Eq),
            named_matrix("Phi"),
            named_vector("p"),
        ])),
        t(match (damped, &modal_damping) {
            (false, _) => " the equations uncouple:",
            (true, Some(_)) => " the damping is proportional and the damped equations uncouple:",
            (true, None) => " the mass and stiffness terms uncouple, but the damping does not (see the damping below); without it the modal equations are",
        }),
    ]));
    out.push(Block::Display(super::abridged_lines(
        (0..md.mass.len())
            .map(|r| {
                let c = modal_damping.as_ref().map(|c| &c[r]);
                equation(r, &md.mass[r], c, &md.stiffness[r], &md.forces[r])
            })
            .collect(),
    )));
    out
}

/// Orthogonality and the modal coordinates in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// The diagonal of Phi^T M Phi with the numeric modes; null without numbers.
    pub modal_mass: Option<Vec<f64>>,
    /// The diagonal of Phi^T K Phi with the numeric modes (k_r, in the unit of stiffness of
    /// the coordinates); null without numbers.
    pub modal_stiffness: Option<Vec<f64>>,
    /// The diagonal of Phi^T M Phi with the exact modes; null unless every mode is exact.
    pub modal_mass_exact: Option<Vec<String>>,
    /// The diagonal of Phi^T K Phi with the exact modes; null unless every mode is exact.
    pub modal_stiffness_exact: Option<Vec<String>>,
    /// Phi^T f, the modal forces: exactly and at the values; null without modes.
    pub modal_forces: Option<ModalForcesJson>,
    /// `M_r*p_r'' + K_r*p_r = F_r` per mode; null without exact or numeric modes.
    pub modal_equations: Option<Vec<String>>,
    /// The largest off-diagonals of Phi^T M Phi and Phi^T K Phi with the numeric modes;
    /// null without numbers.
    pub orthogonality_residual: Option<ResidualJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let text = Text { digits: 6 };
    let sol = a.solution.as_ref();
    let forces_vec = &a.system.linear.forces;
    let exact = a.exact_modal.as_ref();
    let exact_forces: Option<Vec<String>> = a.exact_modal.as_ref().map(|_| {
        a.modes
            .iter()
            .filter_map(|x| x.shape.symbolic.as_ref())
            .map(|shape| {
                s(&shape
                    .iter()
                    .zip(forces_vec)
                    .fold(RatFunc::zero(), |acc, (u, f)| acc.add(&u.mul(f))))
            })
            .collect()
    });
    let numeric_forces: Option<Vec<ValueJson>> = a
        .modes
        .iter()
        .map(|x| {
            x.shape
                .numeric
                .as_deref()
                .map(|sh| modal_force_value(a, sh, forces_vec))
        })
        .collect();
    let modal_forces =
        (exact_forces.is_some() || numeric_forces.is_some()).then_some(ModalForcesJson {
            exact: exact_forces,
            values: numeric_forces,
        });
    let modal_equations = modal(a)
        .filter(|_| !super::one_degree::applies(a))
        .map(|md| {
            let damping = modal_damping(a, md.mass.len());
            (0..md.mass.len())
                .map(|r| {
                    let c = damping.as_ref().map(|c| &c[r]);
                    let l = equation(r, &md.mass[r], c, &md.stiffness[r], &md.forces[r]);
                    let rhs = l
                        .chain
                        .first()
                        .map(|(_, x)| text.math(x))
                        .unwrap_or_default();
                    format!("{} = {rhs}", text.math(&l.lhs))
                })
                .collect()
        });
    Fragment {
        modal_mass: sol.map(|sol| sol.modal_mass.clone()),
        modal_stiffness: sol.map(|sol| sol.modal_stiffness.clone()),
        modal_mass_exact: exact.map(|e| list(&e.modal_mass)),
        modal_stiffness_exact: exact.map(|e| list(&e.modal_stiffness)),
        modal_forces,
        modal_equations,
        orthogonality_residual: sol.map(|sol| ResidualJson {
            mass: sol.orthogonality_mass,
            stiffness: sol.orthogonality_stiffness,
        }),
    }
}
