//! Helpers shared by the algebra tests.
#![allow(dead_code)]

use mdof_algebra::canon::canonical;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{parse, RatFunc, Var};

/// An exact expression from text, every name a symbol.
pub fn ex(s: &str) -> RatFunc {
    let tree = parse::parse(s).unwrap_or_else(|e| panic!("{s}: {e:?}"));
    canonical(&tree, &mut |n, p, _| {
        Ok(Var::symbol(&format!("{n}{}", "'".repeat(p as usize))))
    })
    .unwrap_or_else(|e| panic!("{s}: {e:?}"))
}

pub fn matrix(rows: &[&[&str]]) -> Matrix {
    Matrix::from_rows(
        rows.iter()
            .map(|r| r.iter().map(|s| ex(s)).collect())
            .collect(),
    )
}
