//! Mode shapes (a list per mode, or the columns of a modal matrix) up to scale and sign, in
//! any order, matched to the problem's modes; and the modal masses and stiffnesses
//! u^T M u and u^T K u for the student's own scaling of their modes.

use super::answers::{Given, Item};
use super::compare::{number, text};
use super::solution::{ModeRef, Solution};
use super::{wrong_shape, Checker, Outcome, Place, Symbols, Verdict};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::RatFunc;

/// Whether u is a mode shape of mode m of a solution: exactly (K - lambda M) u = 0, or at
/// the values; else, for numbers, parallel to the numeric shape within the tolerance.
fn is_shape(c: &Checker, s: &Solution, u: &[RatFunc], m: &ModeRef) -> bool {
    if u.iter().all(|x| c.scale.expand(x).is_zero()) {
        return false;
    }
    let exact = |mass: &Matrix, stiffness: &Matrix, lambda: &RatFunc| {
        let u: Vec<RatFunc> = u.iter().map(|x| c.scale.expand(x)).collect();
        let pencil = stiffness
            .sub(&mass.scale(lambda))
            .map(|x| c.scale.expand(x));
        pencil.mul_vec(&u).iter().all(RatFunc::is_zero)
    };
    let numeric_u = u.iter().all(super::compare::is_number);
    if let Some(l) = &m.lambda {
        if exact(&s.mass, &s.stiffness, l) {
            return true;
        }
    }
    if let (Some(l), true) = (&m.lambda_value, numeric_u) {
        if let (Some(mv), Some(kv)) = (s.at_values(&s.mass), s.at_values(&s.stiffness)) {
            if exact(&mv, &kv, l) {
                return true;
            }
        }
    }
    if !numeric_u {
        return false;
    }
    let (Some(e), Some(g)) = (
        m.shape_number.as_ref(),
        u.iter()
            .map(|x| c.scale.value(x))
            .collect::<Option<Vec<f64>>>(),
    ) else {
        return false;
    };
    let ee: f64 = e.iter().map(|x| x * x).sum();
    if ee == 0.0 {
        return false;
    }
    let k = g.iter().zip(e).map(|(a, b)| a * b).sum::<f64>() / ee;
    let size = g.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    g.iter().zip(e).all(|(a, b)| c.scale.close(*a, k * b, size))
}

/// The expected shape scaled like the student's: one of their components kept, the one
/// that leaves the fewest components different (the largest on a tie).
fn scaled_like(c: &Checker, m: &ModeRef, u: &[RatFunc]) -> Vec<String> {
    let g: Vec<f64> = u
        .iter()
        .map(|x| c.scale.at_point(x).unwrap_or(0.0))
        .collect();
    let size = g.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let mut anchors: Vec<usize> = (0..g.len()).filter(|&k| g[k] != 0.0).collect();
    anchors.sort_by(|&a, &b| g[b].abs().total_cmp(&g[a].abs()));
    let mut best: Option<(usize, Vec<String>)> = None;
    for k in anchors {
        let candidate: Option<(Vec<String>, usize)> = if let Some(e) = &m.shape {
            u[k].div(&e[k]).map(|f| {
                let scaled: Vec<RatFunc> = e.iter().map(|x| x.mul(&f)).collect();
                let differ = scaled
                    .iter()
                    .zip(u)
                    .filter(|(a, b)| c.scale.expand(a) != c.scale.expand(b))
                    .count();
                (scaled.iter().map(text).collect(), differ)
            })
        } else {
            m.shape_number.as_ref().filter(|e| e[k] != 0.0).map(|e| {
                let f = g[k] / e[k];
                let differ = e
                    .iter()
                    .zip(&g)
                    .filter(|(a, b)| !c.scale.close(**b, *a * f, size))
                    .count();
                (e.iter().map(|x| number(x * f)).collect(), differ)
            })
        };
        if let Some((shown, differ)) = candidate {
            if best.as_ref().is_none_or(|(d, _)| differ < *d) {
                best = Some((differ, shown));
            }
        }
    }
    best.map(|(_, s)| s).unwrap_or_default()
}

/// The modes of the answer, as vectors of entries (rows of mode_shapes, or columns of the
/// modal matrix).
fn vectors<'a>(
    c: &Checker,
    part: &str,
    given: &'a Given,
) -> Result<Vec<Vec<&'a Item>>, Box<Outcome>> {
    let n = c.reference.size();
    let rows = match given {
        Given::Rows(r) => r,
        _ => {
            return Err(Box::new(wrong_shape(
                c,
                given,
                "a list of modes, each a list of one number per coordinate",
            )))
        }
    };
    if part == "modal_matrix" {
        if rows.len() != n || rows.iter().any(|r| r.len() != n) {
            let mut o = Outcome {
                items: n,
                unmarkable: true,
                ..Outcome::default()
            };
            o.diagnose("size");
            o.feedback.push(format!(
                "The modal matrix is {n} × {n}: one row per coordinate, one column per mode."
            ));
            return Err(Box::new(o));
        }
        return Ok((0..n)
            .map(|j| rows.iter().map(|r| &r[j]).collect())
            .collect());
    }
    Ok(rows.iter().map(|r| r.iter().collect()).collect())
}

