//! The frequency equation (up to a factor free of lambda, in lambda = omega^2 or in omega),
//! and the eigenvalues and natural frequencies as sets in any order and unit (rad/s by
//! default, Hz, rpm), with the rigid-body mode, Hz for rad/s and omega^2 for omega named.

use super::answers::{Given, Item};
use super::compare::{difference, is_number, number, ratio_free_of, text, Difference};
use super::solution::{ModeRef, Solution};
use super::{wrong_shape, Checker, Invalid, Outcome, Place, Symbols, Verdict};
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::elementary::sqrt;
use mdof_algebra::poly::Poly;
use mdof_algebra::{RatFunc, Var};
use std::collections::HashMap;
use std::f64::consts::PI;

/// A polynomial in omega with even powers only, written in lambda = omega^2.
fn in_lambda(p: &RatFunc, omega: Var, lambda: Var) -> Option<RatFunc> {
    if p.den().contains_var(omega) {
        return None;
    }
    let coeffs = p.num().coefficients_in(omega);
    if coeffs
        .iter()
        .enumerate()
        .any(|(k, c)| k % 2 == 1 && !c.is_zero())
    {
        return None;
    }
    let even: Vec<Poly> = coeffs.iter().step_by(2).cloned().collect();
    let num = Poly::from_coefficients(&even, lambda);
    RatFunc::from(num).div(&RatFunc::from(p.den().clone()))
}

fn renamed(p: &RatFunc, from: Var, to: Var) -> Option<RatFunc> {
    let map: HashMap<Var, RatFunc> = [(from, RatFunc::var(to))].into_iter().collect();
    try_substitute(p, &map)
}

/// Whether a polynomial in lambda is det(K - lambda M) of a solution up to a factor free of
/// lambda (exactly, or at the values for a numeric polynomial; numbers with decimals by
/// their roots).
fn same_polynomial(c: &Checker, p: &RatFunc, s: &Solution) -> bool {
    let lambda = [c.lambda];
    let p = c.scale.expand(p);
    if let Some(e) = &s.characteristic {
        if ratio_free_of(&p, &c.scale.expand(e), &lambda).is_some() {
            return true;
        }
    }
    let numeric = p.symbols().iter().all(|v| v.is_numeric() || *v == c.lambda);
    if !numeric {
        return false;
    }
    if let Some(e) = &s.valued_characteristic {
        if ratio_free_of(&p, e, &lambda).is_some() {
            return true;
        }
    }
    // decimals: the roots within the tolerance
    let coeffs: Option<Vec<f64>> = p
        .num()
        .coefficients_in(c.lambda)
        .iter()
        .map(|k| RatFunc::from(k.clone()).eval_f64(&|_| None))
        .collect();
    let Some(coeffs) = coeffs else { return false };
    let mut roots = super::compare::real_roots(&coeffs);
    let mut expected: Vec<f64> = s.modes.iter().filter_map(|m| m.lambda_number).collect();
    if roots.len() != expected.len() || expected.len() != s.size() {
        return false;
    }
    roots.sort_by(f64::total_cmp);
    expected.sort_by(f64::total_cmp);
    let size = s.lambda_size();
    roots
        .iter()
        .zip(&expected)
        .all(|(r, e)| c.scale.close(*r, *e, size * 1e-6))
}

