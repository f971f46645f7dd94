//! The equations of motion, each up to a non-zero factor and rearrangement and in any order,
//! with a wrong one compared term by term with the equation it was meant to be; and the
//! steps of Lagrange's equation per coordinate.

use super::answers::{Given, STEPS};
use super::compare::{difference, ratio_free_of, text, Difference};
use super::solution::Solution;
use super::{wrong_shape, Checker, Outcome, Place, Symbols, Verdict};
use mdof_algebra::calculus::partial;
use mdof_algebra::{RatFunc, Var};

/// The variables of the equations: per coordinate its acceleration, velocity and displacement.
fn motion_vars(c: &Checker) -> Vec<(Var, String)> {
    let mut out = Vec::new();
    for q in &c.analysis.problem.coordinates {
        out.push((q.acceleration, format!("{}''", q.name)));
        out.push((q.velocity, format!("{}'", q.name)));
        out.push((q.var, q.name.clone()));
    }
    out
}

/// Equation i of M x'' + C x' + K x - f of a solution.
fn expected_equation(s: &Solution, c: &Checker, i: usize) -> RatFunc {
    let mut e = s.forces.get(i).map_or_else(RatFunc::zero, |f| f.neg());
    for (j, q) in c.analysis.problem.coordinates.iter().enumerate() {
        e = e
            .add(&s.mass.get(i, j).mul(&RatFunc::var(q.acceleration)))
            .add(&s.damping.get(i, j).mul(&RatFunc::var(q.velocity)))
            .add(&s.stiffness.get(i, j).mul(&RatFunc::var(q.var)));
    }
    e
}

/// The coefficients of an equation in the motion variables, and what is left (the force);
/// None when it is not linear in them.
fn coefficients(f: &RatFunc, vars: &[(Var, String)]) -> Option<(Vec<RatFunc>, RatFunc)> {
    let coeffs: Vec<RatFunc> = vars.iter().map(|(v, _)| partial(f, *v)).collect();
    if coeffs
        .iter()
        .any(|k| vars.iter().any(|(v, _)| k.depends_on(*v)))
    {
        return None;
    }
    let mut rest = f.clone();
    for (k, (v, _)) in coeffs.iter().zip(vars) {
        rest = rest.sub(&k.mul(&RatFunc::var(*v)));
    }
    Some((coeffs, rest))
}

