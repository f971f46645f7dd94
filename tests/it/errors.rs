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
    // sqrt(k*m) is in N s/m, so that the term is an energy and passes the dimension check
    let toml = SPRINGS.replace(
        "1/2*m*x1'^2 + 1/2*m*x2'^2",
        "1/2*m*x1'^2 + 1/2*m*x2'^2 + sqrt(k*m)*x1*x2'",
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

// ---- files that are not problem files (issue 8) ----

/// Runs `mdof ARGS` with a deadline (a regression must fail, not hang the suite).
fn mdof_within(args: &[&str], seconds: u64) -> Failure {
    use std::process::Stdio;
    let mut child = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .env("MDOF_TEST_SECRET", "s3cr3t-value-from-the-environment")
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let deadline = std::time::Instant::now() + std::time::Duration::from_secs(seconds);
    while child.try_wait().unwrap().is_none() {
        if std::time::Instant::now() > deadline {
            let _ = child.kill();
            panic!("`mdof {}` did not finish in {seconds} s", args.join(" "));
        }
        std::thread::sleep(std::time::Duration::from_millis(20));
    }
    let out = child.wait_with_output().unwrap();
    Failure {
        status: out.status.code().unwrap_or(-1),
        stderr: String::from_utf8_lossy(&out.stderr).into_owned(),
    }
}

/// The checks every refusal passes: status 2, one short screen, no panic, no control
/// characters (other than the line ends).
fn refused(f: &Failure, message: &str) {
    assert_eq!(f.status, 2, "{}", f.stderr);
    assert!(f.stderr.starts_with("error: "), "{}", f.stderr);
    assert!(
        f.stderr.contains(message),
        "expected `{message}` in:\n{}",
        f.stderr
    );
    assert!(f.stderr.contains("= help: "), "no help in:\n{}", f.stderr);
    assert!(!f.stderr.contains("panicked") && !f.stderr.contains("RUST_BACKTRACE"));
    assert!(f.stderr.lines().count() <= 12, "{}", f.stderr);
    assert!(
        f.stderr.lines().all(|l| l.chars().count() <= 300),
        "a line too long:\n{}",
        f.stderr
    );
    assert!(
        !f.stderr.chars().any(|c| c.is_control() && c != '\n'),
        "a control character in:\n{:?}",
        f.stderr
    );
}

fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-errors-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

#[test]
fn a_device_is_refused_without_reading_it() {
    for device in ["/dev/zero", "/dev/urandom"] {
        if !std::path::Path::new(device).exists() {
            continue;
        }
        let f = mdof_within(&["solve", device], 10);
        refused(&f, &format!("`{device}` is a device, not a problem file"));
        let f = mdof_within(&["sheet", device, "-o", "/tmp/mdof-never"], 10);
        refused(&f, &format!("`{device}` is a device, not a sheet"));
    }
}

#[test]
fn a_pipe_is_refused_without_waiting_for_a_writer() {
    let dir = scratch("fifo");
    let fifo = dir.join("problem.toml");
    let made = Command::new("mkfifo")
        .arg(&fifo)
        .status()
        .is_ok_and(|s| s.success());
    if !made {
        println!("note: mkfifo is not available; the pipe case is not checked");
        return;
    }
    let f = mdof_within(&["solve", fifo.to_str().unwrap()], 10);
    refused(&f, "is a pipe, not a problem file");
}

#[test]
fn a_folder_a_missing_file_and_a_forgotten_extension() {
    let dir = scratch("folder");
    std::fs::write(dir.join("ok.toml"), SPRINGS).unwrap();
    let f = mdof_within(&["solve", dir.to_str().unwrap()], 10);
    refused(&f, "is a folder, not a problem file");
    assert!(f.stderr.contains("ok.toml"), "{}", f.stderr);
    let f = mdof_within(&["solve", dir.join("ok").to_str().unwrap()], 10);
    refused(&f, "cannot read");
    assert!(
        f.stderr.contains("did you mean") && f.stderr.contains("ok.toml`?"),
        "{}",
        f.stderr
    );
    let f = mdof_within(&["solve", dir.join("none.toml").to_str().unwrap()], 10);
    refused(&f, "there is no such file");
}

#[test]
fn an_unreadable_file_says_so() {
    #[cfg(unix)]
    {
        use std::os::unix::fs::PermissionsExt;
        let dir = scratch("unreadable");
        let path = dir.join("secret.toml");
        std::fs::write(&path, SPRINGS).unwrap();
        std::fs::set_permissions(&path, std::fs::Permissions::from_mode(0o000)).unwrap();
        if std::fs::File::open(&path).is_ok() {
            println!("note: running as root, the file stays readable; not checked");
            return;
        }
        let f = mdof_within(&["solve", path.to_str().unwrap()], 10);
        refused(&f, "permission denied");
    }
}

#[test]
fn a_file_over_the_size_limit_is_refused() {
    let dir = scratch("large");
    let path = dir.join("large.toml");
    let mut text = SPRINGS.to_string();
    text.push_str(&format!("# {}\n", "x".repeat(1 << 20)));
    std::fs::write(&path, text).unwrap();
    let f = mdof_within(&["solve", path.to_str().unwrap()], 10);
    refused(&f, "more than the limit of 1 MiB (1048576 bytes)");
}

#[test]
fn invalid_utf8_and_nul_bytes_are_located_not_echoed() {
    let dir = scratch("bytes");
    let path = dir.join("latin1.toml");
    std::fs::write(&path, b"title = \"ok\"\ndescription = \"caf\xe9\"\n").unwrap();
    let f = mdof_within(&["solve", path.to_str().unwrap()], 10);
    refused(&f, "not UTF-8 text: the byte 0xE9");
    assert!(
        f.stderr.contains(&format!("--> {}:2:19", path.display())),
        "{}",
        f.stderr
    );
    let path = dir.join("nul.toml");
    std::fs::write(&path, b"title = \"a\0b\"\n").unwrap();
    let f = mdof_within(&["solve", path.to_str().unwrap()], 10);
    refused(&f, "contains a NUL byte");
    assert!(
        f.stderr.contains(&format!("--> {}:1:11", path.display())) && f.stderr.contains('␀'),
        "{}",
        f.stderr
    );
    let path = dir.join("utf16.toml");
    std::fs::write(&path, b"\xff\xfet\0i\0").unwrap();
    let f = mdof_within(&["solve", path.to_str().unwrap()], 10);
    refused(&f, "is UTF-16 text, not UTF-8");
}

#[test]
fn control_characters_from_the_file_are_never_printed() {
    // an escape sequence in a key (it would recolour or clear the terminal) and in a line
    let toml = format!("{SPRINGS}\"\\u001b[2J\\u001b[31m\" = 1\n");
    let (_, f) = run("ansi", &toml);
    refused(&f, "unknown key `␛[2J␛[31m`");
    let toml = SPRINGS.replace("title = \"t\"", "title = \"t\"\t\u{7}\u{202e}x = 1");
    let (_, f) = run("bell", &toml);
    assert_eq!(f.status, 2, "{}", f.stderr);
    assert!(
        !f.stderr.contains('\u{7}') && !f.stderr.contains('\u{202e}'),
        "{:?}",
        f.stderr
    );
}

#[test]
fn an_error_on_a_long_line_stays_on_one_screen() {
    // 1900 terms, just under the length limit: walking it once overflowed the default
    // stack and aborted
    let long = format!("{} + kk", vec!["x1"; 1900].join(" + "));
    let toml = SPRINGS.replace("1/2*k*x1^2 + 1/2*k*(x1 - x2)^2", &long);
    let (_, f) = run("wide", &toml);
    refused(&f, "unknown symbol `kk`");
    assert!(f.stderr.contains("…"), "{}", f.stderr);
    // the caret is under the symbol in the window shown
    let lines: Vec<&str> = f.stderr.lines().collect();
    let (code, carets) = (lines[3], lines[4]);
    let at = carets.find('^').unwrap(); // the caret line is ASCII
    let shown: Vec<char> = code.chars().collect();
    assert_eq!(shown[at..at + 2], ['k', 'k'], "{}", f.stderr);
}

#[test]
fn a_quantity_is_a_number_then_a_unit() {
    let toml = SPRINGS.replace("m = \"1 kg\"", "m = \"2*k kg\"");
    let err = expect_error(
        "quantity",
        &toml,
        "`2*k kg` is not a number followed by a unit: write a number (`2 kg`), or an expression without a unit (`2*k`)",
        4,
        6,
        "parameters.m",
    );
    assert!(!err.contains("write `*`"), "{err}");
}

// ---- sheets ----

fn sheet_error(dir: &std::path::Path, problems: &str) -> Failure {
    let sheet = dir.join("sheet.toml");
    std::fs::write(&sheet, format!("title = \"T\"\nproblems = [{problems}]\n")).unwrap();
    mdof_within(
        &[
            "sheet",
            sheet.to_str().unwrap(),
            "-o",
            dir.join("out/key").to_str().unwrap(),
            "--no-pdf",
        ],
        20,
    )
}

#[test]
fn a_sheet_reads_only_toml_problem_files_and_echoes_nothing_it_refuses() {
    let dir = scratch("sheet-files");
    for (listed, message) in [
        (
            "\"/etc/passwd\"",
            "`/etc/passwd` is not a problem file: problem files end in .toml",
        ),
        (
            "\"/proc/self/environ\"",
            "`/proc/self/environ` is not a problem file",
        ),
        ("\"/dev/zero\"", "`/dev/zero` is not a problem file"),
        ("\"sheet.toml\"", "the sheet lists itself"),
        ("\"./sheet.toml\"", "the sheet lists itself"),
        ("\"nowhere.toml\"", "no problem file at"),
        ("\".\"", "is a folder, not a problem file"),
    ] {
        let f = sheet_error(&dir, listed);
        refused(&f, message);
        assert!(f.stderr.contains("key `problems[0]`"), "{}", f.stderr);
        assert!(
            !f.stderr.contains("root:")
                && !f.stderr.contains("s3cr3t")
                && !f.stderr.contains("not valid TOML"),
            "{}",
            f.stderr
        );
    }
    #[cfg(unix)]
    {
        // a .toml link to a file that is not one
        let link = dir.join("passwd.toml");
        let _ = std::fs::remove_file(&link);
        std::os::unix::fs::symlink("/proc/self/environ", &link).unwrap();
        let f = sheet_error(&dir, "\"passwd.toml\"");
        refused(&f, "is not a problem file");
        assert!(!f.stderr.contains("s3cr3t"), "{}", f.stderr);
    }
    // a large .toml file is refused before it is read
    std::fs::write(dir.join("large.toml"), "#".repeat((1 << 20) + 1)).unwrap();
    let f = sheet_error(&dir, "\"large.toml\"");
    refused(&f, "more than the limit of 1 MiB");
    // paths outside the sheet's folder stay allowed
    let outside = format!(
        "\"{}/problems/three-sledges.toml\"",
        env!("CARGO_MANIFEST_DIR")
    );
    let f = sheet_error(&dir, &outside);
    assert_eq!(f.status, 0, "{}", f.stderr);
}

#[test]
fn a_sheet_and_a_problem_file_mistaken_for_each_other() {
    let root = env!("CARGO_MANIFEST_DIR");
    let f = mdof_within(
        &["solve", &format!("{root}/problems/sheets/tutorial-3.toml")],
        10,
    );
    refused(&f, "this is a sheet, not a problem file");
    let f = mdof_within(
        &[
            "sheet",
            &format!("{root}/problems/three-sledges.toml"),
            "-o",
            "/tmp/mdof-never",
        ],
        10,
    );
    refused(&f, "this is a problem file, not a sheet");
}

#[test]
fn an_unknown_entry_of_show() {
    let toml = SPRINGS.replace("coordinates =", "show = [\"energy\"]\ncoordinates =");
    let err = expect_error("show", &toml, "unknown entry of `show`", 2, 9, "show");
    assert!(err.contains("show = [\"energies\"]"), "{err}");
}

// The reproducers of issue 8: values that divide by zero, numbers floating point cannot
// hold, expansions beyond the exact layer's budget, energies undefined at the equilibrium.

#[test]
fn a_parameter_dividing_by_zero_even_unused() {
    let toml = SPRINGS.replace("k = \"1 N/m\"", "k = \"1 N/m\"\nz = \"0\"\nr = \"1/z\"");
    let err = expect_error(
        "zero-den",
        &toml,
        "the value of `r` divides by zero",
        7,
        5,
        "parameters.r",
    );
    assert!(err.contains("`z` is 0"), "{err}");
}

#[test]
fn a_section_of_zero_length_in_the_clamped_rotor() {
    let root = env!("CARGO_MANIFEST_DIR");
    let rotor = std::fs::read_to_string(format!("{root}/problems/clamped-rotor-three-discs.toml"))
        .unwrap()
        .replace("\"0.8 m\"", "\"0 m\"");
    let err = expect_error(
        "rotor-l0",
        &rotor,
        "the value of `k` divides by zero",
        15,
        15,
        "parameters.k.value",
    );
    assert!(err.contains("`L` is 0"), "{err}");
}

#[test]
fn values_beyond_floating_point() {
    let big = SPRINGS.replace("m = \"1 kg\"", "m = \"1e4000 kg\"");
    expect_error(
        "huge",
        &big,
        "the value of `m` is too large for the numeric solution (about 1e4000)",
        4,
        5,
        "parameters.m",
    );
    let small = SPRINGS.replace("m = \"1 kg\"", "m = \"1e-400 kg\"");
    expect_error(
        "tiny",
        &small,
        "the value of `m` is too small for the numeric solution (about 1e-400)",
        4,
        5,
        "parameters.m",
    );
}

#[test]
fn expansions_beyond_the_budget_are_refused_at_their_key() {
    for (i, k) in ["1e4000^100", "(1e4000^100)^3"].iter().enumerate() {
        let toml = SPRINGS.replace("k = \"1 N/m\"", &format!("k = \"{k}\""));
        expect_error(
            &format!("big-{i}"),
            &toml,
            "this expression is too large to expand exactly",
            5,
            6,
            "parameters.k",
        );
    }
    for (i, u) in [
        "((1e4000)^100)^100*x1^2",
        "((((2^100)^100)^100)^100)^100*x1^2",
    ]
    .iter()
    .enumerate()
    {
        let toml = SPRINGS.replace(
            "1/2*k*x1^2 + 1/2*k*(x1 - x2)^2",
            &format!("{u} + 1/2*k*(x1 - x2)^2"),
        );
        expect_error(
            &format!("big-energy-{i}"),
            &toml,
            "this expression is too large to expand exactly",
            8,
            14,
            "energies.potential",
        );
    }
    // p12 = (a + b)^4096 through a chain of parameters, even unused
    let chain: String = (1..=12)
        .map(|i| format!("p{i} = \"p{}^2\"\n", i - 1))
        .collect();
    let toml = SPRINGS.replace(
        "k = \"1 N/m\"",
        &format!("k = \"1 N/m\"\na = {{}}\nb = {{}}\np0 = \"a + b\"\n{chain}"),
    );
    let started = std::time::Instant::now();
    let (_, f) = run("chain", &toml);
    assert_eq!(f.status, 2, "{}", f.stderr);
    assert!(
        f.stderr.contains("is too large to expand exactly"),
        "{}",
        f.stderr
    );
    assert!(f.stderr.contains("(key `parameters.p"), "{}", f.stderr);
    assert!(started.elapsed().as_secs() < 10);
}

#[test]
fn velocities_in_a_denominator() {
    for (i, extra) in ["1/x1'", "x1'^-1"].iter().enumerate() {
        let toml = SPRINGS
            .replace(
                "kinetic = \"1/2*m*x1'^2 + 1/2*m*x2'^2\"",
                &format!("kinetic = \"1/2*x1'^2 + 1/2*x2'^2 + {extra}\""),
            )
            .replace("m = \"1 kg\"\nk = \"1 N/m\"", "k = \"1\"");
        expect_error(
            &format!("velocity-den-{i}"),
            &toml,
            "the kinetic energy is not defined at the equilibrium",
            6,
            11,
            "energies.kinetic",
        );
    }
}

#[test]
fn zero_bending_stiffness_with_matrix_iteration() {
    let toml = "title = \"t\"\n[parameters]\nm = \"1 kg\"\n[beam]\nsupport = \"cantilever\"\nlength = 1\nEI = \"0\"\nmasses = [{ at = 1, mass = \"m\" }, { at = 0.5, mass = \"m\" }]\n[matrix_iteration]\niterations = 2\n";
    expect_error(
        "ei0",
        toml,
        "the bending stiffness EI is zero",
        7,
        6,
        "beam.EI",
    );
}

#[test]
fn a_negative_shift_on_a_free_rotor() {
    let toml = "title = \"t\"\ncoordinates = [\"th1\", \"th2\", \"th3\"]\n[parameters]\nI1 = \"1\"\nI2 = \"1\"\nI3 = \"1\"\nk1 = \"1\"\nk2 = \"1\"\n[energies]\nkinetic = \"1/2*I1*th1'^2 + 1/2*I2*th2'^2 + 1/2*I3*th3'^2\"\npotential = \"1/2*k1*(th2-th1)^2 + 1/2*k2*(th3-th2)^2\"\n[matrix_iteration]\niterations = 2\nshift = -1\n";
    expect_error(
        "shift",
        toml,
        "K + s M is singular for this shift",
        12,
        1,
        "matrix_iteration",
    );
}
