//! Mode shapes (a list per mode, or the columns of a modal matrix), verified against the
//! system — (K - lambda M) u = 0 for one of its eigenvalues, any vector of a repeated
//! one's eigenspace — at any scale and sign, matched to the system's modes as a global
//! assignment so that a wrong mode never takes a right one's place; a wrong one located
//! component by component, a mode left out a `missing` entry with its system mode.

use super::answers::{Given, Item};
use super::assign::{assign, Fit};
use super::checker::{cosine, Checker, Symbols};
use super::compare::{is_number, text};
use super::diagnoses::Diagnosis;
use super::display;
use super::message::{hide, math};
use super::outcome::Outcome;
use super::report::{Place, Verdict};
use super::solution::ModeRef;
use super::wrong_shape;
use mdof_algebra::RatFunc;
use mdof_input::marking::Part;

/// The student's modes, parsed (None for one that does not read), each matched to the
/// system's mode (None for one left over), for the modal masses.
pub(crate) struct Modes {
    pub(crate) vectors: Vec<Option<Vec<RatFunc>>>,
    /// Per vector, whether it is one of the system's modes (else its modal mass follows
    /// from a wrong mode: carried forward at most).
    pub(crate) right: Vec<bool>,
    /// Per vector, the system's mode it was matched to (0-based).
    pub(crate) system: Vec<Option<usize>>,
    /// Per vector, as the student typed it: `(1.2808, -1, 1.2808)`.
    pub(crate) typed: Vec<String>,
}

/// The modes of the answer, as vectors of entries (rows of mode_shapes, or columns of the
/// modal matrix).
fn vectors<'a>(
    c: &Checker,
    part: Part,
    given: &'a Given,
) -> Result<Vec<Vec<&'a Item>>, Box<Outcome>> {
    let n = c.reference.size();
    let Given::Rows(rows) = given else {
        return Err(Box::new(wrong_shape(
            c,
            given,
            "a list of modes, each a list of one number per coordinate",
        )));
    };
    if part == Part::ModalMatrix {
        if rows.len() != n || rows.iter().any(|r| r.len() != n) {
            let mut o = Outcome::of(n);
            o.unmarkable = true;
            o.entry(
                Place::Item("matrix".into()),
                Verdict::Incorrect,
                format!("{n} × {n}"),
                &format!("{} rows", rows.len()),
                vec![Diagnosis::Size],
            );
            o.say(format!(
                "The modal matrix is {n} × {n}: one row per coordinate, one column per mode {}.",
                Diagnosis::Size.tag()
            ));
            return Err(Box::new(o));
        }
        return Ok((0..n)
            .map(|j| rows.iter().map(|r| &r[j]).collect())
            .collect());
    }
    Ok(rows.iter().map(|r| r.iter().collect()).collect())
}

/// The student's vectors as the stages see them: as typed, and what one is called
/// (`Mode`, or `Column` of a modal matrix).
struct Answer<'a> {
    c: &'a Checker<'a>,
    noun: &'static str,
    modes: Vec<Vec<&'a Item>>,
}

/// What the verdicts leave: the system modes matched, the right modes in the student's
/// order (their index, the system's), and whether a rigid-body mode was carried forward.
struct Tally {
    used: Vec<bool>,
    order: Vec<(usize, usize)>,
    carried_rigid: bool,
}

