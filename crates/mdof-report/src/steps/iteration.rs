//! Matrix iteration: the operator, every iterate (exact where the count is fixed, numeric
//! beside), the sweeping matrices, the convergence history as a table and a plot, and the
//! comparison with the determinant method.

use super::{list, matrix, presentable, s, strings, Context, PRESENTABLE_CHARS};
use crate::block::{b, m, note, para, prose, t, table, Block, Figure, Line};
use crate::figures;
use crate::math::{
    exact, frac, indexed, named_matrix, named_vector, number, number_tuple, op, paren, quantity,
    row, sub, sup, sym, text, tuple, Fence, Math, Op,
};
use crate::note::NoteCode;
use mdof_analysis::Lumped;
use mdof_model::methods::iteration::{NumericStep, Operator};
use mdof_model::methods::{IterationResult, IterationRun};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// Iterates shown in the keys before the list is abridged (the JSON has them all).
const SHOWN: usize = 12;

/// An entry of `matrix_iteration.runs[].iterations`: one iterate.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct IterateJson {
    /// D u exactly; null for a numeric iteration.
    pub product: Option<Vec<String>>,
    /// The scaling factor taken out of the product (its largest component), exactly.
    pub factor: Option<String>,
    /// The normalised iterate, exactly (the product divided by the factor).
    pub vector: Option<Vec<String>>,
    /// omega^2 from this iterate, exactly.
    pub estimate: Option<String>,
    /// The normalised iterate in numbers; null when a parameter has no value.
    pub vector_value: Option<Vec<f64>>,
    /// The estimate of omega^2 from this iterate, in (rad/s)^2; null without values.
    pub estimate_value: Option<f64>,
}

/// An entry of `matrix_iteration.runs`: the iteration to one mode.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct RunJson {
    /// The mode it converges to, counted from the lowest (1-based).
    pub mode: usize,
    /// The sweeping matrix S used, exactly; null for the first mode (nothing to sweep) or an
    /// iteration to a tolerance (swept in numbers).
    pub sweeping_matrix: Option<Vec<Vec<String>>>,
    /// The sweeping matrix S used, in numbers (at the parameter values); null for the first
    /// mode or without values.
    pub sweeping_matrix_values: Option<Vec<Vec<f64>>>,
    /// The trial vector this run starts from, exactly: S u0, the start with the modes found
    /// so far swept out, scaled so that its first non-zero component is 1 (the start itself
    /// for the first run).
    pub start: Vec<String>,
    /// Each iterate, exactly and in numbers.
    pub iterations: Vec<IterateJson>,
    /// The last estimate of omega^2, exactly (fixed count) or null.
    pub omega_squared_exact: Option<String>,
    /// The last estimate of omega^2, in (rad/s)^2; null without values.
    pub omega_squared: Option<f64>,
    /// sqrt of the last estimate, in rad/s; null without values.
    pub rad_per_s: Option<f64>,
    /// The same in Hz.
    pub hz: Option<f64>,
    /// The last iterate scaled to its largest component.
    pub mode_shape: Option<Vec<f64>>,
    /// The determinant method's omega^2 for the same mode, in (rad/s)^2; null without
    /// values.
    pub determinant_method_omega_squared: Option<f64>,
    /// (omega_iteration - omega_determinant) / omega_determinant, signed.
    pub relative_error: Option<f64>,
    /// The M-cosine between the last iterate and the mode (1: the mode itself).
    pub mode_cosine: Option<f64>,
}

/// `matrix_iteration`: matrix iteration and its runs.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct IterationJson {
    /// The operator iterated, as used: `D = a M`, `D = K^-1 M`, `D^-1 = M^-1 K`,
    /// `D = (K + s M)^-1 M`.
    pub operator: String,
    /// The shift s of the shifted form, in (rad/s)^2; null without a shift.
    pub shift: Option<String>,
    /// K is singular (rigid-body modes): the flexibility form is not used.
    pub singular_stiffness: bool,
    /// D has the parameter values substituted (exact numbers).
    pub with_values: bool,
    /// The operator iterated (see `operator`), exactly, rows in coordinate order.
    pub dynamic_matrix: Vec<Vec<String>>,
    /// The start vector, exactly.
    pub start: Vec<String>,
    /// The rigid-body modes of a free system, swept out before the first run, exactly;
    /// empty when K is not singular.
    pub rigid_modes: Vec<Vec<String>>,
    /// The fixed number of iterations; null when iterating to a tolerance.
    pub fixed_iterations: Option<usize>,
    /// The tolerance iterated to; null for a fixed number of iterations.
    pub tolerance: Option<f64>,
    /// One run per mode found, lowest first (past the rigid-body modes).
    pub runs: Vec<RunJson>,
}

