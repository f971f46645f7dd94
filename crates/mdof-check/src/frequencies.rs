//! The eigenvalues and natural frequencies (and the damped frequencies, through the same
//! list): each value verified against the system — an eigenvalue is right when
//! det(K - lambda M) vanishes at it, a frequency when its square is an eigenvalue — in any
//! order and unit (rad/s by default, Hz, rpm), matched to the system's modes as a global
//! assignment; a value right when read another way named (`hz_for_rad`,
//! `omega_squared_for_omega`), a mode left out a `missing` entry with its system mode.

use super::answers::{Given, Item};
use super::assign::{assign, Fit};
use super::checker::{Checker, Invalid, Symbols};
use super::compare::{is_number, text};
use super::diagnoses::{diagnose, read_again, Case, Diagnosis, Quantity, Reading, Target};
use super::display;
use super::message::{hide, math};
use super::outcome::Outcome;
use super::quantity::{self, Kind, Unit};
use super::report::{Place, Verdict};
use super::solution::Solution;
use super::wrong_shape;
use mdof_algebra::elementary::sqrt;
use mdof_algebra::RatFunc;

/// The targets a value (as lambda) is.
pub(crate) type Matcher<'a> = Box<dyn Fn(&RatFunc) -> Vec<usize> + 'a>;
/// Whether a value (as lambda) follows from a source of work carried forward.
pub(crate) type Source<'a> = Box<dyn Fn(&RatFunc) -> bool + 'a>;

/// A student's value, read.
pub(crate) struct Read {
    /// As written, without its unit.
    pub(crate) raw: RatFunc,
    /// Its unit.
    pub(crate) unit: Unit,
    /// As an eigenvalue lambda = omega^2 (None for a negative or imaginary frequency).
    pub(crate) lambda: Option<RatFunc>,
}

/// A value of a list of frequencies or eigenvalues.
pub(crate) fn read(c: &Checker, item: &Item, quantity: Quantity) -> Result<Read, Invalid> {
    let s = quantity::split(&item.text, Kind::Frequency);
    let raw = c.parse_text(item, s.body, s.offset, Symbols::Values)?;
    let si = raw.mul(&s.unit.factor);
    let lambda = match quantity {
        Quantity::Frequency if !s.unit.squared => {
            // a negative frequency, or an imaginary one (its square negative, sqrt(-k/m)),
            // is no natural frequency: never right, never carried forward
            let negative = c.scale.at_point(&si).is_some_and(|x| x < 0.0);
            let square = si.mul(&si);
            let imaginary = c.scale.at_point(&square).is_some_and(|x| x < 0.0);
            (!negative && !imaginary).then_some(square)
        }
        Quantity::Eigenvalue if !s.unit.text.is_empty() && !s.unit.squared => None,
        _ => Some(si),
    };
    Ok(Read {
        raw,
        unit: s.unit,
        lambda,
    })
}

/// A list of values matched to the system's: what they are and how each is right.
pub(crate) struct Spec<'a> {
    /// `natural frequency`, `eigenvalue`, `damped natural frequency`.
    pub(crate) noun: &'static str,
    /// What the values are as typed.
    pub(crate) quantity: Quantity,
    /// Per target, lambda (omega^2) exactly and in numbers.
    pub(crate) targets: Vec<Target>,
    /// Per target, its exact form shown (sqrt(k/m)), where it has one.
    pub(crate) exact: Vec<Option<RatFunc>>,
    /// Per target, a rigid-body mode.
    pub(crate) rigid: Vec<bool>,
    /// The targets a value (as lambda) is.
    pub(crate) right: Matcher<'a>,
    /// The sources of work carried forward: their label and whether a lambda is theirs.
    pub(crate) carried: Vec<(String, Source<'a>)>,
    /// Slips a value may be (undamped for damped).
    pub(crate) slips: Vec<(Diagnosis, Vec<Target>)>,
}