impl Answer<'_> {
    /// The vectors read (None for one of the wrong size or that does not read, noted).
    fn read(&self, o: &mut Outcome) -> Vec<Option<Vec<RatFunc>>> {
        let (c, noun) = (self.c, self.noun);
        let n = c.reference.size();
        let mut parsed: Vec<Option<Vec<RatFunc>>> = Vec::new();
        for (k, items) in self.modes.iter().enumerate() {
            let given_text = tuple_text(items);
            if items.len() != n {
                o.entry(
                    Place::mode(k + 1, None),
                    Verdict::Incorrect,
                    format!("{n} components"),
                    &given_text,
                    vec![Diagnosis::Size],
                );
                o.say(format!(
                    "{noun} {} has {} components; a mode shape has one per coordinate ({}) {}.",
                    k + 1,
                    items.len(),
                    c.coordinates().join(", "),
                    Diagnosis::Size.tag()
                ));
                parsed.push(None);
                continue;
            }
            match items
                .iter()
                .map(|i| c.parse(i, Symbols::Values))
                .collect::<Result<Vec<_>, _>>()
            {
                Ok(u) => parsed.push(Some(u)),
                Err(e) => {
                    o.unreadable(
                        Place::mode(k + 1, None),
                        "a mode shape".into(),
                        &given_text,
                        format!("{noun} {} does not read as numbers: {}.", k + 1, e.text()),
                    );
                    parsed.push(None);
                }
            }
        }
        parsed
    }

    /// The verdict on each vector matched (a vector left over an extra mode, unless it
    /// has an entry already).
    fn verdicts(
        &self,
        o: &mut Outcome,
        parsed: &[Option<Vec<RatFunc>>],
        fits: &[Vec<Fit>],
        matched: &[Option<usize>],
    ) -> Tally {
        let n = self.c.reference.size();
        let mut tally = Tally {
            used: vec![false; n],
            order: Vec::new(),
            carried_rigid: false,
        };
        for (k, items) in self.modes.iter().enumerate() {
            let Some(u) = &parsed[k] else { continue };
            let given_text = tuple_text(items);
            let Some(t) = matched[k] else {
                self.extra(o, k, &given_text);
                continue;
            };
            tally.used[t] = true;
            match fits[k][t] {
                Fit::Right => {
                    o.right += 1;
                    tally.order.push((k, t));
                }
                Fit::Carried(_) => {
                    tally.carried_rigid |= self.carried(o, (k, items, &given_text), u, t);
                }
                _ => {
                    let m = &self.c.reference.modes[t];
                    let shown = shown(self.c, m, u, items);
                    wrong_mode(self.c, o, (k, self.noun, &given_text), u, m, t, shown);
                }
            }
        }
        tally
    }

    /// Vector k matched to no system mode: an extra mode, unless it has an entry already.
    fn extra(&self, o: &mut Outcome, k: usize, given_text: &str) {
        let n = self.c.reference.size();
        if !o
            .entries
            .iter()
            .any(|e| e.place == Place::mode(k + 1, None))
        {
            o.entry(
                Place::mode(k + 1, None),
                Verdict::Incorrect,
                format!("{n} modes"),
                given_text,
                vec![Diagnosis::ExtraMode],
            );
            o.say(format!(
                "{} {} {given_text}: the system has only {n} modes {}.",
                self.noun,
                k + 1,
                Diagnosis::ExtraMode.tag()
            ));
        }
    }

    /// Vector k a mode of the student's own matrices, matched to system mode t (carried
    /// forward): whether it is their rigid-body mode.
    fn carried(
        &self,
        o: &mut Outcome,
        (k, items, given_text): (usize, &[&Item], &str),
        u: &[RatFunc],
        t: usize,
    ) -> bool {
        let c = self.c;
        let shown = shown(c, &c.reference.modes[t], u, items);
        let rigid = c
            .own
            .as_ref()
            .is_some_and(|own| c.shape_fit(own, u).iter().any(|&r| own.modes[r].rigid));
        o.carried_entry(
            Place::mode(k + 1, Some(t + 1)),
            shown.clone(),
            given_text,
            &c.own_label,
        );
        o.say(format!(
            "{} {} {given_text} is a mode of your {} (carried forward){}.",
            self.noun,
            k + 1,
            c.own_label,
            hide(format!(
                "; with the correct matrices the nearest mode is {}",
                math(&shown)
            ))
        ));
        rigid
    }

    /// Every mode right but listed in another order: the modes out of place noted
    /// (accepted).
    fn order(&self, o: &mut Outcome, parsed: &[Option<Vec<RatFunc>>], order: &[(usize, usize)]) {
        let c = self.c;
        if o.right == c.reference.size() && order.iter().any(|(k, t)| k != t) {
            let listed: Vec<String> = order.iter().map(|(_, t)| (t + 1).to_string()).collect();
            for &(k, t) in order.iter().filter(|(k, t)| k != t) {
                o.entry(
                    Place::mode(k + 1, Some(t + 1)),
                    Verdict::Correct,
                    shown(
                        c,
                        &c.reference.modes[t],
                        parsed[k].as_deref().unwrap_or_default(),
                        &self.modes[k],
                    ),
                    &tuple_text(&self.modes[k]),
                    vec![Diagnosis::Order],
                );
            }
            o.say(format!("Every mode is right, listed in another order than the natural frequencies rise {}, which is accepted: yours are the system's modes {} in turn.", Diagnosis::Order.tag(), listed.join(", ")));
        }
    }
}

