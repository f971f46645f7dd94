//! Modal masses and stiffnesses: u^T M u and u^T K u of the student's own modes (in their
//! order, another order named and accepted), or without them of the system's modes in the
//! problem's normalisation as a set; matched as a global assignment, a value for the mode
//! at another scale named (`scale`).

use super::answers::Item;
use super::assign::{assign, Fit};
use super::checker::{Checker, Invalid, Symbols};
use super::compare::text;
use super::diagnoses::{diagnose, Case, Diagnosis};
use super::display;
use super::frequencies::items_of;
use super::message::{hide, math};
use super::modes::Modes;
use super::outcome::Outcome;
use super::quantity::{self, Kind};
use super::report::{Place, Verdict};
use super::solution::Solution;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;
use mdof_input::marking::Part;

/// Modal masses or stiffnesses.
pub(super) fn modal(
    c: &Checker,
    part: Part,
    given: &super::answers::Given,
    student: Option<&Modes>,
) -> Outcome {
    let items = match items_of(c, given) {
        Ok(i) => i,
        Err(o) => return *o,
    };
    let stiffness = part == Part::ModalStiffness;
    let (letter, what) = if stiffness {
        ("K", "modal stiffness")
    } else {
        ("M", "modal mass")
    };
    let reference = &c.reference;
    let n = reference.size();
    let own_modes = student.is_some_and(|m| m.vectors.iter().all(Option::is_some));
    let Values {
        modes,
        numbers,
        expected,
        own,
        size,
    } = values(c, stiffness, student, own_modes);
    let count = expected.len().max(numbers.len());
    let mut o = Outcome::of(if own_modes { modes.len() } else { n });
    let parsed = read_all(c, &items, stiffness, what, &mut o);
    let fits = fits_of(c, &parsed, &expected, &numbers, own.as_deref(), size, count);
    let fits = of_wrong_modes(fits, student.filter(|_| own_modes));
    let matched = assign(&fits);
    let mut used = vec![false; count];
    // the system's mode of each target: for the student's own modes, the one theirs was
    // matched to
    let systems: Vec<Option<usize>> = (0..count)
        .map(|t| match student.filter(|_| own_modes) {
            Some(m) => m.system.get(t).copied().flatten(),
            None => Some(t),
        })
        .collect();
    for (k, item) in items.iter().enumerate() {
        let Some(g) = &parsed[k] else { continue };
        let Some(t) = matched[k] else {
            extra(&mut o, k, count, &item.text);
            continue;
        };
        used[t] = true;
        let place = Place::mode(k + 1, systems[t].map(|s| s + 1));
        let shown = match expected.get(t).cloned().flatten() {
            Some(e) => in_numbers(c, &e, &item.text, stiffness)
                .unwrap_or_else(|| display::value_like(&c.scale, &e, (g, &item.text), what)),
            None => numbers.get(t).copied().flatten().map_or_else(
                || what.to_string(),
                |x| display::number_at(x, display::digits(&item.text)),
            ),
        };
        let mode = mode_text(student.filter(|_| own_modes), &modes, t);
        match fits[k][t] {
            Fit::Right if own_modes && k != t => {
                o.right += 1;
                o.entry(
                    place,
                    Verdict::Correct,
                    shown,
                    &item.text,
                    vec![Diagnosis::Order],
                );
                o.say(format!("Value {} is the {what} of your mode {} {}: list them in the order of your modes — accepted.", k + 1, t + 1, Diagnosis::Order.tag()));
            }
            Fit::Right => o.right += 1,
            Fit::Carried(_)
                if student
                    .is_some_and(|m| own_modes && !m.right.get(t).copied().unwrap_or(true)) =>
            {
                o.carried_entry(place, shown.clone(), &item.text, "mode shapes");
                o.say(format!("Value {} is u^T [{letter}] u for your mode {mode}, which is not a mode of the system (carried forward from your mode shapes).", k + 1));
            }
            Fit::Carried(_) => {
                o.carried_entry(place, shown.clone(), &item.text, &c.own_label);
                o.say(format!(
                    "Value {} follows from your {} (carried forward){}.",
                    k + 1,
                    c.own_label,
                    hide(format!(
                        "; with the correct [{letter}] it is {}",
                        math(&shown)
                    ))
                ));
            }
            _ => {
                let whose = if own_modes { "your mode" } else { "the mode" };
                let mode = if mode.is_empty() {
                    format!("{}", t + 1)
                } else {
                    mode
                };
                let e = expected.get(t).cloned().flatten();
                let at = match (&e, modes.get(t)) {
                    (Some(e), Some(u)) => scales(c, u, e),
                    _ => Vec::new(),
                };
                wrong_value(
                    c,
                    &mut o,
                    (k, place),
                    (g, &item.text),
                    (e, at),
                    shown,
                    (letter, what, whose, &mode),
                );
            }
        }
    }
    missing_values(c, &mut o, (&used, &systems), &expected, &numbers, what);
    o
}

