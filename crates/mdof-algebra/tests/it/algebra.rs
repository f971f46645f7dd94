//! The exact layer: parsing and printing round trips, canonical forms, calculus,
//! determinants (Bareiss against the tridiagonal recurrence), factorisation.

use crate::common;
use common::ex;
use mdof_algebra::calculus::{partial, substitute, taylor2};
use mdof_algebra::matrix::{bareiss, det_poly, Matrix};
use mdof_algebra::print::{self, Printer, Style};
use mdof_algebra::{factor, Poly, RatFunc, Var};
use pretty_assertions::assert_eq;
use std::collections::HashMap;

#[test]
fn prints_as_a_lecturer_writes() {
    let cases = [
        ("1/2*k*(x1 - x2)^2", "k*x1^2/2 - k*x1*x2 + k*x2^2/2"),
        ("k1*k2/k2", "k1"),
        ("(a^2 - b^2)/(a - b)", "a + b"),
        ("L0 + m*g/k", "L0 + g*m/k"),
        (
            "96*E*I*(17 - 5*sqrt(11))/(7*L^3*m)",
            "96*E*I*(17 - 5*sqrt(11))/(7*L^3*m)",
        ),
        ("g*(2 - sqrt(2))/L", "g*(2 - sqrt(2))/L"),
        ("k/(2*M)", "k/(2*M)"),
        ("sqrt(44*k^2)", "2*sqrt(11)*k"),
        ("1/(1 + sqrt(2))", "sqrt(2) - 1"),
        ("pi*d^4/32", "pi*d^4/32"),
        ("-k2", "-k2"),
        ("m*L^2", "L^2*m"),
        ("k10 + k2 + k1", "k1 + k2 + k10"),
        ("x^(1/2)*x^(1/2)", "x"),
        ("sqrt((k1 - k2)^2)", "k1 - k2"),
        ("tan(x)*cos(x)", "sin(x)"),
        ("0.19", "19/100"),
        ("7e7", "70000000"),
        ("sin(-x) + sin(x)", "0"),
        ("cos(pi/3)", "1/2"),
    ];
    for (input, printed) in cases {
        let f = ex(input);
        assert_eq!(print::text(&f), printed, "{input}");
        assert_eq!(ex(&print::text(&f)), f, "{input} parses back");
    }
}

#[test]
fn latex_uses_dots_subscripts_and_greek() {
    assert_eq!(
        print::latex(&ex("1/2*m1*x1'^2")),
        "\\frac{m_{1} {\\dot{x}_{1}}^{2}}{2}"
    );
    assert_eq!(print::latex(&ex("theta1''")), "\\ddot{\\theta}_{1}");
    assert_eq!(print::latex(&ex("k/(2*M)")), "\\frac{k}{2 M}");
    assert_eq!(
        print::latex(&ex("g*(2 - sqrt(2))/L")),
        "\\frac{g \\left(2 - \\sqrt{2}\\right)}{L}"
    );
    assert_eq!(print::latex(&ex("EI*k_2")), "\\mathit{EI} k_{2}");
}

#[test]
fn sin_squared_has_one_form() {
    assert_eq!(ex("sin(u)^2 + cos(u)^2"), ex("1"));
    assert_eq!(ex("sin(a - b)^2"), ex("1 - cos(b - a)^2"));
}

#[test]
fn derivatives_through_kernels() {
    let x = Var::symbol("x");
    assert_eq!(partial(&ex("sin(x^2)"), x), ex("2*x*cos(x^2)"));
    assert_eq!(partial(&ex("sqrt(x)"), x), ex("1/(2*sqrt(x))"));
    assert_eq!(partial(&ex("exp(3*x)"), x), ex("3*exp(3*x)"));
    assert_eq!(partial(&ex("1/(1 + x)"), x), ex("-1/(1 + x)^2"));
    assert_eq!(partial(&ex("cos(theta1 - x)"), x), ex("sin(theta1 - x)"));
}

#[test]
fn taylor_expansion_of_a_pendulum_potential() {
    let th = Var::symbol("th");
    let u = ex("-m*g*L*cos(th)");
    assert_eq!(
        taylor2(&u, &[(th, RatFunc::zero())]).unwrap(),
        ex("-m*g*L + m*g*L*th^2/2")
    );
    let mut at = HashMap::new();
    at.insert(th, ex("0"));
    assert_eq!(substitute(&ex("sin(th) + cos(2*th)"), &at), ex("1"));
}