/// The targets of a solution's modes (lambda exactly and in numbers).
pub(crate) fn targets(s: &Solution) -> Vec<Target> {
    s.modes
        .iter()
        .map(|m| Target {
            exact: m.exact().cloned(),
            number: m.lambda_number.or(m.point.filter(|_| m.exact().is_none())),
        })
        .collect()
}

/// The eigenvalues or natural frequencies, as a set.
pub(super) fn values(
    c: &Checker,
    frequencies: bool,
    given: &Given,
    own_polynomial: Option<&RatFunc>,
) -> Outcome {
    let reference = &c.reference;
    let by_polynomial = own_polynomial.map(|p| reference.roots_of(p, c.lambda, &c.scale));
    let mut carried: Vec<(String, Source<'_>)> = Vec::new();
    if let Some(own) = &c.own {
        carried.push((
            format!("your {}", c.own_label),
            Box::new(move |l: &RatFunc| !c.eigen_fit_as(own, l, frequencies).is_empty()),
        ));
    }
    if let Some(roots) = by_polynomial {
        carried.push((
            "your frequency equation".into(),
            Box::new(move |l: &RatFunc| !c.eigen_fit_as(&roots, l, frequencies).is_empty()),
        ));
    }
    let spec = Spec {
        noun: if frequencies {
            "natural frequency"
        } else {
            "eigenvalue"
        },
        quantity: if frequencies {
            Quantity::Frequency
        } else {
            Quantity::Eigenvalue
        },
        targets: targets(reference),
        exact: reference.modes.iter().map(|m| m.exact().cloned()).collect(),
        rigid: reference.modes.iter().map(|m| m.rigid).collect(),
        right: Box::new(move |l: &RatFunc| c.eigen_fit_as(reference, l, frequencies)),
        carried,
        slips: Vec::new(),
    };
    list(c, &spec, given)
}

/// The items of a list answer.
pub(crate) fn items_of<'g>(c: &Checker, given: &'g Given) -> Result<Vec<&'g Item>, Box<Outcome>> {
    match given {
        Given::List(l) => Ok(l.iter().collect()),
        Given::One(i) => Ok(vec![i]),
        _ => Err(Box::new(wrong_shape(
            c,
            given,
            "a list of values, e.g. [\"0\", \"sqrt(k/m)\", \"18.70 Hz\"]",
        ))),
    }
}

/// The scale of a spec's targets: the largest of them (as lambda) at the values.
fn size_of(c: &Checker, spec: &Spec) -> f64 {
    spec.targets
        .iter()
        .filter_map(|t| {
            t.number
                .or_else(|| t.exact.as_ref().and_then(|e| c.scale.at_point(e)))
        })
        .fold(0.0f64, |a, x| a.max(x.abs()))
}

/// The student's values read (None for one that does not read, noted unreadable).
fn read_all(c: &Checker, spec: &Spec, items: &[&Item], o: &mut Outcome) -> Vec<Option<Read>> {
    let mut reads: Vec<Option<Read>> = Vec::new();
    for (k, item) in items.iter().enumerate() {
        match read(c, item, spec.quantity) {
            Ok(r) => reads.push(Some(r)),
            Err(e) => {
                o.unreadable(
                    Place::mode(k + 1, None),
                    format!("a {}", spec.noun),
                    &item.text,
                    format!(
                        "Value {} does not read as an expression: {}.",
                        k + 1,
                        e.text()
                    ),
                );
                reads.push(None);
            }
        }
    }
    reads
}

/// How the values fit the targets: per value a row of the matrix to assign, the finding
/// that explains it read another way, and the source it is carried forward from.
struct Fitted {
    fits: Vec<Vec<Fit>>,
    findings: Vec<Option<super::diagnoses::Finding>>,
    carried_from: Vec<Option<String>>,
}