/// How each vector read fits each system mode (carried forward where it is a mode of the
/// student's own matrices and none of the system's): the matrix to assign.
fn mode_fits(c: &Checker, parsed: &[Option<Vec<RatFunc>>]) -> Vec<Vec<Fit>> {
    let reference = &c.reference;
    let n = reference.size();
    let own_fits: Vec<bool> = parsed
        .iter()
        .map(|u| {
            u.as_ref().is_some_and(|u| {
                c.own
                    .as_ref()
                    .is_some_and(|own| !c.shape_fit(own, u).is_empty())
            })
        })
        .collect();
    parsed
        .iter()
        .zip(&own_fits)
        .map(|(u, own)| {
            let Some(u) = u else { return vec![Fit::No; n] };
            let right = c.shape_fit(reference, u);
            (0..n)
                .map(|t| {
                    let d = c.shape_distance(&reference.modes[t], u);
                    if right.contains(&t) {
                        Fit::Right
                    } else if *own && right.is_empty() {
                        Fit::Carried(d)
                    } else {
                        Fit::Wrong(d)
                    }
                })
                .collect()
        })
        .collect()
}

/// A mode as the student typed it: `(1.2808, -1, 1.2808)`.
fn typed(entries: &[&Item]) -> String {
    let parts: Vec<&str> = entries.iter().map(|i| i.text.trim()).collect();
    format!("({})", parts.join(", "))
}

/// Check the mode shapes: read, fitted to the system's modes, assigned (a repeated mode
/// given twice taken back), each given its verdict; the modes left out missing. The
/// student's modes for the modal masses.
pub(super) fn shapes(c: &Checker, part: Part, given: &Given) -> (Outcome, Option<Modes>) {
    let modes = match vectors(c, part, given) {
        Ok(m) => m,
        Err(o) => return (*o, None),
    };
    let mut o = Outcome::of(c.reference.size());
    let noun = if part == Part::ModalMatrix {
        "Column"
    } else {
        "Mode"
    };
    let answer = Answer { c, noun, modes };
    let parsed = answer.read(&mut o);
    let fits = mode_fits(c, &parsed);
    let mut matched = assign(&fits);
    repeated(c, &parsed, &fits, &mut matched, &mut o, noun, &answer.modes);
    let tally = answer.verdicts(&mut o, &parsed, &fits, &matched);
    answer.order(&mut o, &parsed, &tally.order);
    let all: Vec<&str> = answer
        .modes
        .iter()
        .flatten()
        .map(|i| i.text.as_str())
        .collect();
    let digits = display::digits(&all.join(" "));
    missing(c, &mut o, &tally.used, (tally.carried_rigid, digits));
    let right = (0..parsed.len())
        .map(|k| matched[k].is_some_and(|t| fits[k][t] == Fit::Right))
        .collect();
    (
        o,
        Some(Modes {
            vectors: parsed,
            right,
            system: matched,
            typed: answer.modes.iter().map(|m| typed(m)).collect(),
        }),
    )
}

/// `(1, 0, -1)` as typed.
fn tuple_text(items: &[&Item]) -> String {
    format!(
        "({})",
        items
            .iter()
            .map(|i| i.text.as_str())
            .collect::<Vec<_>>()
            .join(", ")
    )
}

/// Two vectors matched to the modes of one repeated eigenvalue must be independent: a
/// second one parallel to the first is the same mode again.
fn repeated(
    c: &Checker,
    parsed: &[Option<Vec<RatFunc>>],
    fits: &[Vec<Fit>],
    matched: &mut [Option<usize>],
    o: &mut Outcome,
    noun: &str,
    modes: &[Vec<&Item>],
) {
    let at =
        |u: &[RatFunc]| -> Option<Vec<f64>> { u.iter().map(|x| c.scale.at_point(x)).collect() };
    for k in 0..matched.len() {
        let Some(t) = matched[k] else { continue };
        if fits[k][t] != Fit::Right {
            continue;
        }
        for j in 0..k {
            let Some(s) = matched[j] else { continue };
            if fits[j][s] != Fit::Right || !fits[k].get(s).is_some_and(|f| *f == Fit::Right) {
                continue;
            }
            let (Some(a), Some(b)) = (
                parsed[k].as_deref().and_then(at),
                parsed[j].as_deref().and_then(at),
            ) else {
                continue;
            };
            if (1.0 - cosine(&a, &b).abs()) < 1e-9 {
                matched[k] = None;
                let given_text = tuple_text(&modes[k]);
                o.entry(
                    Place::mode(k + 1, None),
                    Verdict::Incorrect,
                    "another mode of the repeated frequency".into(),
                    &given_text,
                    vec![Diagnosis::RepeatedMode],
                );
                o.say(format!("{noun} {} {given_text} is the same mode as your {} {} {}: the frequency is repeated, and its second mode is another vector of the same eigenspace, independent of the first.", k + 1, noun.to_lowercase(), j + 1, Diagnosis::RepeatedMode.tag()));
                break;
            }
        }
    }
}

