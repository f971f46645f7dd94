//! The command line: `mdof solve` in text and JSON, output files, exit statuses.

use crate::common;
use common::ex;
use serde_json::Value;
use std::process::Command;

fn mdof(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(args)
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn json(problem: &str) -> Value {
    let (status, out, err) = mdof(&[
        "solve",
        &format!("problems/{problem}.toml"),
        "--format",
        "json",
    ]);
    assert_eq!(status, 0, "{err}");
    serde_json::from_str(&out).unwrap()
}

fn strings(v: &Value) -> Vec<String> {
    v.as_array()
        .unwrap()
        .iter()
        .map(|x| x.as_str().unwrap().to_string())
        .collect()
}

#[test]
fn json_schema_for_the_three_sledges() {
    let v = json("three-sledges");
    assert_eq!(v["schema"], "mdof.solution/2");
    assert_eq!(v["title"], "Three sledges on ice");
    assert_eq!(strings(&v["coordinates"]), ["x1", "x2", "x3"]);
    assert_eq!(strings(&v["mass_matrix"][0]), ["2*M", "0", "0"]);
    assert_eq!(strings(&v["stiffness_matrix"][1]), ["-k", "2*k", "-k"]);
    assert_eq!(strings(&v["damping_matrix"][2]), ["0", "0", "0"]);
    assert_eq!(
        strings(&v["equations_of_motion"]),
        [
            "2*M*x1'' + k*x1 - k*x2 = 0",
            "M*x2'' - k*x1 + 2*k*x2 - k*x3 = 0",
            "2*M*x3'' - k*x2 + k*x3 = 0"
        ]
    );
    let cp = &v["characteristic_polynomial"];
    assert_eq!(cp["variable"], "lambda");
    assert_eq!(
        cp["expanded"],
        "-4*M^3*lambda^3 + 12*M^2*k*lambda^2 - 5*M*k^2*lambda"
    );
    assert_eq!(
        cp["factored"],
        "-M*lambda*(2*M*lambda - k)*(2*M*lambda - 5*k)"
    );
    let exact: Vec<&str> = v["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["exact"].as_str().unwrap())
        .collect();
    assert_eq!(exact, ["0", "k/(2*M)", "5*k/(2*M)"]);
    let values: Vec<f64> = v["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| e["value"].as_f64().unwrap())
        .collect();
    assert_eq!(values, [0.0, 0.5, 2.5]);
    let f = &v["natural_frequencies"][1];
    assert_eq!(format!("{:.4}", f["rad_per_s"].as_f64().unwrap()), "0.7071");
    assert_eq!(format!("{:.4}", f["hz"].as_f64().unwrap()), "0.1125");
    assert_eq!(format!("{:.2}", f["rpm"].as_f64().unwrap()), "6.75");
    let shapes = &v["mode_shapes"];
    assert_eq!(shapes["normalisation"], "max");
    let modes: Vec<Vec<f64>> = shapes["modes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|m| {
            m.as_array()
                .unwrap()
                .iter()
                .map(|x| (x.as_f64().unwrap() * 1e12).round() / 1e12)
                .collect()
        })
        .collect();
    assert_eq!(
        modes,
        vec![
            vec![1.0, 1.0, 1.0],
            vec![1.0, 0.0, -1.0],
            vec![0.25, -1.0, 0.25]
        ]
    );
    assert_eq!(strings(&shapes["exact"][2]), ["1/4", "-1", "1/4"]);
    let round = |key: &str| -> Vec<f64> {
        v[key]
            .as_array()
            .unwrap()
            .iter()
            .map(|x| (x.as_f64().unwrap() * 1e9).round() / 1e9)
            .collect()
    };
    assert_eq!(round("modal_mass"), [5.0, 4.0, 1.25]);
    assert_eq!(round("modal_stiffness"), [0.0, 2.0, 3.125]);
    assert!(v["orthogonality_residual"]["mass"].as_f64().unwrap() < 1e-12);
    assert!(v["orthogonality_residual"]["stiffness"].as_f64().unwrap() < 1e-12);
}

#[test]
fn every_exact_string_parses_back() {
    for problem in [
        "double-pendulum",
        "clamped-rotor-three-discs",
        "elastic-pendulum",
        "cantilever-two-masses",
    ] {
        let v = json(problem);
        let mut exprs: Vec<String> = Vec::new();
        for key in ["mass_matrix", "stiffness_matrix", "damping_matrix"] {
            for row in v[key].as_array().unwrap() {
                exprs.extend(strings(row));
            }
        }
        for e in v["eigenvalues"].as_array().unwrap() {
            if let Some(s) = e["exact"].as_str() {
                exprs.push(s.to_string());
            }
        }
        for s in &exprs {
            // printing the parsed value gives the same string back
            assert_eq!(&mdof_algebra::print::text(&ex(s)), s, "{problem}");
        }
        let expanded = ex(v["characteristic_polynomial"]["expanded"].as_str().unwrap());
        let factored = ex(v["characteristic_polynomial"]["factored"].as_str().unwrap());
        assert_eq!(expanded, factored, "{problem}");
    }
}

#[test]
fn equilibrium_of_the_elastic_pendulum_in_json() {
    let v = json("elastic-pendulum");
    assert_eq!(v["equilibrium"][0]["coordinate"], "r");
    assert_eq!(v["equilibrium"][0]["value"], "L0 + g*m/k");
    assert_eq!(v["equilibrium"][0]["method"], "solved");
    assert_eq!(v["equilibrium"][1]["coordinate"], "theta");
    assert_eq!(v["equilibrium"][1]["value"], "0");
}

#[test]
fn symbolic_problem_has_null_numbers() {
    let v = json("cantilever-two-masses");
    assert!(v["eigenvalues"][0]["value"].is_null());
    assert!(v["natural_frequencies"][0]["hz"].is_null());
    assert!(v["mode_shapes"]["modes"].is_null());
    assert_eq!(
        v["eigenvalues"][0]["exact"],
        "96*E*I*(17 - 5*sqrt(11))/(7*L^3*m)"
    );
}

#[test]
fn text_output_shows_the_worked_steps() {
    let (status, out, _) = mdof(&["solve", "problems/two-masses-three-springs.toml"]);
    assert_eq!(status, 0);
    for needle in [
        "dT/dx1'       = m1*x1'",
        "d/dt(dT/dx1') = m1*x1''",
        "dU/dx1        = (k1 + k2)*x1 - k2*x2",
        "Q_x1          = f1",
        "m1*x1'' + (k1 + k2)*x1 - k2*x2 = f1",
        "det([K] - lambda [M])",
        "Self-check.",
    ] {
        assert!(out.contains(needle), "missing `{needle}` in\n{out}");
    }
}

#[test]
fn output_file_and_usage_errors() {
    let path = std::env::temp_dir().join(format!("mdof-cli-{}.json", std::process::id()));
    let (status, out, _) = mdof(&[
        "solve",
        "problems/rotor-in-bearings.toml",
        "--format",
        "json",
        "-o",
        path.to_str().unwrap(),
    ]);
    assert_eq!(status, 0);
    assert!(out.is_empty());
    let v: Value = serde_json::from_str(&std::fs::read_to_string(&path).unwrap()).unwrap();
    assert_eq!(v["eigenvalues"][2]["exact"], "2*k/I");
    let (status, _, err) = mdof(&[
        "solve",
        "problems/rotor-in-bearings.toml",
        "--format",
        "pdf",
    ]);
    assert_eq!(status, 2);
    assert!(err.contains("invalid value 'pdf'"), "{err}");
}

#[test]
fn output_is_deterministic() {
    let a = mdof(&["solve", "problems/floor-beam.toml", "--format", "json"]).1;
    let b = mdof(&["solve", "problems/floor-beam.toml", "--format", "json"]).1;
    assert_eq!(a, b);
}

#[test]
fn answer_keys_from_the_command_line() {
    let dir = std::env::temp_dir().join(format!("mdof-keys-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let md = dir.join("rotor.md");
    let (status, _, err) = mdof(&[
        "solve",
        "problems/clamped-rotor-three-discs.toml",
        "--format",
        "md",
        "-o",
        md.to_str().unwrap(),
    ]);
    assert_eq!(status, 0, "{err}");
    let text = std::fs::read_to_string(&md).unwrap();
    assert!(
        text.contains("![Mode shapes") && text.contains("rotor-figures/figure-modes.svg"),
        "{text}"
    );
    assert!(dir.join("rotor-figures/figure-modes.svg").is_file());
    let (status, tex, _) = mdof(&[
        "solve",
        "problems/clamped-rotor-three-discs.toml",
        "--format",
        "tex",
    ]);
    assert_eq!(status, 0);
    assert!(tex.starts_with("\\documentclass") && tex.trim_end().ends_with("\\end{document}"));
    assert!(tex.contains("\\begin{tikzpicture}"));
    let base = dir.join("sheet");
    let (status, out, err) = mdof(&[
        "sheet",
        "problems/sheets/tutorial-3.toml",
        "-o",
        base.to_str().unwrap(),
        "--no-pdf",
    ]);
    assert_eq!(status, 0, "{err}");
    assert!(
        out.contains("sheet-questions.md") && out.contains("sheet.tex"),
        "{out}"
    );
    let questions = std::fs::read_to_string(dir.join("sheet-questions.md")).unwrap();
    assert!(
        questions.contains("Problem 1: Three sledges on ice") && !questions.contains("Solution")
    );
    let answers = std::fs::read_to_string(dir.join("sheet.md")).unwrap();
    assert!(answers.contains("### Solution") && answers.contains("*Vibrations"));
}

#[test]
fn beam_convergence_study() {
    let (status, out, _) = mdof(&["beam-convergence", "--stations", "2,8", "--format", "json"]);
    assert_eq!(status, 0);
    let v: Value = serde_json::from_str(&out).unwrap();
    assert_eq!(v["schema"], "mdof.beam-convergence/1");
    let rows = v["studies"][0]["rows"].as_array().unwrap();
    assert_eq!(rows.len(), 2);
    assert_eq!(
        format!("{:.4}", rows[0]["coefficients"][0].as_f64().unwrap()),
        "3.1562"
    );
    let (status, text, _) = mdof(&["beam-convergence"]);
    assert_eq!(status, 0);
    assert!(
        text.contains("Uniform cantilever beam") && text.contains("-0.18%"),
        "{text}"
    );
}

// ---- outputs that cannot be written, and outputs that must not be (issue 8) ----

fn problem(name: &str) -> String {
    format!("{}/problems/{name}.toml", env!("CARGO_MANIFEST_DIR"))
}

fn scratch(name: &str) -> std::path::PathBuf {
    let dir = std::env::temp_dir().join(format!("mdof-cli-{}-{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    dir
}

/// Runs mdof with standard output going to `stdout`.
fn mdof_to(args: &[&str], stdout: std::process::Stdio) -> (i32, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .args(args)
        .stdout(stdout)
        .stderr(std::process::Stdio::piped())
        .output()
        .unwrap();
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stderr).unwrap(),
    )
}

fn no_panic(err: &str) {
    assert!(
        !err.contains("panicked") && !err.contains("RUST_BACKTRACE") && !err.contains("backtrace"),
        "{err}"
    );
}

#[test]
fn a_closed_pipe_ends_quietly_with_status_1() {
    // the reading end is closed before mdof starts: every write fails with EPIPE
    for args in [
        vec!["solve".to_string(), problem("floor-beam")],
        vec!["schema".into(), "solution".into()],
        vec!["--help".into()],
    ] {
        let (reader, writer) = std::io::pipe().unwrap();
        drop(reader);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (status, err) = mdof_to(&args, writer.into());
        assert_eq!(status, 1, "{args:?}: {err}");
        assert_eq!(err, "", "{args:?}");
    }
}

#[test]
fn a_full_disk_on_standard_output_is_one_line() {
    let Ok(full) = std::fs::OpenOptions::new().write(true).open("/dev/full") else {
        println!("note: no /dev/full here; not checked");
        return;
    };
    for args in [
        vec![
            "solve".to_string(),
            problem("three-sledges"),
            "--format".into(),
            "json".into(),
        ],
        vec!["--help".into()],
        vec!["beam-convergence".into(), "--format".into(), "md".into()],
    ] {
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let (status, err) = mdof_to(&args, full.try_clone().unwrap().into());
        assert_eq!(status, 1, "{args:?}: {err}");
        assert_eq!(
            err, "error: cannot write standard output: No space left on device\n",
            "{args:?}"
        );
    }
    // -o to the device: the same failure, named
    let (status, _, err) = mdof(&["solve", &problem("three-sledges"), "-o", "/dev/full"]);
    assert_eq!(status, 1, "{err}");
    assert_eq!(
        err,
        "error: cannot write `/dev/full`: No space left on device\n"
    );
}

#[test]
fn the_input_is_never_overwritten() {
    let dir = scratch("same");
    let input = dir.join("p.toml");
    std::fs::copy(problem("three-sledges"), &input).unwrap();
    let original = std::fs::read(&input).unwrap();
    let mut spellings = vec![
        input.to_str().unwrap().to_string(),
        format!("{}/./p.toml", dir.display()),
        format!(
            "{}/../{}/p.toml",
            dir.display(),
            dir.file_name().unwrap().to_str().unwrap()
        ),
    ];
    #[cfg(unix)]
    {
        std::os::unix::fs::symlink(&input, dir.join("link.toml")).unwrap();
        std::fs::hard_link(&input, dir.join("hard.toml")).unwrap();
        spellings.push(dir.join("link.toml").to_str().unwrap().into());
        spellings.push(dir.join("hard.toml").to_str().unwrap().into());
    }
    for out in &spellings {
        for format in ["text", "json", "md", "tex"] {
            let (status, _, err) = mdof(&[
                "solve",
                input.to_str().unwrap(),
                "--format",
                format,
                "-o",
                out,
            ]);
            assert_eq!(status, 2, "-o {out}: {err}");
            assert!(
                err.contains("would overwrite the input") && err.contains("= help:"),
                "{err}"
            );
        }
    }
    // relative spellings, from the problem's folder
    for out in ["p.toml", "./p.toml"] {
        let o = Command::new(env!("CARGO_BIN_EXE_mdof"))
            .current_dir(&dir)
            .args(["solve", "p.toml", "-o", out])
            .output()
            .unwrap();
        assert_eq!(
            o.status.code(),
            Some(2),
            "{}",
            String::from_utf8_lossy(&o.stderr)
        );
    }
    assert_eq!(std::fs::read(&input).unwrap(), original);
}

#[test]
fn devices_are_written_directly_and_nothing_is_created_beside_them() {
    if !std::path::Path::new("/dev/null").exists() {
        return;
    }
    let p = problem("clamped-rotor-three-discs");
    // Markdown to a device: the key without figure files
    let (status, _, err) = mdof(&["solve", &p, "--format", "md", "-o", "/dev/null"]);
    assert_eq!(status, 0, "{err}");
    let (status, _, err) = mdof(&["solve", &p, "--format", "md", "-o", "/dev/full"]);
    assert_eq!(status, 1, "{err}");
    assert_eq!(
        err,
        "error: cannot write `/dev/full`: No space left on device\n"
    );
    // a sheet writes several files named after -o: never beside a device
    let (status, _, err) = mdof(&[
        "sheet",
        "problems/sheets/tutorial-3.toml",
        "-o",
        "/dev/full",
        "--no-pdf",
    ]);
    assert_eq!(status, 2, "{err}");
    assert!(err.contains("`/dev/full` is a device"), "{err}");
    // no new file in /dev
    let new = format!("/dev/mdof-test-{}.json", std::process::id());
    let (status, _, err) = mdof(&["solve", &p, "--format", "json", "-o", &new]);
    assert_eq!(status, 2, "{err}");
    assert!(err.contains("would be a new file in /dev"), "{err}");
    for made in [
        "/dev/null-figures",
        "/dev/full-figures",
        "/dev/full.md",
        "/dev/full.tex",
        "/dev/full-questions.md",
        &new,
    ] {
        assert!(!std::path::Path::new(made).exists(), "{made} was created");
    }
    // /dev/stdout, as a pipe: the output arrives on standard output
    let (status, out, err) = mdof(&["solve", &p, "--format", "json", "-o", "/dev/stdout"]);
    assert_eq!(status, 0, "{err}");
    assert!(out.contains("\"schema\": \"mdof.solution/2\""), "{out}");
}

#[test]
fn output_folders_missing_occupied_or_read_only() {
    let dir = scratch("folders");
    let p = problem("three-sledges");
    // a folder that does not exist is created
    let nested = dir.join("new/sub/x.json");
    let (status, _, err) = mdof(&[
        "solve",
        &p,
        "--format",
        "json",
        "-o",
        nested.to_str().unwrap(),
    ]);
    assert_eq!(status, 0, "{err}");
    assert!(nested.is_file());
    // an existing folder as the output file
    let (status, _, err) = mdof(&["solve", &p, "-o", dir.to_str().unwrap()]);
    assert_eq!(status, 2, "{err}");
    assert!(
        err.contains("is a folder") && err.contains("= help: give a file name"),
        "{err}"
    );
    // a file where the folder should be
    let blocked = dir.join("new/sub/x.json/y.json");
    let (status, _, err) = mdof(&["solve", &p, "-o", blocked.to_str().unwrap()]);
    assert_eq!(status, 1, "{err}");
    assert!(
        err.contains("cannot create the folder") && err.contains("is not a folder"),
        "{err}"
    );
    assert_eq!(err.lines().count(), 1, "{err}");
    // a place nobody may write (sysfs refuses new files even to root)
    if std::path::Path::new("/sys/kernel").is_dir() {
        let (status, _, err) = mdof(&["solve", &p, "-o", "/sys/mdof-test.json"]);
        assert_eq!(status, 1, "{err}");
        assert!(
            err.starts_with("error: cannot write `/sys/mdof-test.json`: "),
            "{err}"
        );
        assert_eq!(err.lines().count(), 1, "{err}");
        no_panic(&err);
    }
    // a sheet's -o names files, not a folder
    let (status, _, err) = mdof(&[
        "sheet",
        "problems/sheets/tutorial-3.toml",
        "-o",
        dir.to_str().unwrap(),
        "--no-pdf",
    ]);
    assert_eq!(status, 2, "{err}");
    assert!(err.contains("is a folder: for one sheet"), "{err}");
    // nothing half-written is left beside the outputs
    let leftovers: Vec<_> = std::fs::read_dir(dir.join("new/sub"))
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.file_name().to_string_lossy().ends_with(".tmp"))
        .collect();
    assert!(leftovers.is_empty(), "{leftovers:?}");
}

fn have_pdflatex() -> bool {
    let ok = Command::new("pdflatex")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    if !ok {
        println!("note: pdflatex is not installed; the PDF is not checked");
    }
    ok
}

#[test]
fn file_names_never_reach_pdflatex_as_options() {
    let dir = scratch("jobname");
    let base = dir.join("-jobname=evil");
    let (status, out, err) = mdof(&[
        "sheet",
        "problems/sheets/tutorial-3.toml",
        "-o",
        base.to_str().unwrap(),
    ]);
    assert_eq!(status, 0, "{err}");
    assert!(dir.join("-jobname=evil.tex").is_file(), "{out}");
    if have_pdflatex() {
        let pdf = std::fs::read(dir.join("-jobname=evil.pdf")).unwrap();
        assert!(pdf.starts_with(b"%PDF"), "not a PDF");
        assert!(!dir.join("evil.pdf").exists());
    }
    // pdflatex's own files stay in its private folder
    let names: Vec<String> = std::fs::read_dir(&dir)
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .collect();
    assert!(
        names
            .iter()
            .all(|n| !n.ends_with(".aux") && !n.ends_with(".log") && !n.ends_with(".tmp")),
        "{names:?}"
    );
}

#[test]
fn concurrent_sheets_into_the_same_output() {
    let dir = scratch("concurrent");
    let base = dir.join("same");
    let runs: Vec<_> = (0..3)
        .map(|_| {
            Command::new(env!("CARGO_BIN_EXE_mdof"))
                .current_dir(env!("CARGO_MANIFEST_DIR"))
                .args([
                    "sheet",
                    "problems/sheets/tutorial-2.toml",
                    "-o",
                    base.to_str().unwrap(),
                ])
                .stdout(std::process::Stdio::null())
                .stderr(std::process::Stdio::piped())
                .spawn()
                .unwrap()
        })
        .collect();
    let pids: Vec<u32> = runs.iter().map(|c| c.id()).collect();
    for run in runs {
        let out = run.wait_with_output().unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
    }
    let md = std::fs::read_to_string(dir.join("same.md")).unwrap();
    assert!(md.starts_with("# Tutorial 2"), "{md}");
    if have_pdflatex() {
        for pdf in ["same.pdf", "same-questions.pdf"] {
            let bytes = std::fs::read(dir.join(pdf)).unwrap();
            assert!(
                bytes.starts_with(b"%PDF")
                    && bytes[bytes.len().saturating_sub(32)..]
                        .windows(5)
                        .any(|w| w == b"%%EOF"),
                "{pdf} is not a whole PDF"
            );
        }
    }
    // no temporary folder of these runs is left behind
    let tmp: Vec<String> = std::fs::read_dir(std::env::temp_dir())
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.file_name().to_string_lossy().into_owned()))
        .filter(|n| pids.iter().any(|p| n.starts_with(&format!("mdof-{p}-"))))
        .collect();
    assert!(tmp.is_empty(), "{tmp:?}");
}
