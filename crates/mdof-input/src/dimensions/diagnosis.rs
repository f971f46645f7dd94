//! What is wrong when the equations have no solution: a parameter whose unit, set aside,
//! leaves the problem consistent (named with where it is used), else the first equation in
//! order of trust that contradicts those before it, in words.

use super::dimension::{Dimension, MULTIPLES};
use super::equations::{kind, terms, Builder, Check, Constraint, Kind, Role, Shown, Side};
use super::linear::Solver;
use crate::diagnostic::Diagnostic;
use crate::schema::*;
use mdof_algebra::canon::canonical;
use mdof_algebra::parse::{Expr, ExprKind};
use mdof_algebra::poly::Q;
use mdof_algebra::print::text;
use mdof_algebra::{RatFunc, Var};
use std::fmt::Write as _;

/// The dimensions of the coordinates that are neither lengths nor pure numbers (angles).
fn odd_coordinates(b: &Builder, s: &Solver) -> usize {
    (0..b.problem.coordinates.len())
        .filter(|&i| {
            s.value(i).is_some_and(|v| {
                let d = Dimension::from3(&v, Q::zero());
                !d.is_dimensionless() && d.name() != Some("a length")
            })
        })
        .count()
}

/// A parameter whose unit, set aside, leaves the problem consistent with a named dimension.
struct Suspect<'p> {
    param: &'p Parameter,
    expected: Dimension,
    /// Others of the same unit that are wrong as well.
    also: Vec<&'p str>,
}

fn suspects(problem: &Problem) -> Vec<(usize, Suspect<'_>)> {
    let units: Vec<(&Parameter, Dimension)> = problem
        .parameters
        .iter()
        .filter_map(|p| match kind(p) {
            Kind::Unit(d) => Some((p, *d)),
            _ => None,
        })
        .collect();
    // one parameter at a time, then every parameter of one dimension together
    let mut sets: Vec<Vec<&Parameter>> = units.iter().map(|(p, _)| vec![*p]).collect();
    let mut groups: Vec<(Dimension, Vec<&Parameter>)> = Vec::new();
    for (p, d) in &units {
        match groups.iter_mut().find(|(g, _)| g == d) {
            Some((_, v)) => v.push(p),
            None => groups.push((d.clone(), vec![p])),
        }
    }
    let singles = sets.len();
    sets.extend(groups.into_iter().filter(|(_, v)| v.len() > 1).map(|g| g.1));
    let mut out = Vec::new();
    for (n, set) in sets.into_iter().enumerate() {
        if n == singles && !out.is_empty() {
            break; // a single parameter explains it: no need for groups
        }
        let names: Vec<&str> = set.iter().map(|p| p.name.as_str()).collect();
        let b = Builder::new(problem, names).build();
        let Ok(s) = b.solve() else { continue };
        let wrong: Vec<(&Parameter, Dimension)> = set
            .iter()
            .filter_map(|p| {
                let v = s.value(*b.param_unknowns.get(&p.name)?)?;
                let given = units.iter().find(|(u, _)| u.name == p.name)?.1.clone();
                let found = Dimension::from3(&v, Q::zero());
                (found.0[..3] != given.0[..3]).then_some((*p, found))
            })
            .collect();
        let Some((param, expected)) = wrong.first().cloned() else {
            continue;
        };
        if expected.name().is_none() {
            continue;
        }
        let also = wrong[1..].iter().map(|(p, _)| p.name.as_str()).collect();
        out.push((
            odd_coordinates(&b, &s),
            Suspect {
                param,
                expected,
                also,
            },
        ));
    }
    out
}

pub(super) fn diagnose(problem: &Problem, full: &Builder) -> Diagnostic {
    let mut found = suspects(problem);
    // fewest coordinates of odd dimension first, then the order of the file
    found.sort_by_key(|(odd, _)| *odd);
    if let Some((odd, s)) = found.first() {
        let others: Vec<&str> = found
            .iter()
            .skip(1)
            .filter(|(o, _)| o == odd)
            .map(|(_, s)| s.param.name.as_str())
            .collect();
        return wrong_unit(problem, s, &others);
    }
    inconsistent(problem, full)
}

fn param_dimension(p: &Parameter) -> Dimension {
    match kind(p) {
        Kind::Unit(d) => *d,
        _ => Dimension::of_unit([0; 4]),
    }
}

