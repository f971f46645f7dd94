//! The Markdown keys' math through the real clients: `scripts/js/check-math.mjs` parses
//! every formula of `solutions/` and `tests/golden/` with KaTeX and with MathJax 3 (TeX
//! input with GitHub's packages, `base` and `ams`). It needs `node` and the npm project
//! installed (`npm ci --prefix scripts/js`, which `.ci/run` does before `cargo test`);
//! without them these tests print a note and pass, except under CI (`CI` set), where a
//! missing checker fails rather than skipping the check silently.

use std::path::{Path, PathBuf};
use std::process::Command;

fn root() -> PathBuf {
    PathBuf::from(env!("CARGO_MANIFEST_DIR"))
}

/// Whether the checker can run here; a note on stderr when it cannot (a failure in CI).
fn checker_available() -> bool {
    let why = checker_missing();
    match why {
        None => true,
        Some(why) if std::env::var_os("CI").is_some() => panic!("{why}, and CI must run it"),
        Some(why) => {
            eprintln!("note: {why}: the KaTeX/MathJax check is skipped");
            false
        }
    }
}

fn checker_missing() -> Option<&'static str> {
    let modules = root().join("scripts/js/node_modules");
    let node = Command::new("node").arg("--version").output();
    if !node.is_ok_and(|o| o.status.success()) {
        return Some("no `node` on PATH");
    }
    if !modules.join("katex").is_dir() || !modules.join("mathjax-full").is_dir() {
        return Some("scripts/js/node_modules is missing (run `npm ci --prefix scripts/js`)");
    }
    None
}

/// Runs the checker on the paths: (exit status, stdout).
fn check_math(paths: &[&Path]) -> (i32, String) {
    let out = Command::new("node")
        .current_dir(root())
        .arg("scripts/js/check-math.mjs")
        .args(paths)
        .output()
        .expect("node runs");
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.trim().is_empty(),
        "the checker wrote to stderr: {stderr}"
    );
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).unwrap(),
    )
}

#[test]
fn every_formula_of_the_keys_parses_in_katex_and_mathjax() {
    if !checker_available() {
        return;
    }
    let (status, out) = check_math(&[Path::new("solutions"), Path::new("tests/golden")]);
    assert_eq!(status, 0, "the keys' math fails KaTeX or MathJax:\n{out}");
    let summary = out.lines().last().unwrap_or_default();
    assert!(
        summary.starts_with("check-math: ") && summary.contains(", 0 errors"),
        "{out}"
    );
}

/// The lines the checker printed for one file: `NAME.md:LINE: CLIENT: MESSAGE`.
fn reports<'a>(out: &'a str, name: &str) -> Vec<&'a str> {
    let tag = format!("{}{name}:", std::path::MAIN_SEPARATOR);
    out.lines().filter(|l| l.contains(&tag)).collect()
}

/// The client names reported for one file.
fn clients(out: &str, name: &str) -> Vec<String> {
    reports(out, name)
        .iter()
        .filter_map(|l| l.split(": ").nth(1).map(str::to_string))
        .collect()
}

struct TempDir(PathBuf);