pub(super) fn motion(c: &Checker, given: &Given) -> Outcome {
    let items = match given {
        Given::List(l) => l,
        Given::One(i) => std::slice::from_ref(i),
        _ => {
            return wrong_shape(
                c,
                given,
                "a list of equations, e.g. [\"m*x1'' + k*x1 = 0\", ...]",
            )
        }
    };
    let n = c.reference.size();
    let vars = motion_vars(c);
    let var_list: Vec<Var> = vars.iter().map(|(v, _)| *v).collect();
    let expected: Vec<RatFunc> = (0..n)
        .map(|i| expected_equation(&c.reference, c, i))
        .collect();
    let own: Option<Vec<RatFunc>> = c
        .own
        .as_ref()
        .map(|s| (0..n).map(|i| expected_equation(s, c, i)).collect());
    let mut o = Outcome {
        items: n,
        ..Outcome::default()
    };
    let mut used = vec![false; n];
    let mut own_used = vec![false; n];
    let mut unmatched = Vec::new();
    for (k, item) in items.iter().enumerate() {
        let place = Place::Equation(k + 1);
        let g = match c.equation(item, Symbols::Motion) {
            Ok(g) => c.scale.expand(&g),
            Err(e) => {
                o.unread(
                    place,
                    &item.text,
                    format!(
                        "Equation {} does not read as an equation: {}.",
                        k + 1,
                        e.text()
                    ),
                );
                continue;
            }
        };
        // in the parameters, or (for an equation in numbers) at the values
        let at_values = !c.reference.names_a_value(&g);
        let matches = |e: &RatFunc| {
            ratio_free_of(&g, &c.scale.expand(e), &var_list).is_some()
                || (at_values
                    && c.reference
                        .valued(e)
                        .is_some_and(|v| ratio_free_of(&g, &v, &var_list).is_some()))
        };
        if let Some(i) = (0..n).find(|&i| !used[i] && matches(&expected[i])) {
            used[i] = true;
            o.right += 1;
            continue;
        }
        if let Some(own) = &own {
            if let Some(i) = (0..n).find(|&i| !own_used[i] && matches(&own[i])) {
                own_used[i] = true;
                o.carry(&c.own_label);
                o.entry(
                    place,
                    Verdict::CarriedForward,
                    text(&expected[i]),
                    item.text.clone(),
                    vec![],
                );
                o.feedback.push(format!(
                    "Equation {} follows from your {} (carried forward); with the correct matrices it is `{} = 0`.",
                    k + 1,
                    c.own_label,
                    text(&expected[i])
                ));
                continue;
            }
        }
        unmatched.push((k, item, g));
    }
    for (k, item, g) in unmatched {
        let place = Place::Equation(k + 1);
        let Some((gc, grest)) = coefficients(&g, &vars) else {
            o.entry(
                place,
                Verdict::Incorrect,
                String::new(),
                item.text.clone(),
                vec!["not_linear"],
            );
            o.feedback.push(format!(
                "Equation {}: `{}` is not linear in the coordinates and their derivatives; the equations of small oscillations are (linearise about the equilibrium).",
                k + 1,
                item.text
            ));
            continue;
        };
        // the equation meant: the unused one sharing most non-zero coefficients
        let target = (0..n).filter(|&i| !used[i]).max_by_key(|&i| {
            coefficients(&c.scale.expand(&expected[i]), &vars).map_or(0, |(ec, _)| {
                ec.iter()
                    .zip(&gc)
                    .filter(|(a, b)| !a.is_zero() && !b.is_zero())
                    .count()
            })
        });
        let Some(i) = target else {
            o.entry(
                place,
                Verdict::Incorrect,
                String::new(),
                item.text.clone(),
                vec!["extra_equation"],
            );
            o.feedback.push(format!(
                "Equation {}: there are only {n} equations, one per coordinate.",
                k + 1
            ));
            continue;
        };
        used[i] = true;
        let e = c.scale.expand(&expected[i]);
        let (ec, erest) = coefficients(&e, &vars).expect("M x'' + C x' + K x - f is linear");
        // the factor the student's equation is scaled by: from the first shared term
        // the scale that makes most coefficients agree (the first on a tie)
        let candidates: Vec<RatFunc> = ec
            .iter()
            .zip(&gc)
            .filter(|(a, b)| !a.is_zero() && !b.is_zero())
            .filter_map(|(a, b)| b.div(a))
            .collect();
        let agreeing = |f: &RatFunc| {
            ec.iter()
                .zip(&gc)
                .filter(|(a, b)| !a.is_zero() && b.div(f).is_some_and(|x| x == **a))
                .count()
        };
        let factor = candidates
            .iter()
            .enumerate()
            .max_by_key(|(i, f)| (agreeing(f), std::cmp::Reverse(*i)))
            .map(|(_, f)| f.clone())
            .unwrap_or_else(RatFunc::one);
        let mut codes: Vec<&'static str> = Vec::new();
        let mut notes = Vec::new();
        let terms = ec
            .iter()
            .zip(&gc)
            .zip(&vars)
            .map(|((a, b), (_, name))| (a.clone(), b.clone(), name.clone()));
        let rest = std::iter::once((erest, grest, "the force".to_string()));
        for (ea, gb, name) in terms.chain(rest) {
            let scaled = match gb.div(&factor) {
                Some(s) => s,
                None => continue,
            };
            if scaled == ea {
                continue;
            }
            let d = difference(&c.scale, &scaled, &ea);
            let what = if name == "the force" {
                "the force term (the right-hand side)".to_string()
            } else {
                format!("the coefficient of {name}")
            };
            let note = match &d {
                Some(Difference::MissingTerm(_)) if scaled.is_zero() => {
                    format!("{what} is missing (expected `{}`)", text(&ea))
                }
                Some(Difference::ExtraTerm(_)) if ea.is_zero() => {
                    format!("{what} should not be there (you have `{}`)", text(&scaled))
                }
                Some(d) => format!(
                    "{what} is `{}`, expected `{}` ({})",
                    text(&scaled),
                    text(&ea),
                    d.code()
                ),
                None => format!("{what} is `{}`, expected `{}`", text(&scaled), text(&ea)),
            };
            let code = match &d {
                Some(d) => d.code(),
                None => "wrong_value",
            };
            if !codes.contains(&code) {
                codes.push(code);
            }
            notes.push(note);
        }
        let q = &c.analysis.problem.coordinates[i].name;
        let scaled_by = if factor.is_one() {
            String::new()
        } else {
            format!(" (your equation divided by `{}`)", text(&factor))
        };
        o.feedback.push(format!(
            "Equation {} is the equation of {q}{scaled_by}, but {}. Expected `{} = 0`: Lagrange's equation for {q} collects the inertia, damping and spring forces acting on {q} itself and through its couplings.",
            k + 1,
            notes.join("; "),
            text(&expected[i])
        ));
        o.entry(
            place,
            Verdict::Incorrect,
            format!("{} = 0", text(&expected[i])),
            item.text.clone(),
            codes,
        );
    }
    let missing = n.saturating_sub(items.len());
    if missing > 0 {
        o.diagnose("missing_equation");
        o.feedback.push(format!(
            "There is one equation per coordinate ({}); {missing} of them {} missing.",
            c.coordinates().join(", "),
            if missing == 1 { "is" } else { "are" }
        ));
    }
    o
}

