//! The integration tests of mdof-cli, one binary: `Cargo.toml` sets `autotests = false` and
//! names this file as its only `[[test]]`, so that the workspace is linked once for all of
//! them and their tests share one run of the harness. Each file of this folder is a module:
//! a new group of tests is a new file here and a `mod` line below, never a file of its own
//! under `tests/` (Cargo would not build it). Run one module with
//! `cargo test --test it MODULE::` (e.g. `cargo test --test it documents::`).
//!
//! Paths are relative to `CARGO_MANIFEST_DIR` (the repository root); the data stays beside
//! this folder: `tests/golden/`, `tests/problems/`, `tests/errors/`. `common` holds the
//! helpers the modules share (`use crate::common;`), `diff` a line diff.

mod common;

mod architecture;
mod builder;
mod check;
mod cli;
mod closed_forms;
mod compose;
mod diff;
mod dimensions;
mod documents;
mod elements;
mod error_cases;
mod errors;
mod escaping;
mod figures;
mod formats;
mod free_response;
mod fuzz;
mod golden;
mod html;
mod large;
mod lecturer_form;
mod library;
mod math_clients;
mod methods;
mod names;
mod never_panic;
mod response;
mod schema;
mod serve;
mod serve_course;
mod variants;

/// Every Rust file under `tests/` is part of this binary: `tests/it/NAME.rs` (or
/// `tests/it/NAME/...`) with its `mod NAME;` above. With `autotests = false` Cargo builds no
/// other test, so a file beside this folder, or one without its `mod` line, would never run.
#[test]
fn every_test_file_is_a_module_of_this_binary() {
    let tests = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests");
    let main = std::fs::read_to_string(tests.join("it/main.rs")).unwrap();
    let declared = |name: &str| main.lines().any(|l| l.trim() == format!("mod {name};"));
    let mut stray = Vec::new();
    let mut stack = vec![tests.clone()];
    while let Some(dir) = stack.pop() {
        for entry in std::fs::read_dir(&dir).unwrap() {
            let path = entry.unwrap().path();
            if path.is_dir() {
                stack.push(path);
                continue;
            }
            if path.extension().is_none_or(|x| x != "rs") {
                continue;
            }
            let rel = path.strip_prefix(&tests).unwrap();
            let mut parts = rel.iter().map(|p| p.to_string_lossy());
            let part_of_it = parts.next().is_some_and(|p| p == "it")
                && parts.next().is_some_and(|p| {
                    p == "main.rs" || declared(p.strip_suffix(".rs").unwrap_or(&p))
                });
            if !part_of_it {
                stray.push(format!("tests/{}", rel.display()));
            }
        }
    }
    stray.sort();
    assert!(
        stray.is_empty(),
        "not modules of tests/it/main.rs, so never built: {stray:?}"
    );
}
