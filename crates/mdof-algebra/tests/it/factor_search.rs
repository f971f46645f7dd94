//! The search for every factor of degree 1 and 2 in lambda whose coefficients are
//! polynomials in the parameters: products of random linear and quadratic factors in 2 to
//! 4 symbols split completely (each planted linear factor found, each planted quadratic
//! found or split), homogeneous or not, and frequency equations whose factors mix the
//! parameters in sums, as a lecturer's problems have them.

use crate::common::{ex, matrix};
use mdof_algebra::factor::{self, Factorisation};
use mdof_algebra::gcd::content_in;
use mdof_algebra::{Monomial, Poly, RatFunc, Var, Q};
use proptest::prelude::*;

const SYMBOLS: [&str; 4] = ["a", "b", "c", "d"];

fn lambda() -> Var {
    Var::symbol("lambda")
}

/// A coefficient in the first n symbols: up to three terms, each a small integer times a
/// product of at most two of them.
fn coefficient(n: usize) -> impl Strategy<Value = Poly> {
    let term = (-5i64..=5, proptest::collection::vec(0..n, 0..=2));
    proptest::collection::vec(term, 1..=3).prop_map(|terms| {
        Poly::from_terms(terms.into_iter().map(|(c, vars)| {
            let pairs = vars
                .into_iter()
                .map(|i| (Var::symbol(SYMBOLS[i]), 1))
                .collect();
            (Monomial::from_pairs(pairs), Q::int(c))
        }))
    })
}

/// A factor of degree 1 or 2 in lambda with coefficients in the first n symbols.
fn planted(n: usize) -> impl Strategy<Value = Poly> {
    (1usize..=2)
        .prop_flat_map(move |d| proptest::collection::vec(coefficient(n), d + 1))
        .prop_map(|coeffs| Poly::from_coefficients(&coeffs, lambda()))
}

/// p without its content in lambda, with a positive leading coefficient in lambda.
fn normal(p: &Poly) -> Poly {
    let p = p.exact_div(&content_in(p, lambda())).unwrap();
    let lead = p.coefficients_in(lambda()).pop().unwrap();
    let p = if lead.leading_coeff().is_negative() {
        p.neg()
    } else {
        p
    };
    p.scale(&p.content().recip())
}

/// The factorisation is complete: every factor of degree <= 2, no search cut, the
/// product the input.
fn assert_split(f: &Factorisation, product: &Poly) -> Result<(), TestCaseError> {
    prop_assert_eq!(&f.expand(), &RatFunc::from(product.clone()));
    prop_assert!(!f.search_cut);
    for x in &f.factors {
        prop_assert!(x.poly.degree(lambda()) <= 2, "not split: {}", x.poly);
    }
    Ok(())
}

fn case(n: usize) -> impl Strategy<Value = Vec<Poly>> {
    proptest::collection::vec(planted(n), 2..=4)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(48))]

    /// Products of 2 to 4 random factors in 2 to 4 symbols split completely.
    #[test]
    fn random_linear_and_quadratic_factors_split_completely(
        factors in (2usize..=4).prop_flat_map(case)
    ) {
        let x = lambda();
        prop_assume!(factors.iter().all(|f| {
            let c = f.coefficients_in(x);
            c.len() >= 2 && !c.last().unwrap().is_zero()
        }));
        let product = factors.iter().fold(Poly::one(), |p, f| p.mul(f));
        let f = factor::factor(&RatFunc::from(product.clone()), x);
        assert_split(&f, &product)?;
        let found: Vec<&Poly> = f.factors.iter().map(|x| &x.poly).collect();
        for p in &factors {
            let p = normal(p);
            if p.degree(x) == 0 {
                continue;
            }
            // a planted quadratic may split: then its linear factors are among those found
            let present = found.contains(&&p)
                || (p.degree(x) == 2 && found.iter().any(|g| g.degree(x) == 1 && p.exact_div(g).is_some()));
            prop_assert!(present, "{} not found in {:?}", p, found.iter().map(|g| g.to_string()).collect::<Vec<_>>());
        }
    }

    /// The same for factors shaped like those of a frequency equation: the coefficient of
    /// lambda^j of degree j in the masses a, b and d - j in the stiffnesses c, d, which
    /// the search first dehomogenises.
    #[test]
    fn homogeneous_factors_split_completely(
        factors in proptest::collection::vec(homogeneous(), 2..=4)
    ) {
        let product = factors.iter().fold(Poly::one(), |p, f| p.mul(f));
        let f = factor::factor(&RatFunc::from(product.clone()), lambda());
        assert_split(&f, &product)?;
    }
}