/// Check the frequency equation; the student's polynomial in lambda when it is wrong (its
/// roots carry forward to the eigenvalues and frequencies).
pub(super) fn polynomial(c: &Checker, given: &Given) -> (Outcome, Option<RatFunc>) {
    let item = match given {
        Given::One(i) => i,
        _ => {
            return (
                wrong_shape(c, given, "one equation, e.g. \"lambda*(m*lambda - k) = 0\""),
                None,
            )
        }
    };
    let mut o = Outcome {
        items: 1,
        ..Outcome::default()
    };
    let p = match c.equation(item, Symbols::Polynomial) {
        Ok(p) => p,
        Err(e) => {
            o.unreadable(
                Place::Whole,
                String::new(),
                item.text.clone(),
                format!(
                    "The frequency equation does not read as an equation: {}.",
                    e.text()
                ),
            );
            return (o, None);
        }
    };
    let expected_text = c
        .reference
        .characteristic
        .as_ref()
        .or(c.reference.valued_characteristic.as_ref())
        .map(|e| format!("{} = 0", factored(e, c.lambda)))
        .unwrap_or_default();
    let (has_l, has_w) = (p.depends_on(c.lambda), p.depends_on(c.omega));
    if has_l && has_w {
        o.feedback.push(
            "Write the frequency equation in one variable: lambda = omega^2, or omega.".into(),
        );
        o.entry(
            Place::Whole,
            Verdict::Incorrect,
            expected_text,
            item.text.clone(),
            vec!["mixed_variables"],
        );
        return (o, None);
    }
    if !has_l && !has_w {
        o.feedback.push(format!(
            "The frequency equation is a polynomial in lambda = omega^2 (det(K - lambda M) = 0); yours contains neither lambda nor omega. Expected `{expected_text}`."
        ));
        o.entry(
            Place::Whole,
            Verdict::Incorrect,
            expected_text,
            item.text.clone(),
            vec!["no_variable"],
        );
        return (o, None);
    }
    let in_l = if has_w {
        in_lambda(&p, c.omega, c.lambda)
    } else {
        Some(p.clone())
    };
    if let Some(pl) = &in_l {
        if same_polynomial(c, pl, &c.reference) {
            o.right = 1;
            return (o, None);
        }
        if let Some(own) = &c.own {
            if same_polynomial(c, pl, own) {
                o.carry(&c.own_label);
                o.entry(
                    Place::Whole,
                    Verdict::CarriedForward,
                    expected_text.clone(),
                    item.text.clone(),
                    vec![],
                );
                o.feedback.push(format!(
                    "Your frequency equation is det(K - lambda M) = 0 of your {} (carried forward). With the correct matrices it is `{expected_text}`.",
                    c.own_label
                ));
                return (o, None);
            }
        }
    }
    // omega written where omega^2 belongs
    if has_w {
        if let Some(pl) = renamed(&p, c.omega, c.lambda) {
            if same_polynomial(c, &pl, &c.reference) {
                o.entry(
                    Place::Whole,
                    Verdict::Incorrect,
                    expected_text.clone(),
                    item.text.clone(),
                    vec!["omega_squared_for_omega"],
                );
                o.feedback.push(format!(
                    "Your equation is det(K - omega M) = 0 (diagnosis `omega_squared_for_omega`): the harmonic solution x = X sin(omega t) gives x'' = -omega^2 x, so the frequency equation is det(K - omega^2 M) = 0. Expected `{expected_text}` with lambda = omega^2."
                ));
                return (o, Some(pl));
            }
        }
    }
    let mut codes = Vec::new();
    let mut notes = Vec::new();
    let pl = match in_l {
        Some(pl) => pl,
        None => match renamed(&p, c.omega, c.lambda) {
            Some(pl) => {
                codes.push("omega_squared_for_omega");
                notes.push("it has odd powers of omega, so omega stands where omega^2 belongs: x = X sin(omega t) gives x'' = -omega^2 x and the equation is det(K - omega^2 M) = 0".to_string());
                pl
            }
            None => {
                o.entry(
                    Place::Whole,
                    Verdict::Incorrect,
                    expected_text.clone(),
                    item.text.clone(),
                    vec!["odd_powers"],
                );
                o.feedback.push(format!(
                    "Your equation has odd powers of omega, but det(K - omega^2 M) contains omega only as omega^2. Expected `{expected_text}`."
                ));
                return (o, None);
            }
        },
    };
    let rigid = c.reference.modes.iter().any(|m| m.rigid);
    let zero: HashMap<Var, RatFunc> = [(c.lambda, RatFunc::zero())].into_iter().collect();
    let zero_root = try_substitute(&pl, &zero).is_some_and(|v| v.is_zero());
    if rigid && !zero_root {
        codes.push("missing_rigid_body_mode");
        notes.push("the system can move as a rigid body without straining any spring (K is singular), so lambda = 0 is a root: the equation has a factor lambda".to_string());
    }
    let degree = pl.num().degree(c.lambda) as usize;
    if degree != c.reference.size() {
        codes.push("degree");
        notes.push(format!(
            "det(K - lambda M) of a {n} × {n} system has degree {n} in lambda; yours has degree {degree}",
            n = c.reference.size()
        ));
    }
    let roots = c.reference.roots_of(&pl, c.lambda, &c.scale);
    let shown: Vec<String> = roots
        .modes
        .iter()
        .map(|m| {
            m.lambda
                .as_ref()
                .map(text)
                .or(m.lambda_number.map(number))
                .unwrap_or_default()
        })
        .collect();
    if !shown.is_empty() {
        notes.push(format!("its roots are lambda = {}", shown.join(", ")));
    }
    let expected_roots: Vec<String> = c.reference.modes.iter().map(lambda_text).collect();
    o.feedback.push(format!(
        "Your frequency equation is not det(K - lambda M) = 0{}: {}. Expected `{expected_text}`, with roots lambda = {}.",
        codes.first().map(|c| format!(" (diagnosis `{c}`)")).unwrap_or_default(),
        notes.join("; "),
        expected_roots.join(", ")
    ));
    o.entry(
        Place::Whole,
        Verdict::Incorrect,
        expected_text,
        item.text.clone(),
        codes,
    );
    (o, Some(pl))
}

