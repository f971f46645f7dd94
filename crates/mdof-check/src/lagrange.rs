//! Lagrange's equation step by step: for every coordinate the steps the system has (dT/dq',
//! d/dt(dT/dq'), dU/dq, and dT/dq, dD/dq' and Q where they are not zero), each compared
//! exactly and diagnosed from the terms of the energy it comes from; a step left out is a
//! `missing_step` entry, and the marks are for the steps given of those the system has.

use super::answers::{Given, STEPS};
use super::checker::{Checker, Symbols};
use super::diagnoses::{diagnose, Case, Diagnosis, Share};
use super::display;
use super::message::expected;
use super::outcome::Outcome;
use super::report::{Place, Verdict};
use super::wrong_shape;
use mdof_algebra::calculus::{partial, time_derivative, TimeDependence};
use mdof_algebra::{RatFunc, Var};
use mdof_model::mechanics::contributions::Energy;
use mdof_model::mechanics::lagrange::LagrangeTerms;

/// The coordinates and their rates vary in time.
struct Moving<'a>(&'a [mdof_input::schema::Coordinate]);

impl TimeDependence for Moving<'_> {
    fn derivative_of(&self, v: Var) -> Option<Var> {
        self.0.iter().find_map(|c| {
            if c.var == v {
                Some(c.velocity)
            } else if c.velocity == v {
                Some(c.acceleration)
            } else {
                None
            }
        })
    }
    fn is_time(&self, v: Var) -> bool {
        v.symbol_name().is_some_and(|n| &*n == "t")
    }
}

/// The expected value of a step.
fn value<'a>(terms: &'a LagrangeTerms, step: &str) -> &'a RatFunc {
    match step {
        "dT_dqdot" => &terms.momentum,
        "d_dt_dT_dqdot" => &terms.momentum_rate,
        "dT_dq" => &terms.kinetic_gradient,
        "dU_dq" => &terms.potential_gradient,
        "dD_dqdot" => &terms.dissipation_gradient,
        _ => &terms.force,
    }
}

/// Whether the system has the step for a coordinate: the three of every coordinate, the
/// others where they are not zero.
fn has(terms: &LagrangeTerms, step: &str) -> bool {
    matches!(step, "dT_dqdot" | "d_dt_dT_dqdot" | "dU_dq") || !value(terms, step).is_zero()
}

/// Lagrange's equation step by step.
pub(super) fn lagrange(c: &Checker, given: &Given) -> Outcome {
    let Given::Steps(coordinates) = given else {
        return wrong_shape(
            c,
            given,
            "one table per coordinate: [answers.lagrange.x1] with dT_dqdot = \"...\"",
        );
    };
    let Some(derivation) = &c.analysis.system.derivation else {
        let mut o = Outcome::of(1);
        o.unmarkable = true;
        o.say("This problem gives its matrices, not energies: there is no Lagrange derivation to check.");
        return o;
    };
    let problem = &c.analysis.problem;
    let all = &derivation.terms;
    let items: usize = all
        .iter()
        .map(|t| STEPS.iter().filter(|(s, _)| has(t, s)).count())
        .sum();
    let mut o = Outcome::of(items);
    let mut given_steps: Vec<(usize, String)> = Vec::new();
    for (name, span, steps) in coordinates {
        let Some(i) = problem.coordinates.iter().position(|q| &q.name == name) else {
            let (line, col) = c.file.line_col(span.start);
            o.invalid = true;
            o.say(super::message::syntax(format!(
                "line {line}, column {col}: `{name}` is not a coordinate of the problem (they are {}).",
                c.coordinates().join(", ")
            )));
            continue;
        };
        for (step, item) in steps {
            given_steps.push((i, step.clone()));
            let terms = &all[i];
            let e = c.scale.expand(value(terms, step));
            let reads = reads(step, name);
            let place = Place::Step {
                equation: i + 1,
                coordinate: name.clone(),
                step: step.clone(),
            };
            let shown = display::written(value(terms, step), &c.analysis.problem.coordinates);
            match c.parse(item, Symbols::Motion) {
                Err(err) => o.unreadable(
                    place,
                    shown,
                    &item.text,
                    format!("{reads} does not read as an expression: {}.", err.text()),
                ),
                Ok(g) if c.scale.expand(&g) == e => {
                    if has(terms, step) {
                        o.right += 1;
                    }
                }
                Ok(g) => {
                    let case = Case {
                        scale: &c.scale,
                        given: c.scale.expand(&g),
                        expected: e.clone(),
                        what: reads.clone(),
                        shares: step_shares(c, i, step, &e),
                        others: Vec::new(),
                        scales: Vec::new(),
                    };
                    let finding = undifferentiated(c, &g, &e).or_else(|| diagnose(&case));
                    let why = advice(step, name, finding.as_ref().map(|f| f.code));
                    let code = finding
                        .as_ref()
                        .map(|f| format!(" {} — {}", f.code.tag(), f.clause()))
                        .unwrap_or_default();
                    o.say(format!(
                        "{reads}: you wrote `{}`{}{code}.{why}",
                        item.text,
                        expected(&shown)
                    ));
                    o.entry(
                        place,
                        Verdict::Incorrect,
                        shown,
                        &item.text,
                        finding.map(|f| f.code).into_iter().collect(),
                    );
                }
            }
        }
    }
    missing_steps(c, &mut o, &given_steps);
    o
}

