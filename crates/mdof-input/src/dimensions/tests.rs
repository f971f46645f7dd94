//! The dimension check on problems: names and units of dimensions, the solver, and the
//! diagnostics and warnings of problems that are, or are not, consistent.

use super::dimension::{q, Dimension};
use super::linear::{Lin, Solver};
use crate::diagnostic::Diagnostic;
use crate::schema::Problem;
use crate::units;
use mdof_algebra::poly::Q;

fn problem(toml: &str) -> Result<Problem, Diagnostic> {
    toml.parse()
}

const SPRINGS: &str = r#"coordinates = ["x1", "x2"]
[parameters]
m1 = "2 kg"
m2 = "1 kg"
k1 = "1 kN/m"
k2 = "500 N/m"
k3 = "1 kN/m"
[energies]
kinetic = "1/2*m1*x1'^2 + 1/2*m2*x2'^2"
potential = "1/2*k1*x1^2 + 1/2*k2*(x1 - x2)^2 + 1/2*k3*x2^2"
"#;

fn error(toml: &str) -> Diagnostic {
    problem(toml).expect_err("a dimension error")
}

#[test]
fn names_and_units_of_dimensions() {
    let d = Dimension::of_unit(units::parse_unit("kN/m").unwrap().dims);
    assert_eq!(d.describe(), "a stiffness (N/m)");
    let d = Dimension::of_unit(units::parse_unit("rpm").unwrap().dims);
    assert_eq!(d.describe(), "a speed of rotation (rad/s)");
    let d = Dimension::of_unit([1, 3, -2, 0]);
    assert_eq!(d.name(), Some("a flexural rigidity"));
    let d = Dimension::of_unit([1, 3, -2, 1]);
    assert_eq!(d.si(), "kg m^3 rad/s^2");
    let d = Dimension([Q::new(1.into(), 2.into()), q(1), q(-1), q(0)]);
    assert_eq!(d.si(), "kg^(1/2) m/s");
    assert_eq!(Dimension::of_unit([0, -1, -2, 0]).si(), "1/(m s^2)");
    assert!(Dimension::of_unit([0, 0, 0, 1]).is_dimensionless());
}

#[test]
fn the_solver_finds_what_the_equations_fix() {
    let mut s = Solver::default();
    // u0 + u1 = m ; u0 - u1 = s
    let a = Lin::unknown(0)
        .add(&Lin::unknown(1))
        .sub(&Lin::of([0, 1, 0, 0]));
    let b = Lin::unknown(0)
        .sub(&Lin::unknown(1))
        .sub(&Lin::of([0, 0, 1, 0]));
    assert!(s.add(&a));
    assert_eq!(s.value(0), None);
    assert!(s.add(&b));
    let half = Q::new(1.into(), 2.into());
    assert_eq!(s.value(0), Some([Q::zero(), half.clone(), half.clone()]));
    assert_eq!(s.value(1), Some([Q::zero(), half.clone(), -half]));
    // 2 u0 = m s contradicts nothing; 2 u0 = kg does
    let c = Lin::unknown(0).scale(&q(2)).sub(&Lin::of([0, 1, 1, 0]));
    assert!(s.add(&c));
    let d = Lin::unknown(0).scale(&q(2)).sub(&Lin::of([1, 0, 0, 0]));
    assert!(!s.add(&d));
}

#[test]
fn a_consistent_problem_gives_every_parameter_its_dimension() {
    let p = problem(SPRINGS).unwrap();
    assert!(p.warnings.is_empty());
    let k1 = p.parameter("k1").unwrap();
    assert_eq!(
        k1.dimension.as_ref().unwrap().describe(),
        "a stiffness (N/m)"
    );
}

#[test]
fn a_mass_in_kilonewtons_is_refused() {
    let e = error(&SPRINGS.replace("m1 = \"2 kg\"", "m1 = \"2 kN\""));
    assert_eq!(
            e.message,
            "`m1` is a force (`2 kN`) but it multiplies `x1'^2/2` in the kinetic energy, where a mass is expected"
        );
    assert_eq!(e.key.as_deref(), Some("parameters.m1"));
}

