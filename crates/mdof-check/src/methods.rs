//! The approximate and iterative methods a problem asks for: Dunkerley's and Rayleigh's
//! estimates of omega_1 (in rad/s, Hz, rpm, or as lambda = omega_1^2), and matrix
//! iteration — the estimate and the vector after the iterations the question asks (the
//! vector at any scale), another iteration's named (`iteration_count`).

use super::answers::{Given, Item};
use super::checker::{Checker, Symbols};
use super::compare::is_number;
use super::diagnoses::{Diagnosis, Quantity, Target};
use super::display;
use super::frequencies::{single, target_fit, Spec};
use super::message::{hide, math};
use super::outcome::Outcome;
use super::report::{Place, Verdict};
use super::wrong_shape;
use mdof_algebra::RatFunc;
use mdof_input::marking::Part;

/// An iteration: its estimate of omega_1^2 exactly and in numbers, its vector in numbers
/// and exactly.
type Step = (Option<RatFunc>, f64, Vec<f64>, Option<Vec<RatFunc>>);

/// A target lambda exactly and in numbers.
fn target(c: &Checker, l: &RatFunc) -> Target {
    Target {
        exact: Some(l.clone()),
        number: c.scale.value(l),
    }
}

/// A spec of one estimate of omega_1^2.
fn estimate_spec<'a>(
    c: &'a Checker,
    noun: &'static str,
    t: Target,
    slips: Vec<(Diagnosis, Vec<Target>)>,
) -> Spec<'a> {
    let exact = t.exact.clone();
    let targets = vec![t];
    let for_right = targets.clone();
    Spec {
        noun,
        quantity: Quantity::Frequency,
        exact: vec![exact],
        rigid: vec![false],
        right: Box::new(move |x: &RatFunc| target_fit(c, x, &for_right)),
        carried: Vec::new(),
        slips,
        targets,
    }
}

/// Dunkerley's or Rayleigh's estimate of omega_1.
pub(super) fn estimate(c: &Checker, part: Part, given: &Given) -> Outcome {
    let methods = &c.analysis.methods;
    let (l, noun) = match part {
        Part::Dunkerley => (
            methods.dunkerley.as_ref().map(|d| d.omega_squared.clone()),
            "Dunkerley's estimate of omega_1",
        ),
        _ => (
            methods.rayleigh.as_ref().map(|r| r.omega_squared.clone()),
            "Rayleigh's estimate of omega_1",
        ),
    };
    let Some(l) = l else {
        let mut o = Outcome::of(1);
        o.unmarkable = true;
        o.say(format!(
            "The problem does not ask for {noun}: there is nothing to mark it against."
        ));
        return o;
    };
    let Given::One(item) = given else {
        return wrong_shape(c, given, "one value, e.g. \"60.84 rad/s\"");
    };
    let spec = estimate_spec(c, noun, target(c, &l), Vec::new());
    let mut o = Outcome::of(1);
    let label = super::frequencies::capital(noun);
    if !single(
        c,
        &spec,
        item,
        Place::Item("estimate".into()),
        &mut o,
        &label,
    ) {
        let first = c.reference.modes.iter().find(|m| !m.rigid).map(|m| Target {
            exact: m.exact().cloned(),
            number: m.lambda_number,
        });
        if let (Some(w1), Ok(r)) = (
            first,
            super::frequencies::read(c, item, Quantity::Frequency),
        ) {
            let is_w1 = r
                .lambda
                .as_ref()
                .is_some_and(|x| !target_fit(c, x, std::slice::from_ref(&w1)).is_empty());
            if is_w1 {
                let bound = if part == Part::Dunkerley {
                    "a lower bound on omega_1, below it"
                } else {
                    "an upper bound on omega_1, above it"
                };
                o.say(format!(
                    "That is omega_1 by the determinant method; the estimate is {bound}."
                ));
            }
        }
    }
    o
}