/// A polynomial in lambda shown factored when it factors.
fn factored(p: &RatFunc, lambda: Var) -> String {
    let f = mdof_algebra::factor::factor(p, lambda);
    if f.factors.len() > 1 || f.factors.iter().any(|x| x.multiplicity > 1) {
        mdof_algebra::print::Printer::new(mdof_algebra::print::Style::Text).factorisation(&f)
    } else {
        text(p)
    }
}

fn lambda_text(m: &ModeRef) -> String {
    m.lambda
        .as_ref()
        .or(m.lambda_value.as_ref())
        .map(text)
        .or(m.lambda_number.map(number))
        .unwrap_or_default()
}

fn omega_text(m: &ModeRef) -> String {
    if let Some(l) = m.lambda.as_ref().or(m.lambda_value.as_ref()) {
        let root = sqrt(l);
        let surd = root.vars().iter().any(|v| v.is_kernel());
        return if surd && !l.is_zero() {
            format!("sqrt({})", text(l))
        } else {
            text(&root)
        };
    }
    m.lambda_number
        .map(|l| format!("{} rad/s", number(l.max(0.0).sqrt())))
        .unwrap_or_default()
}

/// A unit of frequency after a value.
#[derive(Copy, Clone, PartialEq, Eq, Debug)]
enum Unit {
    RadPerS,
    Hz,
    Rpm,
}

impl Unit {
    /// rad/s per unit.
    fn factor(self) -> RatFunc {
        let two_pi = RatFunc::var(Var::symbol("pi")).scale(&mdof_algebra::poly::q_int(2));
        match self {
            Unit::RadPerS => RatFunc::one(),
            Unit::Hz => two_pi,
            Unit::Rpm => two_pi.scale(&mdof_algebra::poly::q_frac(1, 60)),
        }
    }
}

/// A value with its unit split off (`"18.70 Hz"`).
fn split_unit(text: &str) -> (&str, Option<Unit>) {
    let t = text.trim_end();
    for (suffix, unit) in [
        ("rad/s", Unit::RadPerS),
        ("1/s", Unit::RadPerS),
        ("Hz", Unit::Hz),
        ("hz", Unit::Hz),
        ("rev/min", Unit::Rpm),
        ("rpm", Unit::Rpm),
    ] {
        if let Some(v) = t.strip_suffix(suffix) {
            if v.ends_with(|c: char| c.is_whitespace() || c.is_ascii_digit() || c == ')') {
                return (v, Some(unit));
            }
        }
    }
    (t, None)
}

/// A student's value: as read, and in rad/s or as lambda.
struct Value {
    raw: RatFunc,
    unit: Unit,
    /// omega in rad/s (natural frequencies) or lambda (eigenvalues).
    value: RatFunc,
}

