//! A fuzz target in the test binary: problem files, answer files and Matrix Market headers
//! mutated by proptest (a fixed number of cases from a fixed seed, so a run is quick and
//! reproducible; `FUZZ_CASES=N` runs more), each read by the library as the commands read
//! it. Whatever the bytes, the result is a value or a diagnostic that names its file, has a
//! one-line message with nothing unprintable in it, and never a panic.

use mdof_check::answers::{AnswerFile, ANSWER_FILE};
use mdof_input::diagnostic::{Diagnostic, Source};
use mdof_input::Problem;
use proptest::prelude::*;
use proptest::test_runner::{Config, RngAlgorithm, TestRng, TestRunner};
use std::path::Path;

/// Cases per target in `cargo test` (a few seconds in a debug build).
const CASES: u32 = 48;

fn runner() -> TestRunner {
    let cases = std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|n| n.parse().ok())
        .unwrap_or(CASES);
    let config = Config {
        cases,
        failure_persistence: None,
        ..Config::default()
    };
    TestRunner::new_with_rng(config, TestRng::deterministic_rng(RngAlgorithm::ChaCha))
}

/// Pieces that make the readers take their less travelled paths.
const TOKENS: &[&str] = &[
    "\"",
    "'",
    "[",
    "]",
    "{",
    "}",
    "=",
    ",",
    "\n",
    "\r\n",
    "#",
    "\\",
    "\\u0000",
    "1e308",
    "-1e400",
    "1e-320",
    "NaN",
    "inf",
    "0",
    "-0",
    "18446744073709551615",
    "^",
    "^20",
    "/0",
    "sqrt(",
    ")",
    "\u{200b}",
    "\u{202e}",
    "\u{feff}",
    "\u{0}",
    "\u{1b}[31m",
    "é",
    "kg",
    "Hz",
    " rpm",
    "[[",
    "]]",
    "x1",
    "m",
    "k",
    "'^2",
    "*",
    "+",
    "-",
    "(",
    "%",
    "..",
    "\t",
];

/// A text mutated by inserting, deleting and replacing at byte offsets (kept on char
/// boundaries).
fn mutated(base: &'static str) -> impl Strategy<Value = String> {
    let edit = (
        any::<prop::sample::Index>(),
        0usize..3,
        0usize..TOKENS.len(),
        0usize..6,
    );
    prop::collection::vec(edit, 1..8).prop_map(move |edits| {
        let mut text = base.to_string();
        for (at, kind, token, len) in edits {
            let mut i = at.index(text.len() + 1);
            while !text.is_char_boundary(i) {
                i -= 1;
            }
            let mut j = (i + len).min(text.len());
            while !text.is_char_boundary(j) {
                j += 1;
            }
            match kind {
                0 => text.insert_str(i, TOKENS[token]),
                1 => text.replace_range(i..j, ""),
                _ => text.replace_range(i..j, TOKENS[token]),
            }
        }
        text
    })
}

/// A diagnostic a user can read: its file named, a message of one line without control
/// characters, and its rendering one screen of printable lines.
fn readable(d: &Diagnostic, text: &str) {
    let shown = d.to_string();
    assert!(shown.starts_with("error: "), "{shown}\n--- on:\n{text}");
    assert!(!d.message.contains('\n'), "{shown}\n--- on:\n{text}");
    for c in shown.chars() {
        assert!(
            c == '\n' || !(c.is_control() || matches!(c, '\u{200b}' | '\u{202e}' | '\u{feff}')),
            "an unprintable {c:?} in:\n{shown}\n--- on:\n{text}"
        );
    }
}

const PROBLEM: &str = include_str!("../../problems/shear-building.toml");
const MATRICES: &str = include_str!("../../problems/cantilever-two-masses.toml");
const VARIANTS: &str = include_str!("../../problems/variants/two-mass-chain.toml");
const ANSWERS: &str = include_str!("../../problems/answers/three-sledges-mistakes.toml");