/// A system mode as the student compares it with theirs: scaled like theirs where its
/// components are plain fractions; else in numbers max-normalised at their digits where
/// they wrote numbers; else exactly, scaled like theirs, where short.
fn shown(c: &Checker, m: &ModeRef, u: &[RatFunc], items: &[&Item]) -> String {
    let digits = items
        .iter()
        .map(|i| display::digits(&i.text))
        .max()
        .unwrap_or(4);
    let like: Vec<f64> = u
        .iter()
        .map(|x| c.scale.at_point(x).unwrap_or(0.0))
        .collect();
    let numeric = !u.is_empty() && u.iter().all(is_number);
    // plain rational components scaled like the student's read best: (1, -4, 1)
    if let Some(s) = scaled_like(c, m, u) {
        let rational = s.iter().all(|x| x.as_constant().is_some());
        let t = format!("({})", s.iter().map(text).collect::<Vec<_>>().join(", "));
        if rational && t.len() <= display::SHORT {
            return t;
        }
    }
    if let (true, Some(e)) = (numeric || c.valued(), &m.shape_number) {
        return display::tuple(e, &like, digits);
    }
    if let Some(s) = scaled_like(c, m, u) {
        let t = format!("({})", s.iter().map(text).collect::<Vec<_>>().join(", "));
        if t.len() <= display::SHORT {
            return t;
        }
    }
    match &m.shape_number {
        Some(e) => display::tuple(e, &like, digits),
        None => m.shape.as_ref().map_or_else(
            || "a mode of the system".into(),
            |s| {
                display::bounded(format!(
                    "({})",
                    s.iter().map(text).collect::<Vec<_>>().join(", ")
                ))
            },
        ),
    }
}

/// The exact shape scaled like the student's: one of their components kept, the one that
/// leaves the fewest components different (the largest on a tie).
fn scaled_like(c: &Checker, m: &ModeRef, u: &[RatFunc]) -> Option<Vec<RatFunc>> {
    let e = m.shape.as_ref()?;
    let g: Vec<f64> = u
        .iter()
        .map(|x| c.scale.at_point(x).unwrap_or(0.0))
        .collect();
    let mut anchors: Vec<usize> = (0..g.len())
        .filter(|&k| g[k] != 0.0 && !e[k].is_zero())
        .collect();
    anchors.sort_by(|&a, &b| g[b].abs().total_cmp(&g[a].abs()));
    let mut best: Option<(usize, Vec<RatFunc>)> = None;
    for k in anchors {
        let Some(f) = u[k].div(&e[k]) else { continue };
        let scaled: Vec<RatFunc> = e.iter().map(|x| x.mul(&f)).collect();
        let differ = scaled
            .iter()
            .zip(u)
            .filter(|(a, b)| c.scale.expand(a) != c.scale.expand(b))
            .count();
        if best.as_ref().is_none_or(|(d, _)| differ < *d) {
            best = Some((differ, scaled));
        }
    }
    best.map(|(_, s)| s)
}

/// A wrong mode against the system mode it was matched to, component by component.
fn wrong_mode(
    c: &Checker,
    o: &mut Outcome,
    (k, noun, given_text): (usize, &str, &str),
    u: &[RatFunc],
    m: &ModeRef,
    t: usize,
    shown: String,
) {
    let names = c.coordinates();
    let (differs, sign) = differing(c, m, u);
    let which: Vec<String> = differs
        .iter()
        .map(|(i, _, _)| format!("{} ({})", i + 1, names[*i]))
        .collect();
    let yours: Vec<String> = differs.iter().map(|(_, g, _)| format!("`{g}`")).collect();
    let theirs: Vec<String> = differs.iter().map(|(_, _, e)| math(e)).collect();
    let codes = if sign {
        vec![Diagnosis::Sign]
    } else {
        Vec::new()
    };
    let located = match which.len() {
        0 => String::new(),
        1 => format!(
            " Against the system's mode {}, component {} differs{}.",
            t + 1,
            which[0],
            hide(format!(": yours is {}, its {}", yours[0], theirs[0]))
        ),
        _ => format!(
            " Against the system's mode {}, components {} differ{}.",
            t + 1,
            super::diagnoses::and_list(&which),
            hide(format!(
                ": yours are {}, its {}",
                yours.join(", "),
                theirs.join(", ")
            ))
        ),
    };
    o.say(format!(
        "{noun} {} {given_text} is not a mode shape: (K - omega^2 M) u is not zero for any natural frequency{}.{}{located}",
        k + 1,
        codes.first().map(|d| format!(" {}", d.tag())).unwrap_or_default(),
        hide(format!(" The nearest mode of the system is {}.", math(&shown)))
    ));
    o.entry(
        Place::mode(k + 1, Some(t + 1)),
        Verdict::Incorrect,
        shown,
        given_text,
        codes,
    );
}

