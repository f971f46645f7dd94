//! Bad input: every case gets a one-screen error naming the file, line, column and key,
//! with what to do, and exit status 2; never a panic.

use std::path::PathBuf;
use std::process::Command;

struct Failure {
    status: i32,
    stderr: String,
}

fn run(name: &str, toml: &str) -> (PathBuf, Failure) {
    let dir = std::env::temp_dir().join(format!("mdof-errors-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, toml).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["solve", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert!(out.stdout.is_empty(), "nothing on stdout for an error");
    let f = Failure {
        status: out.status.code().unwrap_or(-1),
        stderr: String::from_utf8(out.stderr).unwrap(),
    };
    (path, f)
}

/// Runs the file and checks the error: exit 2, message, `file:line:col`, key and help.
fn expect_error(
    name: &str,
    toml: &str,
    message: &str,
    line: usize,
    col: usize,
    key: &str,
) -> String {
    let (path, f) = run(name, toml);
    assert_eq!(f.status, 2, "{}", f.stderr);
    assert!(f.stderr.starts_with("error: "), "{}", f.stderr);
    assert!(
        f.stderr.contains(message),
        "expected `{message}` in:\n{}",
        f.stderr
    );
    let at = format!("--> {}:{line}:{col}", path.display());
    assert!(f.stderr.contains(&at), "expected `{at}` in:\n{}", f.stderr);
    if !key.is_empty() {
        assert!(
            f.stderr.contains(&format!("(key `{key}`)")),
            "expected key `{key}` in:\n{}",
            f.stderr
        );
    }
    assert!(f.stderr.contains("= help: "), "no help in:\n{}", f.stderr);
    assert!(!f.stderr.contains("panicked") && !f.stderr.contains("RUST_BACKTRACE"));
    assert!(
        f.stderr.lines().count() <= 12,
        "more than a screen:\n{}",
        f.stderr
    );
    f.stderr
}

const SPRINGS: &str = r#"title = "t"
coordinates = ["x1", "x2"]
[parameters]
m = "1 kg"
k = "1 N/m"
[energies]
kinetic = "1/2*m*x1'^2 + 1/2*m*x2'^2"
potential = "1/2*k*x1^2 + 1/2*k*(x1 - x2)^2"
"#;

#[test]
fn the_base_file_is_valid() {
    let dir = std::env::temp_dir().join(format!("mdof-errors-ok-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join("ok.toml");
    std::fs::write(&path, SPRINGS).unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["solve", path.to_str().unwrap()])
        .output()
        .unwrap();
    assert_eq!(
        out.status.code(),
        Some(0),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
}

#[test]
fn malformed_toml() {
    let toml = SPRINGS.replace("m = \"1 kg\"", "m = \"1 kg");
    expect_error("malformed", &toml, "not valid TOML", 4, 10, "");
}

#[test]
fn misspelt_symbol_in_an_energy() {
    let toml = SPRINGS.replace("1/2*k*x1^2", "1/2*kk*x1^2");
    let err = expect_error(
        "misspelt",
        &toml,
        "unknown symbol `kk` in the potential energy",
        8,
        18,
        "energies.potential",
    );
    assert!(err.contains("did you mean `k`?"), "{err}");
}

#[test]
fn coordinate_missing_from_the_kinetic_energy() {
    let toml = SPRINGS.replace(" + 1/2*m*x2'^2", "");
    expect_error(
        "missing",
        &toml,
        "the velocity x2' does not appear in the kinetic energy",
        7,
        11,
        "energies.kinetic",
    );
}

#[test]
fn velocity_in_the_potential_energy() {
    let toml = SPRINGS.replace("1/2*k*x1^2", "1/2*k*x1'^2");
    expect_error(
        "velocity",
        &toml,
        "the potential energy contains the velocity x1'",
        8,
        20,
        "energies.potential",
    );
}

const MATRICES: &str = r#"title = "t"
[parameters]
m = "1 kg"
k = "1 N/m"
[matrices]
mass = { factor = "m", entries = [[1, 0], [0, 1]] }
stiffness = { factor = "k", entries = [[2, -1], [-1, 2]] }
"#;

#[test]
fn non_symmetric_matrix() {
    let toml = MATRICES.replace("[[2, -1], [-1, 2]]", "[[2, -1], [-2, 2]]");
    expect_error(
        "asymmetric",
        &toml,
        "is not symmetric: entry (1, 2) differs from entry (2, 1)",
        7,
        44,
        "matrices.stiffness",
    );
}

#[test]
fn wrongly_sized_matrix() {
    let toml = MATRICES.replace("[[2, -1], [-1, 2]]", "[[2, -1], [-1, 2, 0]]");
    expect_error(
        "ragged",
        &toml,
        "row 2 of `matrices.stiffness` has 3 entries",
        7,
        49,
        "matrices.stiffness",
    );
    let toml = MATRICES.replace("[[2, -1], [-1, 2]]", "[[2, -1, 0], [-1, 2, 0], [0, 0, 1]]");
    expect_error(
        "size",
        &toml,
        "this matrix is 3 x 3 but the mass matrix is 2 x 2",
        7,
        13,
        "matrices.stiffness",
    );
}

#[test]
fn mass_matrix_not_positive_definite() {
    let toml = MATRICES.replace("[[1, 0], [0, 1]]", "[[1, 2], [2, 1]]");
    expect_error(
        "indefinite",
        &toml,
        "the mass matrix is not positive definite",
        6,
        8,
        "matrices.mass",
    );
}

#[test]
fn singular_flexibility_matrix() {
    let toml = MATRICES.replace(
        "stiffness = { factor = \"k\", entries = [[2, -1], [-1, 2]] }",
        "flexibility = { factor = \"1/k\", entries = [[1, 1], [1, 1]] }",
    );
    expect_error(
        "singular",
        &toml,
        "the flexibility matrix is singular",
        7,
        15,
        "matrices.flexibility",
    );
}

#[test]
fn unit_that_does_not_parse() {
    let toml = SPRINGS.replace("\"1 kg\"", "\"1 kgs\"");
    let err = expect_error("unit", &toml, "unknown unit `kgs`", 4, 8, "parameters.m");
    assert!(err.contains("units understood"), "{err}");
}

#[test]
fn given_point_that_is_not_an_equilibrium() {
    let toml = format!("{SPRINGS}[equilibrium]\nx1 = \"1\"\n");
    expect_error(
        "equilibrium",
        &toml,
        "not a static equilibrium: dU/dx1 = 2*k there",
        10,
        6,
        "equilibrium.x1",
    );
}

#[test]
fn expression_too_large() {
    let toml = SPRINGS.replace(
        "1/2*k*x1^2",
        "1/2*k*x1^2 + (x1 + x2 + k + m + x1*x2 + k*m + x1*k)^90",
    );
    expect_error(
        "large",
        &toml,
        "more than 200000 terms",
        8,
        27,
        "energies.potential",
    );
}

#[test]
fn unknown_top_level_key() {
    let toml = SPRINGS.replace("[energies]", "[energy]");
    let err = expect_error("key", &toml, "unknown key `energy`", 6, 2, "energy");
    assert!(err.contains("did you mean `energies`?"), "{err}");
}

#[test]
fn unknown_function_and_implicit_multiplication() {
    let toml = SPRINGS.replace("1/2*k*x1^2", "1/2*k*sinh(x1)");
    expect_error(
        "function",
        &toml,
        "unknown function `sinh`",
        8,
        20,
        "energies.potential",
    );
    let toml = SPRINGS.replace("1/2*k*x1^2", "1/2*k x1^2");
    let err = expect_error(
        "implicit",
        &toml,
        "unexpected `x`",
        8,
        20,
        "energies.potential",
    );
    assert!(err.contains("write `*` for multiplication"), "{err}");
}

#[test]
fn circular_parameter_values() {
    let toml = SPRINGS.replace("m = \"1 kg\"\nk = \"1 N/m\"", "m = \"2*k\"\nk = \"m/2\"");
    expect_error(
        "cycle",
        &toml,
        "refer to each other in a circle: m -> k -> m",
        4,
        5,
        "parameters.m",
    );
}

#[test]
fn no_energies_nor_matrices() {
    let (_, f) = run("empty", "title = \"x\"\ncoordinates = [\"x\"]\n");
    assert_eq!(f.status, 2);
    assert!(
        f.stderr.contains("neither [energies] nor [matrices]") && f.stderr.contains("help"),
        "{}",
        f.stderr
    );
}

#[test]
fn missing_file() {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(["solve", "no/such/file.toml"])
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(2));
    let e = String::from_utf8(out.stderr).unwrap();
    assert!(e.contains("cannot read `no/such/file.toml`"), "{e}");
}

#[test]
fn gyroscopic_terms_are_refused() {
    let toml = SPRINGS.replace(
        "1/2*m*x1'^2 + 1/2*m*x2'^2",
        "1/2*m*x1'^2 + 1/2*m*x2'^2 + m*x1*x2'",
    );
    expect_error(
        "gyro",
        &toml,
        "does not follow from a quadratic form",
        7,
        11,
        "energies.kinetic",
    );
}

#[test]
fn expressions_nested_too_deeply_or_too_long() {
    let deep = format!("{}x1{}", "(".repeat(150), ")".repeat(150));
    let toml = SPRINGS.replace("1/2*k*x1^2 + 1/2*k*(x1 - x2)^2", &deep);
    expect_error(
        "deep",
        &toml,
        "nested more than 100 levels deep",
        8,
        114,
        "energies.potential",
    );
    let long = vec!["x1"; 4000].join(" + ");
    let toml = SPRINGS.replace("1/2*k*x1^2 + 1/2*k*(x1 - x2)^2", &long);
    expect_error(
        "long",
        &toml,
        "longer than 10000 characters",
        8,
        14,
        "energies.potential",
    );
}
