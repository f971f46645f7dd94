//! GCDs on polynomials in many symbols finish: sums of several of 19 symbols as masses
//! and springs made the pseudo-remainder sequence try to allocate hundreds of gigabytes.

use crate::common;
use common::ex;
use mdof_algebra::gcd::gcd;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{factor, RatFunc, Var};

#[test]
fn characteristic_polynomial_of_a_two_mass_chain_with_summed_parameters() {
    let m1 = ex("s + e + p");
    let m2 = ex("3*d + a + f + z");
    let (ka, kb, kc) = (
        ex("3*g + f + p + a"),
        ex("v + b + f + w"),
        ex("a + u + z + 3*g"),
    );
    let k = Matrix::from_rows(vec![
        vec![ka.add(&kb), kb.neg()],
        vec![kb.neg(), kb.add(&kc)],
    ]);
    let m = Matrix::from_rows(vec![
        vec![m1.clone(), RatFunc::zero()],
        vec![RatFunc::zero(), m2.clone()],
    ]);
    let lambda = Var::symbol("lambda");
    let det = k.sub(&m.scale(&RatFunc::var(lambda))).det();
    let f = factor::factor(&det, lambda);
    assert_eq!(f.expand(), det);
    // the masses' product leads; nothing else is common to the coefficients
    let lead = det.num().coefficients_in(lambda).pop().unwrap();
    assert_eq!(RatFunc::from(lead), m1.mul(&m2));
    assert_eq!(f.content, RatFunc::one());
    assert_eq!(f.factors.len(), 1);
    assert_eq!(f.factors[0].poly.degree(lambda), 2);
    // the mode shapes at the two roots (with a square root of the discriminant): the
    // eliminations behind them are where the pseudo-remainder sequences exploded
    let roots = f.exact_roots();
    assert_eq!(roots.len(), 2);
    for (root, _) in roots {
        let a = k.sub(&m.scale(&root));
        let shape = a.null_space();
        assert_eq!(shape.len(), 1);
        assert!(a.mul_vec(&shape[0]).iter().all(RatFunc::is_zero));
        // M-orthogonality against itself is a sum of squares of such entries: positive
        let norm = m.mul_vec(&shape[0]);
        let mass: RatFunc = shape[0].iter().zip(&norm).map(|(x, y)| x * y).sum();
        assert!(!mass.is_zero());
    }
}

#[test]
fn gcds_with_many_symbols() {
    let common = ex("3*g + f + p + a + v*w - b");
    let x = ex("(s + e + p)*(3*d + a + f + z)").num().mul(common.num());
    let y = ex("(v + b + f + w)^2*(a + u + z + 3*g)")
        .num()
        .mul(common.num());
    assert_eq!(gcd(&x, &y), common.num().clone());
    let coprime = ex("(s + e + p)*(v + b + f + w) + 1").num().clone();
    assert!(gcd(&x, &coprime).is_one());
    // a common factor that is itself a product, and a cancelling quotient
    let q = ex("((s + e + p)*(a + u + z)^2)/((a + u + z)*(s + e + p + 1))");
    assert_eq!(q, ex("(s + e + p)*(a + u + z)/(s + e + p + 1)"));
}
