//! Property tests of the exact layer: ring laws, one canonical form, derivative rules,
//! and exact evaluation of the canonical form agreeing with evaluating the tree.

mod common;
use mdof::algebra::calculus::partial;
use mdof::algebra::canon::canonical;
use mdof::algebra::parse::{parse, Expr, ExprKind};
use mdof::algebra::print;
use mdof::algebra::{RatFunc, Var, Q};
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
            eval_tree(a, at)? / d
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

#[test]
fn arbitrary_problem_files_never_panic() {
    use mdof::diagnostic::Source;
    use mdof::model::Problem;
    // one alternative from each group, in order: many valid files and many broken ones
    let groups: &[&[&str]] = &[
        &["title = \"t\"\n", ""],
        &["coordinates = [\"x\", \"y\"]\n", "coordinates = [\"x\"]\n", "coordinates = []\n", ""],
        &["[parameters]\nm = \"1 kg\"\nk = \"2 N/m\"\n", "[parameters]\nm = {}\nk = -1\n", "[parameters]\nm = \"0 kg\"\nk = \"k\"\n"],
        &[
            "[energies]\nkinetic = \"1/2*m*x'^2 + 1/2*m*y'^2\"\npotential = \"1/2*k*x^2 + 1/2*k*(x - y)^2\"\n",
            "[energies]\nkinetic = \"1/2*m*x'^2\"\npotential = \"k/x + cos(x)\"\n",
            "[energies]\nkinetic = \"1/2*m*x'^2 + 1/2*m*y'^2\"\npotential = \"-m*cos(x) - m*cos(y)\"\n",
            "[matrices]\nmass = [[\"m\", 0], [0, \"m\"]]\nstiffness = [[\"2*k\", \"-k\"], [\"-k\", \"k\"]]\n",
            "[matrices]\nmass = [[1, 0], [0, 1]]\nflexibility = [[1, 1], [1, 1]]\n",
            "[matrices]\nmass = [[\"m\"]]\nstiffness = [[0]]\n",
            "[beam]\nsupport = \"cantilever\"\nlength = 1\nEI = \"k\"\nmasses = [{ at = 1, mass = \"m\" }, { at = 0.5, mass = \"m\" }]\n",
            "[beam]\nsupport = \"clamped-clamped\"\nlength = 2\nEI = 1\ndistributed_mass = \"m\"\nstations = 2\n",
        ],
        &["", "[equilibrium]\nx = \"0\"\n", "[equilibrium]\nx = \"1\"\n"],
        &["", "[matrix_iteration]\niterations = 3\n", "[matrix_iteration]\nmodes = 2\nhighest = true\n", "[matrix_iteration]\nstart = [1, -1]\n"],
        &["", "[dunkerley]\n", "[rayleigh]\ntrial = \"static\"\n", "[rayleigh]\ntrial = [1, 2]\n", "[whirling]\n"],
        &["", "[solve]\noperating_speed = \"1 Hz\"\nnormalise = \"mass\"\n"],
    ];
    let mut state: u64 = 0x2545_F491_4F6C_DD1D;
    let mut analysed = 0;
    for _ in 0..300 {
        let mut text = String::new();
        for g in groups {
            state ^= state << 13;
            state ^= state >> 7;
            state ^= state << 17;
            text.push_str(g[(state % g.len() as u64) as usize]);
        }
        let result = std::panic::catch_unwind(|| {
            match Problem::parse(Source::new("fuzz.toml", text.as_str())) {
                Ok(p) => mdof::analysis::analyse(p)
                    .map(|a| {
                        let doc = mdof::report::document::build(&a);
                        let _ = mdof::report::json::render(&a, &doc);
                        let _ = mdof::report::key::problem_latex(&doc, &Default::default());
                    })
                    .is_ok(),
                Err(_) => false,
            }
        });
        match result {
            Ok(true) => analysed += 1,
            Ok(false) => {}
            Err(_) => panic!("panicked on:\n{text}"),
        }
    }
    assert!(
        analysed > 10,
        "too few files were valid to exercise the pipeline: {analysed}"
    );
}