fn operator_text(it: &IterationResult) -> String {
    match it.operator {
        Operator::Inverse => format!("D^-1 = {}", it.formed_as),
        _ => format!("D = {}", it.formed_as),
    }
}

/// How D was formed, as a formula: `[a][M]`, `[K]^{-1}[M]`, ...
fn formed_math(formed_as: &str) -> Math {
    let inverse = |x: &str| sup(named_matrix(x), Math::Int(-1));
    match formed_as {
        "a M" => row(vec![named_matrix("a"), named_matrix("M")]),
        "K^-1 M" => row(vec![inverse("K"), named_matrix("M")]),
        "M^-1 K" => row(vec![inverse("M"), named_matrix("K")]),
        _ => row(vec![
            sup(
                paren(row(vec![
                    named_matrix("K"),
                    op(Op::Plus),
                    sym("s"),
                    named_matrix("M"),
                ])),
                Math::Int(-1),
            ),
            named_matrix("M"),
        ]),
    }
}

/// The largest component of the last iterate set to 1.
fn scaled_shape(last: &NumericStep) -> Option<Vec<f64>> {
    let biggest =
        last.vector
            .iter()
            .copied()
            .fold(0.0f64, |acc, x| if x.abs() > acc.abs() { x } else { acc });
    (biggest != 0.0).then(|| last.vector.iter().map(|x| x / biggest).collect())
}

fn signed_error(run: &IterationRun) -> Option<f64> {
    let last = run.numeric.last()?.estimate;
    let reference = run.reference.filter(|r| *r > 0.0)?;
    Some((last.max(0.0).sqrt() - reference.sqrt()) / reference.sqrt())
}

/// The iterations shown in the keys: all, or the first and last few.
fn shown(count: usize) -> Vec<usize> {
    if count <= SHOWN {
        (0..count).collect()
    } else {
        (0..count).filter(|k| *k < 5 || *k + 5 >= count).collect()
    }
}

fn run_blocks(
    a: &Lumped,
    it: &IterationResult,
    run: &IterationRun,
    cx: &Context,
    estimate: &Math,
) -> Vec<Block> {
    let mut out = vec![para(vec![
        b(format!("Mode {}.", run.mode)),
        t(" Starting from "),
        m(row(vec![
            sub(sym("u"), Math::Int(0)),
            op(Op::Eq),
            tuple(&it.start),
        ])),
        t(":"),
    ])];
    out.extend(sweeping(a, it, run));
    let count = run
        .numeric
        .len()
        .max(run.exact.as_ref().map_or(0, Vec::len));
    let mut lines = Vec::new();
    let mut long = false;
    for k in shown(count) {
        let exact_step = run.exact.as_ref().and_then(|e| e.get(k));
        let numeric_step = run.numeric.get(k);
        match (exact_step, numeric_step) {
            (Some(e), n) => {
                let (l, too_long) = exact_iterate(k, e, n);
                lines.extend(l);
                long |= too_long;
            }
            (None, Some(n)) => lines.push(
                Line::eq(
                    sub(sym("u"), Math::Int(k as i64 + 1)),
                    number_tuple(&n.vector),
                )
                .then(
                    Op::Sep,
                    row(vec![
                        sup(sym("omega"), Math::Int(2)),
                        op(Op::Approx),
                        number(n.estimate),
                    ]),
                ),
            ),
            (None, None) => {}
        }
    }
    if !lines.is_empty() {
        out.push(Block::Display(lines));
    }
    if long {
        out.push(note(
            NoteCode::LongForm,
            "matrix_iteration.runs.iterations",
            format!("An exact iterate longer than 240 characters is given in numbers here (or by its estimate alone without values); every iterate is given exactly in {}.", super::IN_FULL),
        ));
    }
    if count > SHOWN {
        out.push(note(
            NoteCode::Abridged,
            "matrix_iteration.runs.iterations",
            format!(
                "Iterations 6 to {} are left out here; every iterate is in {}.",
                count - 5,
                super::IN_FULL
            ),
        ));
    }
    out.push(para(vec![t("with "), m(estimate.clone()), t(".")]));
    out.extend(history(run));
    match run.numeric.last() {
        Some(last) => out.extend(converged(run, last, cx)),
        None => out.extend(exact_only(run, count)),
    }
    out
}