/// A factor of degree 1 or 2 in lambda: the coefficient of lambda^j a sum of one or two
/// terms of degree j in a, b and d - j in c, d.
fn homogeneous() -> impl Strategy<Value = Poly> {
    let coefficient = |j: usize, d: usize| {
        let term = (
            prop_oneof![-4i64..=-1, 1i64..=4],
            proptest::collection::vec(0usize..2, j),
            proptest::collection::vec(2usize..4, d - j),
        );
        proptest::collection::vec(term, 1..=2).prop_map(move |terms| {
            Poly::from_terms(terms.into_iter().map(|(c, masses, springs)| {
                let mut pairs: Vec<(Var, u32)> = masses
                    .into_iter()
                    .chain(springs)
                    .map(|i| (Var::symbol(SYMBOLS[i]), 1))
                    .collect();
                pairs.push((lambda(), j as u32));
                (Monomial::from_pairs(pairs), Q::int(c))
            }))
        })
    };
    (1usize..=2)
        .prop_flat_map(move |d| (0..=d).map(|j| coefficient(j, d)).collect::<Vec<_>>())
        .prop_map(|parts| parts.into_iter().fold(Poly::zero(), |p, q| p.add(&q)))
        .prop_filter("a factor of its degree", |p| p.degree(lambda()) >= 1)
}

#[test]
fn the_issues_two_frequency_equations_split() {
    let x = lambda();
    // masses M + mB/4, 2M + mB/4, M + mB/4 on k [2 -1 0; -1 2 -1; 0 -1 2]
    let m = matrix(&[
        &["M + mB/4", "0", "0"],
        &["0", "2*M + mB/4", "0"],
        &["0", "0", "M + mB/4"],
    ]);
    let k = matrix(&[
        &["2*k", "-k", "0"],
        &["-k", "2*k", "-k"],
        &["0", "-k", "2*k"],
    ]);
    let det = k.sub(&m.scale(&RatFunc::var(x))).det();
    let f = factor::factor(&det, x);
    assert_eq!(f.expand(), det);
    assert_eq!(f.factors.len(), 2);
    assert_eq!(
        f.factors[0].poly,
        ex("(4*M + mB)*lambda - 8*k").num().clone()
    );
    assert!(f.factors.iter().all(|x| x.irreducible));
    let roots: Vec<RatFunc> = f.exact_roots().into_iter().map(|r| r.0).collect();
    assert!(roots.contains(&ex("8*k/(4*M + mB)")));
    assert_eq!(roots.len(), 3);
    // floor-beam-iteration: the machines M, 2M, M and the floor MB lumped at them, the
    // flexibility of the simply supported beam
    let m = matrix(&[
        &["M + MB/4", "0", "0"],
        &["0", "2*M + MB/4", "0"],
        &["0", "0", "M + MB/4"],
    ]);
    let a = matrix(&[&["9", "11", "7"], &["11", "16", "11"], &["7", "11", "9"]])
        .scale(&ex("L^3/(768*EI)"));
    let k = a.inverse().unwrap();
    let det = k.sub(&m.scale(&RatFunc::var(x))).det();
    let f = factor::factor(&det, x);
    assert_eq!(f.expand(), det);
    let linear: Vec<&Poly> = f
        .factors
        .iter()
        .map(|x| &x.poly)
        .filter(|p| p.degree(x) == 1)
        .collect();
    assert_eq!(linear, vec![ex("(4*M + MB)*L^3*lambda - 1536*EI").num()]);
    assert_eq!(f.exact_roots().len(), 3);
}

