//! Bad input as files: every case of `tests/errors/` is run and its standard error compared
//! with the expected one, every failing case reported at the end (with a diff), not only the
//! first.
//!
//! A case is `tests/errors/NAME.toml`, the whole bad file, beside `tests/errors/NAME.stderr`,
//! the exact standard error of `mdof solve tests/errors/NAME.toml` run from the repository
//! root (so the path in it is `tests/errors/NAME.toml`). Each case must also exit with
//! status 2, print nothing on standard output, finish within 10 s, and give a refusal of
//! one screen: standard error starting with `error: `, with a `= help: ` line, at most 12
//! lines of at most 300 characters, no control character but the line ends, no panic.
//!
//! A case that needs another command has a sidecar `tests/errors/NAME.args`: one line, the
//! arguments of `mdof` separated by spaces, `{}` standing for `tests/errors/NAME.toml` and
//! `{tmp}` for an empty scratch folder, which must still be empty afterwards (a refusal
//! writes nothing), e.g. `sheet {} -o {tmp}/key --no-pdf`.
//!
//! To add a case: write `NAME.toml` (and `NAME.args` if needed), run
//! `UPDATE_GOLDEN=1 cargo test --test it error_cases`, which writes every `.stderr` from the
//! current binary, and review the new `NAME.stderr` before committing it. The files are
//! kept byte for byte (`tests/errors/.gitattributes`): the lines and columns of the
//! messages are those of the files as committed.

use crate::diff;
use std::collections::BTreeSet;
use std::io::Read;
use std::path::{Path, PathBuf};
use std::process::{Command, Stdio};
use std::time::{Duration, Instant};

const DEADLINE: Duration = Duration::from_secs(10);

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

fn folder() -> PathBuf {
    root().join("tests/errors")
}

fn updating() -> bool {
    std::env::var_os("UPDATE_GOLDEN").is_some()
}

/// The names of the cases, sorted: the stems of `tests/errors/*.toml`.
fn cases() -> Vec<String> {
    let mut names: Vec<String> = std::fs::read_dir(folder())
        .unwrap()
        .filter_map(|e| e.ok().map(|e| e.path()))
        .filter(|p| p.extension().is_some_and(|x| x == "toml"))
        .map(|p| p.file_stem().unwrap().to_string_lossy().into_owned())
        .collect();
    names.sort();
    names
}

/// What `mdof` did.
struct Run {
    status: Option<i32>,
    stdout: Vec<u8>,
    stderr: Vec<u8>,
    took: Duration,
}

/// Runs `mdof ARGS` from the repository root, killing it at the deadline (`None` then).
fn mdof(args: &[String]) -> Option<Run> {
    let started = Instant::now();
    let mut child = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .current_dir(root())
        .args(args)
        .stdin(Stdio::null())
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap();
    let drain = |mut pipe: Box<dyn Read + Send>| {
        std::thread::spawn(move || {
            let mut bytes = Vec::new();
            let _ = pipe.read_to_end(&mut bytes);
            bytes
        })
    };
    let stdout = drain(Box::new(child.stdout.take().unwrap()));
    let stderr = drain(Box::new(child.stderr.take().unwrap()));
    let status = loop {
        if let Some(status) = child.try_wait().unwrap() {
            break status;
        }
        if started.elapsed() > DEADLINE {
            let _ = child.kill();
            let _ = child.wait();
            return None;
        }
        std::thread::sleep(Duration::from_millis(5));
    };
    Some(Run {
        status: status.code(),
        stdout: stdout.join().unwrap(),
        stderr: stderr.join().unwrap(),
        took: started.elapsed(),
    })
}

/// The arguments of the case `name`, from its `.args` or `solve {}`.
fn arguments(name: &str, scratch: &Path) -> Vec<String> {
    let sidecar = folder().join(format!("{name}.args"));
    let line = std::fs::read_to_string(&sidecar).unwrap_or_else(|_| "solve {}".to_string());
    line.split_whitespace()
        .map(|a| {
            a.replace("{}", &format!("tests/errors/{name}.toml"))
                .replace("{tmp}", scratch.to_str().unwrap())
        })
        .collect()
}

/// What is wrong with a refusal's standard error whatever the case.
fn not_a_refusal(stderr: &str) -> Vec<String> {
    let mut wrong = Vec::new();
    if !stderr.starts_with("error: ") {
        wrong.push("standard error does not start with `error: `".to_string());
    }
    if !stderr.contains("= help: ") {
        wrong.push("no `= help: ` line".to_string());
    }
    if stderr.contains("panicked") || stderr.contains("RUST_BACKTRACE") {
        wrong.push("a panic".to_string());
    }
    if stderr.lines().count() > 12 {
        wrong.push(format!(
            "{} lines, more than a screen",
            stderr.lines().count()
        ));
    }
    if let Some(l) = stderr.lines().find(|l| l.chars().count() > 300) {
        wrong.push(format!("a line of {} characters", l.chars().count()));
    }
    if let Some(c) = stderr.chars().find(|&c| c.is_control() && c != '\n') {
        wrong.push(format!("the control character {c:?}"));
    }
    wrong
}

