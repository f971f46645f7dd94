//! Closed forms wherever the frequency equation has factors of degree 1 or 2 in lambda
//! (issue 23), and banded chains that keep their exact polynomial, through `mdof solve`'s
//! JSON: the factor with a sum of masses of a matrices problem and of the floor beam,
//! a 30-mass chain in `m` and `k` with its 31 terms, a 12-mass chain in four symbols.

use crate::common::ex;
use mdof_algebra::calculus::substitute;
use mdof_algebra::{Poly, RatFunc, Var};
use serde_json::Value;
use std::collections::HashMap;
use std::process::Command;

fn solve(path: &str) -> Value {
    let out = Command::new(env!("CARGO_BIN_EXE_mdof"))
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .args(["solve", path, "--format", "json"])
        .output()
        .unwrap();
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    serde_json::from_slice(&out.stdout).unwrap()
}

fn lambda() -> Var {
    Var::symbol("lambda")
}

/// The factors of the JSON's frequency equation, as polynomials.
fn factors(v: &Value) -> Vec<Poly> {
    v["characteristic_polynomial"]["factors"]
        .as_array()
        .expect("factored")
        .iter()
        .map(|f| ex(f["factor"].as_str().unwrap()).num().clone())
        .collect()
}

/// Every eigenvalue's closed form (panics on a null one).
fn closed_forms(v: &Value) -> Vec<RatFunc> {
    v["eigenvalues"]
        .as_array()
        .unwrap()
        .iter()
        .map(|e| ex(e["exact"].as_str().expect("a closed form")))
        .collect()
}

fn codes(v: &Value) -> Vec<String> {
    v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| n["code"].as_str().unwrap().to_string())
        .collect()
}

/// p up to a sign (factors are printed with a positive leading coefficient in lambda).
fn same_up_to_sign(p: &Poly, q: &Poly) -> bool {
    p == q || p == &q.neg()
}

#[test]
fn the_shared_floor_of_a_matrices_problem_has_its_linear_factor_and_every_closed_form() {
    let v = solve("tests/problems/floor-share-matrices.toml");
    let found = factors(&v);
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(same_up_to_sign(
        &found[0],
        ex("8*k - (4*M + mB)*lambda").num()
    ));
    // the cofactor: det divided by the linear factor, a quadratic
    let det = ex("(2*k - (M + mB/4)*lambda)*((2*k - (2*M + mB/4)*lambda)*(2*k - (M + mB/4)*lambda) - k^2) - k^2*(2*k - (M + mB/4)*lambda)");
    let expanded = ex(v["characteristic_polynomial"]["expanded"].as_str().unwrap());
    assert_eq!(expanded, det);
    let quotient = det
        .num()
        .exact_div(&found[0])
        .expect("the linear factor divides");
    assert_eq!(quotient.degree(lambda()), 2);
    assert!(same_up_to_sign(
        &quotient.primitive(),
        &found[1].primitive()
    ));
    // all three roots in closed form, each a root of det
    let roots = closed_forms(&v);
    assert_eq!(roots.len(), 3);
    assert_eq!(roots[1], ex("8*k/(4*M + mB)"));
    // each root makes the determinant vanish exactly (sqrt(u)^2 = u in canonical form)
    for r in &roots {
        let at = HashMap::from([(lambda(), r.clone())]);
        assert!(substitute(&det, &at).is_zero(), "{r:?} is no root");
    }
    let notes = codes(&v);
    assert!(!notes.iter().any(|c| c == "no_closed_form"), "{notes:?}");
    assert!(!notes.iter().any(|c| c == "budget_exceeded"), "{notes:?}");
}

#[test]
fn the_floor_beam_by_iteration_has_its_linear_factor_and_every_closed_form() {
    let v = solve("problems/floor-beam-iteration.toml");
    let found = factors(&v);
    assert_eq!(found.len(), 2, "{found:?}");
    assert!(same_up_to_sign(
        &found[0],
        ex("1536*EI - (4*M + MB)*L^3*lambda").num()
    ));
    assert_eq!(found[1].degree(lambda()), 2);
    let roots = closed_forms(&v);
    assert_eq!(roots.len(), 3);
    assert_eq!(roots[1], ex("1536*EI/((4*M + MB)*L^3)"));
    // at the values (MB = 200 kg, M = 100 kg, EI = 7e7 N m^2, L = 10 m) exactly
    let eig = &v["eigenvalues"];
    assert_eq!(eig[1]["exact_value"], "179200");
    assert_eq!(eig[0]["exact_value"], "5120*(64 - sqrt(3886))");
    assert_eq!(eig[2]["exact_value"], "5120*(64 + sqrt(3886))");
    let value = eig[0]["value"].as_f64().unwrap();
    assert!((value - 5120.0 * (64.0 - 3886f64.sqrt())).abs() < 1e-6);
    assert!(!codes(&v).iter().any(|c| c == "no_closed_form"));
}

/// det(k T - lambda m I) for T = tridiag(-1, 2, -1) of order n, by the binomials of its
/// coefficients: (-1)^j C(n + 1 + j, 2j + 1) (lambda m)^j k^(n - j).
fn uniform_chain(n: u32) -> RatFunc {
    let mut sum = RatFunc::zero();
    for j in 0..=n {
        let c = binomial(n + 1 + j, 2 * j + 1);
        let sign = if j % 2 == 0 { "" } else { "-" };
        sum = sum.add(&ex(&format!("{sign}{c}*(lambda*m)^{j}*k^{}", n - j)));
    }
    sum
}