/// With every parameter valued, a modal value whose exact form is not plain in numbers at
/// the student's digits, in their unit or the SI one: `8.048 kg`, not `628769*m/781250`.
fn in_numbers(c: &Checker, e: &RatFunc, typed: &str, stiffness: bool) -> Option<String> {
    // a decimal times symbols (`5.2*m`) is answered in its own form
    let decimal_times = typed.contains('.') && typed.contains('*');
    if !c.valued() || display::plain(&text(e)) || decimal_times {
        return None;
    }
    let kind = if stiffness {
        Kind::Stiffness
    } else {
        Kind::Mass
    };
    let unit = quantity::split(typed, kind).unit;
    let x = c.scale.value(e)?;
    let digits = display::digits(typed);
    let split = quantity::split(typed, kind);
    let symbolic = split.body.chars().any(char::is_alphabetic);
    if unit.text.is_empty() {
        // a bare number is answered bare, a value in the parameters with its SI unit
        let si = c
            .unit_of(e)
            .filter(|_| symbolic)
            .map(|u| format!(" {u}"))
            .unwrap_or_default();
        Some(format!("{}{si}", display::number_at(x, digits)))
    } else {
        let per = c.scale.value(&unit.factor)?;
        Some(format!(
            "{} {}",
            display::number_at(x / per, digits),
            unit.text
        ))
    }
}

/// Mode t as the feedback names it: the student's as typed, else the system's.
fn mode_text(student: Option<&Modes>, modes: &[Vec<RatFunc>], t: usize) -> String {
    match student {
        Some(m) => m.typed.get(t).cloned().unwrap_or_default(),
        None => modes
            .get(t)
            .map(|u| format!("({})", u.iter().map(text).collect::<Vec<_>>().join(", ")))
            .unwrap_or_default(),
    }
}

/// Each value read, or an `invalid` entry for one that does not read.
fn read_all(
    c: &Checker,
    items: &[&Item],
    stiffness: bool,
    what: &str,
    o: &mut Outcome,
) -> Vec<Option<RatFunc>> {
    items
        .iter()
        .enumerate()
        .map(|(k, item)| match read(c, item, stiffness) {
            Ok(g) => Some(g),
            Err(e) => {
                o.unreadable(
                    Place::mode(k + 1, None),
                    format!("a {what}"),
                    &item.text,
                    format!(
                        "Value {} does not read as an expression: {}.",
                        k + 1,
                        e.text()
                    ),
                );
                None
            }
        })
        .collect()
}

/// Value k matched to no mode: one more than the system has.
fn extra(o: &mut Outcome, k: usize, count: usize, typed: &str) {
    o.entry(
        Place::mode(k + 1, None),
        Verdict::Incorrect,
        format!("{count} values"),
        typed,
        vec![Diagnosis::ExtraMode],
    );
    o.say(format!(
        "Value {}: the system has only {count} modes {}.",
        k + 1,
        Diagnosis::ExtraMode.tag()
    ));
}

/// A modal mass or stiffness as written, a unit after it (`32.2 kg`, `141 kN/m`) read as
/// for frequencies.
fn read(c: &Checker, item: &Item, stiffness: bool) -> Result<RatFunc, Invalid> {
    let kind = if stiffness {
        Kind::Stiffness
    } else {
        Kind::Mass
    };
    let s = quantity::split(&item.text, kind);
    let g = c.parse_text(item, s.body, s.offset, Symbols::Values)?;
    Ok(g.mul(&s.unit.factor))
}

