//! Models given by Matrix Market files: the sparse modes against SciPy's `eigsh` and the
//! dense `eigh` (the numbers of scripts/sparse_reference.py, in tests/problems/large/), the
//! modal and direct receptances against SciPy's, rigid-body modes, the JSON against the
//! schema, every format, and every bad file refused with its line.

use mdof::{analyse, render, Problem};
use serde_json::Value;
use std::path::{Path, PathBuf};

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn reference() -> Value {
    let text = std::fs::read_to_string(root().join("tests/problems/large/reference.json")).unwrap();
    serde_json::from_str(&text).unwrap()
}

fn solve(name: &str) -> mdof::Analysis {
    let path = root().join("tests/problems/large").join(name);
    analyse(Problem::from_path(&path).expect("reads")).expect("solves")
}

fn close(a: f64, b: f64, rel: f64) -> bool {
    (a - b).abs() <= rel * b.abs().max(f64::MIN_POSITIVE)
}

#[test]
fn the_lowest_modes_are_scipys() {
    let a = solve("lattice.toml");
    let l = a.sparse().expect("a model given by files");
    let want: Vec<f64> = reference()["lattice"]["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(l.n, 480);
    assert_eq!(l.eigenvalues.len(), 12);
    for (got, want) in l.eigenvalues.iter().zip(&want) {
        assert!(close(*got, *want, 1e-9), "{got} against {want}");
    }
    assert!(l.residuals.iter().all(|r| *r < 1e-7), "{:?}", l.residuals);
    assert!(l.orthogonality < 1e-10);
    assert!(!l.effort.dense);
    // the exact layer was never reached
    assert!(a.lumped().is_none(), "no exact matrices");
}

#[test]
fn the_modes_and_receptances_of_a_2000_dof_lattice_are_the_dense_solutions() {
    let a = solve("lattice-2000.toml");
    let l = a.sparse().expect("a model given by files");
    let reference = &reference()["dense_2000"];
    assert_eq!(l.n, 2000);
    assert!(!l.effort.dense, "solved by the sparse route");
    let want: Vec<f64> = reference["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(l.eigenvalues.len(), 30);
    for (got, want) in l.eigenvalues.iter().zip(&want) {
        assert!(close(*got, *want, 1e-9), "{got} against {want}");
    }
    assert!(l.residuals.iter().all(|r| *r < 1e-7), "{:?}", l.residuals);
    let r = a.response().unwrap();
    let want: Vec<(f64, f64)> = reference["modal"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| (v[0].as_f64().unwrap(), v[1].as_f64().unwrap()))
        .collect();
    assert_eq!(r.frf.len(), 2);
    for (k, f) in r.frf.iter().enumerate() {
        let got = f.modal().unwrap();
        assert_eq!(got.len(), 5);
        for (w, h) in got.iter().enumerate() {
            let h = h.unwrap();
            let (re, im) = want[5 * k + w];
            let scale = (re * re + im * im).sqrt();
            assert!(
                ((h.re - re).powi(2) + (h.im - im).powi(2)).sqrt() <= 1e-9 * scale,
                "output {k} frequency {w}: {h:?} against {re} {im}"
            );
        }
    }
}

#[test]
fn the_receptances_are_scipys_by_both_routes() {
    let a = solve("lattice.toml");
    let r = a.response().unwrap();
    let reference = reference();
    let point = |v: &Value| (v[0].as_f64().unwrap(), v[1].as_f64().unwrap());
    let modal: Vec<(f64, f64)> = reference["lattice"]["modal"]
        .as_array()
        .unwrap()
        .iter()
        .map(point)
        .collect();
    let direct: Vec<(f64, f64)> = reference["lattice"]["direct"]
        .as_array()
        .unwrap()
        .iter()
        .map(point)
        .collect();
    assert_eq!(r.frf.len(), 2);
    for (k, f) in r.frf.iter().enumerate() {
        for (w, (hm, hd)) in f
            .modal()
            .unwrap()
            .iter()
            .zip(f.direct().unwrap())
            .enumerate()
        {
            let (hm, hd) = (hm.unwrap(), hd.unwrap());
            let (mr, mi) = modal[3 * k + w];
            let (dr, di) = direct[3 * k + w];
            let scale = (mr * mr + mi * mi).sqrt();
            assert!(
                ((hm.re - mr).powi(2) + (hm.im - mi).powi(2)).sqrt() <= 1e-6 * scale,
                "modal {k} {w}"
            );
            let scale = (dr * dr + di * di).sqrt();
            assert!(
                ((hd.re - dr).powi(2) + (hd.im - di).powi(2)).sqrt() <= 1e-9 * scale,
                "direct {k} {w}"
            );
        }
    }
    assert!(r.agreement.is_some());
}

#[test]
fn the_residual_flexibility_brings_the_modal_route_closer_to_the_direct() {
    let a = solve("lattice-sweep.toml");
    let x = a.sparse().unwrap().extras.as_ref().unwrap();
    assert_eq!(x.checks.len(), 3);
    let r = a.response().unwrap();
    for c in &x.checks {
        let uncorrected = c.uncorrected.as_ref().unwrap();
        for (k, (hm, hd)) in c.values.iter().enumerate() {
            let (hm, hd, hu) = (hm.unwrap(), hd.unwrap(), uncorrected[k].unwrap());
            assert!(
                (hm - hd).norm() < (hu - hd).norm(),
                "at {} rad/s, receptance {k}",
                c.omega
            );
        }
    }
    // below the first mode the static correction is most of the truncation error
    let first = &x.checks[0];
    assert!(first.difference.unwrap() < 1e-4, "{:?}", first.difference);
    assert_eq!(r.omegas.len(), 60);
    assert!(!r.peaks.is_empty());
}

#[test]
fn a_free_lattice_has_three_rigid_body_modes() {
    let a = solve("free.toml");
    let l = a.sparse().unwrap();
    let want: Vec<f64> = reference()["free"]["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|v| v.as_f64().unwrap())
        .collect();
    assert_eq!(&l.eigenvalues[..3], &[0.0, 0.0, 0.0]);
    assert!(a.modes()[..3].iter().all(|m| m.rigid));
    for (got, want) in l.eigenvalues[3..].iter().zip(&want[3..]) {
        assert!(close(*got, *want, 1e-9), "{got} against {want}");
    }
    assert!(l.residuals.iter().all(|r| *r < 1e-7), "{:?}", l.residuals);
}

#[test]
fn a_small_model_by_files_is_the_same_model_inline() {
    let dir = root().join("target/large-tests/inline");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("M.mtx"),
        "%%MatrixMarket matrix coordinate real general\n3 3 3\n1 1 2\n2 2 1\n3 3 2\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("K.mtx"),
        "%%MatrixMarket matrix coordinate real symmetric\n% the three sledges with k = 1\n3 3 5\n1 1 1\n2 1 -1\n2 2 2\n3 2 -1\n3 3 1\n",
    )
    .unwrap();
    std::fs::write(
        dir.join("sledges.toml"),
        "[matrices]\nmass = { file = \"M.mtx\" }\nstiffness = { file = \"K.mtx\" }\n[solve]\nmodes = 3\n",
    )
    .unwrap();
    let a = analyse(Problem::from_path(dir.join("sledges.toml")).unwrap()).unwrap();
    let l = a.sparse().unwrap();
    assert!(l.effort.dense);
    // 0, k/(2M), 5k/(2M) with M = 1, k = 1
    assert_eq!(l.eigenvalues[0], 0.0);
    assert!(close(l.eigenvalues[1], 0.5, 1e-12));
    assert!(close(l.eigenvalues[2], 2.5, 1e-12));
    let inline: Problem = "[matrices]\nmass = [[2, 0, 0], [0, 1, 0], [0, 0, 2]]\nstiffness = [[1, -1, 0], [-1, 2, -1], [0, -1, 1]]\n"
        .parse()
        .unwrap();
    let b = analyse(inline).unwrap();
    for (x, y) in a.modes().iter().zip(b.modes()) {
        assert!((x.eigenvalue.numeric.unwrap() - y.eigenvalue.numeric.unwrap()).abs() < 1e-12);
    }
    // the whole modes are in the JSON of a small model, scaled as the dense path scales them
    let json: Value = serde_json::from_str(&render::json(&a)).unwrap();
    let modes = json["mode_shapes"]["modes"].as_array().unwrap();
    let dense: Value = serde_json::from_str(&render::json(&b)).unwrap();
    for (x, y) in modes
        .iter()
        .zip(dense["mode_shapes"]["modes"].as_array().unwrap())
    {
        for (p, q) in x.as_array().unwrap().iter().zip(y.as_array().unwrap()) {
            assert!(
                (p.as_f64().unwrap() - q.as_f64().unwrap()).abs() < 1e-9,
                "{x} against {y}"
            );
        }
    }
}

#[test]
fn the_json_validates_and_holds_the_modes_at_the_outputs() {
    let schema: Value = serde_json::from_str(&mdof_report::json::schema()).unwrap();
    let validator = jsonschema::validator_for(&schema).expect("a valid schema");
    for name in ["lattice.toml", "lattice-sweep.toml", "free.toml"] {
        let a = solve(name);
        let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
        let errors: Vec<String> = validator
            .iter_errors(&v)
            .map(|e| format!("{e} at {}", e.instance_path()))
            .collect();
        assert!(errors.is_empty(), "{name}: {}", errors.join("\n"));
        assert_eq!(
            v["sparse"]["dof"].as_u64().unwrap() as usize,
            a.sparse().unwrap().n
        );
        assert!(v["notes"]
            .as_array()
            .unwrap()
            .iter()
            .any(|n| n["code"] == "numeric_only"));
        for format in [
            render::text(&a, 6),
            render::markdown(&a, 4),
            render::latex(&a, 4),
        ] {
            assert!(format.contains("Natural frequencies"), "{name}");
        }
    }
    let a = solve("lattice.toml");
    let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
    let rows = v["mode_shapes"]["at_outputs"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(rows[0]["coordinate"], "x480");
    assert_eq!(rows[0]["values"].as_array().unwrap().len(), 12);
    assert_eq!(v["response"]["frf"][0]["output"], "x480");
}

/// A problem with one bad matrix file: the message, and where it points.
fn refused(mtx: &str) -> String {
    let dir = root().join("target/large-tests/bad");
    std::fs::create_dir_all(&dir).unwrap();
    let id = format!(
        "{:x}",
        mtx.len() * 31 + mtx.bytes().map(usize::from).sum::<usize>()
    );
    let file = format!("bad-{id}.mtx");
    std::fs::write(dir.join(&file), mtx).unwrap();
    std::fs::write(
        dir.join("M.mtx"),
        "%%MatrixMarket matrix coordinate real symmetric\n3 3 3\n1 1 1\n2 2 1\n3 3 1\n",
    )
    .unwrap();
    let toml =
        format!("[matrices]\nmass = {{ file = \"M.mtx\" }}\nstiffness = {{ file = \"{file}\" }}\n");
    let path = dir.join(format!("problem-{id}.toml"));
    std::fs::write(&path, toml).unwrap();
    let d = Problem::from_path(&path).expect_err("refused");
    d.to_string()
        .replace(&format!("{}/", dir.display()), "")
        .replace(&file, "K.mtx")
}

#[test]
fn bad_files_are_refused_at_their_line() {
    let head = "%%MatrixMarket matrix coordinate real symmetric\n";
    let cases: &[(&str, &str, &str)] = &[
        (
            "%%MatrixMarket matrix array real general\n3 3\n",
            "the format is `array`",
            "K.mtx:1:",
        ),
        ("3 3 3\n", "not a Matrix Market file", "K.mtx:1:1"),
        (
            &format!("{head}3 4 1\n1 1 1\n"),
            "the matrix is 3 x 4",
            "K.mtx:2:",
        ),
        (
            &format!("{head}3 3 2\n1 1 1\n2 2 nan\n"),
            "entry 2 (2, 2) is `nan`, not a finite number",
            "K.mtx:4:5",
        ),
        (
            &format!("{head}3 3 2\n1 1 1\n2 2 inf\n"),
            "not a finite number",
            "K.mtx:4:5",
        ),
        (
            &format!("{head}3 3 2\n1 1 1\n4 2 1\n"),
            "row 4 is outside the 3 x 3 matrix",
            "K.mtx:4:1",
        ),
        (
            &format!("{head}3 3 2\n1 1 1\n1 2 1\n"),
            "above the diagonal",
            "K.mtx:4:",
        ),
        (
            &format!("{head}3 3 2\n1 1 1\n2 2 x\n"),
            "`x` is not a number",
            "K.mtx:4:5",
        ),
        (
            &format!("{head}3 3 3\n1 1 1\n2 2 1\n"),
            "has 2 entries, fewer than the 3",
            "K.mtx",
        ),
        (
            &format!("{head}3 3 2\n1 1 1\n2 2 1\n3 3 1\n"),
            "more entries than the 2",
            "K.mtx:5:",
        ),
        (
            &format!("{head}3 3 2\n1 1 1 1\n"),
            "entry 1 has 4 fields",
            "K.mtx:3:",
        ),
        // issue 22: the size line bounded before anything is allocated
        (
            &format!("{head}18446744073709551615 18446744073709551615 1\n1 1 1\n"),
            "declares 18446744073709551615 x 18446744073709551615, but the mass matrix is 3 x 3",
            "K.mtx",
        ),
        (
            &format!("{head}1000000000 1000000000 1000000000\n1 1 1\n"),
            "declares 1000000000 entries, but a file of 87 bytes holds at most 14",
            "K.mtx",
        ),
        (
            &format!("{head}3 3 3\n1 1 1\n2 2 1\n2 1 -1\n"),
            "row 3 of `K.mtx` is empty: degree of freedom x3 has no entry",
            "K.mtx",
        ),
        (
            &format!("{head}3 3 1\n1 1 1\n"),
            "declares 3 x 3 with 1 entries: they cannot fill every row",
            "K.mtx",
        ),
        (
            &format!("{head}3 3 3\n1 1 1{}\n2 2 1\n3 3 1\n", " ".repeat(5000)),
            "line 3 of `K.mtx` is longer than 1024 bytes",
            "K.mtx",
        ),
        (
            "%%MatrixMarket matrix coordinate real general\n3 3 4\n1 1 2\n2 1 -1\n1 2 -1.5\n3 3 1\n",
            "not symmetric: entry (1, 2) is -1.5 but entry (2, 1) is -1",
            "K.mtx:5:",
        ),
        (
            &format!("{head}2 2 2\n1 1 1\n2 2 1\n"),
            "is 2 x 2 but the mass matrix `M.mtx` is 3 x 3",
            "problem-",
        ),
        ("", "is empty", "K.mtx"),
    ];
    for (text, message, place) in cases {
        let shown = refused(text);
        assert!(shown.contains(message), "{shown}\nwants: {message}");
        assert!(shown.contains(place), "{shown}\nwants: {place}");
        assert!(shown.contains("help:"), "{shown}");
    }
}

#[test]
fn what_a_model_by_files_cannot_have_is_refused() {
    let dir = root().join("tests/problems/large");
    let base =
        "[matrices]\nmass = { file = \"free-M.mtx\" }\nstiffness = { file = \"free-K.mtx\" }\n";
    let cases = [
        (
            "[equilibrium]\nx1 = \"0\"\n",
            "`equilibrium` is not available",
        ),
        ("coordinates = [\"a\"]\n", "names its coordinates x1, x2"),
        ("[response]\ninputs = [\"x1\"]\n", "needs `outputs`"),
        (
            "[solve]\nmodes = 0\n",
            "`solve.modes` must be a whole number from 1",
        ),
        (
            "[response]\ninputs = [\"x1\"]\noutputs = [\"x9999\"]\n",
            "`x9999` is not a coordinate",
        ),
    ];
    for (extra, message) in cases {
        let text = if extra.starts_with("coordinates") {
            format!("{extra}{base}")
        } else {
            format!("{base}{extra}")
        };
        let path = dir.join("refused.toml");
        let source = mdof_input::diagnostic::Source::new(path.to_string_lossy(), text);
        let d = Problem::parse(source).expect_err("refused");
        assert!(d.to_string().contains(message), "{d}\nwants: {message}");
    }
    let inline = "[matrices]\nmass = [[1]]\nstiffness = [[1]]\n[response]\ninputs = [\"x1\"]\nresidual_flexibility = true\n";
    let d = inline.parse::<Problem>().expect_err("refused");
    assert!(
        d.to_string()
            .contains("for models given by Matrix Market files"),
        "{d}"
    );
}

#[test]
fn paths_are_relative_to_the_problem_file() {
    let d = Problem::from_path(Path::new("tests/problems/large/../large/free.toml"));
    assert!(d.is_ok());
}

#[test]
fn every_mode_is_written_to_a_matrix_market_array_on_request() {
    let dir = std::env::temp_dir().join(format!("mdof-modes-out-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let out = dir.join("modes.mtx");
    let problem = root().join("tests/problems/large/lattice.toml");
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args([
            "solve",
            problem.to_str().unwrap(),
            "--format",
            "json",
            "--modes-out",
        ])
        .arg(&out)
        .output()
        .unwrap();
    assert!(
        run.status.success(),
        "{}",
        String::from_utf8_lossy(&run.stderr)
    );
    let json: Value = serde_json::from_slice(&run.stdout).unwrap();
    let text = std::fs::read_to_string(&out).unwrap();
    let mut lines = text
        .lines()
        .filter(|l| !l.starts_with('%') || l.starts_with("%%"));
    assert_eq!(
        lines.next(),
        Some("%%MatrixMarket matrix array real general")
    );
    let size: Vec<usize> = lines
        .next()
        .unwrap()
        .split_whitespace()
        .map(|x| x.parse().unwrap())
        .collect();
    let values: Vec<f64> = lines.map(|l| l.parse().unwrap()).collect();
    let modes = json["mode_shapes"]["modes"].as_array().unwrap();
    assert_eq!(size, vec![480, modes.len()]);
    assert_eq!(values.len(), 480 * modes.len());
    for (r, mode) in modes.iter().enumerate() {
        for (i, x) in mode.as_array().unwrap().iter().enumerate() {
            // column by column, each value read back to the same double
            assert_eq!(
                values[r * 480 + i],
                x.as_f64().unwrap(),
                "mode {} at {}",
                r + 1,
                i + 1
            );
        }
    }
    // a problem with exact matrices has its modes in the JSON instead
    let run = std::process::Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args([
            "solve",
            root().join("problems/three-sledges.toml").to_str().unwrap(),
            "--modes-out",
        ])
        .arg(dir.join("x.mtx"))
        .output()
        .unwrap();
    assert_eq!(run.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&run.stderr)
        .contains("--modes-out is for models given by Matrix Market files"));
    std::fs::remove_dir_all(&dir).unwrap();
}

/// A model by files written to `target/large-tests/NAME/`: M and K as (row, column, value)
/// lists of the lower triangle, and the rest of the problem file; the analysis or its error.
fn by_files(
    name: &str,
    n: usize,
    mass: &[(usize, usize, f64)],
    stiffness: &[(usize, usize, f64)],
    rest: &str,
) -> Result<mdof::Analysis, String> {
    let path = files(name, n, mass, stiffness, rest);
    let problem = Problem::from_path(&path).map_err(|d| d.to_string())?;
    analyse(problem).map_err(|e| mdof_input::diagnostic::Diagnostic::from(e).to_string())
}

/// The problem file and its two Matrix Market files under target/large-tests/NAME/.
fn files(
    name: &str,
    n: usize,
    mass: &[(usize, usize, f64)],
    stiffness: &[(usize, usize, f64)],
    rest: &str,
) -> PathBuf {
    let dir = root().join("target/large-tests").join(name);
    std::fs::create_dir_all(&dir).unwrap();
    let mtx = |entries: &[(usize, usize, f64)]| {
        let mut out = format!(
            "%%MatrixMarket matrix coordinate real symmetric\n{n} {n} {}\n",
            entries.len()
        );
        for (i, j, v) in entries {
            out.push_str(&format!("{i} {j} {v:e}\n"));
        }
        out
    };
    std::fs::write(dir.join("M.mtx"), mtx(mass)).unwrap();
    std::fs::write(dir.join("K.mtx"), mtx(stiffness)).unwrap();
    let path = dir.join("problem.toml");
    std::fs::write(
        &path,
        format!("title = \"{name}\"\n[matrices]\nmass = {{ file = \"M.mtx\" }}\nstiffness = {{ file = \"K.mtx\" }}\n{rest}"),
    )
    .unwrap();
    path
}

fn diagonal(values: &[f64]) -> Vec<(usize, usize, f64)> {
    values
        .iter()
        .enumerate()
        .map(|(i, &v)| (i + 1, i + 1, v))
        .collect()
}

/// A fixed-free chain of n unit masses on unit springs, one diagonal entry of K lowered by
/// `dip`: (the lower triangle of K).
fn chain_with_dip(n: usize, at: usize, dip: f64) -> Vec<(usize, usize, f64)> {
    let mut k = Vec::new();
    for j in 1..=n {
        k.push((j, j, if j == at { 2.0 - dip } else { 2.0 }));
        if j < n {
            k.push((j + 1, j, -1.0));
        }
    }
    k
}

#[test]
fn an_indefinite_stiffness_gives_its_negative_eigenvalues_not_the_nearest_to_zero() {
    // issue 22: diag(-5, 1, 1, 1), modes = 2 listed 1 and 1 as "the lowest"
    let a = by_files(
        "indefinite-4",
        4,
        &diagonal(&[1.0; 4]),
        &diagonal(&[-5.0, 1.0, 1.0, 1.0]),
        "[solve]\nmodes = 2\n",
    )
    .unwrap();
    let s = a.sparse().unwrap();
    assert_eq!(s.eigenvalues.len(), 2);
    assert!(
        (s.eigenvalues[0] + 5.0).abs() < 1e-12,
        "{:?}",
        s.eigenvalues
    );
    assert!(
        (s.eigenvalues[1] - 1.0).abs() < 1e-12,
        "{:?}",
        s.eigenvalues
    );
    assert_eq!(s.below_zero, 1);
    assert_eq!(s.stability.stable, Some(false));
    let text = render::text(&a, 6);
    assert!(text.contains("K is not positive semi-definite"), "{text}");
    assert!(text.contains("1 eigenvalue omega^2 is negative"), "{text}");
    // issue 24: the unstable mode's frequencies are null, with the note at their path
    let v: Value = serde_json::from_str(&render::json(&a)).unwrap();
    assert!(v["natural_frequencies"][0]["rad_per_s"].is_null());
    let gaps = mdof_report::json::unexplained(&v);
    assert!(
        !gaps.iter().any(|g| g.starts_with("natural_frequencies")),
        "{gaps:?}"
    );
    let unstable = v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .find(|n| n["code"] == "unstable" && n["path"] == "natural_frequencies");
    assert!(unstable.is_some(), "{}", v["notes"]);
    // 2,000 degrees of freedom (Lanczos): the "5 lowest" started at 4.9e-6, the lowest
    // being about -52.04 (numpy.linalg.eigvalsh: -52.0370243, 9.85024438e-06, ...)
    let n = 2000;
    let a = by_files(
        "indefinite-2000",
        n,
        &diagonal(&vec![1.0; n]),
        &chain_with_dip(n, 1001, 54.0),
        "[solve]\nmodes = 5\n",
    )
    .unwrap();
    let s = a.sparse().unwrap();
    assert!(!s.effort.dense);
    let want = [
        -52.037_024_3,
        9.850_244_38e-6,
        9.869_968_60e-6,
        3.940_088_05e-5,
        3.947_977_70e-5,
    ];
    for (got, want) in s.eigenvalues.iter().zip(want) {
        assert!(
            (got - want).abs() <= 1e-8 * want.abs(),
            "{got} against {want}"
        );
    }
    assert_eq!(s.below_zero, 1);
    assert_eq!(s.stability.unstable_modes, vec![1]);
    assert!(s.residuals.iter().all(|r| *r < 1e-6), "{:?}", s.residuals);
}

#[test]
fn more_negative_eigenvalues_than_modes_asked_are_all_counted() {
    // three dips: three unstable modes, two asked
    let n = 300;
    let mut k = chain_with_dip(n, 50, 10.0);
    for e in &mut k {
        if e.0 == e.1 && (e.0 == 150 || e.0 == 250) {
            e.2 -= 20.0 + e.0 as f64 / 50.0;
        }
    }
    let a = by_files(
        "three-unstable",
        n,
        &diagonal(&vec![1.0; n]),
        &k,
        "[solve]\nmodes = 2\n",
    )
    .unwrap();
    let s = a.sparse().unwrap();
    assert_eq!(s.below_zero, 3);
    assert!(
        s.eigenvalues.iter().all(|l| *l < -5.0),
        "{:?}",
        s.eigenvalues
    );
    let text = render::text(&a, 6);
    assert!(
        text.contains("3 eigenvalues omega^2 are negative"),
        "{text}"
    );
    assert!(text.contains("2 of them are found here"), "{text}");
}

#[test]
fn a_mass_matrix_that_is_not_positive_definite_is_refused() {
    // the trace is positive, one mass negative: found by the inertia of M's LDL^T
    let n = 300;
    let mut m = vec![1.0; n];
    m[120] = -0.5;
    let e = by_files(
        "negative-mass",
        n,
        &diagonal(&m),
        &chain_with_dip(n, 1, 0.0),
        "[solve]\nmodes = 3\n",
    )
    .unwrap_err();
    assert!(
        e.contains("the mass matrix is not positive definite"),
        "{e}"
    );
    assert!(e.contains("M.mtx"), "{e}");
}

#[test]
fn a_mass_file_cannot_make_the_reader_allocate_what_it_does_not_hold() {
    let dir = root().join("target/large-tests/mass-sizes");
    std::fs::create_dir_all(&dir).unwrap();
    std::fs::write(
        dir.join("K.mtx"),
        "%%MatrixMarket matrix coordinate real symmetric\n1 1 1\n1 1 1\n",
    )
    .unwrap();
    let head = "%%MatrixMarket matrix coordinate real symmetric\n";
    for (text, message) in [
        // status 101 (index out of bounds) before
        (
            format!("{head}18446744073709551615 18446744073709551615 1\n1 1 1\n"),
            "cannot fill every row",
        ),
        // a 78-byte file declaring 1e9 rows aborted allocating 8 GB
        (
            format!("{head}1000000000 1000000000 1000000000\n1 1 1\n"),
            "holds at most",
        ),
        // 3e7 rows with one entry took 15.5 s and 5.4 GB
        (
            format!("{head}30000000 30000000 1\n1 1 1\n"),
            "cannot fill every row",
        ),
    ] {
        std::fs::write(dir.join("M.mtx"), &text).unwrap();
        std::fs::write(
            dir.join("p.toml"),
            "[matrices]\nmass = { file = \"M.mtx\" }\nstiffness = { file = \"K.mtx\" }\n",
        )
        .unwrap();
        let started = std::time::Instant::now();
        let d = Problem::from_path(dir.join("p.toml"))
            .expect_err("refused")
            .to_string();
        assert!(d.contains(message), "{d}\nwants: {message}");
        assert!(d.contains("key `matrices.mass.file`"), "{d}");
        assert!(started.elapsed() < std::time::Duration::from_secs(2));
    }
}

#[test]
fn a_sparse_solution_too_large_for_memory_is_refused_before_it_is_allocated() {
    // 60,000 degrees of freedom and 1000 modes: a Lanczos basis of about 3.4 GB, past the
    // 2 GiB an analysis may hold (and the 3 GiB address space of a command, where it
    // aborted)
    let n = 60_000;
    let started = std::time::Instant::now();
    let e = by_files(
        "too-many-modes",
        n,
        &diagonal(&vec![1.0; n]),
        &chain_with_dip(n, 1, 0.0),
        "[solve]\nmodes = 1000\n",
    )
    .unwrap_err();
    assert!(
        e.contains("needs more memory than an analysis may hold"),
        "{e}"
    );
    assert!(e.contains("ask for fewer modes"), "{e}");
    assert!(e.contains("mdof solve --memory"), "{e}");
    assert!(started.elapsed() < std::time::Duration::from_secs(60));
}

#[test]
fn the_memory_an_analysis_may_hold_is_the_commands_to_set() {
    // 60,000 degrees of freedom and 300 modes: about 1.3 GB, within the default 2 GiB but
    // past the 1 GiB asked for, so refused at once, before anything is allocated
    let n = 60_000;
    let path = files(
        "memory-asked",
        n,
        &diagonal(&vec![1.0; n]),
        &chain_with_dip(n, 1, 0.0),
        "[solve]\nmodes = 300\n",
    );
    let run = |extra: &[&str]| {
        std::process::Command::new(env!("CARGO_BIN_EXE_mdof"))
            .arg("solve")
            .arg(&path)
            .args(extra)
            .output()
            .unwrap()
    };
    let out = run(&["--memory", "1", "--format", "json"]);
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("needs more memory than an analysis may hold"),
        "{err}"
    );
    assert!(err.contains("--memory"), "{err}");
    // nothing under a GiB, nor an amount past what the option takes
    for bad in ["0", "5000", "lots"] {
        let out = run(&["--memory", bad]);
        assert_eq!(out.status.code(), Some(2), "--memory {bad}");
    }
}