/// A known gap of the search (CI's random case of 2026-12-22, on the code before that day
/// too): this product of a linear and two quadratic homogeneous factors is not split. It is
/// left whole and sound: the product as it was, not cut, and not claimed irreducible (its
/// images cannot certify it, having factors of degrees 1 and 2).
#[test]
fn a_product_the_search_does_not_split_is_left_whole_and_unproven() {
    let product = ex("a^4*b*lambda^5 + a^4*d*lambda^4 + 3*a^3*b^2*lambda^5 + a^3*b*c*lambda^4 + 2*a^3*c*d*lambda^3 - 2*a^3*d^2*lambda^3 + 3*a^2*b^3*lambda^5 + 2*a^2*b^2*c*lambda^4 - 3*a^2*b^2*d*lambda^4 - a^2*b*c*d*lambda^3 - 2*a^2*b*d^2*lambda^3 + a^2*c^2*d*lambda^2 - 6*a^2*c*d^2*lambda^2 + a*b^4*lambda^5 + a*b^3*c*lambda^4 - 2*a*b^3*d*lambda^4 - 5*a*b^2*c*d*lambda^3 - a*b*c^2*d*lambda^2 - 4*a*b*c*d^2*lambda^2 - 6*a*c^2*d^2*lambda - 2*b^3*c*d*lambda^3 - 2*b^2*c^2*d*lambda^2 - 2*b*c^2*d^2*lambda - 2*c^3*d^2");
    let f = factor::factor(&product, lambda());
    assert_eq!(f.expand(), product);
    for x in &f.factors {
        if x.poly.degree(lambda()) >= 3 {
            assert!(!x.irreducible, "claimed irreducible: {}", x.poly);
        }
    }
}

#[test]
fn irreducible_and_over_budget_factors_are_left_as_they_are() {
    let x = lambda();
    // an irreducible cubic with sums in its coefficients: proven so by its images
    let cubic = ex("(a + b)*lambda^3 - (a + 2*b)*c*lambda + a*c^2 + b^3");
    let f = factor::factor(&cubic, x);
    assert_eq!(f.factors.len(), 1);
    assert!(!f.search_cut);
    // with too small a budget the search is cut, says so, and leaves its factor whole
    let product = ex(
        "((a + b)*lambda - c)*((a + c)*lambda^2 - b*lambda + a*b*c + 1)*(lambda^3 + a*lambda + b + c^2)",
    );
    let cut = factor::factor_with_search(&product, x, 100);
    assert!(cut.search_cut);
    assert_eq!(cut.expand(), product);
    assert_eq!(cut.factors.len(), 1);
    let whole = factor::factor(&product, x);
    assert!(!whole.search_cut);
    let degrees: Vec<u32> = whole.factors.iter().map(|f| f.poly.degree(x)).collect();
    assert_eq!(degrees, vec![1, 2, 3]);
}

#[test]
fn inside_a_callers_budget_a_cut_search_leaves_the_factorisation_to_finish() {
    use mdof_algebra::budget::{self, Budget};
    let x = lambda();
    let product = ex(
        "((a + b)*lambda - c)*((a + c)*lambda^2 - b*lambda + a*b*c + 1)*(lambda^3 + a*lambda + b + c^2)",
    );
    // the search takes at most half of what the caller has left: for some budgets the
    // search is cut and says so while the factorisation is still returned whole
    let mut cut_but_returned = 0;
    let mut complete = 0;
    for shift in 8..24 {
        let work = 1u64 << shift;
        match budget::run(Budget::work(work), || factor::factor(&product, x)) {
            Err(_) => {}
            Ok(f) => {
                assert_eq!(f.expand(), product, "{work}");
                if f.search_cut {
                    assert_eq!(f.factors.len(), 1, "{work}");
                    cut_but_returned += 1;
                } else {
                    assert_eq!(f.factors.len(), 3, "{work}");
                    complete += 1;
                }
            }
        }
    }
    assert!(cut_but_returned > 0);
    assert!(complete > 0);
}

