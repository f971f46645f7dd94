//! Property tests of the exact layer: ring laws, one canonical form, derivative rules,
//! and exact evaluation of the canonical form agreeing with evaluating the tree.

use mdof_algebra::calculus::partial;
use mdof_algebra::canon::canonical;
use mdof_algebra::parse::{parse, Expr, ExprKind};
use mdof_algebra::print;
use mdof_algebra::{RatFunc, Var, Q};
use proptest::prelude::*;

const NAMES: [&str; 4] = ["a", "b", "c", "d"];

/// Random expression text over a, b, c, d with small integers.
fn expr_text() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        (-5i64..=5).prop_map(|n| format!("({n})")),
        (0usize..4).prop_map(|i| NAMES[i].to_string()),
        (1i64..=4, 1i64..=4).prop_map(|(p, q)| format!("({p}/{q})")),
    ];
    leaf.prop_recursive(4, 24, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} + {y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} - {y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} * {y})")),
            (inner.clone(), 0u32..3).prop_map(|(x, n)| format!("({x})^{n}")),
            (inner.clone(), 0usize..4).prop_map(|(x, i)| format!("({x}) / ({} + 7)", NAMES[i])),
        ]
    })
}

fn canon(text: &str) -> RatFunc {
    let tree = parse(text).unwrap();
    canonical(&tree, &mut |n, _, _| Ok(Var::symbol(n))).unwrap()
}

/// Evaluate the tree itself, exactly, at a point.
fn eval_tree(e: &Expr, at: &dyn Fn(&str) -> Q) -> Option<Q> {
    Some(match &e.kind {
        ExprKind::Number(q) => q.clone(),
        ExprKind::Symbol(n, _) => at(n),
        ExprKind::Neg(a) => -eval_tree(a, at)?,
        ExprKind::Add(a, b) => eval_tree(a, at)? + eval_tree(b, at)?,
        ExprKind::Sub(a, b) => eval_tree(a, at)? - eval_tree(b, at)?,
        ExprKind::Mul(a, b) => eval_tree(a, at)? * eval_tree(b, at)?,
        ExprKind::Div(a, b) => {
            let d = eval_tree(b, at)?;
            if d == Q::from_integer(0.into()) {
                return None;
            }
            eval_tree(a, at)?.checked_div(&d)?
        }
        ExprKind::Pow(a, b) => {
            let base = eval_tree(a, at)?;
            let n: i32 = eval_tree(b, at)?.to_integer().try_into().ok()?;
            num_traits::pow(base, n as usize)
        }
        ExprKind::Call(..) => return None,
    })
}

fn point() -> impl Strategy<Value = Vec<(i64, i64)>> {
    proptest::collection::vec((-9i64..=9, 1i64..=5), 4)
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn ring_laws(x in expr_text(), y in expr_text(), z in expr_text()) {
        let (a, b, c) = (canon(&x), canon(&y), canon(&z));
        prop_assert_eq!(a.add(&b), b.add(&a));
        prop_assert_eq!(a.mul(&b), b.mul(&a));
        prop_assert_eq!(a.add(&b).add(&c), a.add(&b.add(&c)));
        prop_assert_eq!(a.mul(&b).mul(&c), a.mul(&b.mul(&c)));
        prop_assert_eq!(a.mul(&b.add(&c)), a.mul(&b).add(&a.mul(&c)));
        prop_assert!(a.sub(&a).is_zero());
        if !b.is_zero() {
            prop_assert_eq!(a.mul(&b).div(&b).unwrap(), a.clone());
        }
    }

    #[test]
    fn canonical_form_is_unique_and_printing_round_trips(x in expr_text(), y in expr_text()) {
        // the same value built two ways has one form
        let direct = canon(&format!("({x}) * ({y}) + ({x})"));
        let other = canon(&format!("({x}) * (({y}) + 1)"));
        prop_assert_eq!(&direct, &other);
        prop_assert_eq!(print::text(&direct), print::text(&other));
        prop_assert_eq!(canon(&print::text(&direct)), direct);
    }

    #[test]
    fn derivative_rules(x in expr_text(), y in expr_text()) {
        let v = Var::symbol("a");
        let (f, g) = (canon(&x), canon(&y));
        prop_assert_eq!(partial(&f.add(&g), v), partial(&f, v).add(&partial(&g, v)));
        prop_assert_eq!(partial(&f.mul(&g), v), partial(&f, v).mul(&g).add(&f.mul(&partial(&g, v))));
    }

    #[test]
    fn exact_evaluation_agrees_with_the_tree(x in expr_text(), p in point()) {
        let tree = parse(&x).unwrap();
        let value = |n: &str| {
            let i = NAMES.iter().position(|m| *m == n).unwrap();
            Q::new(p[i].0.into(), p[i].1.into())
        };
        let f = canon(&x);
        if let Some(expected) = eval_tree(&tree, &value) {
            let got = f.eval_q(&|v: Var| Some(value(&v.symbol_name().unwrap())));
            // the canonical form may be defined where the tree divided by zero, never the reverse
            prop_assert_eq!(got, Some(expected));
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(400))]

    /// Whatever is typed, parsing and canonicalising give a value or an error, never a panic.
    #[test]
    fn arbitrary_text_never_panics(s in "[a-d0-9+*/^()'. eEsqrtincoxp-]{0,24}") {
        if let Ok(tree) = parse(&s) {
            let _ = canonical(&tree, &mut |n, p, _| Ok(Var::symbol(&format!("{n}{}", "'".repeat(p as usize)))));
        }
    }
}