/// How each value read fits each target of the spec.
fn fit_all(c: &Checker, spec: &Spec, items: &[&Item], reads: &[Option<Read>]) -> Fitted {
    let n = spec.targets.len();
    let size = size_of(c, spec);
    let mut findings: Vec<Option<super::diagnoses::Finding>> = Vec::new();
    let mut carried_from: Vec<Option<String>> = Vec::new();
    let fits: Vec<Vec<Fit>> = reads
        .iter()
        .zip(items)
        .map(|(r, item)| {
            let Some(r) = r else {
                findings.push(None);
                carried_from.push(None);
                return vec![Fit::No; n];
            };
            let right: Vec<usize> = r
                .lambda
                .as_ref()
                .map(|l| (spec.right)(l))
                .unwrap_or_default();
            let own = r.lambda.as_ref().and_then(|l| {
                spec.carried
                    .iter()
                    .find(|(_, f)| f(l))
                    .map(|(s, _)| s.clone())
            });
            let reading = Reading {
                scale: &c.scale,
                text: &item.text,
                raw: r.raw.clone(),
                unit: r.unit.factor.clone(),
                unit_text: &r.unit.text,
                quantity: spec.quantity,
                targets: &spec.targets,
                slips: &spec.slips,
                size,
            };
            let finding = if right.is_empty() {
                read_again(&reading)
            } else {
                None
            };
            let explained = finding.as_ref().and_then(|f| f.target);
            findings.push(finding);
            carried_from.push(own.clone());
            (0..n)
                .map(|t| {
                    if right.contains(&t) {
                        Fit::Right
                    } else if own.is_some() && right.is_empty() {
                        Fit::Carried(distance(c, r, &spec.targets[t]))
                    } else if explained == Some(t) {
                        Fit::Explained
                    } else {
                        Fit::Wrong(distance(c, r, &spec.targets[t]))
                    }
                })
                .collect()
        })
        .collect();
    Fitted {
        fits,
        findings,
        carried_from,
    }
}

/// What the verdicts leave: the targets matched, and the sources values were carried
/// forward from (in the order first met).
struct Tally {
    used: Vec<bool>,
    from: Vec<String>,
}

/// The verdict on value k against the target it was matched to (an extra value when
/// none).
fn verdict(
    c: &Checker,
    spec: &Spec,
    o: &mut Outcome,
    (k, item, r): (usize, &Item, &Read),
    fitted: &Fitted,
    matched: Option<usize>,
    tally: &mut Tally,
) {
    let Some(t) = matched else {
        let n = spec.targets.len();
        o.entry(
            Place::mode(k + 1, None),
            Verdict::Incorrect,
            format!("{n} values"),
            &item.text,
            vec![Diagnosis::ExtraMode],
        );
        o.say(format!(
            "{} {}: `{}` is not {} of the system, which has only {n} modes {}.",
            capital(spec.noun),
            k + 1,
            item.text,
            article(spec.noun),
            Diagnosis::ExtraMode.tag()
        ));
        return;
    };
    tally.used[t] = true;
    let place = Place::mode(k + 1, Some(t + 1));
    let shown = shown(c, spec, t, Some((item, r)));
    match fitted.fits[k][t] {
        Fit::Right => o.right += 1,
        Fit::Carried(_) => {
            let label = fitted.carried_from[k].clone().unwrap_or_default();
            if !tally.from.contains(&label) {
                tally.from.push(label.clone());
            }
            o.carried_entry(place, shown, &item.text, &label);
        }
        Fit::Explained => {
            let f = fitted.findings[k].clone().expect("explained by a finding");
            o.say(format!(
                "{} {}: {} {}{}.",
                capital(spec.noun),
                k + 1,
                f.why,
                f.code.tag(),
                hide(format!("; it is {}", math(&shown)))
            ));
            o.entry(place, Verdict::Incorrect, shown, &item.text, vec![f.code]);
        }
        _ => wrong_value(c, spec, o, (k, item, r), t, shown),
    }
}