/// The sweeping matrix of a run past the first (or past the rigid-body modes), and the
/// swept trial vector.
fn sweeping(a: &Lumped, it: &IterationResult, run: &IterationRun) -> Vec<Block> {
    let mut out = Vec::new();
    let mut long = false;
    let mut exact_or_numbers = |m: &mdof_algebra::matrix::Matrix| {
        let (shown, too_long) = fitted_matrix(a, m);
        long |= too_long;
        shown
    };
    let sweep = match (&run.sweep, &run.sweep_numeric) {
        (Some(exact_sweep), _) if run.exact.is_some() => Some(exact_or_numbers(exact_sweep)),
        (_, Some(d)) => Some(crate::math::number_grid(Fence::Bracket, d)),
        (Some(exact_sweep), None) => Some(exact_or_numbers(exact_sweep)),
        (None, None) => None,
    };
    if let Some(sw) = sweep {
        out.push(para(vec![
            t(if it.rigid.is_empty() || run.mode > it.rigid.len() + 1 {
                "the modes found so far are swept out with the M-orthogonal sweeping matrix "
            } else {
                "the rigid-body modes are swept out with the M-orthogonal sweeping matrix "
            }),
            m(row(vec![
                named_matrix("S"),
                op(Op::Eq),
                named_matrix("I"),
                op(Op::Minus),
                Math::Notation(crate::math::Notation::Sum),
                frac(
                    row(vec![sym("u"), sup(sym("u"), sym("T")), sym("M")]),
                    row(vec![sup(sym("u"), sym("T")), sym("M"), sym("u")]),
                ),
            ])),
            t(", iterating "),
            m(row(vec![named_matrix("D"), named_matrix("S")])),
            t(":"),
        ]));
        out.push(Block::Display(vec![Line::eq(named_matrix("S"), sw)]));
        if long {
            out.push(note(
                NoteCode::LongForm,
                "matrix_iteration.runs.sweeping_matrix",
                format!("The exact sweeping matrix has rows longer than 240 characters, so it is given in numbers at the parameter values here, and exactly in {}.", super::IN_FULL),
            ));
        }
        if run.start != it.start
            && run.start.iter().map(|x| s(x).len() + 2).sum::<usize>() <= PRESENTABLE_CHARS
        {
            out.push(para(vec![
                t("Swept and scaled, the trial vector is "),
                m(row(vec![
                    named_matrix("S"),
                    sub(sym("u"), Math::Int(0)),
                    op(Op::Eq),
                    tuple(&run.start),
                ])),
                t("."),
            ]));
        }
    }
    out
}

/// A matrix as shown: exactly when each row is within 240 characters, else in numbers at
/// the values (and true), else exactly all the same (and true: the JSON has it).
fn fitted_matrix(a: &Lumped, m: &mdof_algebra::matrix::Matrix) -> (Math, bool) {
    let short = (0..m.rows())
        .all(|i| m.row(i).iter().map(|x| s(x).len() + 2).sum::<usize>() <= PRESENTABLE_CHARS);
    if short {
        return (matrix(m), false);
    }
    let numbers: Option<Vec<Vec<f64>>> = (0..m.rows())
        .map(|i| m.row(i).iter().map(|x| a.eval(x)).collect())
        .collect();
    match numbers {
        Some(d) => (crate::math::number_grid(Fence::Bracket, &d), true),
        None => (matrix(m), true),
    }
}