fn read(c: &Checker, item: &Item, frequencies: bool) -> Result<Value, Invalid> {
    let (body, unit) = if frequencies {
        split_unit(&item.text)
    } else {
        (item.text.as_str(), None)
    };
    // a label before the value (`omega1 = sqrt(k/m)`, `f2 = 3.1 Hz`) is read past
    let (body, offset) = match body.rfind('=') {
        Some(i) => (&body[i + 1..], i + 1),
        None => (body, 0),
    };
    let raw = c.parse_text(item, body, offset, Symbols::Values)?;
    let unit = unit.unwrap_or(Unit::RadPerS);
    let value = raw.mul(&unit.factor());
    Ok(Value { raw, unit, value })
}

/// Whether a student's value is the mode's eigenvalue (or frequency).
fn is_mode(c: &Checker, v: &RatFunc, m: &ModeRef, frequencies: bool, size: f64) -> bool {
    if frequencies {
        if c.scale.at_point(v).is_some_and(|x| x < 0.0) {
            return false;
        }
        if is_number(v) {
            if let (Some(g), Some(l)) = (c.scale.value(v), m.lambda_number) {
                return c.scale.close(g, l.max(0.0).sqrt(), size.sqrt());
            }
        }
        let square = v.mul(v);
        return [&m.lambda, &m.lambda_value]
            .into_iter()
            .flatten()
            .any(|l| c.scale.equal(&square, l, size).is_some());
    }
    if [&m.lambda, &m.lambda_value]
        .into_iter()
        .flatten()
        .any(|l| c.scale.equal(v, l, size).is_some())
    {
        return true;
    }
    m.lambda.is_none()
        && m.lambda_value.is_none()
        && m.lambda_number
            .is_some_and(|l| c.scale.equal_number(v, l, size))
}

