//! Dimensional analysis of problem files: every library and regression problem is
//! consistent and solves without a warning; a parameter whose unit does not fit its use, an
//! energy whose terms differ in dimension, a matrix or a force of the wrong dimension are
//! refused with status 2 naming the key; a bare number used as a dimensioned quantity is a
//! warning (on standard error and in the JSON notes, never in the worked solution). More
//! refusals are the cases `tests/errors/dimensions-*.toml`.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

struct Run {
    status: i32,
    stdout: String,
    stderr: String,
}

fn run(path: &Path, format: &str) -> Run {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["solve", path.to_str().unwrap(), "--format", format])
        .output()
        .unwrap();
    Run {
        status: out.status.code().unwrap_or(-1),
        stdout: String::from_utf8(out.stdout).unwrap(),
        stderr: String::from_utf8(out.stderr).unwrap(),
    }
}

fn write(name: &str, toml: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-dimensions-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, toml).unwrap();
    path
}

/// Runs the file and checks the refusal: status 2, the message, `file:line:col`, the key
/// and a help line; returns standard error.
fn refused(name: &str, toml: &str, message: &str, line: usize, col: usize, key: &str) -> String {
    let path = write(name, toml);
    let r = run(&path, "text");
    assert_eq!(r.status, 2, "{name}: {}", r.stderr);
    assert!(
        r.stdout.is_empty(),
        "{name}: nothing on stdout for an error"
    );
    assert!(r.stderr.starts_with("error: "), "{}", r.stderr);
    assert!(
        r.stderr.contains(message),
        "{name}: expected `{message}` in:\n{}",
        r.stderr
    );
    let at = format!("--> {}:{line}:{col}", path.display());
    assert!(r.stderr.contains(&at), "expected `{at}` in:\n{}", r.stderr);
    assert!(
        r.stderr.contains(&format!("(key `{key}`)")),
        "expected key `{key}` in:\n{}",
        r.stderr
    );
    assert!(r.stderr.contains("= help: "), "no help in:\n{}", r.stderr);
    assert!(!r.stderr.contains("panicked"));
    r.stderr
}

fn solves(name: &str, toml: &str) -> Run {
    let path = write(name, toml);
    let r = run(&path, "json");
    assert_eq!(r.status, 0, "{name}: {}", r.stderr);
    r
}

fn notes(json: &str) -> Vec<(String, String)> {
    let v: serde_json::Value = serde_json::from_str(json).unwrap();
    v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| {
            (
                n["code"].as_str().unwrap().to_string(),
                n["message"].as_str().unwrap().to_string(),
            )
        })
        .collect()
}

const SPRINGS: &str = r#"title = "Two masses, three springs"
coordinates = ["x1", "x2"]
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

const SHAFT: &str = r#"title = "Rotor on a shaft"
coordinates = ["theta1", "theta2"]
[parameters]
I = "0.19 kg m^2"
G = "80 GPa"
d = "25"
L = "0.8 m"
J = "pi*d^4/32"
k = "G*J/L"
[energies]
kinetic = "1/2*I*theta1'^2 + 1/2*(2*I)*theta2'^2"
potential = "1/2*k*theta1^2 + 1/2*k*(theta1 - theta2)^2"
"#;

const MATRICES: &str = r#"title = "Matrices"
coordinates = ["x1", "x2"]
[parameters]
m = "2 kg"
k = "1 kN/m"
c = "20 N s/m"
[matrices]
mass = { factor = "m", entries = [[2, 0], [0, 1]] }
stiffness = { factor = "k", entries = [[2, -1], [-1, 1]] }
damping = [["c", 0], [0, "c"]]
"#;

#[test]
fn every_library_and_regression_problem_is_consistent_and_warns_of_nothing() {
    let mut files = Vec::new();
    for dir in ["problems", "tests/problems"] {
        for e in std::fs::read_dir(root().join(dir)).unwrap() {
            let p = e.unwrap().path();
            if p.extension().is_some_and(|x| x == "toml") {
                files.push(p);
            }
        }
    }
    files.sort();
    assert!(files.len() >= 20, "{files:?}");
    for path in files {
        let r = run(&path, "json");
        assert_eq!(r.status, 0, "{}: {}", path.display(), r.stderr);
        assert!(r.stderr.is_empty(), "{}: {}", path.display(), r.stderr);
        for (code, message) in notes(&r.stdout) {
            assert_ne!(code, "no_unit", "{}: {message}", path.display());
        }
    }
}

