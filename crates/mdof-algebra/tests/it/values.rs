//! The value types as Rust values: operators by reference and by value agree with the
//! methods, `Display` is the problem-file text, `FromStr` parses it back.

use crate::common;
use common::ex;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::rational::NonZeroQ;
use mdof_algebra::{print, Poly, RatFunc, Var, Q};
use proptest::prelude::*;

const NAMES: [&str; 3] = ["a", "b", "c"];

fn expr_text() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        (-5i64..=5).prop_map(|n| format!("({n})")),
        (0usize..3).prop_map(|i| NAMES[i].to_string()),
        (1i64..=4, 1i64..=4).prop_map(|(p, q)| format!("({p}/{q})")),
        (0usize..3).prop_map(|i| format!("sqrt({})", NAMES[i])),
        (0usize..3).prop_map(|i| format!("sin({})", NAMES[i])),
    ];
    leaf.prop_recursive(3, 16, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} + {y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} - {y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} * {y})")),
            (inner.clone(), 0usize..3).prop_map(|(x, i)| format!("({x}) / ({} + 3)", NAMES[i])),
        ]
    })
}

fn small_q() -> impl Strategy<Value = Q> {
    (-7i64..=7, 1i64..=5).prop_map(|(n, d)| Q::new(n.into(), d.into()))
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(120))]

    #[test]
    fn ratfunc_operators_agree_with_the_methods(x in expr_text(), y in expr_text(), k in small_q()) {
        let (a, b) = (ex(&x), ex(&y));
        prop_assert_eq!(&a + &b, a.add(&b));
        prop_assert_eq!(a.clone() + b.clone(), a.add(&b));
        prop_assert_eq!(&a - b.clone(), a.sub(&b));
        prop_assert_eq!(a.clone() * &b, a.mul(&b));
        prop_assert_eq!(-&a, a.neg());
        prop_assert_eq!(&a * &k, a.scale(&k));
        let mut c = a.clone();
        c += &b;
        c -= b.clone();
        prop_assert_eq!(&c, &a);
        c *= &b;
        prop_assert_eq!(&c, &a.mul(&b));
        if let Some(nz) = NonZeroQ::new(k.clone()) {
            prop_assert_eq!(&(&a / &nz) * &k, a.clone());
        }
        let sum: RatFunc = [a.clone(), b.clone(), a.clone()].iter().sum();
        prop_assert_eq!(sum, a.add(&b).add(&a));
        let product: RatFunc = vec![a.clone(), b.clone()].into_iter().product();
        prop_assert_eq!(product, a.mul(&b));
    }

    #[test]
    fn poly_operators_agree_with_the_methods(x in expr_text(), y in expr_text(), k in small_q()) {
        let (p, q) = (ex(&x).num().clone(), ex(&y).num().clone());
        prop_assert_eq!(&p + &q, p.add(&q));
        prop_assert_eq!(p.clone() - q.clone(), p.sub(&q));
        prop_assert_eq!(&p * q.clone(), p.mul(&q));
        prop_assert_eq!(-p.clone(), p.neg());
        prop_assert_eq!(&p * &k, p.scale(&k));
        let total: Poly = [p.clone(), q.clone()].into_iter().sum();
        prop_assert_eq!(total, p.add(&q));
    }

    #[test]
    fn display_is_the_text_and_parses_back(x in expr_text()) {
        let f = ex(&x);
        let shown = f.to_string();
        prop_assert_eq!(&shown, &print::text(&f));
        prop_assert_eq!(shown.parse::<RatFunc>().unwrap(), f.clone());
        prop_assert_eq!(x.parse::<RatFunc>().unwrap(), f.clone());
        prop_assert_eq!(f.num().to_string(), print::poly_text(f.num()));
    }

    #[test]
    fn rational_operators(a in small_q(), b in small_q()) {
        prop_assert_eq!(&a + &b - &b, a.clone());
        prop_assert_eq!(-(-a.clone()), a.clone());
        match NonZeroQ::new(b.clone()) {
            Some(nz) => {
                prop_assert_eq!(&(&a / &nz) * &b, a.clone());
                prop_assert_eq!(a.checked_div(&b), Some(&a / nz));
            }
            None => prop_assert_eq!(a.checked_div(&b), None),
        }
    }
}

#[test]
fn matrices_and_variables_display_in_the_text_syntax() {
    let m = Matrix::from_rows(vec![
        vec![ex("2*k"), ex("-k")],
        vec![ex("-k"), ex("k/(2*m)")],
    ]);
    assert_eq!(m.to_string(), "[[2*k, -k], [-k, k/(2*m)]]");
    assert_eq!(Matrix::zeros(0, 0).to_string(), "[]");
    let c = ex("cos(th1 - th2)");
    let v = c.num().terms()[0].0.pairs()[0].0;
    assert_eq!(v.to_string(), "cos(th1 - th2)");
    assert_eq!(Var::symbol("x1'").to_string(), "x1'");
    assert_eq!(ex("m*L^2").num().terms()[0].0.to_string(), "L^2*m");
    assert_eq!(Q::new((-3).into(), 4.into()).to_string(), "-3/4");
}

#[test]
fn parse_errors_say_where() {
    let e = "1/(a - a)".parse::<RatFunc>().unwrap_err();
    assert_eq!(e.message, "division by zero");
    let e = "2x".parse::<RatFunc>().unwrap_err();
    assert_eq!(e.span, 1..2);
    assert!(e.to_string().starts_with("unexpected `x` (at bytes 1..2)"));
    assert!(e.to_string().contains("\nhelp: "));
    let boxed: Box<dyn std::error::Error> = Box::new(e);
    assert!(boxed.to_string().contains("unexpected"));
}

#[test]
fn conversions() {
    assert_eq!(RatFunc::from(Q::int(3)), ex("3"));
    assert_eq!(RatFunc::from(-2i64), ex("-2"));
    assert_eq!(RatFunc::from(Var::symbol("z")), ex("z"));
    assert_eq!(Poly::from(Var::symbol("z")), ex("z").num().clone());
    assert_eq!(Poly::from(4i64), ex("4").num().clone());
}
