//! Whatever problem file is written, the pipeline gives a solution or an error, never a panic.

#[test]
fn arbitrary_problem_files_never_panic() {
    use mdof_input::diagnostic::Source;
    use mdof_input::Problem;
    // one alternative from each group, in order: many valid files and many broken ones
    let groups: &[&[&str]] = &[
        &["title = \"t\"\n", ""],
        &["coordinates = [\"x\", \"y\"]\n", "coordinates = [\"x\"]\n", "coordinates = []\n", ""],
        &["[parameters]\nm = \"1 kg\"\nk = \"2 N/m\"\n", "[parameters]\nm = {}\nk = -1\n", "[parameters]\nm = \"0 kg\"\nk = \"k\"\n"],
        &[
            "[energies]\nkinetic = \"1/2*m*x'^2 + 1/2*m*y'^2\"\npotential = \"1/2*k*x^2 + 1/2*k*(x - y)^2\"\n",
            "[energies]\nkinetic = \"1/2*m*x'^2\"\npotential = \"k/x + cos(x)\"\n",
            "[energies]\nkinetic = \"1/2*m*x'^2 + 1/2*m*y'^2\"\npotential = \"-m*cos(x) - m*cos(y)\"\n",
            "[matrices]\nmass = [[\"m\", 0], [0, \"m\"]]\nstiffness = [[\"2*k\", \"-k\"], [\"-k\", \"k\"]]\n",
            "[matrices]\nmass = [[1, 0], [0, 1]]\nflexibility = [[1, 1], [1, 1]]\n",
            "[matrices]\nmass = [[\"m\"]]\nstiffness = [[0]]\n",
            "[beam]\nsupport = \"cantilever\"\nlength = 1\nEI = \"k\"\nmasses = [{ at = 1, mass = \"m\" }, { at = 0.5, mass = \"m\" }]\n",
            "[beam]\nsupport = \"clamped-clamped\"\nlength = 2\nEI = 1\ndistributed_mass = \"m\"\nstations = 2\n",
        ],
        &["", "[equilibrium]\nx = \"0\"\n", "[equilibrium]\nx = \"1\"\n"],
        &["", "[matrix_iteration]\niterations = 3\n", "[matrix_iteration]\nmodes = 2\nhighest = true\n", "[matrix_iteration]\nstart = [1, -1]\n"],
        &["", "[dunkerley]\n", "[rayleigh]\ntrial = \"static\"\n", "[rayleigh]\ntrial = [1, 2]\n", "[whirling]\n"],
        &["", "[solve]\noperating_speed = \"1 Hz\"\nnormalise = \"mass\"\n"],
    ];
    let mut state: u64 = 0x2545_F491_4F6C_DD1D;
    let mut analysed = 0;
    for _ in 0..300 {
        let mut text = String::new();
        for g in groups {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            text.push_str(g[(state % g.len() as u64) as usize]);
        }
        let result = std::panic::catch_unwind(|| {
            match Problem::parse(Source::new("fuzz.toml", text.as_str())) {
                Ok(p) => mdof_analysis::analyse(p)
                    .map(|a| {
                        let _ = mdof::render::json(&a);
                        let _ = mdof::render::latex(&a, 4);
                        let _ = mdof::render::text(&a, 6);
                    })
                    .is_ok(),
                Err(_) => false,
            }
        });
        match result {
            Ok(true) => analysed += 1,
            Ok(false) => {}
            Err(_) => panic!("panicked on:\n{text}"),
        }
    }
    assert!(
        analysed > 10,
        "too few files were valid to exercise the pipeline: {analysed}"
    );
}