/// The natural order of names as first written (chunks of digits compared by value).
fn reference_compare_names(a: &str, b: &str) -> std::cmp::Ordering {
    fn chunks(s: &str) -> Vec<(bool, String)> {
        let mut out: Vec<(bool, String)> = Vec::new();
        for c in s.chars() {
            let digit = c.is_ascii_digit();
            match out.last_mut() {
                Some((d, buf)) if *d == digit => buf.push(c),
                _ => out.push((digit, c.to_string())),
            }
        }
        out
    }
    let (ca, cb) = (chunks(a), chunks(b));
    for (x, y) in ca.iter().zip(cb.iter()) {
        let ord = match (x.0, y.0) {
            (true, true) => x.1.len().cmp(&y.1.len()).then_with(|| x.1.cmp(&y.1)),
            _ => x.1.cmp(&y.1),
        };
        if ord != std::cmp::Ordering::Equal {
            return ord;
        }
    }
    ca.len().cmp(&cb.len()).then_with(|| a.cmp(b))
}

/// Expression text over a, b, c, d with kernels too.
fn expr_with_kernels() -> impl Strategy<Value = String> {
    let leaf = prop_oneof![
        (-5i64..=5).prop_map(|n| format!("({n})")),
        (0usize..4).prop_map(|i| NAMES[i].to_string()),
        (0usize..4, 0usize..4).prop_map(|(i, j)| format!("cos({} - {})", NAMES[i], NAMES[j])),
        (0usize..4).prop_map(|i| format!("sin({})", NAMES[i])),
        (0usize..4).prop_map(|i| format!("sqrt({})", NAMES[i])),
    ];
    leaf.prop_recursive(3, 16, 2, |inner| {
        prop_oneof![
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} + {y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} - {y})")),
            (inner.clone(), inner.clone()).prop_map(|(x, y)| format!("({x} * {y})")),
            (inner.clone(), 0usize..4, 0usize..4)
                .prop_map(|(x, i, j)| format!("({x}) / ({} - 2*{} + 3)", NAMES[i], NAMES[j])),
        ]
    })
}

/// `text` with a, b, c, d renamed, interning the new names first in the order `order`.
fn canon_renamed(text: &str, family: &str, order: &[usize]) -> RatFunc {
    let rename = |n: &str| format!("{family}{n}");
    for &i in order {
        Var::symbol(&rename(NAMES[i]));
    }
    let tree = parse(text).unwrap();
    canonical(&tree, &mut |n, _, _| Ok(Var::symbol(&rename(n)))).unwrap()
}

static FAMILY: std::sync::atomic::AtomicUsize = std::sync::atomic::AtomicUsize::new(0);

proptest! {
    #![proptest_config(ProptestConfig::with_cases(200))]

    #[test]
    fn names_sort_in_their_natural_order(a in "[a-zA-Z0-9_']{0,8}", b in "[a-zA-Z0-9_']{0,8}") {
        prop_assert_eq!(print::compare_names(&a, &b), reference_compare_names(&a, &b));
    }

    /// The same expression over fresh symbols interned in two different orders has the
    /// same form, term by term, and the same text.
    #[test]
    fn forms_do_not_depend_on_interning_order(
        x in expr_with_kernels(),
        order in Just(vec![0usize, 1, 2, 3]).prop_shuffle(),
    ) {
        let n = FAMILY.fetch_add(1, std::sync::atomic::Ordering::Relaxed);
        let (fx, fy) = (format!("h{n}x_"), format!("h{n}y_"));
        let reversed: Vec<usize> = order.iter().rev().copied().collect();
        let ex = canon_renamed(&x, &fx, &order);
        let ey = canon_renamed(&x, &fy, &reversed);
        let (tx, ty) = (print::text(&ex), print::text(&ey));
        prop_assert_eq!(tx.replace(&fx, &fy), ty.clone());
        let shape = |f: &RatFunc, family: &str| -> Vec<(String, String)> {
            [f.num(), f.den()]
                .into_iter()
                .flat_map(|p| p.terms().iter())
                .map(|(m, c)| (print::poly_text(&mdof_algebra::Poly::term(m.clone(), Q::one())).replace(family, "_"), c.to_string()))
                .collect()
        };
        prop_assert_eq!(shape(&ex, &fx), shape(&ey, &fy));
        prop_assert_eq!(canon_renamed(&ty, "", &[]), ey);
    }
}