/// Check the mode shapes; the student's modes (parsed) for the modal masses.
pub(super) fn shapes(
    c: &Checker,
    part: &str,
    given: &Given,
) -> (Outcome, Option<Vec<Vec<RatFunc>>>) {
    let modes = match vectors(c, part, given) {
        Ok(m) => m,
        Err(o) => return (*o, None),
    };
    let reference = &c.reference;
    let n = reference.size();
    let mut o = Outcome {
        items: n,
        ..Outcome::default()
    };
    let mut used = vec![false; n];
    let mut own_used = vec![false; c.own.as_ref().map_or(0, |s| s.modes.len())];
    let mut parsed: Vec<Option<Vec<RatFunc>>> = Vec::new();
    let mut order = Vec::new();
    let noun = if part == "modal_matrix" {
        "Column"
    } else {
        "Mode"
    };
    for (k, items) in modes.iter().enumerate() {
        let place = Place::Mode(k + 1);
        let given_text = format!(
            "({})",
            items
                .iter()
                .map(|i| i.text.as_str())
                .collect::<Vec<_>>()
                .join(", ")
        );
        if items.len() != n {
            o.entry(
                place,
                Verdict::Incorrect,
                String::new(),
                given_text,
                vec!["size"],
            );
            o.feedback.push(format!(
                "{noun} {} has {} components; a mode shape has one per coordinate ({}).",
                k + 1,
                items.len(),
                c.coordinates().join(", ")
            ));
            parsed.push(None);
            continue;
        }
        let u: Result<Vec<RatFunc>, _> =
            items.iter().map(|i| c.parse(i, Symbols::Values)).collect();
        let u = match u {
            Ok(u) => u,
            Err(e) => {
                o.unreadable(
                    place,
                    String::new(),
                    given_text,
                    format!("{noun} {} does not read as numbers: {}.", k + 1, e.text()),
                );
                parsed.push(None);
                continue;
            }
        };
        parsed.push(Some(u.clone()));
        if let Some(r) =
            (0..n).find(|&r| !used[r] && is_shape(c, reference, &u, &reference.modes[r]))
        {
            used[r] = true;
            o.right += 1;
            order.push(r);
            continue;
        }
        if let Some(own) = &c.own {
            if let Some(r) =
                (0..own.modes.len()).find(|&r| !own_used[r] && is_shape(c, own, &u, &own.modes[r]))
            {
                own_used[r] = true;
                o.carry(&c.own_label);
                // the mode of the correct matrices it stands for: the nearest by angle
                let shown = nearest(c, &u, &used)
                    .map(|m| scaled_like(c, &reference.modes[m], &u).join(", "))
                    .unwrap_or_default();
                o.entry(
                    place,
                    Verdict::CarriedForward,
                    format!("({shown})"),
                    given_text.clone(),
                    vec![],
                );
                o.feedback.push(format!(
                    "{noun} {} {given_text} is a mode of your {} (carried forward){}.",
                    k + 1,
                    c.own_label,
                    if shown.is_empty() {
                        String::new()
                    } else {
                        format!("; with the correct matrices the nearest mode is ({shown})")
                    }
                ));
                continue;
            }
        }
        let target = nearest(c, &u, &used);
        let (expected, codes) = match target {
            Some(r) => {
                used[r] = true;
                let e = scaled_like(c, &reference.modes[r], &u);
                let mut codes = Vec::new();
                let differs: Vec<usize> = (0..n)
                    .filter(|&i| e.get(i).is_some_and(|x| *x != text(&u[i])))
                    .collect();
                if differs.len() == 1 {
                    let i = differs[0];
                    let minus = e[i]
                        .strip_prefix('-')
                        .map(str::to_string)
                        .unwrap_or_else(|| format!("-{}", e[i]));
                    if text(&u[i]) == minus {
                        codes.push("sign");
                    }
                }
                let detail: Vec<String> = differs
                    .iter()
                    .map(|&i| {
                        format!(
                            "component {} ({}) is `{}`, expected `{}`",
                            i + 1,
                            c.coordinates()[i],
                            text(&u[i]),
                            e[i]
                        )
                    })
                    .collect();
                o.feedback.push(format!(
                    "{noun} {} {given_text} is not a mode shape: (K - omega^2 M) u is not zero for any natural frequency{}. Scaled like yours, the nearest mode is ({}): {}.",
                    k + 1,
                    codes.first().map(|c| format!(" (diagnosis `{c}`)")).unwrap_or_default(),
                    e.join(", "),
                    detail.join("; ")
                ));
                (format!("({})", e.join(", ")), codes)
            }
            None => {
                o.feedback.push(format!(
                    "{noun} {} {given_text}: the system has only {n} modes.",
                    k + 1
                ));
                (String::new(), vec!["extra_mode"])
            }
        };
        o.entry(place, Verdict::Incorrect, expected, given_text, codes);
    }
    if o.right == n && order.windows(2).any(|w| w[0] > w[1]) {
        let listed: Vec<String> = order.iter().map(|r| (r + 1).to_string()).collect();
        o.feedback.push(format!(
            "Every mode is right, listed in another order than the natural frequencies rise (diagnosis `order`), which is accepted: yours are the system's modes {} in turn.",
            listed.join(", ")
        ));
        o.diagnose("order");
    }
    for (r, m) in reference.modes.iter().enumerate() {
        if used[r] {
            continue;
        }
        let carried_rigid = c.own.as_ref().is_some_and(|own| {
            own.modes
                .iter()
                .zip(&own_used)
                .any(|(om, u)| *u && om.rigid)
        });
        if m.rigid && !carried_rigid {
            let shape = m
                .shape
                .as_ref()
                .map(|s| s.iter().map(text).collect::<Vec<_>>().join(", "))
                .unwrap_or_default();
            o.entry(
                Place::Mode(r + 1),
                Verdict::Missing,
                format!("({shape})"),
                String::new(),
                vec!["missing_rigid_body_mode"],
            );
            o.feedback.push(format!(
                "The rigid-body mode ({shape}) is missing (diagnosis `missing_rigid_body_mode`): every coordinate moves alike, no spring is strained, and omega = 0."
            ));
        }
    }
    let count = modes.len();
    if count < n {
        o.diagnose("missing_mode");
        o.feedback
            .push(format!("The system has {n} modes; you gave {count}."));
    }
    let all: Option<Vec<Vec<RatFunc>>> = parsed.into_iter().collect();
    (o, all)
}