#[test]
fn bareiss_agrees_with_the_recurrence_on_a_chain() {
    let n = 6;
    let lambda = Var::symbol("lambda");
    let k = |i: usize| ex(&format!("k{i}"));
    let m = |i: usize| ex(&format!("m{i}"));
    let mut rows = vec![vec![Poly::zero(); n]; n];
    for i in 0..n {
        let diag = k(i).add(&k(i + 1)).sub(&m(i).mul(&RatFunc::var(lambda)));
        rows[i][i] = diag.num().clone();
        if i + 1 < n {
            rows[i][i + 1] = k(i + 1).neg().num().clone();
            rows[i + 1][i] = k(i + 1).neg().num().clone();
        }
    }
    let recurrence = det_poly(rows.clone());
    let mut copy = rows.clone();
    assert_eq!(bareiss(&mut copy), recurrence);
    // 377 terms for n = 6, as the notes say
    assert_eq!(recurrence.len(), 377);
}

#[test]
fn inverse_and_null_space() {
    let a = Matrix::from_rows(vec![vec![ex("2*k"), ex("-k")], vec![ex("-k"), ex("k")]]);
    let inv = a.inverse().unwrap();
    assert_eq!(
        inv,
        Matrix::from_rows(vec![vec![ex("1/k"), ex("1/k")], vec![ex("1/k"), ex("2/k")]])
    );
    assert_eq!(a.mul(&inv), Matrix::identity(2));
    let singular = Matrix::from_rows(vec![vec![ex("k"), ex("-k")], vec![ex("-k"), ex("k")]]);
    assert!(singular.inverse().is_none());
    assert_eq!(singular.null_space(), vec![vec![ex("1"), ex("1")]]);
}

#[test]
fn factorisation_keeps_what_does_not_factor() {
    let lambda = Var::symbol("lambda");
    let p = Printer::with_main(Style::Text, lambda);
    let show = |f: &factor::Factorisation| p.factorisation(f);
    // an irreducible cubic stays a cubic
    let f = factor::factor(&ex("k^3 - 2*m^3*lambda^3"), lambda);
    assert_eq!(show(&f), "-(2*m^3*lambda^3 - k^3)");
    assert!(f.complete());
    assert!(f.exact_roots().is_empty());
    // a repeated root keeps its multiplicity
    let f = factor::factor(&ex("(m*lambda - k)^2*(2*m*lambda - 3*k)"), lambda);
    assert_eq!(show(&f), "(2*m*lambda - 3*k)*(m*lambda - k)^2");
    // two quadratics with irrational roots
    let f = factor::factor(
        &ex("(lambda^2 - 2*w^2)*(lambda^2 - 3*w*lambda + w^2)"),
        lambda,
    );
    assert_eq!(f.factors.len(), 2);
    assert_eq!(f.exact_roots().len(), 4);
    // parameter content and a power of lambda
    let f = factor::factor(&ex("m*k*lambda^2 - k^2*lambda"), lambda);
    assert_eq!(show(&f), "k*lambda*(m*lambda - k)");
}

#[test]
fn minor_expansion_agrees_with_bareiss_on_dense_matrices() {
    use mdof_algebra::matrix::det_minors;
    let names = ["a", "b", "c", "d", "e"];
    for n in 1..=5 {
        // a dense symmetric matrix of distinct-ish polynomial entries
        let rows: Vec<Vec<Poly>> = (0..n)
            .map(|i| {
                (0..n)
                    .map(|j| {
                        let (lo, hi) = (i.min(j), i.max(j));
                        ex(&format!(
                            "{} - {}*{} + {}",
                            lo + hi + 1,
                            names[lo],
                            names[hi],
                            (i * j) as i64 - 2
                        ))
                        .num()
                        .clone()
                    })
                    .collect()
            })
            .collect();
        let mut copy = rows.clone();
        assert_eq!(det_minors(&rows), bareiss(&mut copy), "n = {n}");
    }
    // a zero pivot forces a row swap in Bareiss
    let rows = vec![
        vec![ex("0").num().clone(), ex("a").num().clone()],
        vec![ex("b").num().clone(), ex("1").num().clone()],
    ];
    let mut copy = rows.clone();
    assert_eq!(det_minors(&rows), ex("-a*b").num().clone());
    assert_eq!(bareiss(&mut copy), ex("-a*b").num().clone());
}