/// The modal masses of the student's own modes: right only for a mode of the system; for a
/// wrong mode, carried forward from it; for a zero vector (no mode at all), wrong.
fn of_wrong_modes(fits: Vec<Vec<Fit>>, student: Option<&Modes>) -> Vec<Vec<Fit>> {
    let Some(m) = student else { return fits };
    let modes: Vec<&Vec<RatFunc>> = m.vectors.iter().flatten().collect();
    fits.into_iter()
        .map(|row| {
            row.into_iter()
                .enumerate()
                .map(|(t, f)| match f {
                    Fit::Right | Fit::Carried(_)
                        if modes.get(t).is_some_and(|u| u.iter().all(RatFunc::is_zero)) =>
                    {
                        Fit::Wrong(1.0)
                    }
                    Fit::Right if !m.right.get(t).copied().unwrap_or(true) => Fit::Carried(0.0),
                    f => f,
                })
                .collect()
        })
        .collect()
}

/// How each value fits each target: right, carried forward from the student's own matrices,
/// or wrong at a distance.
fn fits_of(
    c: &Checker,
    parsed: &[Option<RatFunc>],
    expected: &[Option<RatFunc>],
    numbers: &[Option<f64>],
    own: Option<&[RatFunc]>,
    size: f64,
    count: usize,
) -> Vec<Vec<Fit>> {
    let same = |g: &RatFunc, t: usize| -> bool {
        match expected.get(t).cloned().flatten() {
            Some(e) => c.scale.equal(g, &e, size).is_some(),
            None => numbers
                .get(t)
                .copied()
                .flatten()
                .is_some_and(|x| c.scale.equal_number(g, x, size)),
        }
    };
    let fits: Vec<Vec<Fit>> = parsed
        .iter()
        .map(|g| {
            let Some(g) = g else {
                return vec![Fit::No; count];
            };
            (0..count)
                .map(|t| {
                    if same(g, t) {
                        Fit::Right
                    } else if own.is_some_and(|own| {
                        own.get(t)
                            .is_some_and(|e| c.scale.equal(g, e, size).is_some())
                    }) {
                        Fit::Carried(0.0)
                    } else {
                        let (gv, ev) = (
                            c.scale.at_point(g),
                            expected
                                .get(t)
                                .cloned()
                                .flatten()
                                .and_then(|e| c.scale.at_point(&e))
                                .or(numbers.get(t).copied().flatten()),
                        );
                        Fit::Wrong(match (gv, ev) {
                            (Some(a), Some(b)) => ((a - b).abs()
                                / (a.abs() + b.abs()).max(f64::MIN_POSITIVE))
                            .min(1.0),
                            _ => 1.0,
                        })
                    }
                })
                .collect()
        })
        .collect();
    fits
}

/// The values of the modes no value was matched to: `missing` entries.
fn missing_values(
    c: &Checker,
    o: &mut Outcome,
    (used, systems): (&[bool], &[Option<usize>]),
    expected: &[Option<RatFunc>],
    numbers: &[Option<f64>],
    what: &str,
) {
    let count = used.len();
    let shown = |t: usize| {
        expected
            .get(t)
            .cloned()
            .flatten()
            .map(|e| {
                in_numbers(c, &e, "", what.contains("stiffness"))
                    .unwrap_or_else(|| display::value(&c.scale, &e, "", false, what))
            })
            .or_else(|| {
                numbers
                    .get(t)
                    .copied()
                    .flatten()
                    .map(|x| display::number_at(x, 4))
            })
            .unwrap_or_else(|| what.to_string())
    };
    let mut used = used.to_vec();
    o.unreadable_take(&mut used, shown);
    let mut left = 0;
    for t in (0..count).filter(|&t| !used[t]) {
        left += 1;
        let shown = shown(t);
        o.entry(
            Place::Mode {
                given: None,
                system: systems.get(t).copied().flatten().map(|s| s + 1),
            },
            Verdict::Missing,
            shown,
            "",
            vec![Diagnosis::MissingMode],
        );
    }
    if left > 0 {
        o.say(format!(
            "The system has {count} modes; {left} {} missing {}.",
            if left == 1 { "value is" } else { "values are" },
            Diagnosis::MissingMode.tag()
        ));
    }
}