/// The unused reference mode nearest to u: the fewest components that differ at the best
/// scale (one component of the student's kept), then the smallest angle.
fn nearest(c: &Checker, u: &[RatFunc], used: &[bool]) -> Option<usize> {
    let g: Vec<f64> = u
        .iter()
        .map(|x| c.scale.at_point(x).unwrap_or(0.0))
        .collect();
    let gg: f64 = g.iter().map(|x| x * x).sum::<f64>().sqrt();
    let size = g.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let shape = |r: usize| -> Option<Vec<f64>> {
        let m = &c.reference.modes[r];
        m.shape
            .as_ref()
            .and_then(|s| s.iter().map(|x| c.scale.at_point(x)).collect())
            .or_else(|| m.shape_number.clone())
    };
    let differing = |e: &[f64]| -> usize {
        (0..g.len())
            .filter(|&k| g[k] != 0.0 && e[k] != 0.0)
            .map(|k| {
                let f = g[k] / e[k];
                (0..g.len())
                    .filter(|&i| !c.scale.close(g[i], f * e[i], size))
                    .count()
            })
            .min()
            .unwrap_or(g.len())
    };
    let cos = |e: &[f64]| {
        let ee: f64 = e.iter().map(|x| x * x).sum::<f64>().sqrt();
        (g.iter().zip(e).map(|(x, y)| x * y).sum::<f64>() / (gg * ee).max(f64::MIN_POSITIVE)).abs()
    };
    (0..used.len())
        .filter(|&r| !used[r])
        .filter_map(|r| shape(r).map(|e| (r, differing(&e), cos(&e))))
        .min_by(|a, b| a.1.cmp(&b.1).then(b.2.total_cmp(&a.2)))
        .map(|(r, _, _)| r)
}

