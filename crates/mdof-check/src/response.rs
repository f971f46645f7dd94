//! The forced and free responses: the steady-state amplitude of each output under the
//! harmonic loads (`{ x1 = "-0.625 mm" }`: real, magnitude or complex `re + j*im`, with a
//! unit; in omega when the loads are swept), the receptances `{ H11 = "..." }` in omega
//! (compared exactly, `j` the imaginary unit), and the free response `{ x1 = "..." }` in t
//! (exactly, or in numbers at the sampled times). Each entry names its output.

use super::answers::{Given, Item};
use super::checker::{Checker, Symbols};
use super::compare::text;
use super::diagnoses::{read_again, Diagnosis, Quantity, Reading, Target};
use super::display;
use super::message::{hide, math};
use super::outcome::Outcome;
use super::quantity::{self, Kind};
use super::report::{Place, Verdict};
use super::wrong_shape;
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::complex::Complex;
use mdof_algebra::{RatFunc, Var};
use std::collections::HashMap;

fn j() -> Var {
    Var::symbol("j")
}

/// An expected output: its names in an answer file, exactly (complex), and in numbers.
struct Output {
    /// The keys it may be given under (`x1`; `H21`, `H_x2_x1`).
    keys: Vec<String>,
    /// Exactly, `j` the imaginary unit.
    exact: Option<Complex>,
    /// In numbers (re, im), at the single frequency.
    number: Option<(f64, f64)>,
}

/// The entries of a table answer, each matched to an output by its key; a key that names
/// none is an invalid entry.
fn by_output<'g>(
    c: &Checker,
    o: &mut Outcome,
    given: &'g Given,
    outputs: &[Output],
    what: &str,
) -> Option<Vec<Option<&'g Item>>> {
    let Given::Table(entries) = given else {
        return None;
    };
    let mut out = vec![None; outputs.len()];
    for (name, span, g) in entries {
        let Some(k) = outputs
            .iter()
            .position(|x| x.keys.iter().any(|k| k == name))
        else {
            let (line, col) = c.file.line_col(span.start);
            let known: Vec<&str> = outputs.iter().map(|x| x.keys[0].as_str()).collect();
            o.invalid = true;
            o.say(super::message::syntax(format!(
                "line {line}, column {col}: `{name}` is not {what} of the problem (they are {}).",
                known.join(", ")
            )));
            continue;
        };
        match g {
            Given::One(item) => out[k] = Some(item),
            _ => {
                let (line, col) = c.file.line_col(span.start);
                o.unreadable(
                    Place::Output(name.clone()),
                    "one value".into(),
                    "",
                    format!("line {line}, column {col}: `{name}` must be one value."),
                );
            }
        }
    }
    Some(out)
}

/// The steady-state amplitudes under the harmonic loads.
pub(super) fn amplitudes(c: &Checker, given: &Given) -> Outcome {
    let Some(r) = &c.analysis.response else {
        return nothing(
            c,
            "The problem has no harmonic load: there are no amplitudes to mark.",
        );
    };
    let names = c.coordinates();
    let forcing = r.request.forcing.clone().or_else(|| {
        r.omegas_exact
            .as_ref()
            .filter(|w| w.len() == 1)
            .map(|w| w[0].clone())
    });
    let outputs: Vec<Output> = r
        .amplitudes
        .iter()
        .map(|a| {
            let closed = a.exact.as_ref().map(|x| x.ratfunc());
            let exact = closed.and_then(|f| {
                let f = match &forcing {
                    Some(w) => try_substitute(
                        &f,
                        &[(Var::symbol("omega"), w.clone())].into_iter().collect(),
                    )?,
                    None => f,
                };
                Complex::from_ratfunc(&f, j())
            });
            let number = a
                .values
                .as_ref()
                .filter(|v| v.len() == 1)
                .and_then(|v| v[0])
                .map(|z| (z.re, z.im));
            Output {
                keys: vec![names[a.output].clone()],
                exact,
                number,
            }
        })
        .collect();
    if outputs.is_empty() {
        return nothing(
            c,
            "The problem has no harmonic load: there are no amplitudes to mark.",
        );
    }
    let symbols = if forcing.is_some() {
        Symbols::Values
    } else {
        Symbols::Complex
    };
    check_outputs(c, given, &outputs, Kind::Displacement, symbols, "an output")
}