/// Runs `mdof solve` on a file with a time limit and a memory limit (2 GiB of address
/// space, the worker's reserved stack included): its exit status, stdout, stderr and how
/// long it took; None when it had to be killed.
fn solve_bounded(
    path: &std::path::Path,
    format: &str,
    limit: std::time::Duration,
) -> Option<(i32, String, String, std::time::Duration)> {
    use std::io::Read;
    use std::process::{Command, Stdio};
    let started = std::time::Instant::now();
    let out_path = path.with_extension("out");
    let out_file = std::fs::File::create(&out_path).unwrap();
    let mut child = Command::new("sh")
        .arg("-c")
        .arg("ulimit -v 2097152; exec \"$0\" solve \"$1\" --format \"$2\"")
        .arg(env!("CARGO_BIN_EXE_mdof"))
        .arg(path)
        .arg(format)
        .stdout(out_file)
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    loop {
        if let Some(status) = child.try_wait().unwrap() {
            let mut err = String::new();
            child
                .stderr
                .take()
                .unwrap()
                .read_to_string(&mut err)
                .unwrap();
            let out = String::from_utf8_lossy(&std::fs::read(&out_path).unwrap()).into_owned();
            return Some((status.code().unwrap_or(-1), out, err, started.elapsed()));
        }
        if started.elapsed() > limit {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(std::time::Duration::from_millis(5));
    }
}

/// Seconds of a release build in the time of this build (a debug build is about ten
/// times slower).
fn seconds(release: u64) -> std::time::Duration {
    std::time::Duration::from_secs(if cfg!(debug_assertions) {
        release * 10
    } else {
        release
    })
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-never-panic-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    dir.join(name)
}

/// Solved within `seconds` (of a release build), with status 0: the JSON.
fn solves_within(name: &str, toml: &str, release_seconds: u64) -> String {
    let path = scratch(name);
    std::fs::write(&path, toml).unwrap();
    let limit = seconds(release_seconds);
    let (status, out, err, _) = solve_bounded(&path, "json", limit)
        .unwrap_or_else(|| panic!("{name} did not finish in {limit:?}"));
    assert_eq!(status, 0, "{name}: {err}");
    out
}

/// The free rotor: three discs with distinct parameter names, matrix iteration.
const FREE_ROTOR: &str = "title = \"t\"\ncoordinates = [\"th1\", \"th2\", \"th3\"]\n[parameters]\nI1 = \"1\"\nI2 = \"1\"\nI3 = \"1\"\nk1 = \"1\"\nk2 = \"1\"\n[energies]\nkinetic = \"1/2*I1*th1'^2 + 1/2*I2*th2'^2 + 1/2*I3*th3'^2\"\npotential = \"1/2*k1*(th2-th1)^2 + 1/2*k2*(th3-th2)^2\"\n[matrix_iteration]\n";

#[test]
fn matrix_iteration_on_a_free_system_returns() {
    for (i, tail) in ["iterations = 2\n", "iterations = 1\n", "tolerance = 1e-6\n"]
        .iter()
        .enumerate()
    {
        let json = solves_within(
            &format!("free-{i}.toml"),
            &format!("{FREE_ROTOR}{tail}"),
            10,
        );
        assert!(json.contains("\"matrix_iteration\""), "{json}");
    }
    let symbolic = FREE_ROTOR.replace(" = \"1\"", " = {}");
    solves_within(
        "free-symbolic.toml",
        &format!("{symbolic}iterations = 2\n"),
        10,
    );
}

/// A chain whose masses and springs are sums of several of many symbols.
fn many_symbol_chain(masses: &[&str], springs: &[&str]) -> String {
    let mut names: Vec<char> = masses
        .iter()
        .chain(springs)
        .flat_map(|s| s.chars())
        .filter(|c| c.is_ascii_lowercase())
        .collect();
    names.sort_unstable();
    names.dedup();
    let n = masses.len();
    let coords: Vec<String> = (1..=n).map(|i| format!("\"x{i}\"")).collect();
    let kinetic: Vec<String> = masses
        .iter()
        .enumerate()
        .map(|(i, m)| format!("1/2*({m})*x{}'^2", i + 1))
        .collect();
    let mut potential = vec![format!("1/2*({})*x1^2", springs[0])];
    for (i, k) in springs.iter().enumerate().skip(1) {
        potential.push(if i < n {
            format!("1/2*({k})*(x{} - x{})^2", i + 1, i)
        } else {
            format!("1/2*({k})*x{n}^2")
        });
    }
    let params: String = names.iter().map(|c| format!("{c} = {{}}\n")).collect();
    format!("title = \"t\"\ncoordinates = [{}]\n[parameters]\n{params}[energies]\nkinetic = \"{}\"\npotential = \"{}\"\n", coords.join(", "), kinetic.join(" + "), potential.join(" + "))
}

#[test]
fn many_symbol_chains_finish_with_their_frequency_equation() {
    // the 2-mass chain, and one with 20 symbols
    let two = many_symbol_chain(
        &["s + e + p", "3*d + a + f + z"],
        &["3*g + f + p + a", "v + b + f + w", "a + u + z + 3*g"],
    );
    let json = solves_within("sym-2.toml", &two, 10);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let roots = v["eigenvalues"].as_array().unwrap();
    assert_eq!(roots.len(), 2);
    // the closed-form roots of the quadratic, checked against SymPy by scripts/many_symbols.py
    assert!(
        roots
            .iter()
            .all(|r| r["exact"].as_str().is_some_and(|e| e.contains("sqrt("))),
        "{json}"
    );
    let wide = many_symbol_chain(
        &["s + e + p + h", "3*d + y + f + z"],
        &["3*g + l + p + a", "v + b + n + w", "o + u + q + r + c"],
    );
    solves_within("sym-20.toml", &wide, 10);
    let four = many_symbol_chain(
        &["s + e + p", "3*d + a + f", "h + y + l", "n + o + q"],
        &["3*g + f + p", "v + b + f", "a + u + z", "r + k + c"],
    );
    let json = solves_within("sym-4.toml", &four, 10);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    assert!(
        v["characteristic_polynomial"]["expanded"]
            .as_str()
            .is_some_and(|s| s.len() > 100),
        "{json}"
    );
}

#[test]
fn over_budget_exact_work_is_cut_with_a_note() {
    // eight masses, each mass and spring a sum of three of sixteen symbols
    let masses = [
        "a + b + c",
        "d + e + f",
        "g + h + l",
        "n + o + p",
        "q + r + s",
        "u + v + w",
        "a + e + z",
        "b + h + q",
    ];
    let springs = [
        "c + d + g",
        "f + l + n",
        "o + r + u",
        "p + s + w",
        "v + z + a",
        "e + q + b",
        "h + c + d",
        "g + l + o",
    ];
    let json = solves_within("sym-8.toml", &many_symbol_chain(&masses, &springs), 15);
    let v: serde_json::Value = serde_json::from_str(&json).unwrap();
    let notes = v["notes"].as_array().unwrap();
    assert!(
        notes.iter().any(|n| n["code"] == "budget_exceeded"
            && n["message"].as_str().unwrap().contains("work budget")),
        "{json}"
    );
    assert!(
        v["mass_matrix"].is_array() || v["mass_matrix"].is_object(),
        "{json}"
    );
}

/// The library's problem files, mutated at random (numbers made extreme, lines dropped or
/// repeated, operators and powers changed, bytes inserted), run through the binary with a
/// time and memory limit: every run ends with status 0, 1 or 2 and no internal error.
#[test]
fn mutated_library_problems_never_hang_abort_or_panic() {
    use proptest::prelude::*;
    use proptest::test_runner::{Config, TestRunner};
    let root = env!("CARGO_MANIFEST_DIR");
    let mut files: Vec<String> = std::fs::read_dir(format!("{root}/problems"))
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| std::fs::read_to_string(p).unwrap())
        .collect();
    files.sort();
    const REPLACEMENTS: &[&str] = &[
        "0",
        "-1",
        "1e308",
        "1e-400",
        "1e4000",
        "0 m",
        "1/0",
        "x1'",
        "(a+b+c)^60",
        "2^100^100",
        "\"",
        "[",
        "{}",
        "1e4000^100",
    ];
    let mutation = (
        0usize..files.len(),
        0usize..6,
        any::<u32>(),
        0usize..REPLACEMENTS.len(),
    );
    let mut runner = TestRunner::new(Config {
        cases: 40,
        failure_persistence: None,
        ..Config::default()
    });
    let count = std::sync::atomic::AtomicUsize::new(0);
    runner
        .run(&mutation, |(f, kind, at, r)| {
            let text = &files[f];
            let lines: Vec<&str> = text.lines().collect();
            let line = at as usize % lines.len();
            let mut out: Vec<String> = lines.iter().map(|s| s.to_string()).collect();
            let positions: Vec<usize> = text
                .char_indices()
                .filter(|(_, c)| c.is_ascii_digit())
                .map(|(i, _)| i)
                .collect();
            let mutated = match kind {
                0 if !positions.is_empty() => {
                    let p = positions[at as usize % positions.len()];
                    format!("{}{}{}", &text[..p], REPLACEMENTS[r], &text[p + 1..])
                }
                1 => {
                    out.remove(line);
                    out.join("\n")
                }
                2 => {
                    let copy = out[line].clone();
                    out.insert(line, copy);
                    out.join("\n")
                }
                3 => text.replacen('*', ["^", "/", "+", "-"][r % 4], 1 + at as usize % 3),
                4 => text.replace("^2", ["^100", "^-1", "^0", "^(1/3)"][r % 4]),
                _ => {
                    let p = text
                        .char_indices()
                        .map(|(i, _)| i)
                        .nth(at as usize % text.chars().count())
                        .unwrap_or(0);
                    format!("{}{}{}", &text[..p], REPLACEMENTS[r], &text[p..])
                }
            };
            let n = count.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
            let path = scratch(&format!("mutant-{n}.toml"));
            std::fs::write(&path, &mutated).unwrap();
            let format = ["json", "text", "md", "tex"][n % 4];
            match solve_bounded(&path, format, seconds(20)) {
                None => Err(TestCaseError::fail(format!("hung:\n{mutated}"))),
                Some((status, _, err, _))
                    if ![0, 1, 2].contains(&status) || err.contains("internal error") =>
                {
                    Err(TestCaseError::fail(format!(
                        "status {status}, {err}\non:\n{mutated}"
                    )))
                }
                Some(_) => Ok(()),
            }
        })
        .unwrap();
}