#[test]
fn parametric_rational_roots_come_out_when_the_coefficients_mix_parameters() {
    // fixed-fixed chain m, M, m with equal springs: the antisymmetric mode has lambda = 2k/m
    let lambda = Var::symbol("lambda");
    let k = Matrix::from_rows(vec![
        vec![ex("2*k"), ex("-k"), ex("0")],
        vec![ex("-k"), ex("2*k"), ex("-k")],
        vec![ex("0"), ex("-k"), ex("2*k")],
    ]);
    let m = Matrix::from_rows(vec![
        vec![ex("m"), ex("0"), ex("0")],
        vec![ex("0"), ex("M"), ex("0")],
        vec![ex("0"), ex("0"), ex("m")],
    ]);
    let det = k.sub(&m.scale(&RatFunc::var(lambda))).det();
    let f = factor::factor(&det, lambda);
    assert_eq!(f.expand(), det);
    let degrees: Vec<u32> = f.factors.iter().map(|x| x.poly.degree(lambda)).collect();
    assert_eq!(degrees, vec![1, 2]);
    assert_eq!(f.factors[0].poly, ex("m*lambda - 2*k").num().clone());
    let roots: Vec<RatFunc> = f.exact_roots().into_iter().map(|r| r.0).collect();
    assert!(roots.contains(&ex("2*k/m")));
    assert_eq!(roots.len(), 3);
}

/// det(K - lambda M) of an n-mass numeric chain with unequal masses and springs.
fn numeric_chain(n: usize) -> RatFunc {
    let lambda = RatFunc::var(Var::symbol("lambda"));
    let m = |i: usize| RatFunc::int(1 + (i as i64 * 7) % 5);
    let k = |i: usize| RatFunc::int(100 * (1 + (i as i64 * 3) % 9));
    Matrix::from_fn(n, n, |i, j| {
        if i == j {
            k(i).add(&k(i + 1)).sub(&m(i).mul(&lambda))
        } else if i.abs_diff(j) == 1 {
            k(i.max(j)).neg()
        } else {
            RatFunc::zero()
        }
    })
    .det()
}

#[test]
fn a_thirty_mass_numeric_chain_factors_exactly() {
    let x = Var::symbol("lambda");
    let det = numeric_chain(30);
    let f = factor::factor(&det, x);
    assert_eq!(f.expand(), det);
    // distinct real eigenvalues of an irreducible degree-30 polynomial: nothing splits
    // off, and its images modulo primes prove it irreducible
    assert_eq!(f.factors.len(), 1);
    assert_eq!(f.factors[0].poly.degree(x), 30);
    assert!(f.complete());
    // a planted rational root and a planted quadratic are found
    let planted = numeric_chain(8).mul(&ex("(7*lambda - 3)*(lambda^2 - 2)"));
    let g = factor::factor(&planted, x);
    assert_eq!(g.expand(), planted);
    let degrees: Vec<u32> = g.factors.iter().map(|f| f.poly.degree(x)).collect();
    assert_eq!(degrees, vec![1, 2, 8]);
}

#[test]
fn mathml_has_the_structure_of_the_latex() {
    let p = Printer::new(Style::MathMl);
    // a quotient, a power over a subscript, a true minus
    assert_eq!(
        p.ratfunc(&ex("-3*k1^2/(2*m)")),
        "<mrow><mo>&#x2212;</mo><mfrac><mrow><mn>3</mn><msubsup><mi>k</mi><mn>1</mn><mn>2</mn></msubsup></mrow><mrow><mn>2</mn><mi>m</mi></mrow></mfrac></mrow>"
    );
    // a square root in parentheses that keep their size; a Greek capital upright; a
    // product is a sequence of elements
    assert_eq!(
        p.ratfunc(&ex("Delta*(9 - sqrt(17))")),
        "<mi mathvariant=\"normal\">Δ</mi><mrow><mo stretchy=\"false\">(</mo><mrow><mn>9</mn><mo>&#x2212;</mo><msqrt><mn>17</mn></msqrt></mrow><mo stretchy=\"false\">)</mo></mrow>"
    );
    // a time derivative as a dot, a name of several letters spaced
    assert_eq!(
        p.ratfunc(&ex("EI*theta1'")),
        "<mrow><mspace width=\"0.1667em\"/><mi mathvariant=\"italic\">EI</mi><mspace width=\"0.1667em\"/></mrow><msub><mover accent=\"true\"><mi>θ</mi><mo>&#x2D9;</mo></mover><mn>1</mn></msub>"
    );
    assert_eq!(p.ratfunc(&ex("0")), "<mn>0</mn>");
    assert_eq!(
        print::mathml_symbol("x_a<b"),
        "<msub><mi>x</mi><mrow><mi>a</mi><mi>&lt;</mi><mi>b</mi></mrow></msub>"
    );
}

#[test]
fn a_power_is_refused_only_when_its_terms_would_be_too_many() {
    // (a + 1)^20 has 21 terms: far under the limit, though 2^20 is over it
    assert_eq!(ex("(a + 1)^20").num().len(), 21);
    assert_eq!(ex("(a + b + c)^12").num().len(), 91);
    let too_many = mdof_algebra::parse::parse("(a + b + c + d + e + f + g + h)^40").unwrap();
    let r = mdof_algebra::canon::canonical(&too_many, &mut |n, _, _| Ok(Var::symbol(n)));
    assert!(r.is_err());
}