/// A value that is neither right nor carried forward: diagnosed against the expected one.
fn wrong_value(
    c: &Checker,
    o: &mut Outcome,
    (k, place): (usize, Place),
    (g, typed): (&RatFunc, &str),
    (expected, at): (Option<RatFunc>, Vec<(String, RatFunc)>),
    shown: String,
    (letter, what, whose, mode): (&str, &str, &str, &str),
) {
    let finding = expected.and_then(|e| {
        diagnose(&Case {
            scale: &c.scale,
            given: c.scale.expand(g),
            expected: e,
            what: format!("the {what}"),
            shares: Vec::new(),
            others: Vec::new(),
            scales: at,
        })
    });
    let why = finding
        .as_ref()
        .map(|f| format!(" {}: {}", f.code.tag(), f.clause()))
        .unwrap_or_default();
    o.say(format!(
        "Value {}: you wrote `{typed}`, but it is not u^T [{letter}] u for {whose} {mode}{why}.{}",
        k + 1,
        hide(format!(" It is {}.", math(&shown)))
    ));
    o.entry(
        place,
        Verdict::Incorrect,
        shown,
        typed,
        finding.map(|f| f.code).into_iter().collect(),
    );
}

/// The modal value `e` of the mode `u` at the other scales a student may have used, each
/// with how the mode is scaled: a component 1 (each one that is not zero), unit length,
/// mass normalised, and the vector doubled, tripled, halved or divided by 3; those equal to
/// `e` left out.
fn scales(c: &Checker, u: &[RatFunc], e: &RatFunc) -> Vec<(String, RatFunc)> {
    let expand = |x: &RatFunc| c.scale.expand(x);
    let mut out: Vec<(String, RatFunc)> = Vec::new();
    let mut push = |how: String, squared: Option<RatFunc>| {
        let Some(v) = squared.map(|a2| expand(&a2.mul(e))) else {
            return;
        };
        if v != *e && !v.is_zero() && !out.iter().any(|(_, w)| *w == v) {
            out.push((how, v));
        }
    };
    for (i, x) in u.iter().enumerate() {
        if !x.is_zero() {
            push(
                format!("scaled so that its component {} is 1", i + 1),
                RatFunc::one().div(&x.mul(x)),
            );
        }
    }
    let length = u.iter().fold(RatFunc::zero(), |s, x| s.add(&x.mul(x)));
    push("scaled to unit length".into(), RatFunc::one().div(&length));
    let m = expand(&c.reference.mass.inner(u, u));
    push(
        "mass-normalised (u^T M u = 1)".into(),
        RatFunc::one().div(&m),
    );
    for (k, up, down) in [(2, "doubled", "halved"), (3, "tripled", "divided by 3")] {
        let k2 = RatFunc::int(k * k);
        push(up.into(), Some(k2.clone()));
        push(down.into(), RatFunc::one().div(&k2));
    }
    out
}

/// What the values are compared with.
struct Values {
    /// The modes the values are of: the student's, or the system's in its normalisation.
    modes: Vec<Vec<RatFunc>>,
    /// The values in numbers, where the modes are the system's numeric ones.
    numbers: Vec<Option<f64>>,
    /// u^T M u (or K) exactly, per mode.
    expected: Vec<Option<RatFunc>>,
    /// The same with the student's own matrices, for work carried forward.
    own: Option<Vec<RatFunc>>,
    /// The size of the values, for comparing a zero.
    size: f64,
}

fn values(c: &Checker, stiffness: bool, student: Option<&Modes>, own_modes: bool) -> Values {
    let matrix = |s: &Solution| -> Matrix {
        if stiffness {
            s.stiffness.clone()
        } else {
            s.mass.clone()
        }
    };
    let reference = &c.reference;
    let n = reference.size();
    let modes: Vec<Vec<RatFunc>> = match student.filter(|_| own_modes) {
        Some(m) => m.vectors.iter().flatten().cloned().collect(),
        None => reference
            .modes
            .iter()
            .filter_map(|m| m.shape.clone())
            .collect(),
    };
    let numbers: Vec<Option<f64>> = match (&c.analysis.solution, own_modes) {
        (Some(s), false) if modes.len() != n => (if stiffness {
            &s.modal_stiffness
        } else {
            &s.modal_mass
        })
        .iter()
        .map(|x| Some(*x))
        .collect(),
        _ => Vec::new(),
    };
    let expected: Vec<Option<RatFunc>> = modes
        .iter()
        .map(|u| Some(c.scale.expand(&matrix(reference).inner(u, u))))
        .collect();
    let own: Option<Vec<RatFunc>> = c
        .own
        .as_ref()
        .map(|s| modes.iter().map(|u| matrix(s).inner(u, u)).collect());
    let size = expected
        .iter()
        .flatten()
        .filter_map(|e| c.scale.value(e))
        .chain(numbers.iter().flatten().copied())
        .fold(0.0f64, |a, x| a.max(x.abs()));
    Values {
        modes,
        numbers,
        expected,
        own,
        size,
    }
}