/// issue 22: reading was quadratic in places (43.5 s for a chain of 50,000 parameters,
/// 13.8 s for 60,000 values of a variant); both are linear now (about 2 s and 1 s in a
/// release build), and a quadratic reading would be far over these bounds. A debug build
/// reads a chain of 5,000 (the 4 s deadline of one expression would cut 50,000 there).
#[test]
fn long_parameter_chains_and_variant_lists_are_read_in_linear_time() {
    let n = if cfg!(debug_assertions) {
        5_000
    } else {
        50_000
    };
    let mut chain = String::from("title = \"links\"\ncoordinates = [\"x1\"]\n\n[parameters]\nm = \"1 kg\"\nk = \"100 N/m\"\nq = \"1/(p0 - 1)\"\n");
    for i in 0..n - 1 {
        chain.push_str(&format!("p{i} = \"p{}\"\n", i + 1));
    }
    chain.push_str(&format!(
        "p{} = \"1\"\n\n[energies]\nkinetic = \"1/2*m*x1'^2\"\npotential = \"1/2*k*x1^2\"\n",
        n - 1
    ));
    let values: Vec<String> = (1..=60_000).map(|v| format!("\"{v} kg\"")).collect();
    let variants = format!(
        "title = \"t\"\ncoordinates = [\"x1\"]\n[parameters]\nm = \"2 kg\"\nk = \"100 N/m\"\n[energies]\nkinetic = \"1/2*m*x1'^2\"\npotential = \"1/2*k*x1^2\"\n[variants]\nm = [{}, \"7 kg\"]\n",
        values.join(", ")
    );
    for (name, text, message, release_seconds) in [
        ("chain.toml", chain, "the value of `q` divides by zero", 8),
        ("values.toml", variants, "`7 kg` is listed twice", 5),
    ] {
        let path = scratch(name);
        std::fs::write(&path, text).unwrap();
        let limit = seconds(release_seconds);
        let (status, _, err, took) = solve_bounded(&path, "text", limit)
            .unwrap_or_else(|| panic!("{name} was not read in {limit:?}"));
        assert_eq!(status, 2, "{err}");
        assert!(err.contains(message), "{err}");
        println!("{name}: {took:?}");
    }
}