/// Runs the case `name`: what is wrong with it (empty when it passes); with
/// `UPDATE_GOLDEN`, writes its `.stderr` first.
fn check(name: &str) -> Vec<String> {
    let scratch =
        std::env::temp_dir().join(format!("mdof-error-cases-{}/{name}", std::process::id()));
    let _ = std::fs::remove_dir_all(&scratch);
    std::fs::create_dir_all(&scratch).unwrap();
    let args = arguments(name, &scratch);
    let Some(run) = mdof(&args) else {
        return vec![format!(
            "`mdof {}` did not finish in {DEADLINE:?}",
            args.join(" ")
        )];
    };
    let mut wrong = Vec::new();
    if run.status != Some(2) {
        wrong.push(format!("exit status {:?}, not 2", run.status));
    }
    if !run.stdout.is_empty() {
        let stdout = String::from_utf8_lossy(&run.stdout);
        let lines: Vec<&str> = stdout.lines().collect();
        wrong.push(format!(
            "standard output is not empty ({} lines):\n{}{}",
            lines.len(),
            lines[..lines.len().min(8)].join("\n"),
            if lines.len() > 8 { "\n…" } else { "" }
        ));
    }
    let written: Vec<String> = std::fs::read_dir(&scratch)
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    if !written.is_empty() {
        wrong.push(format!("it wrote {written:?} into {{tmp}}"));
    }
    let _ = std::fs::remove_dir_all(&scratch);
    let stderr = match String::from_utf8(run.stderr) {
        Ok(s) => s,
        Err(e) => {
            wrong.push(format!("standard error is not UTF-8: {e}"));
            return wrong;
        }
    };
    wrong.extend(not_a_refusal(&stderr));
    let path = folder().join(format!("{name}.stderr"));
    if updating() {
        std::fs::write(&path, &stderr).unwrap();
    }
    match std::fs::read_to_string(&path) {
        Ok(expected) if expected == stderr => {}
        Ok(expected) => wrong.push(format!(
            "standard error differs from {name}.stderr (- expected, + now):\n{}",
            diff::lines(&expected, &stderr)
        )),
        Err(_) => wrong.push(format!("{name}.stderr is missing; it would be:\n{stderr}")),
    }
    if run.took > DEADLINE / 2 {
        println!("note: {name} took {:?}", run.took);
    }
    wrong
}

#[test]
fn every_error_case_gives_its_expected_output() {
    let names = cases();
    assert!(names.len() >= 100, "{names:?}");
    // two at a time: each case is a process of its own
    let next = std::sync::atomic::AtomicUsize::new(0);
    let mut failures: Vec<(String, Vec<String>)> = std::thread::scope(|s| {
        let workers: Vec<_> = (0..2)
            .map(|_| {
                s.spawn(|| {
                    let mut failed = Vec::new();
                    loop {
                        let i = next.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
                        let Some(name) = names.get(i) else {
                            return failed;
                        };
                        let wrong = check(name);
                        if !wrong.is_empty() {
                            failed.push((name.clone(), wrong));
                        }
                    }
                })
            })
            .collect();
        workers
            .into_iter()
            .flat_map(|w| w.join().unwrap())
            .collect()
    });
    failures.sort();
    let report: Vec<String> = failures
        .iter()
        .map(|(name, wrong)| format!("--- tests/errors/{name}.toml\n{}", wrong.join("\n")))
        .collect();
    assert!(
        failures.is_empty(),
        "{} of {} error cases fail (UPDATE_GOLDEN=1 cargo test --test it error_cases \
         rewrites the .stderr files):\n\n{}",
        failures.len(),
        names.len(),
        report.join("\n\n")
    );
}

#[test]
fn every_case_has_its_expected_output_and_nothing_else_is_there() {
    let files: BTreeSet<String> = std::fs::read_dir(folder())
        .unwrap()
        .map(|e| e.unwrap().file_name().to_string_lossy().into_owned())
        .collect();
    let cases: BTreeSet<String> = cases().into_iter().collect();
    let mut wrong = Vec::new();
    for f in &files {
        let (stem, ext) = f.rsplit_once('.').unwrap_or((f, ""));
        match ext {
            _ if f == ".gitattributes" => {}
            "toml" => {
                if !updating() && !files.contains(&format!("{stem}.stderr")) {
                    wrong.push(format!("{f} has no {stem}.stderr"));
                }
            }
            "stderr" | "args" if !cases.contains(stem) => {
                wrong.push(format!("{f} has no {stem}.toml"));
            }
            "stderr" | "args" => {}
            _ => wrong.push(format!("{f} is not a case's .toml, .stderr or .args")),
        }
    }
    assert!(
        wrong.is_empty(),
        "in tests/errors/ (UPDATE_GOLDEN=1 cargo test --test it error_cases writes the \
         missing .stderr files):\n{}",
        wrong.join("\n")
    );
}