/// An exact iterate: D u_k, its factor and vector, the estimate, and the same in numbers.
fn exact_iterate(
    k: usize,
    e: &mdof_model::methods::iteration::ExactStep,
    n: Option<&mdof_model::methods::iteration::NumericStep>,
) -> (Vec<Line>, bool) {
    let chars = |v: &[mdof_algebra::RatFunc]| v.iter().map(|x| s(x).len() + 2).sum::<usize>();
    // the line as printed: its label, the two forms, the factor and the estimate
    let long =
        24 + chars(&e.product) + chars(&e.vector) + s(&e.factor).len() + s(&e.estimate).len()
            > PRESENTABLE_CHARS;
    let lhs = row(vec![named_matrix("D"), sub(sym("u"), Math::Int(k as i64))]);
    if long {
        // longer than the rule allows in the parameters or in exact numbers: in numbers
        // where there are values, else the estimate alone (the JSON has every iterate)
        let line = match n {
            Some(n) => Line::eq(
                lhs,
                Math::product(vec![number(n.factor), number_tuple(&n.vector)]),
            )
            .then(
                Op::Sep,
                row(vec![
                    sup(sym("omega"), Math::Int(2)),
                    op(Op::Approx),
                    number(n.estimate),
                ]),
            ),
            None => Line::eq(lhs, text(super::TOO_LONG)).then(
                Op::Sep,
                row(vec![
                    sup(sym("omega"), Math::Int(2)),
                    op(Op::Approx),
                    if presentable(&e.estimate) {
                        exact(&e.estimate)
                    } else {
                        text(super::TOO_LONG)
                    },
                ]),
            ),
        };
        return (vec![line], true);
    }
    // a problem with values iterates in decimals, as by hand: exact fractions such as
    // 6540281047/55661178316800 only for a symbolic problem (the JSON keeps them exactly)
    let at_values = e.product.iter().all(mdof_algebra::RatFunc::is_constant);
    if let Some(n) = n.filter(|_| at_values) {
        let line = Line::eq(lhs, number_tuple(&n.product))
            .then(
                Op::Eq,
                Math::product(vec![number(n.factor), number_tuple(&n.vector)]),
            )
            .then(
                Op::Sep,
                row(vec![
                    sup(sym("omega"), Math::Int(2)),
                    op(Op::Approx),
                    number(n.estimate),
                ]),
            );
        return (vec![line], false);
    }
    let mut lines = Vec::new();
    let (f, rest) =
        mdof_algebra::matrix::Matrix::from_rows(vec![e.product.clone()]).common_factor();
    let product = match f {
        Some(f) => Math::product(vec![
            if f.num().len() > 1 && !mdof_algebra::print::led_as_product(&f) {
                paren(exact(&f))
            } else {
                exact(&f)
            },
            tuple(&rest.to_rows()[0]),
        ]),
        None => tuple(&e.product),
    };
    let factor = if e.factor.num().len() > 1 && !mdof_algebra::print::led_as_product(&e.factor) {
        paren(exact(&e.factor))
    } else {
        exact(&e.factor)
    };
    let first = Line::eq(lhs, product).then(Op::Eq, Math::product(vec![factor, tuple(&e.vector)]));
    let estimate = row(vec![
        sup(sym("omega"), Math::Int(2)),
        op(Op::Approx),
        exact(&e.estimate),
    ]);
    match n {
        Some(n) => {
            lines.push(first);
            lines.push(Line {
                lhs: Math::Text(String::new()),
                chain: vec![(
                    Op::Eq,
                    row(vec![
                        Math::product(vec![number(n.factor), number_tuple(&n.vector)]),
                        op(Op::Sep),
                        estimate,
                        op(Op::Eq),
                        number(n.estimate),
                    ]),
                )],
            });
        }
        None => lines.push(first.then(Op::Sep, estimate)),
    }
    (lines, false)
}

/// The estimates per iteration, as a table.
fn history(run: &IterationRun) -> Option<Block> {
    let header = vec![
        vec![t("Iteration")],
        vec![m(sup(sym("omega"), Math::Int(2)))],
        vec![m(sym("omega")), t(" (rad/s)")],
        vec![m(sym("f")), t(" (Hz)")],
    ];
    let rows = shown(run.numeric.len())
        .into_iter()
        .map(|k| {
            let s = &run.numeric[k];
            let w = s.estimate.max(0.0).sqrt();
            vec![
                vec![t((k + 1).to_string())],
                vec![m(number(s.estimate))],
                vec![m(number(w))],
                vec![m(number(w / (2.0 * std::f64::consts::PI)))],
            ]
        })
        .collect();
    table(header, rows)
}

