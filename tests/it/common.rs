//! Helpers shared by the integration tests.
#![allow(dead_code)]

use mdof_algebra::canon::canonical;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{parse, RatFunc, Var};
use mdof_analysis::{analyse, Lumped};
use mdof_input::Problem;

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

/// The analysis of a library problem.
pub fn analysis(name: &str) -> mdof_analysis::Analysis {
    let path = format!("{}/problems/{name}.toml", env!("CARGO_MANIFEST_DIR"));
    let p = Problem::load(&path).unwrap_or_else(|d| panic!("{d}"));
    analyse(p).unwrap_or_else(|d| panic!("{d}"))
}

/// The analysis of a library problem, a lumped model.
pub fn solve(name: &str) -> Lumped {
    lumped(analysis(name))
}

/// A lumped analysis as the whole analysis the renderers take.
pub fn whole(a: &Lumped) -> mdof_analysis::Analysis {
    mdof_analysis::Analysis::Lumped(Box::new(a.clone()))
}

/// The lumped analysis inside an analysis (a test's problem is not given by files).
pub fn lumped(a: mdof_analysis::Analysis) -> Lumped {
    *a.into_lumped()
        .unwrap_or_else(|_| panic!("a model given by files"))
}

/// x to the given number of decimals, as the worked examples print it.
pub fn fixed(x: f64, decimals: usize) -> String {
    format!("{x:.decimals$}")
}
