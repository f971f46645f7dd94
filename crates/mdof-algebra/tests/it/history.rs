//! Canonical forms and printed text do not depend on which symbols the process met
//! first. Each test runs in a process of its own (`alone`: the test binary started again for
//! that test only), so that it interns names in an adversarial order before anything else
//! of the suite has interned them.

use crate::common;
use common::ex;
use mdof_algebra::print;
use mdof_algebra::{RatFunc, Var};
use pretty_assertions::assert_eq;

/// Whether the test `name` of this module is in its process of its own. If not, runs this
/// binary again for that test only (`--exact`, one thread, `MDOF_ALONE` set), checks that it
/// ran and passed, and returns false: the caller returns at once.
fn alone(name: &str) -> bool {
    let module = module_path!().split_once("::").map_or("", |m| m.1);
    let test = format!("{module}::{name}");
    if std::env::var("MDOF_ALONE").is_ok_and(|t| t == test) {
        return true;
    }
    let out = std::process::Command::new(std::env::current_exe().unwrap())
        .args([test.as_str(), "--exact", "--test-threads=1"])
        .env("MDOF_ALONE", &test)
        .output()
        .unwrap();
    let stdout = String::from_utf8_lossy(&out.stdout);
    assert!(
        out.status.success() && stdout.contains("test result: ok. 1 passed"),
        "{test} alone:\n{stdout}\n{}",
        String::from_utf8_lossy(&out.stderr)
    );
    false
}

#[test]
fn adversarial_interning_order_changes_nothing() {
    if !alone("adversarial_interning_order_changes_nothing") {
        return;
    }
    // first use in reverse alphabetical order: interning order is the opposite of names'
    for name in ["zz", "x", "k2", "k10", "k1", "b", "a", "A"] {
        Var::symbol(name);
    }
    let f = ex("x/(k1 - k2)");
    assert_eq!(print::text(&f), "x/(k1 - k2)");
    // the denominator's leading term is the first by name, with a positive coefficient
    let (m, c) = &f.den().terms()[0];
    assert_eq!(m.pairs(), [(Var::symbol("k1"), 1)]);
    assert!(c.is_positive());
    assert_eq!(print::text(&ex("1/(k2 - k1)")), "-1/(k1 - k2)");
    assert_eq!(
        print::text(&ex("(a - b)/(k10 - k2 + A)")),
        "(a - b)/(A - k2 + k10)"
    );
    // the numerator's terms are stored by name too: k1 < k2 < k10
    let p = ex("k10 + k2 + k1");
    let lead: Vec<String> = p
        .num()
        .terms()
        .iter()
        .map(|(m, _)| print::text(&RatFunc::var(m.pairs()[0].0)))
        .collect();
    assert_eq!(lead, ["k1", "k2", "k10"]);
}

#[test]
fn kernels_order_by_their_printed_text() {
    if !alone("kernels_order_by_their_printed_text") {
        return;
    }
    // sin(q) interned before cos(p): kernels still order cos(p) < sin(q)
    let s = ex("sin(q)");
    let c = ex("cos(p)");
    let sum = s.add(&c);
    let first = sum.num().terms()[0].0.pairs()[0].0;
    assert_eq!(RatFunc::var(first), c);
    assert_eq!(print::text(&sum), "cos(p) + sin(q)");
    assert_eq!(
        print::text(&ex("1/(sin(q) - cos(p))")),
        "-1/(cos(p) - sin(q))"
    );
    // symbols come before kernels whatever their names
    let mixed = ex("sin(q)*zz + a*cos(p)");
    let vars: Vec<String> = mixed
        .num()
        .vars()
        .into_iter()
        .map(|v| print::text(&RatFunc::var(v)))
        .collect();
    assert_eq!(vars, ["a", "zz", "cos(p)", "sin(q)"]);
}
