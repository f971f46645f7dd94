//! The integration tests of mdof-algebra, one binary: `Cargo.toml` sets `autotests = false`
//! and names this file as its only `[[test]]`. Each file of this folder is a module: a new
//! group of tests is a new file here and a `mod` line below, never a file of its own under
//! `tests/` (Cargo would not build it). Run one module with `cargo test -p mdof-algebra
//! --test it MODULE::`. `common` holds the helpers the modules share
//! (`use crate::common;`).

mod common;

mod algebra;
mod factor_search;
mod history;
mod many_symbols;
mod props;
mod values;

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