/// Modal masses or stiffnesses: u^T M u (u^T K u) for each of the student's modes, in
/// their order; without their modes, the problem's in its normalisation, as a set.
pub(super) fn modal(
    c: &Checker,
    part: &str,
    given: &Given,
    student: Option<&[Vec<RatFunc>]>,
) -> Outcome {
    let items = match given {
        Given::List(l) => l.clone(),
        Given::One(i) => vec![i.clone()],
        _ => return wrong_shape(c, given, "a list of values, one per mode"),
    };
    let stiffness = part == "modal_stiffness";
    let (letter, what) = if stiffness {
        ("K", "modal stiffness")
    } else {
        ("M", "modal mass")
    };
    let reference = &c.reference;
    let matrix = |s: &Solution| {
        if stiffness {
            s.stiffness.clone()
        } else {
            s.mass.clone()
        }
    };
    let n = reference.size();
    let mut o = Outcome {
        items: n,
        ..Outcome::default()
    };
    // what each mode's value should be: for the student's modes, or the problem's
    let modes: Vec<Vec<RatFunc>> = match student {
        Some(m) => m.to_vec(),
        None => reference
            .modes
            .iter()
            .filter_map(|m| m.shape.clone())
            .collect(),
    };
    let own_modes = student.is_some();
    let quad = |m: &Matrix, u: &[RatFunc]| m.inner(u, u);
    let expected: Vec<RatFunc> = modes.iter().map(|u| quad(&matrix(reference), u)).collect();
    let own: Option<Vec<RatFunc>> = c
        .own
        .as_ref()
        .map(|s| modes.iter().map(|u| quad(&matrix(s), u)).collect());
    let size = expected
        .iter()
        .filter_map(|e| c.scale.value(e))
        .fold(0.0f64, |a, x| a.max(x.abs()));
    let mut used = vec![false; expected.len()];
    for (k, item) in items.iter().enumerate() {
        let place = Place::Mode(k + 1);
        let g = match c.parse(item, Symbols::Values) {
            Ok(g) => g,
            Err(e) => {
                o.unread_value(place, &item.text, k + 1, &e);
                continue;
            }
        };
        let same = |e: &RatFunc| c.scale.equal(&g, e, size).is_some();
        // for the student's modes, value k belongs to mode k
        if own_modes {
            if expected.get(k).is_some_and(same) {
                o.right += 1;
                continue;
            }
            if let Some(j) = (0..expected.len()).find(|&j| j != k && same(&expected[j])) {
                o.right += 1;
                o.diagnose("order");
                o.entry(
                    place,
                    Verdict::Correct,
                    text(&expected[k.min(expected.len() - 1)]),
                    item.text.clone(),
                    vec!["order"],
                );
                o.feedback.push(format!(
                    "Value {} is the {what} of your mode {} (diagnosis `order`): list them in the order of your modes — accepted.",
                    k + 1,
                    j + 1
                ));
                continue;
            }
            if let Some(own) = &own {
                if own.get(k).is_some_and(same) {
                    o.carry(&c.own_label);
                    o.entry(
                        place,
                        Verdict::CarriedForward,
                        text(&expected[k]),
                        item.text.clone(),
                        vec![],
                    );
                    o.feedback.push(format!("Value {} follows from your {} (carried forward); with the correct [{letter}] it is `{}`.", k + 1, c.own_label, text(&expected[k])));
                    continue;
                }
            }
        } else if let Some(j) = (0..expected.len()).find(|&j| !used[j] && same(&expected[j])) {
            used[j] = true;
            o.right += 1;
            continue;
        }
        // another normalisation: a constant multiple of the expected value
        let target = if own_modes {
            k
        } else {
            (0..expected.len()).find(|&j| !used[j]).unwrap_or(0)
        };
        let Some(e) = expected.get(target) else {
            o.entry(
                place,
                Verdict::Incorrect,
                String::new(),
                item.text.clone(),
                vec!["extra_mode"],
            );
            o.feedback
                .push(format!("Value {}: the system has only {n} modes.", k + 1));
            continue;
        };
        if !own_modes {
            used[target] = true;
        }
        let ratio = g.div(e).and_then(|r| r.as_constant());
        let positive_ratio = ratio
            .as_ref()
            .is_some_and(|r| !r.is_negative() && !r.is_zero());
        let mode = modes
            .get(target)
            .map(|u| u.iter().map(text).collect::<Vec<_>>().join(", "))
            .unwrap_or_default();
        let (codes, why) = if positive_ratio {
            (vec!["scale"], format!(
                "it is the {what} of the mode at another scale (diagnosis `scale`): a {what} depends on how the mode is scaled, u^T [{letter}] u, and for {} ({mode}) it is `{}`",
                if own_modes { "your mode" } else { "the mode" },
                text(e)
            ))
        } else {
            (
                vec![],
                format!("for the mode ({mode}) u^T [{letter}] u = `{}`", text(e)),
            )
        };
        o.feedback.push(format!(
            "Value {}: you wrote `{}`, but {why}.",
            k + 1,
            item.text
        ));
        o.entry(place, Verdict::Incorrect, text(e), item.text.clone(), codes);
    }
    if items.len() < n {
        o.diagnose("missing_mode");
        o.feedback.push(format!(
            "The system has {n} modes; you gave {} values.",
            items.len()
        ));
    }
    o
}
