//! The equations of motion, each up to a non-zero factor and rearrangement, matched to the
//! coordinates as a global assignment (in any order); a wrong one compared coefficient by
//! coefficient with the equation it stands for, each coefficient diagnosed from the
//! contributions of its entry of M, C or K; the expected equations in the lecturer's order.

use super::answers::{Given, Item};
use super::assign::{assign, Fit};
use super::checker::{Checker, Symbols};
use super::compare::{as_typed, ratio_free_of, text};
use super::diagnoses::{diagnose, Case, Diagnosis};
use super::display;
use super::message::{expected, hide, math};
use super::outcome::Outcome;
use super::report::{Place, Verdict};
use super::solution::Solution;
use super::wrong_shape;
use mdof_algebra::calculus::partial;
use mdof_algebra::{RatFunc, Var};
use mdof_model::mechanics::contributions::Energy;

/// An equation as read: lhs - rhs, and its coefficients of the coordinates and the rest.
type Parsed = (RatFunc, Option<(Vec<RatFunc>, RatFunc)>);

/// A variable of the equations: its symbol, as written, the coordinate and what it is.
struct MotionVar {
    var: Var,
    name: String,
    coordinate: usize,
    energy: Energy,
}

/// Per coordinate its acceleration, velocity and displacement.
fn motion_vars(c: &Checker) -> Vec<MotionVar> {
    let mut out = Vec::new();
    for (j, q) in c.analysis.problem.coordinates.iter().enumerate() {
        for (var, name, energy) in [
            (q.acceleration, format!("{}''", q.name), Energy::Kinetic),
            (q.velocity, format!("{}'", q.name), Energy::Dissipation),
            (q.var, q.name.clone(), Energy::Potential),
        ] {
            out.push(MotionVar {
                var,
                name,
                coordinate: j,
                energy,
            });
        }
    }
    out
}

/// Equation i of M x'' + C x' + K x - f of a solution.
fn expected_equation(s: &Solution, c: &Checker, i: usize) -> RatFunc {
    let mut e = s.forces.get(i).map_or_else(RatFunc::zero, |f| f.neg());
    for (j, q) in c.analysis.problem.coordinates.iter().enumerate() {
        e = e
            .add(&s.mass.get(i, j).mul(&RatFunc::var(q.acceleration)))
            .add(&s.damping.get(i, j).mul(&RatFunc::var(q.velocity)))
            .add(&s.stiffness.get(i, j).mul(&RatFunc::var(q.var)));
    }
    c.scale.expand(&e)
}

/// The coefficients of an equation in the motion variables, and what is left (the force);
/// None when it is not linear in them.
fn coefficients(f: &RatFunc, vars: &[MotionVar]) -> Option<(Vec<RatFunc>, RatFunc)> {
    let coeffs: Vec<RatFunc> = vars.iter().map(|v| partial(f, v.var)).collect();
    if coeffs
        .iter()
        .any(|k| vars.iter().any(|v| k.depends_on(v.var)))
    {
        return None;
    }
    let mut rest = f.clone();
    for (k, v) in coeffs.iter().zip(vars) {
        rest = rest.sub(&k.mul(&RatFunc::var(v.var)));
    }
    Some((coeffs, rest))
}

/// Whether a student's equation is `e` up to a factor free of the motion variables (at
/// the values for an equation in numbers).
fn same_equation(c: &Checker, g: &RatFunc, e: &RatFunc, vars: &[Var]) -> bool {
    ratio_free_of(g, e, vars).is_some()
        || (!c.reference.names_a_value(g)
            && c.reference
                .valued(e)
                .is_some_and(|v| ratio_free_of(g, &v, vars).is_some()))
}

/// How far apart two equations are: the share of their non-zero coefficients that differ
/// once scaled alike.
fn distance(g: &[RatFunc], e: &[RatFunc]) -> f64 {
    let f = scale_of(g, e);
    let union = g
        .iter()
        .zip(e)
        .filter(|(a, b)| !a.is_zero() || !b.is_zero())
        .count();
    let agree = g
        .iter()
        .zip(e)
        .filter(|(a, b)| !b.is_zero() && a.div(&f).is_some_and(|x| x == **b))
        .count();
    1.0 - agree as f64 / union.max(1) as f64
}

/// The factor a student's equation is scaled by: the ratio of a shared coefficient that
/// makes the most coefficients agree (the first on a tie).
fn scale_of(g: &[RatFunc], e: &[RatFunc]) -> RatFunc {
    let candidates: Vec<RatFunc> = e
        .iter()
        .zip(g)
        .filter(|(a, b)| !a.is_zero() && !b.is_zero())
        .filter_map(|(a, b)| b.div(a))
        .collect();
    let agreeing = |f: &RatFunc| {
        e.iter()
            .zip(g)
            .filter(|(a, b)| !a.is_zero() && b.div(f).is_some_and(|x| x == **a))
            .count()
    };
    candidates
        .iter()
        .enumerate()
        .max_by_key(|(i, f)| (agreeing(f), std::cmp::Reverse(*i)))
        .map(|(_, f)| f.clone())
        .unwrap_or_else(RatFunc::one)
}

