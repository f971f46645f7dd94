//! The integration tests of mdof-algebra, one binary: `Cargo.toml` sets `autotests = false`
//! and names this file as its only `[[test]]`. Each file of this folder is a module: a new
//! group of tests is a new file here and a `mod` line below, never a file of its own under
//! `tests/` (Cargo would not build it). Run one module with `cargo test -p mdof-algebra
//! --test it MODULE::`. `common` holds the helpers the modules share
//! (`use crate::common;`).

mod common;

mod algebra;
mod history;
mod many_symbols;
mod props;
mod values;