/// The receptances H_kl(omega), compared exactly.
pub(super) fn receptances(c: &Checker, given: &Given) -> Outcome {
    let Some(r) = &c.analysis.response else {
        return nothing(
            c,
            "The problem asks for no response: there are no receptances to mark.",
        );
    };
    let names = c.coordinates();
    let outputs: Vec<Output> = r
        .frf
        .iter()
        .map(|h| {
            let input = &r.request.inputs[h.input];
            let column = match input.kind {
                mdof_input::response::InputKind::Force(i) => i + 1,
                _ => h.input + 1,
            };
            Output {
                keys: vec![
                    format!("H{}{}", h.output + 1, column),
                    format!("H_{}_{}", names[h.output], input.name),
                ],
                exact: h
                    .h
                    .symbolic
                    .as_ref()
                    .and_then(|x| Complex::from_ratfunc(&x.ratfunc(), j())),
                number: None,
            }
        })
        .collect();
    check_outputs(
        c,
        given,
        &outputs,
        Kind::Plain,
        Symbols::Complex,
        "a receptance",
    )
}

/// A table of outputs against their expected values.
fn check_outputs(
    c: &Checker,
    given: &Given,
    outputs: &[Output],
    kind: Kind,
    symbols: Symbols,
    what: &str,
) -> Outcome {
    let mut o = Outcome::of(outputs.len());
    let Some(items) = by_output(c, &mut o, given, outputs, what) else {
        return wrong_shape(
            c,
            given,
            &format!(
                "a table by output, e.g. {{ {} = \"...\" }}",
                outputs[0].keys[0]
            ),
        );
    };
    for (out, item) in outputs.iter().zip(&items) {
        let place = Place::Output(out.keys[0].clone());
        let Some(item) = item else {
            o.entry(
                place,
                Verdict::Missing,
                shown(c, out, "", false),
                "",
                // an output left out is missing, not a mode of the system
                Vec::new(),
            );
            continue;
        };
        let s = quantity::split(&item.text, kind);
        let z = match c
            .parse_text(item, s.body, s.offset, symbols)
            .map(|raw| (raw.clone(), raw.mul(&s.unit.factor)))
        {
            Ok(z) => z,
            Err(e) => {
                o.unreadable(
                    place,
                    shown(c, out, &item.text, false),
                    &item.text,
                    format!(
                        "{} does not read as an expression: {}.",
                        out.keys[0],
                        e.text()
                    ),
                );
                continue;
            }
        };
        let (raw, si) = z;
        let Some(g) = Complex::from_ratfunc(&si, j()) else {
            o.unreadable(
                place,
                shown(c, out, &item.text, false),
                &item.text,
                format!("{}: `j` may stand only outside functions.", out.keys[0]),
            );
            continue;
        };
        if same(c, &g, out) {
            o.right += 1;
            continue;
        }
        let expected = shown(c, out, &item.text, g.is_number());
        let targets: Vec<Target> = magnitude_targets(c, out);
        let reading = Reading {
            scale: &c.scale,
            text: &item.text,
            raw,
            unit: s.unit.factor.clone(),
            unit_text: &s.unit.text,
            quantity: Quantity::Plain,
            targets: &targets,
            slips: &[],
            size: targets.iter().filter_map(|t| t.number).fold(0.0, f64::max),
        };
        let finding = if g.is_real() {
            read_again(&reading)
        } else {
            None
        };
        let sign = finding.is_none() && same(c, &g.neg(), out) && !g.is_real();
        let codes: Vec<Diagnosis> = finding
            .as_ref()
            .map(|f| f.code)
            .into_iter()
            .chain(sign.then_some(Diagnosis::Sign))
            .collect();
        let why = finding
            .map(|f| format!(" {}: {}", f.code.tag(), f.clause()))
            .or(sign.then(|| {
                format!(
                    " {}: it is the negative of the value",
                    Diagnosis::Sign.tag()
                )
            }))
            .unwrap_or_default();
        o.say(format!(
            "{}: `{}` is not right{why}.{}",
            out.keys[0],
            item.text,
            hide(format!(" It is {}.", math(&expected)))
        ));
        o.entry(place, Verdict::Incorrect, expected, &item.text, codes);
    }
    o
}