/// A factor of degree 1 to 3 in lambda with coefficients in the first n symbols.
fn planted_upto_cubic(n: usize) -> impl Strategy<Value = Poly> {
    (1usize..=3)
        .prop_flat_map(move |d| proptest::collection::vec(coefficient(n), d + 1))
        .prop_map(|coeffs| Poly::from_coefficients(&coeffs, lambda()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// A product is never reported irreducible: no factor proven irreducible has a degree
    /// above the largest planted one, and the product is never a single proven factor.
    #[test]
    fn a_product_is_never_proven_irreducible(
        factors in (2usize..=3).prop_flat_map(|n| proptest::collection::vec(planted_upto_cubic(n), 2..=3))
    ) {
        let x = lambda();
        prop_assume!(factors.iter().all(|f| f.degree(x) >= 1));
        let product = factors.iter().fold(Poly::one(), |p, f| p.mul(f));
        let f = factor::factor(&RatFunc::from(product.clone()), x);
        prop_assert_eq!(&f.expand(), &RatFunc::from(product));
        let largest = factors.iter().map(|f| f.degree(x)).max().unwrap();
        for g in f.factors.iter().filter(|g| g.irreducible) {
            prop_assert!(g.poly.degree(x) <= largest, "{} proven irreducible", g.poly);
        }
        let single = f.factors.len() == 1 && f.factors[0].multiplicity == 1;
        prop_assert!(!(single && f.factors[0].irreducible));
    }
}

fn matrix_of(rows: &[Vec<String>]) -> mdof_algebra::matrix::Matrix {
    let rows: Vec<Vec<&str>> = rows
        .iter()
        .map(|row| row.iter().map(String::as_str).collect())
        .collect();
    matrix(&rows.iter().map(Vec::as_slice).collect::<Vec<_>>())
}

#[test]
fn a_chain_of_six_distinct_masses_is_proven_irreducible() {
    let x = lambda();
    let mass = |i: usize| format!("m{i}");
    let mut k_rows = Vec::new();
    let mut m_rows = Vec::new();
    for i in 1..=6usize {
        let (mut k, mut m) = (Vec::new(), Vec::new());
        for j in 1..=6 {
            k.push(match i.abs_diff(j) {
                0 => format!("k{i} + k{}", i + 1),
                1 => format!("-k{}", i.max(j)),
                _ => "0".to_string(),
            });
            m.push(if i == j { mass(i) } else { "0".to_string() });
        }
        k_rows.push(k);
        m_rows.push(m);
    }
    let k = matrix_of(&k_rows);
    let m = matrix_of(&m_rows);
    let det = k.sub(&m.scale(&RatFunc::var(x))).det();
    assert_eq!(det.num().len(), 377);
    let f = factor::factor(&det, x);
    assert_eq!(f.factors.len(), 1);
    assert_eq!(f.factors[0].poly.degree(x), 6);
    assert!(f.complete() && !f.search_cut);
    assert_eq!(f.expand(), det);
    // Swinnerton-Dyer's quartic: irreducible, yet split modulo every prime; no certificate,
    // and the search finds no factor of degree 1 or 2, so it is not claimed irreducible
    let sd = ex("lambda^4 - 10*a^2*lambda^2 + a^4");
    let f = factor::factor(&sd, x);
    assert_eq!(f.factors.len(), 1);
    assert!(!f.complete());
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// The leading number of the leading coefficient in lambda, found without the other
    /// coefficients, is that of the leading coefficient.
    #[test]
    fn the_leading_number_in_lambda_is_that_of_the_leading_coefficient(
        factors in proptest::collection::vec(planted_upto_cubic(3), 1..=2)
    ) {
        let p = factors.iter().fold(Poly::one(), |p, f| p.mul(f));
        let x = lambda();
        let lead = p.coefficients_in(x).pop().unwrap_or_default();
        prop_assert_eq!(p.leading_coeff_in(x), lead.leading_coeff());
    }
}