fn upoly_mul(a: &[Q], b: &[Q]) -> Vec<Q> {
    let mut out = vec![Q::zero(); a.len() + b.len() - 1];
    for (i, x) in a.iter().enumerate() {
        for (j, y) in b.iter().enumerate() {
            out[i + j] += x * y;
        }
    }
    out
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(64))]

    /// Planted linear factors (some repeated) and quadratics with real roots come out of
    /// the numeric factorisation, and the factors multiply back to the input.
    #[test]
    fn numeric_factorisation_finds_planted_factors(
        linear in proptest::collection::vec((1i64..=40, -60i64..=60, 1u32..=2), 0..4),
        quadratic in proptest::collection::vec((1i64..=9, 1i64..=30), 0..3),
        scale in 1i64..=12,
    ) {
        let mut p = vec![Q::int(scale)];
        let mut planted = Vec::new();
        for &(b, a, mult) in &linear {
            for _ in 0..mult {
                p = upoly_mul(&p, &[Q::int(a), Q::int(b)]);
            }
            planted.push(Q::new((-a).into(), b.into()));
        }
        for &(c, s) in &quadratic {
            // c x^2 - s: real roots, irrational unless c s is a square
            p = upoly_mul(&p, &[Q::int(-s), Q::int(0), Q::int(c)]);
        }
        let factors = mdof_algebra::factor::numeric_factors(&p);
        let mut product = vec![Q::one()];
        for (f, mult, _) in &factors {
            for _ in 0..*mult {
                product = upoly_mul(&product, f);
            }
        }
        let degree = |v: &[Q]| v.len() - 1;
        prop_assert_eq!(degree(&product), degree(&p));
        let ratio = p[degree(&p)].checked_div(&product[degree(&product)]).unwrap();
        let scaled: Vec<Q> = product.iter().map(|c| c * &ratio).collect();
        prop_assert_eq!(scaled, p.clone());
        for r in planted {
            let found = factors.iter().any(|(f, _, irr)| {
                f.len() == 2 && *irr && (-&f[0]).checked_div(&f[1]) == Some(r.clone())
            });
            prop_assert!(found, "root {} not found", r);
        }
        for (f, _, irreducible) in &factors {
            if f.len() == 2 {
                prop_assert!(*irreducible);
            }
        }
    }
}

proptest! {
    #![proptest_config(ProptestConfig::with_cases(150))]

    /// Substituting rational functions and then evaluating equals evaluating at the
    /// substituted values.
    #[test]
    fn substitution_commutes_with_evaluation(
        x in expr_text(),
        va in expr_text(),
        vb in expr_text(),
        p in point(),
    ) {
        use mdof_algebra::calculus::try_substitute;
        let f = canon(&x);
        let (a, b) = (Var::symbol("a"), Var::symbol("b"));
        // the values use c and d only, so that the substitution is simultaneous
        let only_cd = |t: &str| canon(&t.replace('a', "c").replace('b', "d"));
        let values: std::collections::HashMap<Var, RatFunc> =
            [(a, only_cd(&va)), (b, only_cd(&vb))].into_iter().collect();
        let point = |v: Var| {
            let i = NAMES.iter().position(|m| **m == *v.symbol_name().unwrap()).unwrap();
            Some(Q::new(p[i].0.into(), p[i].1.into()))
        };
        let (Some(at_a), Some(at_b)) = (values[&a].eval_q(&point), values[&b].eval_q(&point)) else {
            return Ok(());
        };
        let shifted = |v: Var| {
            if v == a { Some(at_a.clone()) } else if v == b { Some(at_b.clone()) } else { point(v) }
        };
        let Some(expected) = f.eval_q(&shifted) else {
            return Ok(());
        };
        if let Some(g) = try_substitute(&f, &values) {
            if let Some(got) = g.eval_q(&point) {
                prop_assert_eq!(got, expected);
            }
        }
    }
}
