//! The mass, stiffness and damping matrices, entry by entry: each wrong entry named with
//! what was expected and what it is made of — the springs, masses, dampers and gravity terms
//! that contribute to it (`the spring k between x2 and x3 is missing from K22`) — and
//! whether the student's matrix is symmetric.

use super::answers::Given;
use super::checker::{Checker, Symbols};
use super::compare::text;
use super::diagnoses::{diagnose, Case, Diagnosis};
use super::display;
use super::message::{expected, hide, math};
use super::outcome::Outcome;
use super::report::{Place, Verdict};
use super::wrong_shape;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_input::marking::Part;
use mdof_input::schema::System;
use mdof_model::mechanics::contributions::Energy;

/// The letter, the energy and whether by velocities, of a matrix part.
fn kind(part: Part) -> (&'static str, Energy, bool) {
    match part {
        Part::MassMatrix => ("M", Energy::Kinetic, true),
        Part::DampingMatrix => ("C", Energy::Dissipation, true),
        _ => ("K", Energy::Potential, false),
    }
}

/// Check a matrix answer; the student's matrix when every entry parses and the size is right.
pub(super) fn check(c: &Checker, part: Part, given: &Given) -> (Outcome, Option<Matrix>) {
    let reference = &c.reference;
    let expected_matrix = match part {
        Part::MassMatrix => &reference.mass,
        Part::DampingMatrix => &reference.damping,
        _ => &reference.stiffness,
    };
    let n = expected_matrix.rows();
    let (letter, _, _) = kind(part);
    let rows = match given {
        Given::Rows(r) => r,
        _ => {
            let needs = format!("a matrix: {n} rows of {n} entries, e.g. [[\"a\", 0], [0, \"b\"]]");
            return (wrong_shape(c, given, &needs), None);
        }
    };
    let mut o = Outcome::of(n * n);
    o.per_entry = true;
    if rows.len() != n || rows.iter().any(|r| r.len() != n) {
        let shape: Vec<String> = rows.iter().map(|r| r.len().to_string()).collect();
        o.unmarkable = true;
        o.say(format!(
            "The system has {n} coordinates ({}), so [{letter}] is {n} × {n}; your matrix has {} rows of {} entries.",
            c.coordinates().join(", "),
            rows.len(),
            shape.join(", ")
        ));
        let given_shape = format!("{} rows", rows.len());
        o.entry(
            Place::Item("matrix".into()),
            Verdict::Incorrect,
            format!("{n} × {n}"),
            &given_shape,
            vec![Diagnosis::Size],
        );
        return (o, None);
    }
    let mut cells: Vec<Vec<Option<RatFunc>>> = vec![vec![None; n]; n];
    let mut wrong: Vec<(usize, usize)> = Vec::new();
    for (i, row) in rows.iter().enumerate() {
        for (j, item) in row.iter().enumerate() {
            let place = Place::Entry {
                row: i + 1,
                col: j + 1,
            };
            let e = expected_matrix.get(i, j);
            match c.parse(item, Symbols::Values) {
                Err(err) => {
                    o.wrong += 1;
                    let shown =
                        display::value(&c.scale, e, &item.text, false, &entry_name(letter, i, j));
                    o.unreadable(
                        place,
                        shown,
                        &item.text,
                        format!(
                            "Entry ({}, {}) does not read as an expression: {}.",
                            i + 1,
                            j + 1,
                            err.text()
                        ),
                    );
                }
                Ok(g) => {
                    if same(c, &g, e, expected_matrix) {
                        o.right += 1;
                    } else {
                        wrong.push((i, j));
                    }
                    cells[i][j] = Some(g);
                }
            }
        }
    }
    for &(i, j) in &wrong {
        let g = cells[i][j].clone().unwrap_or_else(RatFunc::zero);
        let pair = i > j
            && wrong.contains(&(j, i))
            && cells[j][i].as_ref().map(|x| c.scale.expand(x)) == Some(c.scale.expand(&g));
        if !pair {
            o.wrong += 1;
        }
        let item = &rows[i][j];
        let (codes, message) = explain(c, part, i, j, &item.text, &g);
        if !pair {
            o.say(message);
        }
        let shown = display::value_like(
            &c.scale,
            expected_matrix.get(i, j),
            (&g, &item.text),
            &entry_name(letter, i, j),
        );
        o.entry(
            Place::Entry {
                row: i + 1,
                col: j + 1,
            },
            Verdict::Incorrect,
            shown,
            &item.text,
            codes,
        );
    }
    let complete: Option<Vec<Vec<RatFunc>>> =
        cells.into_iter().map(|r| r.into_iter().collect()).collect();
    let matrix = complete.map(Matrix::from_rows);
    if let Some(m) = &matrix {
        symmetry(c, part, m, rows, &mut o);
    }
    if !wrong.is_empty() && o.right > 0 {
        o.say("The other entries are right.");
    }
    (o, matrix)
}

