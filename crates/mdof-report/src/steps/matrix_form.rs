//! The equations of motion, one per coordinate, and in matrix form M x'' + C x' + K x = f.

use super::{coordinates, list, matrix, strings, Context};
use crate::block::{m, para, prose, t, Block, Line};
use crate::math::{column, exact, named_matrix, named_vector, op, row, sym, Math, Op};
use mdof_analysis::Lumped;
use mdof_model::mechanics::equations::equations_of_motion;
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// The notes among `blocks(a, _)`: only that a large problem's matrices are abridged.
pub(crate) fn notes(a: &Lumped) -> Vec<Block> {
    if !super::large(&a.problem) {
        return Vec::new();
    }
    vec![super::abridged_note(&[
        "equations_of_motion",
        "mass_matrix",
        "stiffness_matrix",
        "damping_matrix",
    ])]
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let lin = &a.system.linear;
    let names = coordinates(&a.problem);
    let equations = equations_of_motion(lin, &names);
    let mut out = vec![Block::Heading(
        cx.sub(),
        "Equations of motion in matrix form".into(),
    )];
    out.extend(notes(a));
    out.push(Block::Display(super::abridged_lines(
        equations
            .iter()
            .map(|e| {
                Line::eq(
                    Math::Combination(e.terms.iter().map(|(c, n)| (c.clone(), sym(n))).collect()),
                    exact(&e.rhs),
                )
            })
            .collect(),
    )));
    let damped = !lin.damping.is_zero();
    let mut form = vec![named_matrix("M"), named_vector("x''")];
    if damped {
        form.extend([op(Op::Plus), named_matrix("C"), named_vector("x'")]);
    }
    form.extend([
        op(Op::Plus),
        named_matrix("K"),
        named_vector("x"),
        op(Op::Eq),
        named_vector("f"),
    ]);
    out.push(para(vec![t("that is "), m(row(form)), t(" with")]));
    let mut lines = vec![Line::eq(named_matrix("M"), matrix(&lin.mass))];
    if damped {
        lines.push(Line::eq(named_matrix("C"), matrix(&lin.damping)));
    }
    lines.push(Line::eq(named_matrix("K"), matrix(&lin.stiffness)));
    out.push(Block::Display(lines));
    let vector = |suffix: &str| column(names.iter().map(|c| sym(format!("{c}{suffix}"))).collect());
    out.push(Block::Display(vec![Line::just(row(vec![
        named_vector("x"),
        op(Op::Eq),
        vector(""),
        op(Op::Sep),
        named_vector("x'"),
        op(Op::Eq),
        vector("'"),
        op(Op::Sep),
        named_vector("x''"),
        op(Op::Eq),
        vector("''"),
        op(Op::Sep),
        named_vector("f"),
        op(Op::Eq),
        column(lin.forces.iter().map(exact).collect()),
    ]))]));
    out.extend(valued(a));
    out
}

/// M, C and K with the parameter values, when they all have values and are not numbers
/// already.
fn valued(a: &Lumped) -> Vec<Block> {
    let lin = &a.system.linear;
    let symbolic = |m: &mdof_algebra::matrix::Matrix| {
        m.to_rows_ref()
            .iter()
            .any(|x| x.vars().iter().any(|v| !v.is_numeric()))
    };
    if !a.numeric || !(symbolic(&lin.mass) || symbolic(&lin.stiffness) || symbolic(&lin.damping)) {
        return Vec::new();
    }
    let at = |m: &mdof_algebra::matrix::Matrix| {
        m.map(|x| mdof_algebra::calculus::substitute(x, &a.values.exact))
    };
    let mut lines = vec![Line::eq(named_matrix("M"), at_values(&at(&lin.mass)))];
    let c = at(&lin.damping);
    if !lin.damping.is_zero()
        && c.to_rows_ref()
            .iter()
            .all(|x| x.vars().iter().all(|v| v.is_numeric()))
    {
        lines.push(Line::eq(named_matrix("C"), at_values(&c)));
    }
    lines.push(Line::eq(named_matrix("K"), at_values(&at(&lin.stiffness))));
    vec![
        prose("With the parameter values (SI units):"),
        Block::Display(lines),
    ]
}

/// The most digits of a numerator or denominator of a fraction a key prints as it is at the values
/// (`1/2`, `75/2`); a longer one (`16658361/8000000`) is a decimal to the key's digits, as
/// by hand.
const SMALL_FRACTION: usize = 4;

/// Whether a value is a rational number too long to read as a fraction.
fn long_fraction(x: &mdof_algebra::RatFunc) -> bool {
    let digits = |n: String| n.trim_start_matches('-').len();
    x.as_constant().is_some_and(|q| {
        !q.is_integer()
            && (digits(q.numer().to_string()) > SMALL_FRACTION
                || digits(q.denom().to_string()) > SMALL_FRACTION)
    })
}

/// A matrix at the parameter values: exactly, unless an entry is a long fraction; then
/// every entry that is one as a decimal (the JSON keeps them exactly).
fn at_values(mat: &mdof_algebra::matrix::Matrix) -> Math {
    if !mat.to_rows_ref().iter().any(|x| long_fraction(x)) {
        return matrix(mat);
    }
    crate::math::grid(
        crate::math::Fence::Bracket,
        mat.rows(),
        mat.cols(),
        |i, j| {
            let x = mat.get(i, j);
            match x.eval_f64(&|_| None).filter(|_| long_fraction(x)) {
                Some(v) => crate::math::number(v),
                None => exact(x),
            }
        },
    )
}

/// The matrices and the equations of motion in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// M, exactly (entries in the problem-file syntax), rows in the order of `coordinates`.
    pub mass_matrix: Vec<Vec<String>>,
    /// K, exactly, rows in the order of `coordinates`.
    pub stiffness_matrix: Vec<Vec<String>>,
    /// C, exactly (zeros without damping), rows in the order of `coordinates`.
    pub damping_matrix: Vec<Vec<String>>,
    /// The flexibility matrix, where the problem gives one or is a beam; null otherwise.
    pub flexibility_matrix: Option<Vec<Vec<String>>>,
    /// f, the generalised forces, exactly, one per coordinate (in t where they depend on
    /// it).
    pub forces: Vec<String>,
    /// `lhs = rhs` per coordinate, in the problem-file syntax.
    pub equations_of_motion: Vec<String>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let lin = &a.system.linear;
    let mass_matrix = strings(&lin.mass);
    let stiffness_matrix = strings(&lin.stiffness);
    let damping_matrix = strings(&lin.damping);
    let flexibility_matrix = a.system.flexibility.as_ref().map(strings);
    let forces = list(&lin.forces);
    let equations_of_motion = equations_of_motion(lin, &coordinates(&a.problem))
        .iter()
        .map(|e| e.text())
        .collect();
    Fragment {
        mass_matrix,
        stiffness_matrix,
        damping_matrix,
        flexibility_matrix,
        forces,
        equations_of_motion,
    }
}