/// The note on values carried forward: where from, and (hidden) the system's values.
fn carried_note(c: &Checker, spec: &Spec, o: &mut Outcome, from: &[String]) {
    if from.is_empty() {
        return;
    }
    let all: Vec<String> = (0..spec.targets.len())
        .map(|t| shown(c, spec, t, None))
        .collect();
    o.say(format!(
        "Your values that are not the system's follow correctly from {} (carried forward).{}",
        from.join(" and "),
        hide(format!(
            " With the correct {} the {} are {}.",
            if from.iter().any(|s| s.contains("equation")) {
                "frequency equation"
            } else {
                "matrices"
            },
            plural(spec.noun),
            all.iter().map(math).collect::<Vec<_>>().join(", ")
        ))
    ));
}

/// A list of values against a spec: read, fitted to the targets, matched as a global
/// assignment, each given its verdict; the targets left out missing.
pub(crate) fn list(c: &Checker, spec: &Spec, given: &Given) -> Outcome {
    let items = match items_of(c, given) {
        Ok(i) => i,
        Err(o) => return *o,
    };
    let n = spec.targets.len();
    let mut o = Outcome::of(n);
    let reads = read_all(c, spec, &items, &mut o);
    let fitted = fit_all(c, spec, &items, &reads);
    let matched = assign(&fitted.fits);
    let mut tally = Tally {
        used: vec![false; n],
        from: Vec::new(),
    };
    for (k, item) in items.iter().enumerate() {
        let Some(r) = &reads[k] else { continue };
        verdict(
            c,
            spec,
            &mut o,
            (k, item, r),
            &fitted,
            matched[k],
            &mut tally,
        );
    }
    carried_note(c, spec, &mut o, &tally.from);
    missing(c, spec, &mut o, &tally.used, &reads);
    o
}

/// How far a value is from a target at the point: 0 (near) to 1 (far).
fn distance(c: &Checker, r: &Read, t: &Target) -> f64 {
    let g = r.lambda.as_ref().and_then(|l| c.scale.at_point(l));
    let e = t
        .number
        .or_else(|| t.exact.as_ref().and_then(|e| c.scale.at_point(e)));
    match (g, e) {
        (Some(g), Some(e)) => {
            let (g, e) = (g.max(0.0).sqrt(), e.max(0.0).sqrt());
            ((g - e).abs() / (g.abs() + e.abs()).max(f64::MIN_POSITIVE)).min(1.0)
        }
        _ => 1.0,
    }
}

/// A wrong value, with how it differs from the target it was matched to.
fn wrong_value(
    c: &Checker,
    spec: &Spec,
    o: &mut Outcome,
    (k, item, r): (usize, &Item, &Read),
    t: usize,
    shown: String,
) {
    let frequency = spec.quantity == Quantity::Frequency;
    let finding = spec.exact[t].as_ref().and_then(|l| {
        let (given, expected) = if frequency {
            (r.raw.mul(&r.unit.factor), sqrt(l))
        } else {
            (r.raw.clone(), l.clone())
        };
        diagnose(&Case {
            scale: &c.scale,
            given,
            expected,
            what: format!("{} {}", spec.noun, k + 1),
            shares: Vec::new(),
            others: Vec::new(),
            scales: Vec::new(),
        })
    });
    let codes: Vec<Diagnosis> = finding.iter().map(|f| f.code).collect();
    let why = finding
        .map(|f| format!(" {}: {}", f.code.tag(), f.clause()))
        .unwrap_or_default();
    o.say(format!(
        "{} {}: `{}` is not {} of the system{why}.{}",
        capital(spec.noun),
        k + 1,
        item.text,
        article(spec.noun),
        hide(format!(" The nearest expected value is {}.", math(&shown)))
    ));
    o.entry(
        Place::mode(k + 1, Some(t + 1)),
        Verdict::Incorrect,
        shown,
        &item.text,
        codes,
    );
}