fn wrong_unit(problem: &Problem, s: &Suspect, others: &[&str]) -> Diagnostic {
    let p = s.param;
    let given = param_dimension(p);
    let what = match given.name() {
        Some(n) => n.to_string(),
        None => format!("a quantity in {}", given.si()),
    };
    let typed = match &p.value {
        Some(v) => v.text.trim().to_string(),
        None => p.unit.clone().unwrap_or_default(),
    };
    let expected = s.expected.name().unwrap_or("another dimension");
    let message = format!(
        "`{}` is {what} (`{typed}`) but {}, where {expected} is expected",
        p.name,
        usage(problem, &p.name)
    );
    let si = s.expected.si();
    let units = match MULTIPLES.iter().find(|(u, _)| *u == si) {
        Some((_, m)) => format!("{si} or {m}"),
        None => si,
    };
    let mut help = format!(
        "write `{}` in {units}, or correct the term where it is used",
        p.name
    );
    if !s.also.is_empty() {
        let _ = write!(help, "; `{}` too", s.also.join("`, `"));
    }
    if !others.is_empty() {
        let _ = write!(
            help,
            "; if `{}` is right, check `{}`",
            p.name,
            others.join("`, `")
        );
    }
    let (span, key) = match (&p.value, &p.loc) {
        (Some(v), _) => (v.loc.span.clone(), v.loc.key.clone()),
        (None, Some(l)) => (l.span.clone(), l.key.clone()),
        (None, None) => (0..0, format!("parameters.{}", p.name)),
    };
    Diagnostic::new(message)
        .at(&problem.source, span)
        .key(key)
        .help(help)
}

fn mentions(e: &Expr, name: &str) -> bool {
    match &e.kind {
        ExprKind::Number(_) => false,
        ExprKind::Symbol(n, _) => n == name,
        ExprKind::Neg(a) | ExprKind::Call(_, a) => mentions(a, name),
        ExprKind::Add(a, b)
        | ExprKind::Sub(a, b)
        | ExprKind::Mul(a, b)
        | ExprKind::Div(a, b)
        | ExprKind::Pow(a, b) => mentions(a, name) || mentions(b, name),
    }
}

fn exact(e: &Expr) -> Option<RatFunc> {
    canonical(e, &mut |n, p, _| {
        Ok(Var::symbol(&format!("{n}{}", "'".repeat(p as usize))))
    })
    .ok()
}

/// Where a parameter is used, in words: "it multiplies `x1'^2/2` in the kinetic energy".
fn usage(problem: &Problem, name: &str) -> String {
    let in_term = |x: &Expression, what: &str| -> Option<String> {
        let t = terms(&x.tree).into_iter().find(|t| mentions(t, name))?;
        let typed = x.text.get(t.span.clone()).unwrap_or_default().trim();
        let v = RatFunc::symbol(name);
        let rest = exact(t)
            .and_then(|value| value.div(&v))
            .filter(|r| !r.depends_on(Var::symbol(name)));
        Some(match rest {
            Some(r) if r.is_one() => format!("it is a term of {what}"),
            Some(r) => format!("it multiplies `{}` in {what}", text(&r)),
            None => format!("it is in the term `{typed}` of {what}"),
        })
    };
    let direct = |x: &Expression| mentions(&x.tree, name);
    match &problem.system {
        System::Energies(e) => {
            let energies = [
                (Some(&e.kinetic), "the kinetic energy"),
                (Some(&e.potential), "the potential energy"),
                (e.dissipation.as_ref(), "the dissipation function"),
            ];
            for (x, what) in energies {
                if let Some(u) = x.and_then(|x| in_term(x, what)) {
                    return u;
                }
            }
        }
        System::Matrices(m) => {
            let mut list = vec![
                (&m.mass, "the mass matrix"),
                (
                    &m.stiffness,
                    match m.stiffness_kind {
                        StiffnessKind::Stiffness => "the stiffness matrix",
                        StiffnessKind::Flexibility => "the flexibility matrix",
                    },
                ),
            ];
            if let Some(c) = &m.damping {
                list.push((c, "the damping matrix"));
            }
            for (mi, what) in list {
                if mi.factor.as_ref().is_some_and(direct) {
                    return format!("it is in the factor of {what}");
                }
                for (i, row) in mi.cells.iter().enumerate() {
                    for (j, c) in row.iter().enumerate() {
                        if direct(c) {
                            return format!("it is in entry ({}, {}) of {what}", i + 1, j + 1);
                        }
                    }
                }
            }
        }
        System::Elements(el) => {
            if let Some(u) = el.usage(name) {
                return u;
            }
        }
        System::MatrixFiles(_) => {}
        System::Beam(b) => {
            if direct(&b.length) {
                return "it is the beam's length".into();
            }
            if direct(&b.ei) {
                return "it is in the beam's EI".into();
            }
            for (i, m) in b.masses.iter().enumerate() {
                if direct(&m.at) {
                    return format!("it is in the position of point mass {}", i + 1);
                }
                if direct(&m.mass) {
                    return format!("it is in point mass {}", i + 1);
                }
            }
            if b.distributed.as_ref().is_some_and(|d| direct(&d.mass)) {
                return "it is in the beam's mass".into();
            }
        }
    }
    for (i, f) in problem.forces().iter().enumerate() {
        if let Some(f) = f.as_ref().filter(|f| direct(f)) {
            return format!(
                "it is in the generalised force on {} (`{}`)",
                problem.coordinates[i].name, f.text
            );
        }
    }
    for (i, x) in &problem.equilibrium {
        if direct(x) {
            return format!(
                "it is in the equilibrium position of {}",
                problem.coordinates[*i].name
            );
        }
    }
    for p in &problem.parameters {
        if let Some(v) = p.value.as_ref().filter(|v| direct(v)) {
            return format!("it is used in `{} = {}`", p.name, v.text.trim());
        }
    }
    if name == "g" {
        return "it is the acceleration of gravity of the static deflection".into();
    }
    "it is used".into()
}