/// Whether a student's value is the output: complex exactly or in numbers; a real value
/// equal to a real output or, if not negative, to its magnitude.
fn same(c: &Checker, g: &Complex, out: &Output) -> bool {
    let sc = &c.scale;
    let expand = |x: &Complex| Complex::new(sc.expand(&x.re), sc.expand(&x.im));
    if let Some(e) = &out.exact {
        let (ge, ee) = (expand(g), expand(e));
        if ge == ee {
            return true;
        }
        if g.is_real()
            && sc.at_point(&g.re).is_some_and(|x| x >= 0.0)
            && sc.expand(&g.re.mul(&g.re)) == sc.expand(&ee.norm_sqr())
        {
            return true;
        }
    }
    let number = out.number.or_else(|| {
        out.exact
            .as_ref()
            .and_then(|e| Some((sc.value(&e.re)?, sc.value(&e.im)?)))
    });
    let (Some((er, ei)), true) = (number, g.is_number()) else {
        return false;
    };
    let (Some(gr), Some(gi)) = (sc.value(&g.re), sc.value(&g.im)) else {
        return false;
    };
    let size = er.hypot(ei);
    let close = |a: f64, b: f64| (a - b).abs() <= sc.tolerance * size.max(f64::MIN_POSITIVE);
    (close(gr, er) && close(gi, ei)) || (gi == 0.0 && gr >= 0.0 && close(gr, size))
}

/// What a real value may be read against: the output if real, and its magnitude.
fn magnitude_targets(c: &Checker, out: &Output) -> Vec<Target> {
    let number = out.number.or_else(|| {
        out.exact
            .as_ref()
            .and_then(|e| Some((c.scale.value(&e.re)?, c.scale.value(&e.im)?)))
    });
    let mut t = Vec::new();
    if let Some((re, im)) = number {
        t.push(Target {
            exact: None,
            number: Some(re.hypot(im)),
        });
        if im == 0.0 {
            t.push(Target {
                exact: None,
                number: Some(re),
            });
        }
    }
    t
}

/// An output as shown: in numbers at the student's digits where they wrote numbers (in
/// their unit), else exactly where short, else named (never over 240 characters).
fn shown(c: &Checker, out: &Output, given: &str, numeric: bool) -> String {
    let s = quantity::split(given, Kind::Displacement);
    let per = c.scale.value(&s.unit.factor).unwrap_or(1.0);
    let number = out.number.or_else(|| {
        out.exact
            .as_ref()
            .and_then(|e| Some((c.scale.value(&e.re)?, c.scale.value(&e.im)?)))
    });
    let exact = out.exact.as_ref().map(complex_text);
    match (exact, number) {
        (Some(t), _) if (!numeric || number.is_none()) && t.len() <= display::SHORT => t,
        (_, Some((re, im))) => {
            let d = display::digits(given);
            let unit = if s.unit.text.is_empty() {
                String::new()
            } else {
                format!(" {}", s.unit.text)
            };
            if im == 0.0 {
                format!("{}{unit}", display::number_at(re / per, d))
            } else {
                format!(
                    "{} {} j*{}{unit}",
                    display::number_at(re / per, d),
                    if im < 0.0 { "-" } else { "+" },
                    display::number_at(im.abs() / per, d)
                )
            }
        }
        (Some(t), None) if t.chars().count() <= display::LONGEST => t,
        // too long to read: named, never cut
        (Some(t), None) => format!(
            "{} of the worked solution ({} characters written out)",
            out.keys[0],
            t.chars().count()
        ),
        _ => out.keys[0].clone(),
    }
}