/// The converged estimate, against the determinant method, the mode shape and the plot of
/// the estimates.
fn converged(
    run: &IterationRun,
    last: &mdof_model::methods::iteration::NumericStep,
    cx: &Context,
) -> Vec<Block> {
    let mut out = Vec::new();
    let w = last.estimate.max(0.0).sqrt();
    let mut items = vec![
        t(format!("After {} iterations ", run.numeric.len())),
        m(row(vec![
            indexed("omega", run.mode),
            op(Op::Approx),
            quantity(number(w), "rad/s"),
        ])),
        t(", "),
        m(row(vec![
            indexed("f", run.mode),
            op(Op::Approx),
            quantity(number(w / (2.0 * std::f64::consts::PI)), "Hz"),
        ])),
    ];
    if let (Some(r), Some(e)) = (run.reference, signed_error(run)) {
        items.push(t("; the determinant method gives "));
        items.push(m(quantity(number(r.sqrt()), "rad/s")));
        if e.abs() < 1e-13 {
            // rounding: a bound, not a number
            items.push(t(" (relative error "));
            items.push(m(crate::math::bound(e.abs())));
            items.push(t(")"));
        } else {
            items.push(t(format!(" (relative error {e:+.1e})")));
        }
    }
    if let Some(c) = run.cosine {
        items.push(t(format!("; the iterate's M-cosine to the mode is {c:.8}")));
    }
    items.push(t("."));
    out.push(para(items));
    if let Some(shape) = scaled_shape(last) {
        out.push(para(vec![
            t("The last iterate scaled to its largest component is the mode shape "),
            m(number_tuple(&shape)),
            t("."),
        ]));
    }
    let points: Vec<(f64, f64)> = run
        .numeric
        .iter()
        .enumerate()
        .map(|(k, s)| ((k + 1) as f64, s.estimate.max(0.0).sqrt()))
        .collect();
    let chart = figures::LineChart {
        series: vec![figures::Series::dotted(&points)],
        reference: run.reference.map(f64::sqrt),
        x_label: "iteration",
        y_label: "$omega$ estimate (rad/s)",
    };
    out.push(Block::Figure(Figure {
        name: format!("{}-iteration-{}", cx.figure_prefix, run.mode),
        caption: format!("Matrix iteration, mode {}: the estimate of omega per iteration (the dashed line is the determinant method).", run.mode),
        scene: chart.scene(),
    }));
    out
}

/// Without values: the last exact estimate, and why there are no numbers.
fn exact_only(run: &IterationRun, count: usize) -> Vec<Block> {
    let mut out = Vec::new();
    if let Some(last) = run.exact.as_ref().and_then(|e| e.last()) {
        out.push(para(vec![
            t(format!("After {count} iterations ")),
            m(row(vec![
                sup(indexed("omega", run.mode), Math::Int(2)),
                op(Op::Approx),
                exact(&last.estimate),
            ])),
            t("."),
        ]));
    }
    out.push(note(
        NoteCode::NoValues,
        "matrix_iteration.runs.omega_squared",
        "Some parameters have no value, so the iteration is not given in numbers.",
    ));
    out
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    let Some(it) = &a.methods.iteration else {
        return super::estimates::not_applicable(a, cx, "matrix_iteration", "Matrix iteration");
    };
    let mut out = vec![Block::Heading(cx.sub(), "Matrix iteration".into())];
    if it.singular_stiffness {
        out.push(para(vec![
            t("K is singular (the system has a rigid-body mode), so "),
            m(row(vec![
                named_matrix("D"),
                op(Op::Eq),
                formed_math("K^-1 M"),
            ])),
            t(" does not exist."),
        ]));
    }
    if !it.rigid.is_empty() {
        let mut items = vec![t(if it.rigid.len() == 1 {
            "Its rigid-body mode "
        } else {
            "Its rigid-body modes "
        })];
        for (i, u) in it.rigid.iter().enumerate() {
            if i > 0 {
                items.push(t(", "));
            }
            items.push(m(tuple(u)));
        }
        items.push(t(" (the solutions of "));
        items.push(m(row(vec![
            named_matrix("K"),
            named_vector("u"),
            op(Op::Eq),
            Math::Int(0),
        ])));
        items.push(t(", made M-orthogonal) would dominate the iteration: they are swept out before the first run, so the iteration converges to the first elastic mode."));
        out.push(para(items));
    }
    let omega2 = sup(sym("omega"), Math::Int(2));
    let factor = text("factor");
    let (intro, estimate) = match &it.operator {
        Operator::Dynamic => (
            vec![
                t("The dynamic matrix "),
                m(row(vec![named_matrix("D"), op(Op::Eq), formed_math(it.formed_as)])),
                t(" satisfies "),
                m(row(vec![
                    named_matrix("D"),
                    named_vector("u"),
                    op(Op::Eq),
                    frac(named_vector("u"), omega2.clone()),
                ])),
                t(": iterating and taking out a factor converges to the lowest mode, and the factor to "),
                m(frac(Math::Int(1), sup(indexed("omega", 1), Math::Int(2)))),
                t("."),
            ],
            row(vec![omega2.clone(), op(Op::Approx), frac(Math::Int(1), factor.clone())]),
        ),
        Operator::Inverse => (
            vec![
                t("Iterating with "),
                m(row(vec![sup(named_matrix("D"), Math::Int(-1)), op(Op::Eq), formed_math(it.formed_as)])),
                t(" converges to the highest mode; the factor estimates "),
                m(omega2.clone()),
                t("."),
            ],
            row(vec![omega2.clone(), op(Op::Approx), factor.clone()]),
        ),
        Operator::Shifted(sh) => (
            vec![
                t("Iterating instead with "),
                m(formed_math(it.formed_as)),
                t(", whose eigenvalues are "),
                m(frac(Math::Int(1), paren(row(vec![omega2.clone(), op(Op::Plus), sym("s")])))),
                t(", with the shift "),
                m(row(vec![sym("s"), op(Op::Eq), exact(sh)])),
                t("."),
            ],
            row(vec![
                omega2.clone(),
                op(Op::Approx),
                frac(Math::Int(1), factor.clone()),
                op(Op::Minus),
                sym("s"),
            ]),
        ),
    };
    out.push(para(intro));
    let (dynamic, long) = fitted_matrix(a, &it.dynamic);
    out.push(Block::Display(vec![Line::eq(named_matrix("D"), dynamic)]));
    if long {
        out.push(note(
            NoteCode::LongForm,
            "matrix_iteration.dynamic_matrix",
            format!("The exact matrix has rows longer than 240 characters, so it is given in numbers at the parameter values here, and exactly in {}.", super::IN_FULL),
        ));
    }
    if it.at_values {
        out.push(prose(
            "The entries are exact, with the parameter values substituted.",
        ));
    }
    for run in &it.runs {
        out.extend(run_blocks(a, it, run, cx, &estimate));
    }
    out
}