/// No parameter's unit explains the inconsistency: the first equation, in order of trust
/// (inside parameter values, inside expressions, then the roles: the kinetic energy first,
/// which fixes the coordinates), that contradicts those before it.
fn inconsistent(problem: &Problem, b: &Builder) -> Diagnostic {
    let mut order: Vec<&Constraint> = b.constraints.iter().collect();
    order.sort_by_key(|c| c.priority);
    let mut s = Solver::default();
    let mut failed = None;
    for c in order {
        if !s.add(&c.lin) && failed.is_none() {
            failed = Some(c);
        }
    }
    let Some(c) = failed else {
        return Diagnostic::new("the dimensions of the problem are inconsistent")
            .in_file(&problem.source)
            .help("check the units of the parameters");
    };
    let at = |side: &Side| c.loc.inner(&side.span);
    let shown = if c.what.contains("energy") || c.what.contains("dissipation") {
        Shown::Energy
    } else if c.what.contains("force") {
        Shown::Force
    } else {
        Shown::Plain
    };
    let (message, span, help) = match &c.check {
        Check::Sum { first, other } => (
            format!(
                "{} is not homogeneous: `{}` is {} but `{}` is {}",
                c.what,
                first.text,
                b.show(&s, &first.lin, shown),
                other.text,
                b.show(&s, &other.lin, shown)
            ),
            at(other),
            if shown == Shown::Energy {
                "every term of an energy has the same dimension, J (W in the dissipation function); check the units of the parameters in these terms and the powers of the coordinates".to_string()
            } else {
                "every term of a sum has the same dimension; check the units of the parameters in these terms".to_string()
            },
        ),
        Check::Argument { func, arg } => (
            format!(
                "the argument of {func} in {} must be a pure number (or an angle), but `{}` is {}",
                c.what,
                arg.text,
                b.show(&s, &arg.lin, Shown::Plain)
            ),
            at(arg),
            "sin, cos, tan and exp take angles (in rad) or pure numbers; check the units of the parameters inside".to_string(),
        ),
        Check::Role {
            value,
            target,
            role,
        } => {
            let expected = b.show(&s, target, shown);
            let found = b.show(&s, &value.lin, shown);
            let (message, help) =
                role_message(problem, &s, role, &c.what, value, &found, &expected);
            (message, at(value), help)
        }
    };
    Diagnostic::new(message)
        .at(&problem.source, span)
        .key(c.loc.key.clone())
        .help(help)
}

/// The coordinates' dimensions as far as they are fixed: "with x1 a length".
fn with_coordinates(problem: &Problem, s: &Solver, which: &[usize]) -> String {
    let parts: Vec<String> = which
        .iter()
        .filter_map(|&i| {
            let v = s.value(i)?;
            let d = Dimension::from3(&v, Q::zero());
            let what = if d.is_dimensionless() {
                "an angle or a pure number".to_string()
            } else if d.name().is_some() {
                d.describe()
            } else {
                format!("in {}", d.si())
            };
            Some(format!("{} {what}", problem.coordinates[i].name))
        })
        .collect();
    if parts.is_empty() {
        String::new()
    } else {
        format!(", with {}", parts.join(" and "))
    }
}