/// The components that differ from the mode at the student's scale (exactly, or in
/// numbers max-normalised), and whether the only difference is one component's sign.
fn differing(c: &Checker, m: &ModeRef, u: &[RatFunc]) -> (Vec<(usize, String, String)>, bool) {
    let numeric = u.iter().all(is_number);
    if !numeric || m.shape_number.is_none() {
        if let Some(e) = scaled_like(c, m, u) {
            let d: Vec<(usize, String, String)> = (0..u.len())
                .filter(|&i| c.scale.expand(&e[i]) != c.scale.expand(&u[i]))
                .map(|i| (i, text(&u[i]), text(&e[i])))
                .collect();
            let sign =
                d.len() == 1 && c.scale.expand(&e[d[0].0]).neg() == c.scale.expand(&u[d[0].0]);
            return (d, sign);
        }
    }
    let (Some(e), Some(g)) = (
        m.shape_number.as_ref().or(m.shape_point.as_ref()),
        u.iter()
            .map(|x| c.scale.value(x).or_else(|| c.scale.at_point(x)))
            .collect::<Option<Vec<f64>>>(),
    ) else {
        return (Vec::new(), false);
    };
    // the best scale keeping one of the student's components
    let size = g.iter().fold(0.0f64, |a, x| a.max(x.abs()));
    let mut best: Option<(usize, f64)> = None;
    for k in (0..g.len()).filter(|&k| g[k] != 0.0 && e[k] != 0.0) {
        let f = g[k] / e[k];
        let differ = (0..g.len())
            .filter(|&i| !c.scale.close(g[i], f * e[i], size))
            .count();
        if best.is_none_or(|(d, _)| differ < d) {
            best = Some((differ, f));
        }
    }
    let Some((_, f)) = best else {
        return (Vec::new(), false);
    };
    let digits = 4;
    let d: Vec<(usize, String, String)> = (0..g.len())
        .filter(|&i| !c.scale.close(g[i], f * e[i], size))
        .map(|i| {
            (
                i,
                display::number_at(g[i], digits),
                display::number_at(f * e[i], digits),
            )
        })
        .collect();
    let sign = d.len() == 1 && c.scale.close(-g[d[0].0], f * e[d[0].0], size);
    (d, sign)
}

/// The system modes no vector was matched to: `missing` entries; the rigid-body mode named.
/// (With every parameter valued, a mode whose exact form is not plain is shown in numbers
/// at the student's digits.)
fn missing(c: &Checker, o: &mut Outcome, used: &[bool], (carried_rigid, digits): (bool, usize)) {
    let modes = &c.reference.modes;
    let shown = |t: usize| {
        let m = &modes[t];
        let exact = m
            .shape
            .as_ref()
            .map(|s| format!("({})", s.iter().map(text).collect::<Vec<_>>().join(", ")));
        let shape = exact
            .clone()
            .filter(|e| !c.valued() || display::plain(e))
            .or_else(|| {
                m.shape_number
                    .as_ref()
                    .map(|e| display::tuple(e, e, digits))
            })
            .or(exact)
            .unwrap_or_else(|| format!("mode {}", t + 1));
        display::bounded(shape)
    };
    let mut used = used.to_vec();
    o.unreadable_take(&mut used, shown);
    let mut left = 0;
    for (t, m) in modes.iter().enumerate() {
        if used[t] {
            continue;
        }
        let shape = shown(t);
        let place = Place::Mode {
            given: None,
            system: Some(t + 1),
        };
        if m.rigid && !carried_rigid {
            o.entry(
                place,
                Verdict::Missing,
                shape.clone(),
                "",
                vec![Diagnosis::MissingRigidBodyMode],
            );
            o.say(format!("The rigid-body mode{} is missing {}: every coordinate moves alike, no spring is strained, and omega = 0.", hide(format!(" {}", math(&shape))), Diagnosis::MissingRigidBodyMode.tag()));
        } else {
            left += 1;
            o.entry(
                place,
                Verdict::Missing,
                shape,
                "",
                vec![Diagnosis::MissingMode],
            );
        }
    }
    if left > 0 {
        o.say(format!(
            "The system has {} modes; {left} {} missing {}.",
            c.reference.size(),
            if left == 1 { "is" } else { "are" },
            Diagnosis::MissingMode.tag()
        ));
    }
}
