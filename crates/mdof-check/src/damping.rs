//! Damped free vibration: the modal damping ratios zeta_r = c_r / (2 m_r omega_r), one per
//! mode (exactly where the modes are exact, in numbers at the values), as ratios or
//! percentages; and the damped natural frequencies omega_d = omega sqrt(1 - zeta^2), an
//! undamped frequency given for a damped one named (`undamped_frequency`).

use super::answers::Given;
use super::assign::{assign, Fit};
use super::checker::{Checker, Symbols};
use super::diagnoses::{diagnose, read_again, Case, Diagnosis, Quantity, Reading, Target};
use super::display;
use super::frequencies::{items_of, list, target_fit, targets, Spec};
use super::message::{hide, math};
use super::outcome::Outcome;
use super::quantity::{self, Kind};
use super::report::{Place, Verdict};
use mdof_algebra::poly::Q;
use mdof_algebra::RatFunc;

/// Per mode: zeta_r^2 exactly (c_r^2 / (4 lambda_r m_r^2), where the mode and its
/// eigenvalue are exact and the damping is proportional), and zeta_r in numbers.
fn ratio_targets(c: &Checker) -> Vec<Option<(Option<RatFunc>, Option<f64>)>> {
    let s = &c.reference;
    let numbers: Vec<Option<f64>> = c
        .analysis
        .damping
        .as_ref()
        .map(|d| d.ratios.clone())
        .unwrap_or_default();
    let proportional = c.analysis.damping.as_ref().and_then(|d| d.proportional) == Some(true);
    s.modes
        .iter()
        .enumerate()
        .map(|(r, m)| {
            if m.rigid {
                return None;
            }
            let exact = m
                .shape
                .as_ref()
                .zip(m.exact())
                .filter(|_| proportional)
                .and_then(|(u, l)| {
                    let cr = s.damping.inner(u, u);
                    let mr = s.mass.inner(u, u);
                    cr.mul(&cr).div(&l.mul(&mr).mul(&mr).scale(&Q::int(4)))
                });
            let number = numbers.get(r).copied().flatten();
            (exact.is_some() || number.is_some()).then_some((exact, number))
        })
        .collect()
}