/// A step right once the coordinates are read as their velocities or accelerations (or
/// the velocities as accelerations): a derivative left out (`2*M*x3` for `2*M*x3''`).
fn undifferentiated(c: &Checker, g: &RatFunc, e: &RatFunc) -> Option<super::diagnoses::Finding> {
    let q = &c.analysis.problem.coordinates;
    let maps: [(Vec<(Var, Var)>, &str); 3] = [
        (
            q.iter().map(|x| (x.var, x.acceleration)).collect(),
            "a coordinate where its acceleration belongs",
        ),
        (
            q.iter().map(|x| (x.var, x.velocity)).collect(),
            "a coordinate where its velocity belongs",
        ),
        (
            q.iter().map(|x| (x.velocity, x.acceleration)).collect(),
            "a velocity where its acceleration belongs",
        ),
    ];
    maps.iter().find_map(|(m, what)| {
        let map: std::collections::HashMap<Var, RatFunc> =
            m.iter().map(|(a, b)| (*a, RatFunc::var(*b))).collect();
        let moved = mdof_algebra::calculus::try_substitute(g, &map)?;
        (moved != *g && c.scale.expand(&moved) == *e).then(|| {
            super::diagnoses::Finding::new(
                Diagnosis::MissingDerivative,
                format!("a derivative is missing: you have {what}"),
            )
        })
    })
}

/// `dU/dx1`.
fn reads(step: &str, name: &str) -> String {
    let r = STEPS
        .iter()
        .find(|(s, _)| *s == step)
        .map_or("", |(_, r)| r);
    r.replace('q', name)
}

/// What to remember about a step when it is wrong.
fn advice(step: &str, name: &str, code: Option<Diagnosis>) -> String {
    match (code, step) {
        (Some(Diagnosis::Factor), "dT_dqdot" | "dU_dq" | "dD_dqdot") => {
            " The derivative of 1/2*m*v^2 by v is m*v: the 1/2 cancels against the exponent 2.".into()
        }
        (_, "d_dt_dT_dqdot") => format!(" Differentiate dT/d{name}' in time, every coordinate and velocity in it by the chain rule."),
        (_, "dT_dq") => " dT/dq is zero unless the kinetic energy depends on the coordinate itself (an angle in a velocity, a moving length).".into(),
        _ => String::new(),
    }
}

/// Each energy term's share of a step, in words; none when they do not add up to it.
fn step_shares(c: &Checker, i: usize, step: &str, e: &RatFunc) -> Vec<Share> {
    let Some(contrib) = &c.contributions else {
        return Vec::new();
    };
    let q = &c.analysis.problem.coordinates[i];
    let moving = Moving(&c.analysis.problem.coordinates);
    let (energy, by) = match step {
        "dT_dqdot" | "d_dt_dT_dqdot" => (Energy::Kinetic, q.velocity),
        "dT_dq" => (Energy::Kinetic, q.var),
        "dU_dq" => (Energy::Potential, q.var),
        "dD_dqdot" => (Energy::Dissipation, q.velocity),
        _ => return Vec::new(),
    };
    let shares: Vec<Share> = contrib
        .terms
        .iter()
        .filter(|t| t.energy == energy)
        .filter_map(|t| {
            let d = partial(&t.value, by);
            let d = if step == "d_dt_dT_dqdot" {
                time_derivative(&d, &moving)
            } else {
                d
            };
            (!d.is_zero()).then(|| Share {
                about: c.about(t),
                value: c.scale.expand(&d),
                half: t.text.contains("1/2"),
            })
        })
        .collect();
    let sum = shares.iter().fold(RatFunc::zero(), |s, x| s.add(&x.value));
    if c.scale.expand(&sum) == *e {
        shares
    } else {
        Vec::new()
    }
}

/// Every step the system has that the answer leaves out: a `missing_step` entry each.
fn missing_steps(c: &Checker, o: &mut Outcome, given: &[(usize, String)]) {
    let Some(derivation) = &c.analysis.system.derivation else {
        return;
    };
    let mut left: Vec<String> = Vec::new();
    for (i, terms) in derivation.terms.iter().enumerate() {
        let name = &c.analysis.problem.coordinates[i].name;
        for (step, _) in STEPS.iter().filter(|(s, _)| has(terms, s)) {
            if given.iter().any(|(j, s)| *j == i && s == step) {
                continue;
            }
            let shown = display::written(value(terms, step), &c.analysis.problem.coordinates);
            let place = Place::Step {
                equation: i + 1,
                coordinate: name.clone(),
                step: step.to_string(),
            };
            o.entry(
                place,
                Verdict::Missing,
                shown,
                "",
                vec![Diagnosis::MissingStep],
            );
            left.push(reads(step, name));
        }
    }
    if !left.is_empty() {
        let shown: Vec<String> = left.iter().take(8).cloned().collect();
        let more = if left.len() > 8 {
            format!(" and {} more", left.len() - 8)
        } else {
            String::new()
        };
        o.say(format!(
            "Steps missing {}: {}{more} ({} of the {} steps the system has given). Each coordinate needs dT/dq', d/dt(dT/dq') and dU/dq, and dT/dq, dD/dq' and Q where they are not zero.",
            Diagnosis::MissingStep.tag(),
            shown.join(", "),
            o.items.saturating_sub(left.len()),
            o.items
        ));
    }
}