fn binomial(n: u32, k: u32) -> u128 {
    (0..k).fold(1u128, |acc, i| acc * u128::from(n - i) / u128::from(i + 1))
}

#[test]
fn a_thirty_mass_chain_in_m_and_k_keeps_its_exact_polynomial() {
    let v = solve("tests/problems/chain-thirty-symbols.toml");
    let cp = &v["characteristic_polynomial"];
    let expanded = ex(cp["expanded"].as_str().expect("expanded"));
    assert_eq!(expanded.num().len(), 31);
    assert_eq!(expanded, uniform_chain(30));
    // the same at the values m = 1 kg, k = 1 N/m
    let at = ex(cp["at_values"]["expanded"].as_str().expect("at the values"));
    let one = HashMap::from([
        (Var::symbol("m"), RatFunc::one()),
        (Var::symbol("k"), RatFunc::one()),
    ]);
    assert_eq!(at, substitute(&uniform_chain(30), &one));
    // the lowest frequency, 2 sin(pi/62) rad/s, as the numeric eigen-solution finds it
    let omega = v["natural_frequencies"][0]["rad_per_s"].as_f64().unwrap();
    let expected = 2.0 * (std::f64::consts::PI / 62.0).sin();
    assert!((omega - expected).abs() < 1e-9, "{omega} vs {expected}");
}

#[test]
fn a_twelve_mass_chain_in_four_symbols_keeps_its_exact_polynomial() {
    let v = solve("tests/problems/chains/chain-twelve-symbols.toml");
    let expanded = ex(v["characteristic_polynomial"]["expanded"]
        .as_str()
        .expect("expanded"));
    // the continuant: D_i = (K_ii - lambda M_ii) D_(i-1) - K_(i,i-1)^2 D_(i-2), springs
    // k1, k2, k1, ... from the left wall, masses m1, m2, m1, ...
    let spring = |i: usize| if i % 2 == 0 { "k1" } else { "k2" };
    let mass = |i: usize| if i % 2 == 0 { "m1" } else { "m2" };
    let (mut before, mut d) = (RatFunc::one(), RatFunc::one());
    for i in 0..12 {
        let diagonal = ex(&format!(
            "{} + {} - lambda*{}",
            spring(i),
            spring(i + 1),
            mass(i)
        ));
        let coupling = if i == 0 {
            RatFunc::zero()
        } else {
            ex(&format!("{}^2", spring(i)))
        };
        let next = diagonal.mul(&d).sub(&coupling.mul(&before));
        before = d;
        d = next;
    }
    assert_eq!(expanded, d);
    assert_eq!(expanded.num().degree(lambda()), 12);
}

/// The notes of a problem's JSON, as (code, path, message).
fn notes_of(a: &mdof::Analysis) -> Vec<(String, String, String)> {
    let v: Value = serde_json::from_str(&mdof::render::json(a)).unwrap();
    v["notes"]
        .as_array()
        .unwrap()
        .iter()
        .map(|n| {
            let s = |k: &str| n[k].as_str().unwrap().to_string();
            (s("code"), s("path"), s("message"))
        })
        .collect()
}

#[test]
fn a_factor_search_cut_by_its_budget_says_so() {
    let path = format!(
        "{}/tests/problems/symbolic-chain.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let a = mdof::analyse(mdof::Problem::from_path(&path).unwrap()).unwrap();
    let cut_note = |notes: &[(String, String, String)]| {
        notes.iter().any(|(code, path, message)| {
            code == "budget_exceeded"
                && path == "characteristic_polynomial.factored"
                && message.contains("stopped by its work budget")
        })
    };
    // three distinct masses: an irreducible cubic, searched in full
    let whole = notes_of(&a);
    assert!(!cut_note(&whole), "{whole:?}");
    // the same factorisation as a search stopped by its budget would leave it
    let mdof::Analysis::Lumped(mut lumped) = a else {
        panic!("a lumped model")
    };
    let equation = lumped.frequency_equation.symbolic.as_mut().unwrap();
    let factored = equation.factored.as_mut().expect("factored");
    assert!(!factored.search_cut);
    factored.search_cut = true;
    let cut = notes_of(&mdof::Analysis::Lumped(lumped));
    assert!(cut_note(&cut), "{cut:?}");
}

#[test]
fn without_values_roots_without_a_closed_form_are_not_said_to_be_found() {
    let path = format!(
        "{}/tests/problems/symbolic-chain.toml",
        env!("CARGO_MANIFEST_DIR")
    );
    let a = mdof::analyse(mdof::Problem::from_path(&path).unwrap()).unwrap();
    let notes = notes_of(&a);
    let closed = notes
        .iter()
        .find(|n| n.0 == "no_closed_form")
        .expect("a cubic without closed forms");
    assert!(
        closed.2.contains("once every parameter has a value"),
        "{closed:?}"
    );
    assert!(notes.iter().any(|n| n.0 == "no_values"));
}