#[test]
fn problem_files_are_read_or_refused_never_a_panic() {
    for base in [PROBLEM, MATRICES, VARIANTS] {
        runner()
            .run(&mutated(base), |text| {
                if let Err(d) = Problem::parse(Source::new("fuzz.toml", text.as_str())) {
                    readable(&d, &text);
                }
                Ok(())
            })
            .unwrap();
    }
}

#[test]
fn answer_files_are_read_or_refused_never_a_panic() {
    runner()
        .run(&mutated(ANSWERS), |text| {
            let source = Source::from_bytes("answers.toml", text.clone().into_bytes(), ANSWER_FILE);
            match source.map(AnswerFile::parse) {
                Ok(Ok(_)) => {}
                Ok(Err(d)) | Err(d) => readable(&d, &text),
            }
            Ok(())
        })
        .unwrap();
}

/// A Matrix Market header and size line, with sizes small and huge (the reader bounds a
/// size by the file's length and the memory a matrix may take before allocating), then
/// entries.
fn mtx_header() -> impl Strategy<Value = String> {
    let banner = prop::sample::select(vec![
        "%%MatrixMarket matrix coordinate real symmetric",
        "%%MatrixMarket matrix coordinate real general",
        "%%MatrixMarket matrix coordinate integer symmetric",
        "%%MatrixMarket matrix array real general",
        "%%MatrixMarket matrix coordinate complex hermitian",
        "%%MatrixMarket matrix coordinate pattern symmetric",
        "%%matrixmarket MATRIX Coordinate REAL Symmetric",
        "%%MatrixMarket vector coordinate real general",
        "%MatrixMarket matrix coordinate real symmetric",
        "",
    ]);
    let dimension = || {
        prop_oneof![
            4 => 0u64..6,
            1 => prop::sample::select(vec![
                2u64,
                30_000_000,
                1_000_000_000,
                u64::MAX / 2,
                u64::MAX,
            ]),
        ]
    };
    let size = (dimension(), dimension(), dimension());
    let entry = (
        1u64..7,
        1u64..7,
        prop::sample::select(vec![
            "1", "-2.5", "1e308", "1e400", "nan", "inf", "x", "", "0",
        ]),
    );
    (
        banner,
        prop::sample::select(vec!["", "% a comment\n", "%\n%\n"]),
        size,
        prop::collection::vec(entry, 0..12),
    )
        .prop_map(|(banner, comments, (r, c, nnz), entries)| {
            let mut text = format!("{banner}\n{comments}{r} {c} {nnz}\n");
            for (i, j, v) in entries {
                text.push_str(&format!("{i} {j} {v}\n"));
            }
            text
        })
}

#[test]
fn matrix_market_headers_are_read_or_refused_never_a_panic() {
    let dir = std::env::temp_dir().join(format!("mdof-fuzz-mtx-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let problem = "title = \"t\"\n[matrices]\nmass = { file = \"M.mtx\" }\nstiffness = { file = \"K.mtx\" }\n";
    let k = "%%MatrixMarket matrix coordinate real symmetric\n2 2 3\n1 1 2\n2 1 -1\n2 2 1\n";
    std::fs::write(dir.join("K.mtx"), k).unwrap();
    let path = dir.join("p.toml");
    runner()
        .run(&mtx_header(), |mtx| {
            std::fs::write(dir.join("M.mtx"), &mtx).unwrap();
            let shown = path.to_string_lossy().into_owned();
            match Problem::parse(Source::new(shown, problem)) {
                Err(d) => readable(&d, &mtx),
                // read: the sparse analysis gives its modes or says why not
                Ok(p) => {
                    if let Err(e) = mdof::analyse(p) {
                        readable(&Diagnostic::from(e), &mtx);
                    }
                }
            }
            Ok(())
        })
        .unwrap();
    let _ = std::fs::remove_dir_all(Path::new(&dir));
}