#[test]
fn a_stiffness_in_rpm_is_refused() {
    let e = error(&SPRINGS.replace("k1 = \"1 kN/m\"", "k1 = \"35 rpm\""));
    assert!(
        e.message
            .starts_with("`k1` is a speed of rotation (`35 rpm`)"),
        "{}",
        e.message
    );
    assert!(
        e.message.ends_with("where a stiffness is expected"),
        "{}",
        e.message
    );
    assert_eq!(e.key.as_deref(), Some("parameters.k1"));
}

#[test]
fn two_masses_in_newtons_are_named_together() {
    let e = error(
        &SPRINGS
            .replace("m1 = \"2 kg\"", "m1 = \"2 N\"")
            .replace("m2 = \"1 kg\"", "m2 = \"1 N\""),
    );
    assert!(e.message.starts_with("`m1` is a force"), "{}", e.message);
    assert!(
        e.help.as_deref().unwrap().contains("`m2` too"),
        "{:?}",
        e.help
    );
}

#[test]
fn an_inhomogeneous_potential_names_its_terms() {
    let toml = r#"coordinates = ["x"]
[parameters]
m = "1 kg"
k = "100 N/m"
g = "9.81 m/s^2"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + m*g*x^2"
"#;
    let e = error(toml);
    assert_eq!(e.key.as_deref(), Some("energies.potential"));
    assert_eq!(
            e.message,
            "the potential energy is not homogeneous: `1/2*k*x^2` is an energy (J) but `m*g*x^2` is kg m^3/s^2"
        );
    // m*g*x is an energy
    assert!(problem(&toml.replace("m*g*x^2", "m*g*x")).is_ok());
}

#[test]
fn angles_in_functions_are_pure_numbers() {
    let toml = r#"coordinates = ["x"]
[parameters]
m = "1 kg"
k = "100 N/m"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + k*cos(x)"
"#;
    let e = error(toml);
    assert_eq!(e.key.as_deref(), Some("energies.potential"));
}

#[test]
fn a_bare_number_used_as_a_length_is_a_warning() {
    let toml = r#"coordinates = ["theta"]
[parameters]
I = "0.19 kg m^2"
G = "80 GPa"
d = "25"
L = "0.8 m"
J = "pi*d^4/32"
k = "G*J/L"
[energies]
kinetic = "1/2*I*theta'^2"
potential = "1/2*k*theta^2"
"#;
    let p = problem(toml).unwrap();
    assert_eq!(p.warnings.len(), 1, "{:?}", p.warnings);
    assert_eq!(
            p.warnings[0].message,
            "`d = 25` has no unit; it is used as a length, so it is read as 25 m — write `25 mm` if that was meant"
        );
    assert_eq!(p.warnings[0].key, "parameters.d");
    let j = p.parameter("J").unwrap().dimension.clone().unwrap();
    assert_eq!(j.describe(), "a second moment of area (m^4)");
    assert!(p.warnings[0]
        .render(&p.source)
        .ends_with("  --> problem.toml:5:5\n"));
}

#[test]
fn symbols_take_the_dimension_their_use_requires() {
    let toml = r#"coordinates = ["x"]
[parameters]
m = {}
k = "100 N/m"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2"
"#;
    let p = problem(toml).unwrap();
    assert!(p.warnings.is_empty());
    assert_eq!(
        p.parameter("m").unwrap().dimension.as_ref().unwrap().name(),
        Some("a mass")
    );
}

#[test]
fn nothing_is_checked_without_units() {
    let toml = r#"coordinates = ["x"]
[parameters]
m = 2
k = 3
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + k*x^3"
"#;
    let p = problem(toml).unwrap();
    assert!(p.warnings.is_empty());
}
