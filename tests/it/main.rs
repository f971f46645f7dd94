//! The integration tests of mdof-cli, one binary: `Cargo.toml` sets `autotests = false` and
//! names this file as its only `[[test]]`, so that the workspace is linked once for all of
//! them and their tests share one run of the harness. Each file of this folder is a module:
//! a new group of tests is a new file here and a `mod` line below, never a file of its own
//! under `tests/` (Cargo would not build it). Run one module with
//! `cargo test --test it MODULE::` (e.g. `cargo test --test it documents::`).
//!
//! Paths are relative to `CARGO_MANIFEST_DIR` (the repository root); the data stays beside
//! this folder: `tests/golden/`, `tests/problems/`. `common` holds the helpers the modules
//! share (`use crate::common;`).

mod common;

mod architecture;
mod check;
mod cli;
mod dimensions;
mod documents;
mod elements;
mod error_cases;
mod errors;
mod escaping;
mod figures;
mod formats;
mod free_response;
mod html;
mod large;
mod library;
mod math_clients;
mod methods;
mod never_panic;
mod response;
mod schema;
mod serve;
mod variants;
