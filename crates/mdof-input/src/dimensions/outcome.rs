//! The outcome of a consistent problem: the initial values checked against their
//! coordinates, each parameter's dimension, and the warnings (a bare number read as SI, a
//! `unit` key that names a unit without converting).

use super::dimension::{q, Dimension, MULTIPLES};
use super::equations::{has_symbols, is_bare_number, kind, quantity_unit, unit_of, Builder, Kind};
use super::linear::Solver;
use super::{Checked, Warning, WarningKind};
use crate::diagnostic::Diagnostic;
use crate::schema::*;
use crate::units;
use mdof_algebra::poly::Q;
use mdof_algebra::print::text;

/// Each initial value of `[initial]` has its coordinate's dimension (a velocity that per
/// second), where both are known: `"2 deg"` is refused for a coordinate that is a length.
pub(super) fn initial_values(
    problem: &Problem,
    b: &mut Builder,
    s: &Solver,
) -> Result<(), Diagnostic> {
    let Some(spec) = &problem.initial else {
        return Ok(());
    };
    let lists = [(&spec.displacements, 0), (&spec.velocities, -1)];
    for (list, per_second) in lists {
        for (i, x) in list {
            let Some(coordinate) = s.value(*i) else {
                continue;
            };
            let what = format!("the initial value of `{}`", problem.coordinates[*i].name);
            let typed = match quantity_unit(x) {
                Some(u) => Dimension::of_unit(u.dims),
                None if !has_symbols(&x.tree) => continue, // a bare number is SI
                None => match b.walk(&x.tree, x, &what, 2).map(|l| s.eval(&l)) {
                    Some(l) if l.terms.is_empty() => Dimension(l.known),
                    _ => continue,
                },
            };
            let mut expected = coordinate.clone();
            expected[2] += &q(per_second);
            if typed.0[..3] != expected[..] {
                return Err(initial_mismatch(
                    problem,
                    *i,
                    x,
                    &typed,
                    &coordinate,
                    per_second,
                ));
            }
        }
    }
    Ok(())
}

fn initial_mismatch(
    problem: &Problem,
    i: usize,
    x: &Expression,
    typed: &Dimension,
    coordinate: &[Q; 3],
    per_second: i64,
) -> Diagnostic {
    let name = &problem.coordinates[i].name;
    let own = if per_second == 0 {
        "displacement"
    } else {
        "velocity"
    };
    let length = [q(0), q(1), q(0)];
    let angle = [q(0), q(0), q(0)];
    let (is, expected, units) = match per_second {
        0 if *coordinate == length => ("a length", "a length", "m or mm (`10 mm`)"),
        0 if *coordinate == angle => (
            "an angle",
            "an angle",
            "rad or deg (`2 deg`), or a bare number of radians",
        ),
        _ if *coordinate == length => ("a length", "a velocity", "m/s (`0.5 m/s`)"),
        _ if *coordinate == angle => ("an angle", "a rate of rotation", "rad/s (`3 rad/s`)"),
        _ => ("", "", ""),
    };
    let mut wanted = Dimension::from3(coordinate, Q::zero());
    wanted.0[2] += &q(per_second);
    let (is, expected, units) = if is.is_empty() {
        let c = Dimension::from3(coordinate, Q::zero()).describe();
        let si = wanted.si();
        (c, wanted.describe(), si)
    } else {
        (is.to_string(), expected.to_string(), units.to_string())
    };
    Diagnostic::new(format!(
        "`{}` is {}, but `{name}` is {is}, so its initial {own} must be {expected}",
        x.text.trim(),
        typed.describe()
    ))
    .at(&problem.source, x.loc.span.clone())
    .key(x.loc.key.clone())
    .help(format!(
        "the energies (or elements) make `{name}` {is}: write its initial {own} in {units}"
    ))
}

pub(super) fn outcome(problem: &Problem, b: &Builder, s: &Solver) -> Checked {
    let mut warnings = Vec::new();
    let mut dimensions = Vec::new();
    for p in &problem.parameters {
        let lin = b.params.get(&p.name).cloned().flatten();
        let d = lin.map(|l| s.eval(&l)).filter(|l| l.terms.is_empty());
        let d = d.map(|l| Dimension(l.known));
        if let (Kind::Bare, Some(d), Some(v)) = (kind(p), &d, &p.value) {
            if !d.is_dimensionless() && !p.implicit {
                warnings.push(no_unit(p, v, d));
            }
        }
        if let (Some(v), Some(u)) = (&p.value, p.unit.as_deref()) {
            let in_value = quantity_unit(v).is_some();
            if let Some(unit) = unit_of(u).filter(|u| !in_value && !u.factor.is_one()) {
                if !has_symbols(&v.tree) {
                    warnings.push(unit_not_applied(p, v, u, &unit));
                }
            }
        }
        dimensions.push(d);
    }
    Checked {
        warnings,
        dimensions,
    }
}

fn value_text(v: &Expression) -> String {
    if is_bare_number(&v.tree) {
        v.text.trim().to_string()
    } else {
        text(&v.value)
    }
}

fn no_unit(p: &Parameter, v: &Expression, d: &Dimension) -> Warning {
    let si = d.si();
    let shown = value_text(v);
    let what = match d.name() {
        Some(n) => n.to_string(),
        None => format!("a quantity in {si}"),
    };
    let fix = match MULTIPLES.iter().find(|(u, _)| *u == si) {
        Some((_, m)) if is_bare_number(&v.tree) => {
            format!("write `{shown} {m}` if that was meant")
        }
        _ => format!("write the unit (`{shown} {si}`) to say so"),
    };
    Warning {
        kind: WarningKind::NoUnit,
        message: format!(
            "`{} = {}` has no unit; it is used as {what}, so it is read as {shown} {si} — {fix}",
            p.name,
            v.text.trim()
        ),
        key: v.loc.key.clone(),
        span: Some(v.loc.span.clone()),
    }
}

fn unit_not_applied(p: &Parameter, v: &Expression, u: &str, unit: &units::Unit) -> Warning {
    let si = Dimension::of_unit(unit.dims).si();
    let shown = value_text(v);
    Warning {
        kind: WarningKind::NoUnit,
        message: format!(
            "`{} = {}` has no unit in its value, so it is read as {shown} {si}; `unit = \"{u}\"` names the unit but does not convert — write value = \"{shown} {u}\" if that was meant",
            p.name,
            v.text.trim()
        ),
        key: v.loc.key.clone(),
        span: Some(v.loc.span.clone()),
    }
}