fn role_message(
    problem: &Problem,
    s: &Solver,
    role: &Role,
    what: &str,
    value: &Side,
    found: &str,
    expected: &str,
) -> (String, String) {
    let coordinates = |which: &[usize]| with_coordinates(problem, s, which);
    match role {
        Role::Energy(name) => {
            let which: Vec<usize> = (0..problem.coordinates.len())
                .filter(|i| value.lin.terms.contains_key(i))
                .collect();
            let mut help = "T and U are energies (J) and D a power (W), the kinetic energy fixing the coordinates' dimensions: check the units of the parameters in this term".to_string();
            let odd: Vec<&str> = which
                .iter()
                .filter(|&&i| {
                    s.value(i).is_some_and(|v| {
                        let d = Dimension::from3(&v, Q::zero());
                        !d.is_dimensionless() && d.name() != Some("a length")
                    })
                })
                .map(|&i| problem.coordinates[i].name.as_str())
                .collect();
            if !odd.is_empty() {
                let _ = write!(
                    help,
                    ", and the kinetic energy, from which `{}` is neither a length nor an angle",
                    odd.join("`, `")
                );
            }
            (
                format!(
                    "{name} is not {expected}: `{}` is {found}{}",
                    value.text,
                    coordinates(&which)
                ),
                help,
            )
        }
        Role::Force(i) => (
            format!("{what} is {found}, but {expected} is expected{}", coordinates(&[*i])),
            "a generalised force Q_i has the dimension of energy / dim(q_i): a force (N) on a length, a moment (N m) on an angle".into(),
        ),
        Role::Equilibrium(i) => (
            format!(
                "{what} is {found}, but {expected} is expected, the dimension of {}",
                problem.coordinates[*i].name
            ),
            "the equilibrium position of a coordinate has the coordinate's dimension".into(),
        ),
        Role::Matrix(name, i, j) => {
            let ratio = match *name {
                "the stiffness matrix" => "K_ij/M_ij is 1/s^2",
                "the damping matrix" => "C_ij/M_ij is 1/s",
                "the flexibility matrix" => "the flexibility matrix is the inverse of K",
                _ => "M_ij q_j'' is a force or a moment",
            };
            let which = if i == j { vec![*i] } else { vec![*i, *j] };
            (
                format!(
                    "{what} is {found}, but {expected} is expected: {ratio}{}",
                    coordinates(&which)
                ),
                "M holds masses or moments of inertia, K stiffnesses and C damping coefficients for the same pair of coordinates: check the units of the parameters in the entry and the factor".into(),
            )
        }
        Role::Beam(role) => (
            format!("{what} is {found}, where {role} is expected"),
            "a beam has a length (m), EI (N m^2), positions (m) and masses (kg)".into(),
        ),
        Role::Element(role) => (
            format!(
                "{what} is {found}, where {} is expected{}",
                if expected.starts_with(role) { expected.to_string() } else { format!("{role} ({expected})") },
                coordinates(&(0..problem.coordinates.len()).filter(|i| value.lin.terms.contains_key(i)).collect::<Vec<_>>())
            ),
            "the masses fix the coordinates' dimensions; masses are in kg (inertias in kg m^2), stiffnesses in N/m (N m/rad for a shaft), damping coefficients in N s/m, forces in N (moments in N m), the inputs of E A/L, G J/L and EI/L^3 in Pa, m^2, m^4, N m^2 and m: check the units of the parameters".into(),
        ),
        Role::ElementEnds => (
            format!("{what} do not move alike: `{}` is {found} but the other end is {expected}", value.text),
            "a spring or damper joins two displacements (m) or two angles (rad); a point of a rigid body is y + a*theta with a lever arm a in m".into(),
        ),
        Role::Gravity => (
            format!("`g` is {found}, but the static deflection uses it as the acceleration of gravity (m/s^2)"),
            "write g = \"9.81 m/s^2\"".into(),
        ),
        Role::Shift => (
            format!("{what} is {found}, where a value of omega^2 (1/s^2) is expected"),
            "the shift s iterates (K + s M)^-1 M, so it is in 1/s^2".into(),
        ),
        Role::UnitKey(name, unit) => (
            format!("`{name}` has `unit = \"{unit}\"` but its value `{}` is {found}", value.text),
            format!("its unit must be that of its value ({expected}); correct the unit or the value"),
        ),
    }
}