/// The equations of a list answer (one equation on its own, or a list).
fn equation_items<'g>(c: &Checker, given: &'g Given) -> Result<&'g [Item], Box<Outcome>> {
    match given {
        Given::List(l) => Ok(l.as_slice()),
        Given::One(i) => Ok(std::slice::from_ref(i)),
        _ => Err(Box::new(wrong_shape(
            c,
            given,
            "a list of equations, e.g. [\"m*x1'' + k*x1 = 0\", ...] (x1' a velocity, x1'' an acceleration)",
        ))),
    }
}

/// What the student's equations are marked against: the motion variables, the system's
/// equations (whole and as coefficients) and those of the student's own matrices.
struct Targets<'a> {
    c: &'a Checker<'a>,
    vars: Vec<MotionVar>,
    var_list: Vec<Var>,
    equations: Vec<RatFunc>,
    coefficients: Vec<(Vec<RatFunc>, RatFunc)>,
    own: Option<Vec<RatFunc>>,
}

impl<'a> Targets<'a> {
    /// The system's equations of motion, and those of the student's own matrices.
    fn new(c: &'a Checker<'a>) -> Self {
        let n = c.reference.size();
        let vars = motion_vars(c);
        let var_list: Vec<Var> = vars.iter().map(|v| v.var).collect();
        let equations: Vec<RatFunc> = (0..n)
            .map(|i| expected_equation(&c.reference, c, i))
            .collect();
        let own: Option<Vec<RatFunc>> = c
            .own
            .as_ref()
            .map(|s| (0..n).map(|i| expected_equation(s, c, i)).collect());
        let coefficients = equations
            .iter()
            .map(|e| coefficients(e, &vars).expect("M x'' + C x' + K x - f is linear"))
            .collect();
        Targets {
            c,
            vars,
            var_list,
            equations,
            coefficients,
            own,
        }
    }

    /// The student's equations read (None for one that does not read, noted unreadable).
    fn read(&self, items: &[Item], o: &mut Outcome) -> Vec<Option<Parsed>> {
        let c = self.c;
        let mut parsed: Vec<Option<Parsed>> = Vec::new();
        for (k, item) in items.iter().enumerate() {
            match c.equation(item, Symbols::Motion) {
                Ok(g) => {
                    let g = c.scale.expand(&g);
                    let coeffs = coefficients(&g, &self.vars);
                    parsed.push(Some((g, coeffs)));
                }
                Err(e) => {
                    o.unreadable(
                        Place::Equation(k + 1),
                        String::new(),
                        &item.text,
                        format!(
                            "Equation {} does not read as an equation: {}.",
                            k + 1,
                            e.text()
                        ),
                    );
                    parsed.push(None);
                }
            }
        }
        parsed
    }

    /// How each equation read fits each of the system's: the matrix to assign.
    fn fits(&self, parsed: &[Option<Parsed>]) -> Vec<Vec<Fit>> {
        let c = self.c;
        parsed
            .iter()
            .map(|p| {
                (0..self.equations.len())
                    .map(|i| match p {
                        None | Some((_, None)) => Fit::No,
                        Some((g, Some((gc, _)))) => {
                            if same_equation(c, g, &self.equations[i], &self.var_list) {
                                Fit::Right
                            } else if self
                                .own
                                .as_ref()
                                .is_some_and(|own| same_equation(c, g, &own[i], &self.var_list))
                            {
                                Fit::Carried(0.0)
                            } else {
                                Fit::Wrong(distance(gc, &self.coefficients[i].0))
                            }
                        }
                    })
                    .collect()
            })
            .collect()
    }