/// Matrix iteration: `{ estimate = "...", vector = [...] }` after the iterations asked.
pub(super) fn iteration(c: &Checker, given: &Given) -> Outcome {
    let Some(it) = &c.analysis.methods.iteration else {
        let mut o = Outcome::of(2);
        o.unmarkable = true;
        o.say(
            "The problem does not ask for matrix iteration: there is nothing to mark it against.",
        );
        return o;
    };
    let Given::Table(entries) = given else {
        return wrong_shape(
            c,
            given,
            "a table, e.g. { estimate = \"92.25 rad/s\", vector = [1, 1.6, 1.8] }",
        );
    };
    let Some(run) = it.runs.first() else {
        let mut o = Outcome::of(2);
        o.unmarkable = true;
        return o;
    };
    // the steps: exact where a fixed number of iterations is asked, else in numbers
    let steps: Vec<Step> = match &run.exact {
        Some(exact) => exact
            .iter()
            .zip(&run.numeric)
            .map(|(e, n)| {
                (
                    Some(e.estimate.clone()),
                    n.estimate,
                    n.vector.clone(),
                    Some(e.vector.clone()),
                )
            })
            .collect(),
        None => run
            .numeric
            .iter()
            .map(|n| (None, n.estimate, n.vector.clone(), None))
            .collect(),
    };
    let Some(last) = steps.len().checked_sub(1) else {
        let mut o = Outcome::of(2);
        o.unmarkable = true;
        return o;
    };
    let step_target = |k: usize| Target {
        exact: steps[k].0.clone(),
        number: Some(steps[k].1),
    };
    // the estimate after any other number of iterations of the run
    let others: Vec<Target> = (0..steps.len())
        .filter(|&k| k != last)
        .map(step_target)
        .collect();
    let mut o = Outcome::of(2);
    let count = it.fixed.map_or_else(
        || format!("{} iterations (to the tolerance)", steps.len()),
        |n| format!("{n} iterations"),
    );
    for (name, span, g) in entries {
        match (name.as_str(), g) {
            ("estimate", Given::One(item)) => {
                let spec = estimate_spec(
                    c,
                    "the estimate of omega_1",
                    step_target(last),
                    vec![(Diagnosis::IterationCount, others.clone())],
                );
                single(
                    c,
                    &spec,
                    item,
                    Place::Item("estimate".into()),
                    &mut o,
                    &format!("The estimate after {count}"),
                );
            }
            ("vector", Given::List(items)) => vector(c, &mut o, items, &steps, last, &count),
            ("estimate" | "vector", _) => {
                o.unreadable(
                    Place::Item(name.clone()),
                    "a value".into(),
                    "",
                    format!(
                        "`iteration.{name}` must be {}.",
                        if name == "estimate" {
                            "one value"
                        } else {
                            "a list of numbers"
                        }
                    ),
                );
            }
            _ => {
                let (line, col) = c.file.line_col(span.start);
                o.invalid = true;
                o.say(super::message::syntax(format!("line {line}, column {col}: `iteration.{name}` is not part of the answer (write estimate and vector).")));
            }
        }
    }
    for name in ["estimate", "vector"] {
        if !entries.iter().any(|(n, _, _)| n == name) {
            let shown = if name == "estimate" {
                format!(
                    "{} rad/s",
                    display::number_at(steps[last].1.max(0.0).sqrt(), 4)
                )
            } else {
                display::tuple(&steps[last].2, &steps[last].2, 4)
            };
            o.entry(
                Place::Item(name.into()),
                Verdict::Missing,
                shown,
                "",
                vec![Diagnosis::MissingStep],
            );
        }
    }
    o
}

/// The vector after the iterations asked, at any scale.
fn vector(c: &Checker, o: &mut Outcome, items: &[Item], steps: &[Step], last: usize, count: &str) {
    let place = Place::Item("vector".into());
    let typed = format!(
        "({})",
        items
            .iter()
            .map(|i| i.text.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    );
    let parsed: Result<Vec<RatFunc>, _> =
        items.iter().map(|i| c.parse(i, Symbols::Values)).collect();
    let expected = &steps[last].2;
    let digits = items
        .iter()
        .map(|i| display::digits(&i.text))
        .max()
        .unwrap_or(4);
    let u = match parsed {
        Ok(u) => u,
        Err(e) => {
            o.unreadable(
                place,
                display::tuple(expected, expected, 4),
                &typed,
                format!("The vector does not read as numbers: {}.", e.text()),
            );
            return;
        }
    };
    let g: Option<Vec<f64>> = u
        .iter()
        .map(|x| c.scale.value(x).or_else(|| c.scale.at_point(x)))
        .collect();
    let shown = display::tuple(expected, g.as_deref().unwrap_or(expected), digits);
    let fits = |k: usize| -> bool {
        let exact = steps[k].3.as_ref().is_some_and(|e| {
            e.len() == u.len() && {
                let f = (0..e.len())
                    .find(|&i| !e[i].is_zero())
                    .and_then(|i| u[i].div(&e[i]));
                f.is_some_and(|f| {
                    !f.is_zero()
                        && e.iter()
                            .zip(&u)
                            .all(|(a, b)| c.scale.expand(&a.mul(&f)) == c.scale.expand(b))
                })
            }
        });
        exact
            || (u.iter().all(is_number) && g.as_ref().is_some_and(|g| parallel(c, g, &steps[k].2)))
    };
    if u.len() != expected.len() {
        o.entry(
            place,
            Verdict::Incorrect,
            shown,
            &typed,
            vec![Diagnosis::Size],
        );
        o.say(format!(
            "The vector has {} components; it has one per coordinate ({}) {}.",
            u.len(),
            c.coordinates().join(", "),
            Diagnosis::Size.tag()
        ));
    } else if fits(last) {
        o.right += 1;
    } else if let Some(k) = (0..steps.len()).find(|&k| k != last && fits(k)) {
        o.entry(
            place,
            Verdict::Incorrect,
            shown.clone(),
            &typed,
            vec![Diagnosis::IterationCount],
        );
        o.say(format!("The vector {typed} is the vector after {} iterations {}; the question asks for {count}{}.", k + 1, Diagnosis::IterationCount.tag(), hide(format!(": {}", math(&shown)))));
    } else {
        o.entry(place, Verdict::Incorrect, shown.clone(), &typed, Vec::new());
        o.say(format!("The vector {typed} is not the vector after {count}{}. The iteration multiplies by D and scales the result; any scale is accepted.", hide(format!(": it is {}", math(&shown)))));
    }
}

/// Whether g is a multiple of e, component by component within the tolerance.
fn parallel(c: &Checker, g: &[f64], e: &[f64]) -> bool {
    let ee: f64 = e.iter().map(|x| x * x).sum();
    if ee == 0.0 || g.len() != e.len() {
        return false;
    }
    let k = g.iter().zip(e).map(|(a, b)| a * b).sum::<f64>() / ee;
    let size = g.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    k != 0.0 && g.iter().zip(e).all(|(a, b)| c.scale.close(*a, k * b, size))
}
