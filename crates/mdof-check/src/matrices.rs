//! The mass, stiffness and damping matrices, entry by entry: each wrong entry named with
//! what was expected, why (the second derivative of the energy it comes from), and
//! whether the student's matrix is symmetric.

use super::compare::{difference, is_number, number, text, Difference};
use super::{wrong_shape, Checker, Outcome, Place, Symbols, Verdict};
use crate::answers::Given;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_input::schema::System;

struct Kind {
    /// "M", "K", "C".
    letter: &'static str,
    /// "T", "U", "D".
    energy: &'static str,
    /// Whether the derivatives are by velocities.
    by_velocity: bool,
}

fn kind(part: &str) -> Kind {
    match part {
        "mass_matrix" => Kind {
            letter: "M",
            energy: "T",
            by_velocity: true,
        },
        "damping_matrix" => Kind {
            letter: "C",
            energy: "D",
            by_velocity: true,
        },
        _ => Kind {
            letter: "K",
            energy: "U",
            by_velocity: false,
        },
    }
}

/// Check a matrix answer; the student's matrix when every entry parses and the size is right.
pub(super) fn check(c: &Checker, part: &str, given: &Given) -> (Outcome, Option<Matrix>) {
    let reference = &c.reference;
    let expected = match part {
        "mass_matrix" => &reference.mass,
        "damping_matrix" => &reference.damping,
        _ => &reference.stiffness,
    };
    let n = expected.rows();
    let rows = match given {
        Given::Rows(r) => r,
        _ => {
            return (
                wrong_shape(
                    c,
                    given,
                    &format!("a matrix: {n} rows of {n} entries, e.g. [[\"a\", 0], [0, \"b\"]]"),
                ),
                None,
            )
        }
    };
    let k = kind(part);
    let mut o = Outcome {
        items: n * n,
        ..Outcome::default()
    };
    if rows.len() != n || rows.iter().any(|r| r.len() != n) {
        let shape: Vec<String> = rows.iter().map(|r| r.len().to_string()).collect();
        o.unmarkable = true;
        o.feedback.push(format!(
            "The system has {n} coordinates ({}), so [{}] is {n} × {n}; your matrix has {} rows of {} entries.",
            c.coordinates().join(", "),
            k.letter,
            rows.len(),
            shape.join(", ")
        ));
        o.diagnose("size");
        return (o, None);
    }
    let size = (0..n)
        .flat_map(|i| (0..n).map(move |j| (i, j)))
        .filter_map(|(i, j)| c.scale.value(expected.get(i, j)))
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let mut cells: Vec<Vec<Option<RatFunc>>> = vec![vec![None; n]; n];
    let mut wrong: Vec<(usize, usize, Option<Difference>)> = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        for (j, item) in row.iter().enumerate() {
            let place = Place::Entry {
                row: i + 1,
                col: j + 1,
            };
            match c.parse(item, Symbols::Values) {
                Err(e) => {
                    o.wrong += 1;
                    o.unreadable(
                        place,
                        text(expected.get(i, j)),
                        item.text.clone(),
                        format!(
                            "Entry ({}, {}) does not read as an expression: {}.",
                            i + 1,
                            j + 1,
                            e.text()
                        ),
                    );
                }
                Ok(g) => {
                    let e = expected.get(i, j);
                    if c.scale.equal(&g, e, size).is_some() {
                        o.right += 1;
                    } else {
                        let d = difference(&c.scale, &g, e);
                        let codes = d.iter().map(Difference::code).collect();
                        o.entry(place, Verdict::Incorrect, text(e), item.text.clone(), codes);
                        wrong.push((i, j, d));
                    }
                    cells[i][j] = Some(g);
                }
            }
        }
    }
    // a symmetric pair wrong in the same way is one mistake
    for &(i, j, _) in &wrong {
        let pair_counted = i > j && wrong.iter().any(|&(a, b, _)| a == j && b == i);
        if !pair_counted {
            o.wrong += 1;
        }
    }
    for (i, j, d) in &wrong {
        if i > j && wrong.iter().any(|(a, b, _)| a == j && b == i) {
            continue;
        }
        let g = &rows[*i][*j].text;
        o.feedback
            .push(explain(c, &k, *i, *j, g, expected.get(*i, *j), d.as_ref()));
    }
    let complete: Option<Vec<Vec<RatFunc>>> =
        cells.into_iter().map(|r| r.into_iter().collect()).collect();
    let matrix = complete.map(Matrix::from_rows);
    if let Some(m) = &matrix {
        let asymmetric: Vec<(usize, usize)> = (0..n)
            .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
            .filter(|&(i, j)| c.scale.expand(m.get(i, j)) != c.scale.expand(m.get(j, i)))
            .collect();
        if let Some(&(i, j)) = asymmetric.first() {
            o.diagnose("not_symmetric");
            for e in o.entries.iter_mut() {
                if matches!(e.place, Place::Entry { row, col } if (row, col) == (i + 1, j + 1) || (row, col) == (j + 1, i + 1))
                {
                    e.diagnosis.push("not_symmetric");
                }
            }
            let (qi, qj) = (coordinate(c, i, false), coordinate(c, j, false));
            o.feedback.push(format!(
                "Your [{l}] is not symmetric: entry ({a}, {b}) is `{x}` but ({b}, {a}) is `{y}`. [{l}] is the matrix of second derivatives of {en}, and ∂²{en}/∂{qi}∂{qj} = ∂²{en}/∂{qj}∂{qi}, so {l}{a}{b} = {l}{b}{a} always (Maxwell's reciprocity for the stiffness).",
                l = k.letter,
                en = k.energy,
                a = i + 1,
                b = j + 1,
                x = rows[i][j].text,
                y = rows[j][i].text,
            ));
        }
    }
    if !wrong.is_empty() && o.right > 0 {
        o.feedback.push("The other entries are right.".into());
    }
    (o, matrix)
}