impl TempDir {
    fn new(what: &str) -> TempDir {
        let dir = std::env::temp_dir().join(format!("mdof-{what}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&dir);
        std::fs::create_dir_all(&dir).unwrap();
        TempDir(dir)
    }
    fn file(&self, name: &str, text: &str) -> PathBuf {
        let p = self.0.join(name);
        std::fs::write(&p, text).unwrap();
        p
    }
}

impl Drop for TempDir {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

#[test]
fn the_checker_flags_what_katex_or_mathjax_cannot_render() {
    if !checker_available() {
        return;
    }
    let dir = TempDir::new("math-clients-bad");
    let long_tail = "a + ".repeat(1400);
    let bad = [
        // MathJax reads `[M]` as aligned's optional position argument and drops it
        (
            "aligned-bracket.md",
            "Matrices\n\n$$\n\\begin{aligned}\n[M] &= 1\n\\end{aligned}\n$$\n".to_string(),
            &["mathjax-pitfall"][..],
        ),
        (
            "unknown-command.md",
            "An unknown command $\\foo x$ here.\n".to_string(),
            &["katex", "mathjax"][..],
        ),
        (
            "left-without-right.md",
            "$$\n\\left( x + y\n$$\n".to_string(),
            &["structure", "katex", "mathjax"][..],
        ),
        (
            "braces.md",
            "Text $\\frac{a}{b$ here.\n".to_string(),
            &["structure", "katex", "mathjax"][..],
        ),
        (
            "environments.md",
            "$$\n\\begin{bmatrix} 1 & 0 \\end{pmatrix}\n$$\n".to_string(),
            &["structure", "katex", "mathjax"][..],
        ),
        // over MathJax's maxBuffer (5*1024) with a macro (`\ `) expanded near the start
        (
            "buffer.md",
            format!("$$\nm = 2\\ \\mathrm{{kg}} + {long_tail} b\n$$\n"),
            &["mathjax"][..],
        ),
        // a raw `|` in a table cell splits the cell, and the formula with it
        (
            "table-pipe.md",
            "| a | b |\n|---|---|\n| $P(A|B)$ | x |\n".to_string(),
            &["markdown"][..],
        ),
        // a line starting `+ ` inside $$ starts a list item on GitHub
        (
            "list-line.md",
            "$$\na\n+ b\n$$\n".to_string(),
            &["markdown"][..],
        ),
        (
            "unclosed.md",
            "An unclosed $x + y\n".to_string(),
            &["markdown"][..],
        ),
    ];
    let paths: Vec<PathBuf> = bad.iter().map(|(n, t, _)| dir.file(n, t)).collect();
    let refs: Vec<&Path> = paths.iter().map(PathBuf::as_path).collect();
    let (status, out) = check_math(&refs);
    assert_eq!(status, 1, "{out}");
    for (name, _, expected) in &bad {
        let got = clients(&out, name);
        for client in *expected {
            assert!(
                got.iter().any(|c| c == client),
                "{name}: no `{client}` report in\n{out}"
            );
        }
    }
    // the reports name the file and the line of the bad formula
    assert!(
        reports(&out, "aligned-bracket.md")
            .iter()
            .any(|l| l.contains("aligned-bracket.md:5: mathjax-pitfall:") && l.contains("[M]")),
        "{out}"
    );
    assert!(
        out.contains("unknown-command.md:1: katex: Undefined control sequence")
            && out.contains("unknown-command.md:1: mathjax: Undefined control sequence \\foo"),
        "{out}"
    );
    assert!(
        out.contains("MathJax internal buffer size exceeded"),
        "{out}"
    );
    let summary = out.lines().last().unwrap();
    assert!(
        summary.starts_with(&format!("check-math: {} files,", bad.len())),
        "{out}"
    );
    assert!(!summary.contains(", 0 errors"), "{out}");
}

#[test]
fn the_checker_passes_good_math_as_github_hands_it_over() {
    if !checker_available() {
        return;
    }
    let dir = TempDir::new("math-clients-good");
    // a long formula without a macro passes MathJax (with a warning)
    let long = "a + ".repeat(1400);
    let good = dir.file(
        "good.md",
        &format!(
            "# Good $\\omega_{{1}}$\n\n\
             Fine: $\\frac{{k}}{{2 M}}$ and $\\lvert x \\rvert$, a price \\$5, code `$\\foo$`.\n\n\
             $$\n\\begin{{aligned}}\n{{[M]}} &= \\begin{{bmatrix}} m_{{1}} & 0 \\\\ 0 & m_{{2}} \\end{{bmatrix}} \\\\\n\
             [K] &= \\left(k_{{1}} + k_{{2}}\\right)\n\\end{{aligned}}\n$$\n\n\
             | Mode | $\\omega$ | norm |\n|---|---|---|\n| 1 | $2\\ \\mathrm{{rad/s}}$ | $P(A\\|B)$ |\n\n\
             ```\n$\\foo$ in a code block\n```\n\n\
             ```math\n\\det\\left([K] - \\lambda [M]\\right) = 0\n```\n\n\
             $$\n{long} b\n$$\n"
        ),
    );
    let (status, out) = check_math(&[&good]);
    assert_eq!(status, 0, "{out}");
    let summary = out.lines().last().unwrap();
    assert!(
        summary.starts_with("check-math: 1 files, 9 formulas, 0 errors,"),
        "{out}"
    );
    assert!(
        out.contains("mathjax: warning:") && out.contains("maxBuffer"),
        "{out}"
    );
}

/// The keys of the regression problems (generated chains, a free-free rotor with unequal
/// discs, a 30-mass chain, a damped 3-DOF system, ...) are not committed: they are written
/// here and checked the same way.
#[test]
fn every_formula_of_the_regression_keys_parses_in_katex_and_mathjax() {
    if !checker_available() {
        return;
    }
    let dir = TempDir::new("regression-keys");
    let mut count = 0;
    for entry in std::fs::read_dir(root().join("tests/problems")).unwrap() {
        let path = entry.unwrap().path();
        if path.extension().is_none_or(|x| x != "toml") {
            continue;
        }
        let problem = mdof::Problem::from_path(&path).unwrap_or_else(|d| panic!("{d}"));
        let a = mdof::analyse(problem).unwrap_or_else(|d| panic!("{d}"));
        let name = path.file_stem().unwrap().to_string_lossy().into_owned();
        dir.file(&format!("{name}.md"), &mdof::render::markdown(&a, 4));
        count += 1;
    }
    assert!(count >= 10, "only {count} regression problems");
    let (status, out) = check_math(&[&dir.0]);
    assert_eq!(
        status, 0,
        "the regression keys' math fails KaTeX or MathJax:\n{out}"
    );
}