fn complex_text(z: &Complex) -> String {
    text(&z.to_ratfunc(j()))
}

fn nothing(_c: &Checker, why: &str) -> Outcome {
    let mut o = Outcome::of(1);
    o.unmarkable = true;
    o.say(why);
    o
}

/// The free response x(t) from the initial conditions.
pub(super) fn free(c: &Checker, given: &Given) -> Outcome {
    let Some(f) = &c.analysis.free else {
        return nothing(
            c,
            "The problem has no initial conditions: there is no free response to mark.",
        );
    };
    let names = c.coordinates();
    let mut o = Outcome::of(names.len());
    let Given::Table(entries) = given else {
        return wrong_shape(
            c,
            given,
            &format!("a table by coordinate, e.g. {{ {} = \"...\" }}", names[0]),
        );
    };
    let t = Var::symbol("t");
    for (i, name) in names.iter().enumerate() {
        let place = Place::Output(name.clone());
        let exact = f.exact.as_ref().map(|x| x[i].clone());
        let shown = exact
            .as_ref()
            .map(|e| display::bounded(text(e)))
            .unwrap_or_else(|| format!("{name}(t)"));
        let Some((_, _, g)) = entries.iter().find(|(n, _, _)| n == name) else {
            o.entry(place, Verdict::Missing, shown, "", Vec::new());
            continue;
        };
        let Given::One(item) = g else {
            o.unreadable(
                place,
                shown,
                "",
                format!("`{name}` must be one expression in t."),
            );
            continue;
        };
        let s = quantity::split(&item.text, Kind::Displacement);
        let x = match c.parse_text(item, s.body, s.offset, Symbols::Time) {
            Ok(raw) => c.scale.expand(&raw.mul(&s.unit.factor)),
            Err(e) => {
                o.unreadable(
                    place,
                    shown,
                    &item.text,
                    format!("{name}(t) does not read as an expression: {}.", e.text()),
                );
                continue;
            }
        };
        let right =
            exact.as_ref().is_some_and(|e| c.scale.expand(e) == x) || sampled(c, &x, t, f, i);
        if right {
            o.right += 1;
        } else {
            o.say(format!("{name}(t): `{}` is not the motion that follows from the initial conditions.{} Each mode contributes its shape times a_r cos(omega_r t) + b_r sin(omega_r t), with a_r and b_r from x(0) and x'(0).", item.text, hide(format!(" It is {}.", math(&shown)))));
            o.entry(place, Verdict::Incorrect, shown, &item.text, Vec::new());
        }
    }
    for (name, span, _) in entries {
        if !names.contains(name) {
            let (line, col) = c.file.line_col(span.start);
            o.invalid = true;
            o.say(super::message::syntax(format!("line {line}, column {col}: `{name}` is not a coordinate of the problem (they are {}).", names.join(", "))));
        }
    }
    o
}

/// Whether x(t) agrees with the sampled free response within the tolerance of its largest
/// value.
fn sampled(c: &Checker, x: &RatFunc, t: Var, f: &mdof_analysis::FreeResponse, i: usize) -> bool {
    if f.samples.is_empty()
        || !x
            .symbols()
            .iter()
            .all(|v| v.is_numeric() || *v == t || c.scale.numeric.contains_key(v))
    {
        return false;
    }
    let size = f
        .samples
        .iter()
        .map(|(_, v)| v[i].abs())
        .fold(0.0, f64::max);
    f.samples.iter().all(|(time, v)| {
        let at: HashMap<Var, f64> = [(t, *time)].into_iter().collect();
        x.eval_f64(&|s| {
            at.get(&s)
                .copied()
                .or_else(|| c.scale.numeric.get(&s).copied())
        })
        .is_some_and(|g| (g - v[i]).abs() <= c.scale.tolerance * size.max(f64::MIN_POSITIVE) * 2.0)
    })
}