    /// The verdict on equation k (its fits and the equation it was matched to): the
    /// system's equation it stands for, if any.
    fn verdict(
        &self,
        o: &mut Outcome,
        (k, item): (usize, &Item),
        parsed: &Option<Parsed>,
        fits: &[Fit],
        matched: Option<usize>,
    ) -> Option<usize> {
        let c = self.c;
        let n = self.equations.len();
        let (_, coeffs) = parsed.as_ref()?;
        let place = Place::Equation(k + 1);
        let Some((gc, grest)) = coeffs else {
            o.entry(
                place,
                Verdict::Incorrect,
                "a linear equation".into(),
                &item.text,
                vec![Diagnosis::NotLinear],
            );
            o.say(format!("Equation {}: `{}` is not linear in the coordinates and their derivatives {}; the equations of small oscillations are (linearise about the equilibrium).", k + 1, item.text, Diagnosis::NotLinear.tag()));
            return None;
        };
        let Some(i) = matched else {
            o.entry(
                place,
                Verdict::Incorrect,
                format!("{n} equations"),
                &item.text,
                vec![Diagnosis::ExtraEquation],
            );
            o.say(format!(
                "Equation {}: there are only {n} equations, one per coordinate {}.",
                k + 1,
                Diagnosis::ExtraEquation.tag()
            ));
            return None;
        };
        let shown = display::equation(&c.reference, &c.analysis.problem.coordinates, i);
        match fits[i] {
            Fit::Right => o.right += 1,
            Fit::Carried(_) => {
                o.carried_entry(place, shown.clone(), &item.text, &c.own_label);
                o.say(format!(
                    "Equation {} follows from your {} (carried forward){}.",
                    k + 1,
                    c.own_label,
                    hide(format!(
                        "; with the correct matrices it is {}",
                        math(&shown)
                    ))
                ));
            }
            _ => wrong_equation(
                c,
                o,
                k,
                item,
                i,
                (gc, grest),
                &self.coefficients[i],
                &self.vars,
                shown,
            ),
        }
        Some(i)
    }

    /// The system's equations no equation was matched to: `missing` entries.
    fn missing(&self, o: &mut Outcome, used: &[bool]) {
        let c = self.c;
        for i in (0..self.equations.len()).filter(|&i| !used[i]) {
            let shown = display::equation(&c.reference, &c.analysis.problem.coordinates, i);
            o.entry(
                Place::Equation(i + 1),
                Verdict::Missing,
                shown.clone(),
                "",
                vec![Diagnosis::MissingEquation],
            );
            o.say(format!(
                "The equation of {} is missing {}{}.",
                c.coordinates()[i],
                Diagnosis::MissingEquation.tag(),
                hide(format!(": {}", math(&shown)))
            ));
        }
    }
}

/// Check the equations of motion: read, fitted to the system's, assigned, each given its
/// verdict; the equations left out missing.
pub(super) fn motion(c: &Checker, given: &Given) -> Outcome {
    let items = match equation_items(c, given) {
        Ok(i) => i,
        Err(o) => return *o,
    };
    let n = c.reference.size();
    let targets = Targets::new(c);
    let mut o = Outcome::of(n);
    let parsed = targets.read(items, &mut o);
    let fits = targets.fits(&parsed);
    let matched = assign(&fits);
    let mut used = vec![false; n];
    for (k, item) in items.iter().enumerate() {
        if let Some(i) = targets.verdict(&mut o, (k, item), &parsed[k], &fits[k], matched[k]) {
            used[i] = true;
        }
    }
    targets.missing(&mut o, &used);
    o
}

/// A wrong equation against the one it stands for, coefficient by coefficient.
#[allow(clippy::too_many_arguments)]
fn wrong_equation(
    c: &Checker,
    o: &mut Outcome,
    k: usize,
    item: &Item,
    i: usize,
    (gc, grest): (&[RatFunc], &RatFunc),
    (ec, erest): &(Vec<RatFunc>, RatFunc),
    vars: &[MotionVar],
    shown: String,
) {
    let factor = scale_of(gc, ec);
    let mut codes: Vec<Diagnosis> = Vec::new();
    let mut notes = Vec::new();
    let (gc, derivatives) = derivatives_left_out(gc, ec, vars, &factor);
    let gc = gc.as_slice();
    for (from, to, inertia) in derivatives {
        notes.push(format!(
            "`{from}` stands where `{to}` belongs {}: a derivative is missing, {}",
            Diagnosis::MissingDerivative.tag(),
            if inertia {
                "the inertia force is the mass times the acceleration"
            } else {
                "the damping force is the coefficient times the velocity"
            }
        ));
        if !codes.contains(&Diagnosis::MissingDerivative) {
            codes.push(Diagnosis::MissingDerivative);
        }
    }
    let letter = |e: Energy| match e {
        Energy::Kinetic => "M",
        Energy::Dissipation => "C",
        Energy::Potential => "K",
    };
    for (v, (e, g)) in vars.iter().zip(ec.iter().zip(gc)) {
        let Some(scaled) = g.div(&factor) else {
            continue;
        };
        if scaled == *e {
            continue;
        }
        let what = format!(
            "the coefficient of {} ({}{}{})",
            v.name,
            letter(v.energy),
            i + 1,
            v.coordinate + 1
        );
        let case = Case {
            scale: &c.scale,
            given: scaled.clone(),
            expected: e.clone(),
            what: what.clone(),
            shares: c.shares(v.energy, i, v.coordinate),
            others: c.others(v.energy, i, v.coordinate),
            scales: Vec::new(),
        };
        let finding = diagnose(&case);
        notes.push(note(
            &what,
            (&scaled, &item.text),
            e,
            finding.as_ref().map(|f| (f.code, f.why.as_str())),
        ));
        if let Some(f) = finding {
            if !codes.contains(&f.code) {
                codes.push(f.code);
            }
        }
    }
    if let Some(scaled) = grest.div(&factor) {
        if scaled != *erest {
            // the force is on the right: - f
            let (g, e) = (scaled.neg(), erest.neg());
            let what = "the force (the right-hand side)".to_string();
            let case = Case {
                scale: &c.scale,
                given: g.clone(),
                expected: e.clone(),
                what: what.clone(),
                shares: Vec::new(),
                others: Vec::new(),
                scales: Vec::new(),
            };
            let finding = diagnose(&case);
            notes.push(note(
                &what,
                (&g, &item.text),
                &e,
                finding.as_ref().map(|f| (f.code, f.why.as_str())),
            ));
            if let Some(f) = finding {
                if !codes.contains(&f.code) {
                    codes.push(f.code);
                }
            }
        }
    }
    let q = &c.analysis.problem.coordinates[i].name;
    let scaled_by = if factor.is_one() {
        String::new()
    } else {
        format!(" (your equation divided by `{}`)", text(&factor))
    };
    o.say(format!(
        "Equation {} is the equation of {q}{scaled_by}, but {}.{} Lagrange's equation for {q} collects the inertia, damping and spring forces acting on {q} itself and through its couplings.",
        k + 1,
        super::diagnoses::and_list(&notes),
        hide(format!(" Expected {}.", math(&shown)))
    ));
    o.entry(
        Place::Equation(k + 1),
        Verdict::Incorrect,
        shown,
        &item.text,
        codes,
    );
}