/// The coordinate (or its velocity) of index i, as written.
fn coordinate(c: &Checker, i: usize, velocity: bool) -> String {
    let name = c
        .analysis
        .problem
        .coordinates
        .get(i)
        .map_or("q", |q| q.name.as_str());
    if velocity {
        format!("{name}'")
    } else {
        name.to_string()
    }
}

/// Why an entry is what it is, and what the mistake was.
fn explain(
    c: &Checker,
    k: &Kind,
    i: usize,
    j: usize,
    given: &str,
    expected: &RatFunc,
    d: Option<&Difference>,
) -> String {
    let e = text(expected);
    let (qi, qj) = (
        coordinate(c, i, k.by_velocity),
        coordinate(c, j, k.by_velocity),
    );
    let entry = format!("{}{}{}", k.letter, i + 1, j + 1);
    let definition = if i == j {
        format!("{entry} = ∂²{}/∂{qi}² = `{e}`", k.energy)
    } else {
        format!("{entry} = ∂²{}/∂{qi}∂{qj} = `{e}`", k.energy)
    };
    let from_energy = !matches!(c.analysis.problem.system, System::Matrices(_));
    let at_values = if is_number(expected) {
        None
    } else {
        c.scale.value(expected)
    };
    let head = format!(
        "Entry ({}, {}): you wrote `{given}`, expected `{e}`{}",
        i + 1,
        j + 1,
        at_values.map_or_else(String::new, |v| format!(" = {}", number(v)))
    );
    let positive = c.scale.at_point(expected).is_some_and(|x| x > 0.0);
    let why = match d {
        Some(Difference::Sign) if i != j && k.letter == "K" && !positive => format!(
            "a coupling term with the wrong sign. The spring between {qi} and {qj} is stretched by their difference, so displacing {qj} alone pulls {qi} the same way and the force needed to hold {qi} still is opposite to it: {definition} is negative."
        ),
        Some(Difference::Sign) if i != j && k.letter == "C" && !positive => format!(
            "a coupling term with the wrong sign. A damper between {qi} and {qj} resists their relative velocity, so a velocity of {qj} alone drags {qi} along and the force holding {qi} is opposite: {definition} is negative."
        ),
        Some(Difference::Sign) if i == j => format!(
            "the sign. A diagonal entry is what {qi} itself feels and is positive: {definition}."
        ),
        Some(Difference::Sign) => format!("the sign of this coupling term: {definition}."),
        Some(Difference::Factor(r)) if i == j && from_energy => {
            let hint = if r == "2" || r == "1/2" {
                " A factor of 2 usually comes from the 1/2 of the energy, which the second derivative cancels: it must be neither kept nor doubled."
            } else {
                ""
            };
            format!("a factor of {r}. {} holds the term `1/2*({e})*{qi}^2`, so {definition}.{hint}", k.energy)
        }
        Some(Difference::Factor(r)) if (r == "2" || r == "1/2") && from_energy => format!(
            "a factor of {r}. {definition}: the 1/2 of the energy ({} = 1/2 ...) is cancelled by the second derivative, so it must be neither kept nor doubled.",
            k.energy
        ),
        Some(Difference::Factor(r)) => format!("a factor of {r}: {definition}."),
        Some(Difference::MissingTerm(t)) if i == j && k.letter == "K" => format!(
            "a missing term. {entry} collects every spring that {qi} stretches, so it is `{e}`; you left out `{}`.",
            t.join("`, `")
        ),
        Some(Difference::MissingTerm(t)) if i == j && k.letter == "M" => format!(
            "a missing term. {entry} collects all the inertia that moves with {qi}, so it is `{e}`; you left out `{}`.",
            t.join("`, `")
        ),
        Some(Difference::MissingTerm(t)) => format!("a missing term: {definition}; you left out `{}`.", t.join("`, `")),
        Some(Difference::ExtraTerm(t)) => format!(
            "`{}` does not belong here: {definition}.",
            t.join("`, `")
        ),
        None => format!("{definition}."),
    };
    let code = d
        .map(|d| format!(" (diagnosis `{}`)", d.code()))
        .unwrap_or_default();
    format!("{head}{code} — {why}")
}