/// The targets no value was matched to: `missing` entries with their system mode; the
/// rigid-body mode named.
fn missing(c: &Checker, spec: &Spec, o: &mut Outcome, used: &[bool], reads: &[Option<Read>]) {
    let zero_given = reads.iter().flatten().any(|r| {
        r.lambda
            .as_ref()
            .is_some_and(|l| l.is_zero() || c.scale.value(l).is_some_and(|x| x.abs() <= 1e-12))
    });
    let mut used = used.to_vec();
    o.unreadable_take(&mut used, |t| shown(c, spec, t, None));
    let mut left = 0;
    for t in (0..spec.targets.len()).filter(|&t| !used[t]) {
        let shown = shown(c, spec, t, None);
        let place = Place::Mode {
            given: None,
            system: Some(t + 1),
        };
        if spec.rigid[t] && !zero_given {
            o.entry(
                place,
                Verdict::Missing,
                shown,
                "",
                vec![Diagnosis::MissingRigidBodyMode],
            );
            o.say(format!(
                "The rigid-body mode is missing {}: nothing ties the system to the ground, so it can move as a rigid body without straining any spring; K is singular, lambda = 0 is a root and omega = 0 belongs to the answer{}.",
                Diagnosis::MissingRigidBodyMode.tag(),
                c.reference.modes.get(t).and_then(|m| m.shape.as_ref()).map(|s| hide(format!(", with the mode ({})", s.iter().map(text).collect::<Vec<_>>().join(", ")))).unwrap_or_default()
            ));
        } else {
            left += 1;
            o.entry(
                place,
                Verdict::Missing,
                shown,
                "",
                vec![Diagnosis::MissingMode],
            );
        }
    }
    if left > 0 {
        o.say(format!(
            "The system has {} modes; {left} {} missing {}.",
            spec.targets.len(),
            if left == 1 { "value is" } else { "values are" },
            Diagnosis::MissingMode.tag()
        ));
    }
}

/// A target as the student compares it with their value: a frequency in their unit at
/// their digits (in rad/s, exactly where short, without a value given), an eigenvalue.
pub(crate) fn shown(c: &Checker, spec: &Spec, t: usize, given: Option<(&Item, &Read)>) -> String {
    let target = &spec.targets[t];
    let numeric = given.is_some_and(|(_, r)| is_number(&r.raw));
    let digits = given.map_or(4, |(i, _)| display::digits(&i.text));
    let unit = given.map(|(_, r)| r.unit.clone());
    let number = target
        .number
        .or_else(|| target.exact.as_ref().and_then(|e| c.scale.value(e)));
    if spec.quantity == Quantity::Eigenvalue || unit.as_ref().is_some_and(|u| u.squared) {
        return match (&target.exact, number) {
            (Some(e), _) if !numeric && readable(c, &text(e)) => text(e),
            (_, Some(x)) => display::number_at(x, digits),
            (Some(e), None) => display::bounded(text(e)),
            _ => format!("lambda_{}", t + 1),
        };
    }
    let omega_exact = spec.exact[t]
        .as_ref()
        .or(target.exact.as_ref())
        .map(omega_text);
    match (omega_exact, number) {
        (Some(w), _) if !numeric && readable(c, &w) => w,
        (_, Some(l)) => {
            let w = l.max(0.0).sqrt();
            match unit.filter(|u| !u.text.is_empty()) {
                Some(u) => {
                    let per = c.scale.value(&u.factor).unwrap_or(1.0);
                    format!("{} {}", display::number_at(w / per, digits), u.text)
                }
                None => display::number_at(w, digits),
            }
        }
        (Some(w), None) => display::bounded(w),
        _ => format!("omega_{}", t + 1),
    }
}

/// `natural frequencies`, `eigenvalues`.
fn plural(noun: &str) -> String {
    match noun.strip_suffix('y') {
        Some(stem) => format!("{stem}ies"),
        None => format!("{noun}s"),
    }
}

/// An exact form shown as it is: short, and plain when every parameter has a value (else
/// its number reads better).
fn readable(c: &Checker, t: &str) -> bool {
    t.len() <= display::SHORT && (!c.valued() || display::plain(t))
}