/// The coefficients of an acceleration (or velocity) written on a lower derivative of the
/// same coordinate (`m*x3` for `m*x3''`): the coefficients with each such term moved back,
/// and the terms moved (as written, as they should be, whether an inertia force).
fn derivatives_left_out(
    gc: &[RatFunc],
    ec: &[RatFunc],
    vars: &[MotionVar],
    factor: &RatFunc,
) -> (Vec<RatFunc>, Vec<(String, String, bool)>) {
    let mut g: Vec<RatFunc> = gc.to_vec();
    let mut moved = Vec::new();
    let index = |j: usize, e: Energy| vars.iter().position(|v| v.coordinate == j && v.energy == e);
    let coordinates = vars.iter().map(|v| v.coordinate).max().map_or(0, |m| m + 1);
    for j in 0..coordinates {
        for (high, low) in [
            (Energy::Kinetic, Energy::Potential),
            (Energy::Kinetic, Energy::Dissipation),
            (Energy::Dissipation, Energy::Potential),
        ] {
            let (Some(h), Some(l)) = (index(j, high), index(j, low)) else {
                continue;
            };
            let Some(gh) = g[h].div(factor) else { continue };
            let Some(gl) = g[l].div(factor) else { continue };
            let lost = ec[h].sub(&gh);
            if lost.is_zero() || gl.sub(&ec[l]) != lost {
                continue;
            }
            let term = lost.mul(factor);
            moved.push((
                text(&term.mul(&RatFunc::var(vars[l].var))),
                text(&term.mul(&RatFunc::var(vars[h].var))),
                vars[h].energy == Energy::Kinetic,
            ));
            g[h] = g[h].add(&term);
            g[l] = g[l].sub(&term);
        }
    }
    (g, moved)
}

/// One coefficient that differs: what it is, what it should be, and why.
fn note(
    what: &str,
    (given, typed): (&RatFunc, &str),
    expected_value: &RatFunc,
    finding: Option<(Diagnosis, &str)>,
) -> String {
    let body = if given.is_zero() {
        format!(
            "{what} is missing{}",
            hide(format!(" (it is {})", math(text(expected_value))))
        )
    } else if expected_value.is_zero() {
        format!(
            "{what} should not be there (you have `{}`)",
            as_typed(given, typed)
        )
    } else {
        format!(
            "{what} is `{}`{}",
            as_typed(given, typed),
            expected(text(expected_value))
        )
    };
    match finding {
        Some((code, why)) => format!(
            "{body} {}: {}",
            code.tag(),
            lower(why.trim_end_matches('.'))
        ),
        None => body,
    }
}

fn lower(s: &str) -> String {
    let mut c = s.chars();
    match c.next() {
        Some(f) if !s.starts_with("K") && !s.starts_with("M") && !s.starts_with("C") => {
            f.to_lowercase().chain(c).collect()
        }
        _ => s.to_string(),
    }
}