#[test]
fn an_inhomogeneous_potential_is_refused_with_two_of_its_terms() {
    let toml = r#"coordinates = ["x"]
[parameters]
m = "1 kg"
k = "100 N/m"
g = "9.81 m/s^2"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2 + m*g*x^2"
"#;
    refused(
        "inhomogeneous",
        toml,
        "the potential energy is not homogeneous: `1/2*k*x^2` is an energy (J) but `m*g*x^2` is kg m^3/s^2",
        8,
        26,
        "energies.potential",
    );
    // m*g*x is an energy
    solves("homogeneous", &toml.replace("m*g*x^2", "m*g*x"));
}

#[test]
fn a_bare_shaft_diameter_is_read_in_metres_with_a_warning() {
    let path = write("shaft", SHAFT);
    let message = "`d = 25` has no unit; it is used as a length, so it is read as 25 m — write `25 mm` if that was meant";
    let text = run(&path, "text");
    assert_eq!(text.status, 0, "{}", text.stderr);
    assert_eq!(
        text.stderr,
        format!("warning: {message}\n  --> {}:6:5\n", path.display())
    );
    assert!(
        !text.stdout.contains("has no unit"),
        "never in the document"
    );
    let json = run(&path, "json");
    assert_eq!(json.status, 0);
    assert!(
        notes(&json.stdout).contains(&("no_unit".to_string(), message.to_string())),
        "{:?}",
        notes(&json.stdout)
    );
    for format in ["md", "tex"] {
        let r = run(&path, format);
        assert_eq!(r.status, 0, "{}", r.stderr);
        assert!(
            !r.stdout.contains("has no unit"),
            "{format}: never in the key"
        );
        assert!(r.stderr.starts_with("warning: "), "{format}: {}", r.stderr);
    }
    // with the unit, nothing to say
    let fixed = solves("shaft-mm", &SHAFT.replace("d = \"25\"", "d = \"25 mm\""));
    assert!(fixed.stderr.is_empty(), "{}", fixed.stderr);
}

#[test]
fn symbols_and_bare_numbers_take_the_dimension_of_their_use() {
    // a symbolic mass, a bare stiffness in SI: nothing to refuse, a warning for k only
    let toml = SPRINGS
        .replace("m1 = \"2 kg\"", "m1 = {}")
        .replace("k2 = \"500 N/m\"", "k2 = 500");
    let r = solves("symbols", &toml);
    assert!(r.stderr.contains("`k2 = 500` has no unit; it is used as a stiffness, so it is read as 500 N/m — write `500 kN/m` if that was meant"), "{}", r.stderr);
    assert_eq!(r.stderr.matches("warning: ").count(), 1, "{}", r.stderr);
    // nothing has a unit: nothing is checked
    let toml = r#"coordinates = ["x"]
[parameters]
m = 2
k = 300
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2"
"#;
    assert!(solves("no-units", toml).stderr.is_empty());
}

#[test]
fn matrices_are_masses_stiffnesses_and_damping_coefficients() {
    let r = solves("matrices", MATRICES);
    assert!(r.stderr.is_empty(), "{}", r.stderr);
    refused(
        "mass-matrix-in-newtons",
        &MATRICES.replace("m = \"2 kg\"", "m = \"2 N\""),
        "`m` is a force (`2 N`) but it is in the factor of the mass matrix, where a mass is expected",
        4,
        5,
        "parameters.m",
    );
    // K_ij/M_ij is 1/s^2 and C_ij/M_ij is 1/s for the same pair of coordinates
    refused(
        "damping-matrix-with-a-stiffness",
        &MATRICES.replace("[0, \"c\"]]", "[0, \"k\"]]"),
        "entry (2, 2) of the damping matrix is a stiffness (N/m), but a damping coefficient (N s/m) is expected: C_ij/M_ij is 1/s, with x2 a length (m)",
        10,
        27,
        "matrices.damping[1][1]",
    );
    // the SI values of a mass matrix without a factor take the dimension of their use
    let bare = MATRICES.replace(
        "mass = { factor = \"m\", entries = [[2, 0], [0, 1]] }",
        "mass = [[4, 0], [0, 2]]",
    );
    assert!(solves("bare-mass-matrix", &bare).stderr.is_empty());
}