/// The matrix iteration in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// Matrix iteration (`[matrix_iteration]`), its runs and their iterates; null unless
    /// asked for.
    pub matrix_iteration: Option<IterationJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let Some(it) = &a.methods.iteration else {
        return Fragment::default();
    };
    let matrix_iteration = Some(IterationJson {
        operator: operator_text(it),
        shift: match &it.operator {
            Operator::Shifted(sh) => Some(s(sh)),
            _ => None,
        },
        singular_stiffness: it.singular_stiffness,
        with_values: it.at_values,
        dynamic_matrix: strings(&it.dynamic),
        start: list(&it.start),
        rigid_modes: it.rigid.iter().map(|u| list(u)).collect(),
        fixed_iterations: it.fixed,
        tolerance: if it.fixed.is_some() {
            None
        } else {
            Some(it.tolerance)
        },
        runs: it
            .runs
            .iter()
            .map(|r| {
                let count = r.numeric.len().max(r.exact.as_ref().map_or(0, Vec::len));
                let last = r.numeric.last();
                RunJson {
                    mode: r.mode,
                    sweeping_matrix: r.sweep.as_ref().map(strings),
                    sweeping_matrix_values: r.sweep_numeric.clone(),
                    start: list(&r.start),
                    iterations: (0..count)
                        .map(|k| {
                            let e = r.exact.as_ref().and_then(|e| e.get(k));
                            let n = r.numeric.get(k);
                            IterateJson {
                                product: e.map(|e| list(&e.product)),
                                factor: e.map(|e| s(&e.factor)),
                                vector: e.map(|e| list(&e.vector)),
                                estimate: e.map(|e| s(&e.estimate)),
                                vector_value: n.map(|n| n.vector.clone()),
                                estimate_value: n.map(|n| n.estimate),
                            }
                        })
                        .collect(),
                    omega_squared_exact: r
                        .exact
                        .as_ref()
                        .and_then(|e| e.last())
                        .map(|e| s(&e.estimate)),
                    omega_squared: last.map(|l| l.estimate),
                    rad_per_s: last.map(|l| l.estimate.max(0.0).sqrt()),
                    hz: last.map(|l| l.estimate.max(0.0).sqrt() / (2.0 * std::f64::consts::PI)),
                    mode_shape: last.and_then(scaled_shape),
                    determinant_method_omega_squared: r.reference,
                    relative_error: signed_error(r),
                    mode_cosine: r.cosine,
                }
            })
            .collect(),
    });
    Fragment { matrix_iteration }
}