/// The eigenvalues or natural frequencies, as a set.
pub(super) fn values(
    c: &Checker,
    part: &str,
    given: &Given,
    own_polynomial: Option<&RatFunc>,
) -> Outcome {
    let frequencies = part == "natural_frequencies";
    let items = match given {
        Given::List(l) => l.clone(),
        Given::One(i) => vec![i.clone()],
        _ => {
            return wrong_shape(
                c,
                given,
                "a list of values, e.g. [\"0\", \"sqrt(k/m)\", \"18.70 Hz\"]",
            )
        }
    };
    let reference = &c.reference;
    let n = reference.size();
    let size = reference.lambda_size();
    let by_polynomial = own_polynomial.map(|p| reference.roots_of(p, c.lambda, &c.scale));
    let sources: Vec<(&Solution, String)> = c
        .own
        .iter()
        .map(|s| (s, format!("your {}", c.own_label)))
        .chain(
            by_polynomial
                .iter()
                .map(|s| (s, "your frequency equation".to_string())),
        )
        .collect();
    let mut o = Outcome {
        items: n,
        ..Outcome::default()
    };
    let mut used = vec![false; n];
    let mut own_used: Vec<Vec<bool>> = sources
        .iter()
        .map(|(s, _)| vec![false; s.modes.len()])
        .collect();
    let mut carried_from: Vec<String> = Vec::new();
    let mut wrong = Vec::new();
    let what = if frequencies {
        "natural frequency"
    } else {
        "eigenvalue"
    };
    for (k, item) in items.iter().enumerate() {
        let place = Place::Mode(k + 1);
        let v = match read(c, item, frequencies) {
            Ok(v) => v,
            Err(e) => {
                o.unread_value(place, &item.text, k + 1, &e);
                continue;
            }
        };
        if let Some(r) = (0..n)
            .find(|&r| !used[r] && is_mode(c, &v.value, &reference.modes[r], frequencies, size))
        {
            used[r] = true;
            o.right += 1;
            continue;
        }
        let own = sources.iter().enumerate().find_map(|(s, (sol, label))| {
            (0..sol.modes.len())
                .find(|&r| {
                    !own_used[s][r] && is_mode(c, &v.value, &sol.modes[r], frequencies, size)
                })
                .map(|r| (s, r, label))
        });
        if let Some((s, r, label)) = own {
            own_used[s][r] = true;
            o.carry(label);
            if !carried_from.contains(label) {
                carried_from.push(label.clone());
            }
            o.entry(
                place,
                Verdict::CarriedForward,
                String::new(),
                item.text.clone(),
                vec![],
            );
            continue;
        }
        wrong.push((k, item, v));
    }
    for (k, item, v) in wrong {
        let place = Place::Mode(k + 1);
        let free: Vec<usize> = (0..n).filter(|&r| !used[r]).collect();
        let mut diagnosis = None;
        if frequencies {
            // the unit: a value in rad/s labelled Hz, or a value in Hz taken as rad/s
            let other = match v.unit {
                Unit::Hz => Some(Unit::RadPerS),
                Unit::RadPerS => Some(Unit::Hz),
                Unit::Rpm => None,
            };
            if let Some(u) = other {
                let alt = v.raw.mul(&u.factor());
                if let Some(&r) = free
                    .iter()
                    .find(|&&r| is_mode(c, &alt, &reference.modes[r], true, size))
                {
                    used[r] = true;
                    let m = &reference.modes[r];
                    let w = m.lambda_number.map(|l| l.max(0.0).sqrt());
                    let (hz, rad) = (w.map(|w| number(w / (2.0 * PI))), w.map(number));
                    let explain = match v.unit {
                        Unit::Hz => format!(
                            "`{}` is the value in rad/s labelled Hz (diagnosis `hz_for_rad`): f = omega/(2*pi), so it is {} Hz ({} rad/s)",
                            item.text,
                            hz.unwrap_or_default(),
                            rad.unwrap_or_default()
                        ),
                        _ => format!(
                            "`{}` is the value in Hz given as rad/s (diagnosis `hz_for_rad`): omega = 2*pi*f = {} rad/s; a value without a unit is read as rad/s, so write \"{} Hz\"",
                            item.text,
                            rad.unwrap_or_default(),
                            item.text.trim()
                        ),
                    };
                    diagnosis = Some(("hz_for_rad", explain, omega_text(m)));
                }
            }
            if diagnosis.is_none() {
                if let Some(&r) = free
                    .iter()
                    .find(|&&r| is_mode(c, &v.raw, &reference.modes[r], false, size))
                {
                    used[r] = true;
                    let m = &reference.modes[r];
                    diagnosis = Some((
                        "omega_squared_for_omega",
                        format!(
                            "`{}` is omega^2, the eigenvalue lambda of det(K - lambda M) = 0 (diagnosis `omega_squared_for_omega`): the natural frequency is its square root, omega = `{}`",
                            item.text,
                            omega_text(m)
                        ),
                        omega_text(m),
                    ));
                }
            }
        } else if let Some(&r) = free
            .iter()
            .find(|&&r| is_mode(c, &v.raw, &reference.modes[r], true, size))
        {
            used[r] = true;
            let m = &reference.modes[r];
            diagnosis = Some((
                "omega_squared_for_omega",
                format!(
                    "`{}` is the natural frequency omega (diagnosis `omega_squared_for_omega`); the eigenvalue is lambda = omega^2 = `{}`",
                    item.text,
                    lambda_text(m)
                ),
                lambda_text(m),
            ));
        }
        let (codes, expected) = match diagnosis {
            Some((code, explain, expected)) => {
                o.feedback
                    .push(format!("{} {}: {explain}.", capital(what), k + 1));
                (vec![code], expected)
            }
            None => {
                // the nearest expected value, and how it differs
                let nearest = free.iter().copied().min_by(|&a, &b| {
                    let d = |r: usize| {
                        let g = c.scale.at_point(&v.value).unwrap_or(f64::NAN);
                        let l = reference.modes[r].lambda_number.unwrap_or(f64::NAN);
                        let e = if frequencies { l.max(0.0).sqrt() } else { l };
                        (g - e).abs()
                    };
                    d(a).total_cmp(&d(b))
                });
                let mut value = None;
                let (expected, d) = match nearest {
                    Some(r) => {
                        let m = &reference.modes[r];
                        value = m
                            .lambda
                            .as_ref()
                            .and_then(|l| c.scale.value(l))
                            .or(m.lambda_number)
                            .filter(|_| m.lambda.as_ref().is_none_or(|l| !is_number(l)))
                            .map(|l| {
                                if frequencies {
                                    format!("{} rad/s", number(l.max(0.0).sqrt()))
                                } else {
                                    format!("{} s^-2", number(l))
                                }
                            });
                        let exact = m.lambda.as_ref().or(m.lambda_value.as_ref());
                        let d = exact.and_then(|l| {
                            let e = if frequencies { sqrt(l) } else { l.clone() };
                            difference(&c.scale, &v.value, &e)
                        });
                        (
                            if frequencies {
                                omega_text(m)
                            } else {
                                lambda_text(m)
                            },
                            d,
                        )
                    }
                    None => (String::new(), None),
                };
                let codes: Vec<&'static str> = d.iter().map(Difference::code).collect();
                let tail = if expected.is_empty() {
                    format!(" There are only {n} modes.")
                } else {
                    match &value {
                        // a long form says less than its number
                        Some(v) if expected.len() > 40 => {
                            format!(" The nearest expected value is {v}.")
                        }
                        Some(v) => format!(" The nearest expected value is `{expected}` = {v}."),
                        None => format!(" The nearest expected value is `{expected}`."),
                    }
                };
                o.feedback.push(format!(
                    "{} {}: `{}` is not {} {what} of the system{}.{tail}",
                    capital(what),
                    k + 1,
                    item.text,
                    if what.starts_with('e') { "an" } else { "a" },
                    codes
                        .first()
                        .map(|c| format!(" (diagnosis `{c}`)"))
                        .unwrap_or_default()
                ));
                (codes, expected)
            }
        };
        o.entry(
            place,
            Verdict::Incorrect,
            expected,
            item.text.clone(),
            codes,
        );
    }
    if !carried_from.is_empty() {
        let list: Vec<String> = reference
            .modes
            .iter()
            .map(|m| {
                if frequencies {
                    omega_text(m)
                } else {
                    lambda_text(m)
                }
            })
            .collect();
        o.feedback.push(format!(
            "Your values that are not the system's follow correctly from {} (carried forward). With the correct {} the {} are {}.",
            carried_from.join(" and "),
            if carried_from.iter().any(|s| s.contains("equation")) { "frequency equation" } else { "matrices" },
            if frequencies { "natural frequencies" } else { "eigenvalues" },
            list.join(", ")
        ));
    }
    // modes not given
    let matched_total = o.right + o.carried;
    let mut missing = n.saturating_sub(items.len().max(matched_total));
    for (r, m) in reference.modes.iter().enumerate() {
        if used[r] || !m.rigid {
            continue;
        }
        let given_zero = items.iter().any(|i| {
            read(c, i, frequencies).ok().is_some_and(|v| {
                v.value.is_zero() || c.scale.value(&v.value).is_some_and(|x| x.abs() <= 1e-12)
            })
        });
        if given_zero {
            continue;
        }
        o.entry(
            Place::Mode(r + 1),
            Verdict::Missing,
            "0".into(),
            String::new(),
            vec!["missing_rigid_body_mode"],
        );
        o.feedback.push(format!(
            "The rigid-body mode is missing (diagnosis `missing_rigid_body_mode`): nothing ties the system to the ground, so it can move as a rigid body without straining any spring; K is singular, lambda = 0 is a root and omega = 0 belongs to the answer{}.",
            c.reference
                .modes
                .get(r)
                .and_then(|m| m.shape.as_ref())
                .map(|s| format!(", with the mode ({})", s.iter().map(text).collect::<Vec<_>>().join(", ")))
                .unwrap_or_default()
        ));
        missing = missing.saturating_sub(1);
    }
    if missing > 0 {
        o.diagnose("missing_mode");
        o.feedback.push(format!(
            "The system has {n} modes; {missing} {} missing.",
            if missing == 1 {
                "value is"
            } else {
                "values are"
            }
        ));
    }
    o
}

fn capital(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) => f.to_uppercase().chain(c).collect(),
        None => String::new(),
    }
}