#[test]
fn generalised_forces_have_the_dimension_of_energy_per_coordinate() {
    let toml = r#"coordinates = ["x", "theta"]
[parameters]
m = "2 kg"
I = "0.5 kg m^2"
k = "1 kN/m"
kt = "100 N m/rad"
F = "10 N"
T0 = "5 N m"
w = "3 rad/s"
[energies]
kinetic = "1/2*m*x'^2 + 1/2*I*theta'^2"
potential = "1/2*k*x^2 + 1/2*kt*theta^2"
[forces]
x = "F*sin(w*t)"
theta = "T0*cos(w*t) + 2*sin(3*t)"
"#;
    let r = solves("forces", toml);
    assert!(r.stderr.is_empty(), "{}", r.stderr);
    refused(
        "force-in-newton-metres",
        &toml.replace("F = \"10 N\"", "F = \"10 N m\""),
        "`F` is a moment or torsional stiffness (`10 N m`) but it is in the generalised force on x (`F*sin(w*t)`), where a force is expected",
        7,
        5,
        "parameters.F",
    );
    refused(
        "moment-on-a-length",
        &toml.replace("x = \"F*sin(w*t)\"", "x = \"T0*sin(w*t)\""),
        "the generalised force on x is a moment (N m), but a force (N) is expected, with x a length (m)",
        14,
        6,
        "forces.x",
    );
}

#[test]
fn an_equilibrium_has_the_dimension_of_its_coordinate() {
    let toml = r#"coordinates = ["r", "theta"]
[parameters]
m = "0.5 kg"
k = "200 N/m"
L0 = "0.4 m"
g = "9.81 m/s^2"
[energies]
kinetic = "1/2*m*(r'^2 + r^2*theta'^2)"
potential = "1/2*k*(r - L0)^2 - m*g*r*cos(theta)"
[equilibrium]
r = "L0 + m*g/k"
"#;
    assert!(solves("equilibrium", toml).stderr.is_empty());
    refused(
        "equilibrium-a-mass",
        &toml.replace("r = \"L0 + m*g/k\"", "r = \"L0 + m\""),
        "the equilibrium position of r is not homogeneous: `L0` is a length (m) but `m` is a mass (kg)",
        11,
        11,
        "equilibrium.r",
    );
}

#[test]
fn a_beam_has_a_length_a_flexural_rigidity_and_masses() {
    let toml = r#"[parameters]
L = "0.5 m"
EI = "20 N m^2"
mB = "0.3 kg"
[beam]
support = "cantilever"
length = "L"
EI = "EI"
distributed_mass = "mB"
stations = 2
"#;
    assert!(solves("beam", toml).stderr.is_empty());
    refused(
        "beam-ei-a-stiffness",
        &toml.replace("EI = \"20 N m^2\"", "EI = \"20 N/m\""),
        "`EI` is a stiffness (`20 N/m`) but it is in the beam's EI, where a flexural rigidity is expected",
        3,
        6,
        "parameters.EI",
    );
}

#[test]
fn a_unit_key_names_a_dimension() {
    // a symbol with a unit has that dimension; an expression's unit must be its own
    let toml = r#"coordinates = ["x"]
[parameters]
m = { unit = "kg" }
k = { value = "2*k0", unit = "N/m" }
k0 = "100 N/m"
[energies]
kinetic = "1/2*m*x'^2"
potential = "1/2*k*x^2"
"#;
    assert!(solves("unit-key", toml).stderr.is_empty());
    refused(
        "unit-key-wrong",
        &toml.replace("unit = \"N/m\"", "unit = \"N\""),
        "`k` has `unit = \"N\"` but its value `2*k0` is a stiffness (N/m)",
        4,
        16,
        "parameters.k.value",
    );
    refused(
        "symbol-with-a-wrong-unit",
        &toml.replace("m = { unit = \"kg\" }", "m = { unit = \"N\" }"),
        "`m` is a force (`N`) but it multiplies `x'^2/2` in the kinetic energy, where a mass is expected",
        3,
        1,
        "parameters.m",
    );
}

#[test]
fn a_sheet_gives_the_warnings_of_its_problems() {
    let problem = write("sheet-shaft", SHAFT);
    let dir = problem.parent().unwrap();
    let sheet = dir.join("sheet-of-shaft.toml");
    std::fs::write(
        &sheet,
        "title = \"Shafts\"\nmode = \"answers\"\nproblems = [\"sheet-shaft.toml\"]\n",
    )
    .unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["sheet", sheet.to_str().unwrap(), "--no-pdf", "-o"])
        .arg(dir.join("sheet-of-shaft-key"))
        .output()
        .unwrap();
    let stderr = String::from_utf8(out.stderr).unwrap();
    assert_eq!(out.status.code(), Some(0), "{stderr}");
    assert!(
        stderr.starts_with("warning: `d = 25` has no unit"),
        "{stderr}"
    );
    let key = std::fs::read_to_string(dir.join("sheet-of-shaft-key.md")).unwrap();
    assert!(!key.contains("has no unit"), "never in the key");
}