/// Lagrange's equation step by step, for each coordinate the answer gives.
pub(super) fn lagrange(c: &Checker, given: &Given) -> Outcome {
    let Given::Steps(coordinates) = given else {
        return wrong_shape(
            c,
            given,
            "one table per coordinate: [answers.lagrange.x1] with dT_dqdot = \"...\"",
        );
    };
    let Some(derivation) = &c.analysis.system.derivation else {
        let mut o = Outcome {
            items: 1,
            unmarkable: true,
            ..Outcome::default()
        };
        o.feedback.push("This problem gives its matrices, not energies: there is no Lagrange derivation to check.".into());
        return o;
    };
    let problem = &c.analysis.problem;
    let main_steps = 4;
    let mut o = Outcome {
        items: coordinates.len() * main_steps,
        ..Outcome::default()
    };
    for (name, span, steps) in coordinates {
        let Some(i) = problem.coordinates.iter().position(|q| &q.name == name) else {
            let (line, col) = c.file.line_col(span.start);
            o.invalid = true;
            o.feedback.push(format!(
                "line {line}, column {col}: `{name}` is not a coordinate of the problem (they are {}).",
                c.coordinates().join(", ")
            ));
            continue;
        };
        let terms = &derivation.terms[i];
        for (step, item) in steps {
            let expected = match step.as_str() {
                "dT_dqdot" => &terms.momentum,
                "d_dt_dT_dqdot" => &terms.momentum_rate,
                "dT_dq" => &terms.kinetic_gradient,
                "dU_dq" => &terms.potential_gradient,
                "dD_dqdot" => &terms.dissipation_gradient,
                _ => &terms.force,
            };
            if !matches!(
                step.as_str(),
                "dT_dqdot" | "d_dt_dT_dqdot" | "dT_dq" | "dU_dq"
            ) {
                o.items += 1;
            }
            let reads = STEPS
                .iter()
                .find(|(s, _)| s == step)
                .map_or("", |(_, r)| r)
                .replace('q', name);
            let place = Place::Step {
                equation: i + 1,
                coordinate: name.clone(),
                step: step.clone(),
            };
            match c.parse(item, Symbols::Motion) {
                Err(e) => o.unreadable(
                    place,
                    text(expected),
                    item.text.clone(),
                    format!("{reads} does not read as an expression: {}.", e.text()),
                ),
                Ok(g) if c.scale.expand(&g) == c.scale.expand(expected) => o.right += 1,
                Ok(g) => {
                    let d = difference(&c.scale, &g, expected);
                    let why = match (&d, step.as_str()) {
                        (Some(Difference::Factor(r)), "dT_dqdot" | "dU_dq" | "dD_dqdot") if r == "2" || r == "1/2" => {
                            " The derivative of 1/2*m*v^2 by v is m*v: the 1/2 cancels against the exponent 2.".to_string()
                        }
                        (_, "d_dt_dT_dqdot") => format!(
                            " Differentiate dT/d{name}' in time, every coordinate and velocity in it by the chain rule."
                        ),
                        (_, "dT_dq") => " dT/dq is zero unless the kinetic energy depends on the coordinate itself (an angle in a velocity, a moving length).".to_string(),
                        _ => String::new(),
                    };
                    let code = d.as_ref().map(Difference::code);
                    o.feedback.push(format!(
                        "{reads} for {name}: you wrote `{}`, expected `{}`{}.{why}",
                        item.text,
                        text(expected),
                        code.map(|c| format!(" (diagnosis `{c}`)"))
                            .unwrap_or_default()
                    ));
                    o.entry(
                        place,
                        Verdict::Incorrect,
                        text(expected),
                        item.text.clone(),
                        code.into_iter().collect(),
                    );
                }
            }
        }
    }
    let given_main: usize = coordinates
        .iter()
        .map(|(_, _, s)| {
            s.iter()
                .filter(|(n, _)| {
                    matches!(n.as_str(), "dT_dqdot" | "d_dt_dT_dqdot" | "dT_dq" | "dU_dq")
                })
                .count()
        })
        .sum();
    if given_main < coordinates.len() * main_steps {
        o.feedback.push(format!(
            "Steps missing: each coordinate needs dT/dq', d/dt(dT/dq'), dT/dq and dU/dq ({} of {} given).",
            given_main,
            coordinates.len() * main_steps
        ));
        o.diagnose("missing_step");
    }
    let absent: Vec<&str> = problem
        .coordinates
        .iter()
        .filter(|q| coordinates.iter().all(|(n, _, _)| n != &q.name))
        .map(|q| q.name.as_str())
        .collect();
    if !absent.is_empty() && !coordinates.is_empty() {
        o.feedback.push(format!(
            "Not checked: the steps for {} (not given).",
            absent.join(", ")
        ));
    }
    o
}