/// Whether an entry is right: exactly, or at the values for a number.
fn same(c: &Checker, g: &RatFunc, e: &RatFunc, m: &Matrix) -> bool {
    let size = (0..m.rows())
        .flat_map(|i| (0..m.cols()).map(move |j| (i, j)))
        .filter_map(|(i, j)| c.scale.value(m.get(i, j)))
        .fold(0.0f64, |a, x| a.max(x.abs()));
    c.scale.equal(g, e, size).is_some()
}

/// `K12`.
pub(crate) fn entry_name(letter: &str, i: usize, j: usize) -> String {
    format!("{letter}{}{}", i + 1, j + 1)
}

/// The symmetry of the student's matrix: an entry (i, j) different from (j, i) named.
fn symmetry(
    c: &Checker,
    part: Part,
    m: &Matrix,
    rows: &[Vec<super::answers::Item>],
    o: &mut Outcome,
) {
    let (letter, energy, by_velocity) = kind(part);
    let n = m.rows();
    let asymmetric = (0..n)
        .flat_map(|i| (i + 1..n).map(move |j| (i, j)))
        .find(|&(i, j)| c.scale.expand(m.get(i, j)) != c.scale.expand(m.get(j, i)));
    let Some((i, j)) = asymmetric else { return };
    for e in o.entries.iter_mut() {
        if matches!(e.place, Place::Entry { row, col } if (row, col) == (i + 1, j + 1) || (row, col) == (j + 1, i + 1))
        {
            e.diagnosis.push(Diagnosis::NotSymmetric);
        }
    }
    if !o.names(Diagnosis::NotSymmetric) {
        // both entries right? then one of them was not flagged: flag the pair
        let (x, y) = (&rows[i][j].text, &rows[j][i].text);
        o.entry(
            Place::Entry {
                row: i + 1,
                col: j + 1,
            },
            Verdict::Incorrect,
            y.clone(),
            x,
            vec![Diagnosis::NotSymmetric],
        );
    }
    let (qi, qj) = (coordinate(c, i, by_velocity), coordinate(c, j, by_velocity));
    o.say(format!(
        "Your [{letter}] is not symmetric {}: entry ({a}, {b}) is `{x}` but ({b}, {a}) is `{y}`. [{letter}] is the matrix of second derivatives of {en}, and ∂²{en}/∂{qi}∂{qj} = ∂²{en}/∂{qj}∂{qi}, so {letter}{a}{b} = {letter}{b}{a} always (Maxwell's reciprocity for the stiffness).",
        Diagnosis::NotSymmetric.tag(),
        en = energy.letter(),
        a = i + 1,
        b = j + 1,
        x = rows[i][j].text,
        y = rows[j][i].text,
    ));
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

/// A wrong entry's diagnosis and message: what it is made of, what was left out or changed.
fn explain(
    c: &Checker,
    part: Part,
    i: usize,
    j: usize,
    given_text: &str,
    g: &RatFunc,
) -> (Vec<Diagnosis>, String) {
    let (letter, energy, by_velocity) = kind(part);
    let e = match part {
        Part::MassMatrix => c.reference.mass.get(i, j),
        Part::DampingMatrix => c.reference.damping.get(i, j),
        _ => c.reference.stiffness.get(i, j),
    };
    let name = entry_name(letter, i, j);
    let case = Case {
        scale: &c.scale,
        given: c.scale.expand(g),
        expected: c.scale.expand(e),
        what: name.clone(),
        shares: c.shares(energy, i, j),
        others: c.others(energy, i, j),
        scales: Vec::new(),
    };
    let finding = diagnose(&case);
    let (qi, qj) = (coordinate(c, i, by_velocity), coordinate(c, j, by_velocity));
    let en = energy.letter();
    let definition = if matches!(c.analysis.problem.system, System::Matrices(_)) {
        format!("the problem gives [{letter}]")
    } else if i == j {
        format!("{name} = ∂²{en}/∂{qi}²")
    } else {
        format!("{name} = ∂²{en}/∂{qi}∂{qj}")
    };
    let shown = display::value_like(&c.scale, e, (g, given_text), &name);
    let value = c
        .scale
        .value(e)
        .filter(|_| !super::compare::is_number(e) && !display::numeric(Some(g)))
        .map(|v| hide(format!(" = {}", display::number_at(v, 4))))
        .unwrap_or_default();
    let head = format!(
        "Entry ({}, {}): you wrote `{given_text}`{}{value}",
        i + 1,
        j + 1,
        expected(&shown)
    );
    match finding {
        Some(f) => {
            let positive = i == j && f.code == Diagnosis::Sign && case.shares.len() <= 1;
            let extra = if positive {
                format!(" A diagonal entry is what {qi} itself feels, and it is positive: {definition}.")
            } else {
                String::new()
            };
            (
                vec![f.code],
                format!("{head} {} — {}.{extra}", f.code.tag(), f.clause()),
            )
        }
        None => (
            Vec::new(),
            format!(
                "{head} — {definition}{}.",
                hide(format!(" = {}", math(text(e))))
            ),
        ),
    }
}