/// omega = sqrt(lambda) as text: the square root simplified where it is exact.
pub(crate) fn omega_text(l: &RatFunc) -> String {
    let root = sqrt(l);
    let surd = root.vars().iter().any(|v| v.is_kernel());
    if surd && !l.is_zero() {
        format!("sqrt({})", text(l))
    } else {
        text(&root)
    }
}

fn article(noun: &str) -> String {
    if noun.starts_with(['a', 'e', 'i', 'o', 'u']) {
        format!("an {noun}")
    } else {
        format!("a {noun}")
    }
}

pub(crate) fn capital(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}

/// One value against the one target of a spec (an estimate of omega_1): right, right read
/// another way (a diagnosis names the slip), or wrong with how it differs. Whether right.
pub(crate) fn single(
    c: &Checker,
    spec: &Spec,
    item: &Item,
    place: Place,
    o: &mut Outcome,
    label: &str,
) -> bool {
    let r = match read(c, item, spec.quantity) {
        Ok(r) => r,
        Err(e) => {
            let shown = shown(c, spec, 0, None);
            o.unreadable(
                place,
                shown,
                &item.text,
                format!("{label} does not read as an expression: {}.", e.text()),
            );
            return false;
        }
    };
    if r.lambda
        .as_ref()
        .is_some_and(|l| !(spec.right)(l).is_empty())
    {
        o.right += 1;
        return true;
    }
    let shown = shown(c, spec, 0, Some((item, &r)));
    let size = spec.targets[0]
        .number
        .or_else(|| {
            spec.targets[0]
                .exact
                .as_ref()
                .and_then(|e| c.scale.at_point(e))
        })
        .map_or(1.0, f64::abs);
    let reading = Reading {
        scale: &c.scale,
        text: &item.text,
        raw: r.raw.clone(),
        unit: r.unit.factor.clone(),
        unit_text: &r.unit.text,
        quantity: spec.quantity,
        targets: &spec.targets,
        slips: &spec.slips,
        size,
    };
    let finding = read_again(&reading).or_else(|| {
        let l = spec.exact[0].as_ref()?;
        let (given, expected) = if spec.quantity == Quantity::Frequency && !r.unit.squared {
            (r.raw.mul(&r.unit.factor), sqrt(l))
        } else {
            (r.raw.mul(&r.unit.factor), l.clone())
        };
        diagnose(&Case {
            scale: &c.scale,
            given,
            expected,
            what: label.to_string(),
            shares: Vec::new(),
            others: Vec::new(),
            scales: Vec::new(),
        })
    });
    let codes: Vec<Diagnosis> = finding.iter().map(|f| f.code).collect();
    let why = finding
        .map(|f| format!(" {}: {}", f.code.tag(), f.clause()))
        .unwrap_or_default();
    o.say(format!(
        "{label}: `{}` is not {}{why}.{}",
        item.text,
        spec.noun,
        hide(format!(" It is {}.", math(&shown)))
    ));
    o.entry(place, Verdict::Incorrect, shown, &item.text, codes);
    false
}

/// The targets a lambda is, among values known exactly or in numbers.
pub(crate) fn target_fit(c: &Checker, l: &RatFunc, targets: &[Target]) -> Vec<usize> {
    let size = targets
        .iter()
        .filter_map(|t| t.number)
        .fold(0.0f64, |a, x| a.max(x.abs()));
    (0..targets.len())
        .filter(|&k| {
            let t = &targets[k];
            t.exact
                .as_ref()
                .is_some_and(|e| c.scale.expand(e) == c.scale.expand(l))
                || (is_number(l) && t.number.is_some_and(|x| c.scale.equal_number(l, x, size)))
                || (t.number.is_none()
                    && t.exact
                        .as_ref()
                        .is_some_and(|e| c.scale.equal(l, e, size).is_some()))
        })
        .collect()
}
