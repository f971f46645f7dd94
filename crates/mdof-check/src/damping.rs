//! Damped free vibration: the modal damping ratios zeta_r = c_r / (2 m_r omega_r), one per
//! mode (exactly where the modes are exact, in numbers at the values), as ratios or
//! percentages; and the damped natural frequencies omega_d = omega sqrt(1 - zeta^2), an
//! undamped frequency given for a damped one named (`undamped_frequency`).

use super::answers::{Given, Item};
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

/// A damping ratio as read: zeta in SI, its unit's factor and the unit as typed.
struct RatioValue {
    zeta: RatFunc,
    factor: RatFunc,
    unit_text: String,
}

/// The damping ratios to mark: per damped mode (its system index in `modes`) zeta^2
/// exactly and in numbers (`squares`), and zeta in numbers (`plain`).
struct RatioTargets<'a> {
    c: &'a Checker<'a>,
    modes: Vec<usize>,
    squares: Vec<Target>,
    plain: Vec<Target>,
}

impl<'a> RatioTargets<'a> {
    /// The targets of the modes with a damping ratio known.
    fn new(c: &'a Checker<'a>) -> Self {
        let all = ratio_targets(c);
        let modes: Vec<usize> = (0..all.len()).filter(|&r| all[r].is_some()).collect();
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
        RatioTargets {
            c,
            modes,
            squares,
            plain,
        }
    }