/// The modal damping ratios, one per mode.
pub(super) fn ratios(c: &Checker, given: &Given) -> Outcome {
    let items = match items_of(c, given) {
        Ok(i) => i,
        Err(o) => return *o,
    };
    let all = ratio_targets(c);
    let modes: Vec<usize> = (0..all.len()).filter(|&r| all[r].is_some()).collect();
    let mut o = Outcome::of(modes.len());
    if modes.is_empty() {
        o.unmarkable = true;
        o.say(
            "The system has no damping ratio to mark: it is undamped, or its modes are not known.",
        );
        return o;
    }
    let squares: Vec<Target> = modes
        .iter()
        .map(|&r| {
            let (e, n) = all[r].clone().unwrap_or_default();
            Target {
                exact: e,
                number: n.map(|x| x * x),
            }
        })
        .collect();
    let plain: Vec<Target> = modes
        .iter()
        .map(|&r| Target {
            exact: None,
            number: all[r].clone().and_then(|t| t.1),
        })
        .collect();
    let mut values: Vec<Option<(RatFunc, RatFunc, String)>> = Vec::new();
    for (k, item) in items.iter().enumerate() {
        let s = quantity::split(&item.text, Kind::Ratio);
        match c.parse_text(item, s.body, s.offset, Symbols::Values) {
            Ok(raw) => values.push(Some((
                raw.mul(&s.unit.factor),
                s.unit.factor.clone(),
                s.unit.text.clone(),
            ))),
            Err(e) => {
                o.unreadable(
                    Place::mode(k + 1, None),
                    "a damping ratio".into(),
                    &item.text,
                    format!(
                        "Value {} does not read as an expression: {}.",
                        k + 1,
                        e.text()
                    ),
                );
                values.push(None);
            }
        }
    }
    let fits: Vec<Vec<Fit>> = values
        .iter()
        .map(|v| {
            let Some((z, _, _)) = v else {
                return vec![Fit::No; modes.len()];
            };
            let nonneg = c.scale.at_point(z).is_none_or(|x| x >= 0.0);
            let right = if nonneg {
                target_fit(c, &z.mul(z), &squares)
            } else {
                Vec::new()
            };
            (0..modes.len())
                .map(|t| {
                    if right.contains(&t) {
                        Fit::Right
                    } else {
                        let (g, e) = (c.scale.at_point(z), plain[t].number);
                        Fit::Wrong(match (g, e) {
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
    let matched = assign(&fits);
    let mut used = vec![false; modes.len()];
    let shown = |t: usize, text: &str, numeric: bool| -> String {
        match (&squares[t].exact, plain[t].number) {
            (_, Some(x)) if numeric || squares[t].exact.is_none() => {
                display::number_at(x, display::digits(text))
            }
            (Some(e), _) => format!("sqrt({})", display::value(&c.scale, e, text, false, "zeta")),
            (None, Some(x)) => display::number_at(x, 4),
            _ => format!("zeta_{}", modes[t] + 1),
        }
    };
    for (k, item) in items.iter().enumerate() {
        let Some((z, factor, unit_text)) = &values[k] else {
            continue;
        };
        let Some(t) = matched[k] else {
            o.entry(
                Place::mode(k + 1, None),
                Verdict::Incorrect,
                format!("{} values", modes.len()),
                &item.text,
                vec![Diagnosis::ExtraMode],
            );
            o.say(format!(
                "Value {}: the system has {} damped modes {}.",
                k + 1,
                modes.len(),
                Diagnosis::ExtraMode.tag()
            ));
            continue;
        };
        used[t] = true;
        let place = Place::mode(k + 1, Some(modes[t] + 1));
        let numeric = super::compare::is_number(z);
        let expected = shown(t, &item.text, numeric);
        if fits[k][t] == Fit::Right {
            o.right += 1;
            if k != t {
                o.entry(
                    place,
                    Verdict::Correct,
                    expected,
                    &item.text,
                    vec![Diagnosis::Order],
                );
                o.say(format!("Value {} is the damping ratio of mode {} {}: list them in the order of the natural frequencies — accepted.", k + 1, modes[t] + 1, Diagnosis::Order.tag()));
            }
            continue;
        }
        let raw = z.div(factor).unwrap_or_else(|| z.clone());
        let reading = Reading {
            scale: &c.scale,
            text: &item.text,
            raw,
            unit: factor.clone(),
            unit_text,
            quantity: Quantity::Plain,
            targets: &plain,
            slips: &[],
            size: 1.0,
        };
        let finding = read_again(&reading)
            .filter(|f| f.target == Some(t))
            .or_else(|| {
                let number = plain[t].number?;
                diagnose(&Case {
                    scale: &c.scale,
                    given: z.clone(),
                    expected: approximately(number),
                    what: format!("zeta_{}", modes[t] + 1),
                    shares: Vec::new(),
                    others: Vec::new(),
                    modal: false,
                })
            });
        let why = finding
            .as_ref()
            .map(|f| format!(" {}: {}", f.code.tag(), f.clause()))
            .unwrap_or_default();
        o.say(format!("Damping ratio {}: `{}` is not zeta of mode {}{why}.{} zeta_r = c_r/(2 m_r omega_r), with c_r = u^T C u and m_r = u^T M u of the mode.", k + 1, item.text, modes[t] + 1, hide(format!(" It is {}", math(&expected)))));
        o.entry(
            place,
            Verdict::Incorrect,
            expected,
            &item.text,
            finding.map(|f| f.code).into_iter().collect(),
        );
    }
    for t in (0..modes.len()).filter(|&t| !used[t]) {
        o.entry(
            Place::Mode {
                given: None,
                system: Some(modes[t] + 1),
            },
            Verdict::Missing,
            shown(t, "", true),
            "",
            vec![Diagnosis::MissingMode],
        );
    }
    if used.iter().any(|u| !u) {
        o.say(format!(
            "Each mode has a damping ratio; some are missing {}.",
            Diagnosis::MissingMode.tag()
        ));
    }
    o
}

/// A number as an exact rational close to it (for a diagnosis against a numeric target).
fn approximately(x: f64) -> RatFunc {
    let scale = 1e9_f64;
    let n = (x * scale).round() as i64;
    RatFunc::constant(Q::new(n.into(), (scale as i64).into()))
}

/// The damped natural frequencies, in any order and unit.
pub(super) fn frequencies(c: &Checker, given: &Given) -> Outcome {
    let s = &c.reference;
    let proportional = c.analysis.damping.as_ref().and_then(|d| d.proportional) == Some(true);
    let numbers: Vec<f64> = c
        .analysis
        .damping
        .as_ref()
        .map(|d| {
            d.modes
                .iter()
                .filter(|m| !m.overdamped && m.damped > 0.0)
                .map(|m| m.damped * m.damped)
                .collect()
        })
        .unwrap_or_default();
    // exactly: omega_d^2 = lambda - c_r^2 / (4 m_r^2) per vibrating mode
    let exact: Vec<RatFunc> = s
        .modes
        .iter()
        .filter(|m| !m.rigid)
        .filter_map(|m| {
            let (u, l) = (m.shape.as_ref()?, m.exact()?);
            let (cr, mr) = (s.damping.inner(u, u), s.mass.inner(u, u));
            l.sub(&cr.mul(&cr).div(&mr.mul(&mr).scale(&Q::int(4)))?)
                .into()
        })
        .collect();
    let vibrating = s.modes.iter().filter(|m| !m.rigid).count();
    let use_exact = proportional && exact.len() == vibrating;
    let count = if use_exact {
        exact.len()
    } else {
        numbers.len()
    };
    let mut sorted = numbers.clone();
    sorted.sort_by(f64::total_cmp);
    let targets_d: Vec<Target> = (0..count)
        .map(|k| Target {
            exact: if use_exact {
                Some(exact[k].clone())
            } else {
                None
            },
            number: if use_exact {
                c.scale.value(&exact[k])
            } else {
                sorted.get(k).copied()
            },
        })
        .collect();
    if targets_d.is_empty() {
        let mut o = Outcome::of(1);
        o.unmarkable = true;
        o.say("The system has no damped frequencies to mark: it is undamped, over-damped, or its modes are not known in numbers.");
        return o;
    }
    let undamped: Vec<Target> = targets(s)
        .into_iter()
        .zip(&s.modes)
        .filter(|(_, m)| !m.rigid)
        .map(|(t, _)| t)
        .collect();
    let for_right = targets_d.clone();
    let spec = Spec {
        noun: "damped natural frequency",
        quantity: Quantity::Frequency,
        exact: targets_d.iter().map(|t| t.exact.clone()).collect(),
        rigid: vec![false; targets_d.len()],
        right: Box::new(move |l: &RatFunc| target_fit(c, l, &for_right)),
        carried: Vec::new(),
        slips: vec![(Diagnosis::UndampedFrequency, undamped)],
        targets: targets_d,
    };
    list(c, &spec, given)
}