    /// The student's values read (None for one that does not read, noted unreadable).
    fn read(&self, items: &[&Item], o: &mut Outcome) -> Vec<Option<RatioValue>> {
        let mut values: Vec<Option<RatioValue>> = Vec::new();
        for (k, item) in items.iter().enumerate() {
            let s = quantity::split(&item.text, Kind::Ratio);
            match self.c.parse_text(item, s.body, s.offset, Symbols::Values) {
                Ok(raw) => values.push(Some(RatioValue {
                    zeta: raw.mul(&s.unit.factor),
                    factor: s.unit.factor.clone(),
                    unit_text: s.unit.text.clone(),
                })),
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
        values
    }

    /// How each value fits each mode's ratio: the matrix to assign.
    fn fits(&self, values: &[Option<RatioValue>]) -> Vec<Vec<Fit>> {
        let c = self.c;
        let count = self.modes.len();
        values
            .iter()
            .map(|v| {
                let Some(RatioValue { zeta: z, .. }) = v else {
                    return vec![Fit::No; count];
                };
                let nonneg = c.scale.at_point(z).is_none_or(|x| x >= 0.0);
                let right = if nonneg {
                    target_fit(c, &z.mul(z), &self.squares)
                } else {
                    Vec::new()
                };
                (0..count)
                    .map(|t| {
                        if right.contains(&t) {
                            Fit::Right
                        } else {
                            let (g, e) = (c.scale.at_point(z), self.plain[t].number);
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
            .collect()
    }

    /// The ratio of target t as the student compares it with theirs (`text`).
    fn shown(&self, t: usize, text: &str, numeric: bool) -> String {
        match (&self.squares[t].exact, self.plain[t].number) {
            (_, Some(x)) if numeric || self.squares[t].exact.is_none() => {
                display::number_at(x, display::digits(text))
            }
            (Some(e), _) => format!(
                "sqrt({})",
                display::value(&self.c.scale, e, text, false, "zeta")
            ),
            (None, Some(x)) => display::number_at(x, 4),
            _ => format!("zeta_{}", self.modes[t] + 1),
        }
    }

    /// The verdict on value k (its fits and the target it was matched to): the target it
    /// stands for, if any.
    fn verdict(
        &self,
        o: &mut Outcome,
        (k, item): (usize, &Item),
        value: &RatioValue,
        fits: &[Fit],
        matched: Option<usize>,
    ) -> Option<usize> {
        let Some(t) = matched else {
            o.entry(
                Place::mode(k + 1, None),
                Verdict::Incorrect,
                format!("{} values", self.modes.len()),
                &item.text,
                vec![Diagnosis::ExtraMode],
            );
            o.say(format!(
                "Value {}: the system has {} damped modes {}.",
                k + 1,
                self.modes.len(),
                Diagnosis::ExtraMode.tag()
            ));
            return None;
        };
        let place = Place::mode(k + 1, Some(self.modes[t] + 1));
        let numeric = super::compare::is_number(&value.zeta);
        let expected = self.shown(t, &item.text, numeric);
        if fits[t] == Fit::Right {
            o.right += 1;
            if k != t {
                o.entry(
                    place,
                    Verdict::Correct,
                    expected,
                    &item.text,
                    vec![Diagnosis::Order],
                );
                o.say(format!("Value {} is the damping ratio of mode {} {}: list them in the order of the natural frequencies — accepted.", k + 1, self.modes[t] + 1, Diagnosis::Order.tag()));
            }
        } else {
            self.wrong(o, (k, item), value, t, place, expected);
        }
        Some(t)
    }

    /// A wrong value against the ratio of target t, with a diagnosis where one is found.
    fn wrong(
        &self,
        o: &mut Outcome,
        (k, item): (usize, &Item),
        value: &RatioValue,
        t: usize,
        place: Place,
        expected: String,
    ) {
        let c = self.c;
        let RatioValue {
            zeta: z,
            factor,
            unit_text,
        } = value;
        let raw = z.div(factor).unwrap_or_else(|| z.clone());
        let reading = Reading {
            scale: &c.scale,
            text: &item.text,
            raw,
            unit: factor.clone(),
            unit_text,
            quantity: Quantity::Plain,
            targets: &self.plain,
            slips: &[],
            size: 1.0,
        };
        let finding = read_again(&reading)
            .filter(|f| f.target == Some(t))
            .or_else(|| {
                let number = self.plain[t].number?;
                diagnose(&Case {
                    scale: &c.scale,
                    given: z.clone(),
                    expected: approximately(number),
                    what: format!("zeta_{}", self.modes[t] + 1),
                    shares: Vec::new(),
                    others: Vec::new(),
                    scales: Vec::new(),
                })
            });
        let why = finding
            .as_ref()
            .map(|f| format!(" {}: {}", f.code.tag(), f.clause()))
            .unwrap_or_default();
        o.say(format!("Damping ratio {}: `{}` is not zeta of mode {}{why}.{} zeta_r = c_r/(2 m_r omega_r), with c_r = u^T C u and m_r = u^T M u of the mode.", k + 1, item.text, self.modes[t] + 1, hide(format!(" It is {}", math(&expected)))));
        o.entry(
            place,
            Verdict::Incorrect,
            expected,
            &item.text,
            finding.map(|f| f.code).into_iter().collect(),
        );
    }

    /// The modes no value was matched to: `missing` entries.
    fn missing(&self, o: &mut Outcome, used: &[bool]) {
        for t in (0..self.modes.len()).filter(|&t| !used[t]) {
            o.entry(
                Place::Mode {
                    given: None,
                    system: Some(self.modes[t] + 1),
                },
                Verdict::Missing,
                self.shown(t, "", true),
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
    }
}

/// The modal damping ratios, one per mode: read, fitted to the modes', assigned, each
/// given its verdict; the modes left out missing.
pub(super) fn ratios(c: &Checker, given: &Given) -> Outcome {
    let items = match items_of(c, given) {
        Ok(i) => i,
        Err(o) => return *o,
    };
    let targets = RatioTargets::new(c);
    let mut o = Outcome::of(targets.modes.len());
    if targets.modes.is_empty() {
        o.unmarkable = true;
        o.say(
            "The system has no damping ratio to mark: it is undamped, or its modes are not known.",
        );
        return o;
    }
    let values = targets.read(&items, &mut o);
    let fits = targets.fits(&values);
    let matched = assign(&fits);
    let mut used = vec![false; targets.modes.len()];
    for (k, item) in items.iter().enumerate() {
        let Some(value) = &values[k] else { continue };
        if let Some(t) = targets.verdict(&mut o, (k, item), value, &fits[k], matched[k]) {
            used[t] = true;
        }
    }
    targets.missing(&mut o, &used);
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
