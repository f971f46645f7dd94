//! The frequency equation det(K - lambda M) = 0: accepted up to a factor free of lambda, in
//! lambda = omega^2 or in omega; a wrong one diagnosed from the determinant itself — a
//! product of its expansion with the wrong sign or left out, an entry that differs, a root
//! lambda = 0 missing, the wrong degree — with its expected form factored and bounded.

use super::answers::Given;
use super::checker::{Checker, Symbols};
use super::compare::{number, ratio_free_of, text};
use super::diagnoses::Diagnosis;
use super::display;
use super::message::{hide, math};
use super::outcome::Outcome;
use super::report::{Place, Verdict};
use super::solution::Solution;
use super::wrong_shape;
use mdof_algebra::calculus::try_substitute;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::poly::{Poly, Q};
use mdof_algebra::{RatFunc, Var};
use std::collections::HashMap;

/// A polynomial in omega with even powers only, written in lambda = omega^2.
fn in_lambda(p: &RatFunc, omega: Var, lambda: Var) -> Option<RatFunc> {
    if p.den().contains_var(omega) {
        return None;
    }
    let coeffs = p.num().coefficients_in(omega);
    if coeffs
        .iter()
        .enumerate()
        .any(|(k, c)| k % 2 == 1 && !c.is_zero())
    {
        return None;
    }
    let even: Vec<Poly> = coeffs.iter().step_by(2).cloned().collect();
    let num = Poly::from_coefficients(&even, lambda);
    RatFunc::from(num).div(&RatFunc::from(p.den().clone()))
}

fn renamed(p: &RatFunc, from: Var, to: Var) -> Option<RatFunc> {
    let map: HashMap<Var, RatFunc> = [(from, RatFunc::var(to))].into_iter().collect();
    try_substitute(p, &map)
}

/// Whether a polynomial in lambda is det(K - lambda M) of a solution up to a factor free of
/// lambda (exactly, or at the values for a numeric polynomial; numbers with decimals by
/// their roots).
fn same_polynomial(c: &Checker, p: &RatFunc, s: &Solution) -> bool {
    let lambda = [c.lambda];
    let p = c.scale.expand(p);
    if let Some(e) = &s.characteristic {
        if ratio_free_of(&p, &c.scale.expand(e), &lambda).is_some() {
            return true;
        }
    }
    if !p.symbols().iter().all(|v| v.is_numeric() || *v == c.lambda) {
        return false;
    }
    if let Some(e) = &s.valued_characteristic {
        if ratio_free_of(&p, e, &lambda).is_some() {
            return true;
        }
    }
    // decimals: the roots within the tolerance
    let coeffs: Option<Vec<f64>> = p
        .num()
        .coefficients_in(c.lambda)
        .iter()
        .map(|k| RatFunc::from(k.clone()).eval_f64(&|_| None))
        .collect();
    let Some(coeffs) = coeffs else { return false };
    let mut roots = super::compare::real_roots(&coeffs);
    let mut expected: Vec<f64> = s.modes.iter().filter_map(|m| m.lambda_number).collect();
    if roots.len() != expected.len() || expected.len() != s.size() {
        return false;
    }
    roots.sort_by(f64::total_cmp);
    expected.sort_by(f64::total_cmp);
    let size = s.lambda_size();
    roots
        .iter()
        .zip(&expected)
        .all(|(r, e)| c.scale.close(*r, *e, size * 1e-6))
}

/// The expected equation as shown: factored when it factors, bounded.
fn expected_text(c: &Checker) -> String {
    let e = c
        .reference
        .characteristic
        .as_ref()
        .or(c.reference.valued_characteristic.as_ref());
    match e {
        Some(e) => display::bounded(format!("{} = 0", factored(e, c.lambda))),
        None => "det(K - lambda*M) = 0".into(),
    }
}

/// Check the frequency equation; the student's polynomial in lambda when it is wrong (its
/// roots carry forward to the eigenvalues and frequencies).
pub(super) fn polynomial(c: &Checker, given: &Given) -> (Outcome, Option<RatFunc>) {
    let Given::One(item) = given else {
        return (
            wrong_shape(c, given, "one equation, e.g. \"lambda*(m*lambda - k) = 0\""),
            None,
        );
    };
    let place = || Place::Item("equation".into());
    let mut o = Outcome::of(1);
    let shown = expected_text(c);
    let p = match c.equation(item, Symbols::Polynomial) {
        Ok(p) => p,
        Err(e) => {
            o.unreadable(
                place(),
                shown,
                &item.text,
                format!(
                    "The frequency equation does not read as an equation: {}.",
                    e.text()
                ),
            );
            return (o, None);
        }
    };
    let expected_clause = hide(format!(" Expected {}.", math(&shown)));
    let (has_l, has_w) = (p.depends_on(c.lambda), p.depends_on(c.omega));
    if has_l == has_w {
        let (code, why) = if has_l {
            (
                Diagnosis::MixedVariables,
                "Write the frequency equation in one variable: lambda = omega^2, or omega",
            )
        } else {
            (Diagnosis::NoVariable, "The frequency equation is a polynomial in lambda = omega^2 (det(K - lambda M) = 0); yours contains neither lambda nor omega")
        };
        o.say(format!("{why} {}.{expected_clause}", code.tag()));
        o.entry(place(), Verdict::Incorrect, shown, &item.text, vec![code]);
        return (o, None);
    }
    let in_l = if has_w {
        in_lambda(&p, c.omega, c.lambda)
    } else {
        Some(p.clone())
    };
    if let Some(pl) = &in_l {
        if same_polynomial(c, pl, &c.reference) {
            o.right = 1;
            return (o, None);
        }
        if c.own
            .as_ref()
            .is_some_and(|own| same_polynomial(c, pl, own))
        {
            o.carried_entry(place(), shown.clone(), &item.text, &c.own_label);
            o.say(format!(
                "Your frequency equation is det(K - lambda M) = 0 of your {} (carried forward).{}",
                c.own_label,
                hide(format!(
                    " With the correct matrices it is {}.",
                    math(&shown)
                ))
            ));
            return (o, None);
        }
    }
    // omega written where omega^2 belongs
    if has_w {
        if let Some(pl) =
            renamed(&p, c.omega, c.lambda).filter(|pl| same_polynomial(c, pl, &c.reference))
        {
            o.entry(
                place(),
                Verdict::Incorrect,
                shown,
                &item.text,
                vec![Diagnosis::OmegaSquaredForOmega],
            );
            o.say(format!("Your equation is det(K - omega M) = 0 {}: the harmonic solution x = X sin(omega t) gives x'' = -omega^2 x, so the frequency equation is det(K - omega^2 M) = 0.{expected_clause}", Diagnosis::OmegaSquaredForOmega.tag()));
            return (o, Some(pl));
        }
    }
    let mut codes = Vec::new();
    let mut notes = Vec::new();
    let pl = match in_l.or_else(|| {
        let pl = renamed(&p, c.omega, c.lambda)?;
        codes.push(Diagnosis::OmegaSquaredForOmega);
        notes.push("it has odd powers of omega, so omega stands where omega^2 belongs: x = X sin(omega t) gives x'' = -omega^2 x".to_string());
        Some(pl)
    }) {
        Some(pl) => pl,
        None => {
            o.entry(place(), Verdict::Incorrect, shown, &item.text, vec![Diagnosis::OddPowers]);
            o.say(format!("Your equation has odd powers of omega {}, but det(K - omega^2 M) contains omega only as omega^2.{expected_clause}", Diagnosis::OddPowers.tag()));
            return (o, None);
        }
    };
    wrong_polynomial(c, &pl, &mut codes, &mut notes);
    o.say(format!(
        "Your frequency equation is not det(K - lambda M) = 0{}: {}.{expected_clause}",
        codes
            .first()
            .map(|d| format!(" {}", d.tag()))
            .unwrap_or_default(),
        notes.join("; ")
    ));
    o.entry(place(), Verdict::Incorrect, shown, &item.text, codes);
    (o, Some(pl))
}

/// What is wrong with a polynomial in lambda that is not the frequency equation.
fn wrong_polynomial(
    c: &Checker,
    pl: &RatFunc,
    codes: &mut Vec<Diagnosis>,
    notes: &mut Vec<String>,
) {
    let n = c.reference.size();
    let rigid = c.reference.modes.iter().any(|m| m.rigid);
    let zero: HashMap<Var, RatFunc> = [(c.lambda, RatFunc::zero())].into_iter().collect();
    let zero_root = try_substitute(pl, &zero).is_some_and(|v| v.is_zero());
    if rigid && !zero_root {
        codes.push(Diagnosis::MissingRigidBodyMode);
        notes.push("the system can move as a rigid body without straining any spring (K is singular), so lambda = 0 is a root: the equation has a factor lambda".to_string());
    }
    let degree = pl.num().degree(c.lambda) as usize;
    if degree != n {
        codes.push(Diagnosis::Degree);
        notes.push(format!("det(K - lambda M) of a {n} × {n} system has degree {n} in lambda; yours has degree {degree}"));
    } else if let Some((code, why)) = determinant_slip(c, pl) {
        codes.push(code);
        notes.push(why);
    }
    let roots = c.reference.roots_of(pl, c.lambda, &c.scale);
    let shown: Vec<String> = roots
        .modes
        .iter()
        .map(|m| {
            m.lambda
                .as_ref()
                .map(text)
                .or(m.lambda_number.map(number))
                .unwrap_or_default()
        })
        .collect();
    if !shown.is_empty() && shown.iter().all(|s| s.len() <= 40) {
        notes.push(format!("its roots are lambda = {}", shown.join(", ")));
    }
    if notes.is_empty() {
        notes.push("its roots are not the system's eigenvalues".into());
    }
}

/// The slip in expanding det(K - lambda M) that gives the student's polynomial (up to a
/// factor free of lambda): a product of the expansion with the wrong sign or left out, or
/// a diagonal entry of K or M that differs.
fn determinant_slip(c: &Checker, pl: &RatFunc) -> Option<(Diagnosis, String)> {
    let s = &c.reference;
    let n = s.size();
    if n > 4 {
        return None;
    }
    let lambda = RatFunc::var(c.lambda);
    let pencil = s
        .stiffness
        .sub(&s.mass.scale(&lambda))
        .map(|x| c.scale.expand(x));
    let e = c.scale.expand(s.characteristic.as_ref()?);
    let g = c.scale.expand(pl);
    let (gc, ec) = (
        g.num().coefficients_in(c.lambda),
        e.num().coefficients_in(c.lambda),
    );
    let mut ratios: Vec<RatFunc> = Vec::new();
    for (a, b) in gc.iter().zip(&ec) {
        if a.is_zero() || b.is_zero() {
            continue;
        }
        let r = RatFunc::from(a.clone())
            .mul(&RatFunc::from(e.den().clone()))
            .div(&RatFunc::from(b.clone()).mul(&RatFunc::from(g.den().clone())))?;
        if !ratios.contains(&r) {
            ratios.push(r);
        }
    }
    for r in ratios {
        let d = g.div(&r)?.sub(&e);
        if d.is_zero() {
            continue;
        }
        if let Some(found) = product_slip(c, &pencil, &d) {
            return Some(found);
        }
        if let Some(found) = entry_slip(c, &pencil, &d) {
            return Some(found);
        }
    }
    factor_slip(c, &pencil, &g, &e)
}

/// A sign slip inside one factor of a factored equation: the student's factors are the
/// determinant's but one, which is the determinant's with some of its terms negated; named
/// with the entry of K - lambda M it is, or the entries taken out before it.
fn factor_slip(
    c: &Checker,
    pencil: &Matrix,
    g: &RatFunc,
    e: &RatFunc,
) -> Option<(Diagnosis, String)> {
    let (fg, fe) = (
        mdof_algebra::factor::factor(g, c.lambda),
        mdof_algebra::factor::factor(e, c.lambda),
    );
    let mut theirs: Vec<Poly> = Vec::new();
    for f in &fg.factors {
        theirs.extend(std::iter::repeat_n(f.poly.clone(), f.multiplicity as usize));
    }
    let mut left: Vec<Poly> = Vec::new();
    for f in &fe.factors {
        for _ in 0..f.multiplicity {
            match theirs.iter().position(|t| *t == f.poly) {
                Some(k) => {
                    theirs.remove(k);
                }
                None => left.push(f.poly.clone()),
            }
        }
    }
    let ([yours], [right]) = (theirs.as_slice(), left.as_slice()) else {
        return None;
    };
    let flipped = |a: &Poly, b: &Poly| -> Option<Vec<(mdof_algebra::poly::Monomial, Q)>> {
        let mut out = Vec::new();
        for (m, q) in b.terms() {
            let mine = a
                .terms()
                .iter()
                .find(|(n, _)| n == m)
                .map(|(_, r)| r.clone());
            match mine {
                Some(r) if r == *q => {}
                Some(r) if r == -q.clone() => out.push((m.clone(), q.clone())),
                _ => return None,
            }
        }
        (a.terms().len() == b.terms().len() && !out.is_empty() && out.len() < b.terms().len())
            .then_some(out)
    };
    let wrong = [flipped(yours, right), flipped(&yours.neg(), right)]
        .into_iter()
        .flatten()
        .min_by_key(|w| w.len())?;
    let poly_text = |p: &Poly| text(&RatFunc::from(p.clone()));
    let shown = |sign: i64| -> Vec<String> {
        wrong
            .iter()
            .map(|(m, q)| {
                let t = poly_text(&Poly::term(m.clone(), q.clone() * Q::int(sign)));
                format!("`{}{t}`", if t.starts_with('-') { "" } else { "+" })
            })
            .collect()
    };
    let (mine, theirs_terms) = (shown(-1), shown(1));
    // the entries of K - lambda M the factors are (up to a number)
    let n = pencil.rows();
    let entry = |f: &Poly| -> Option<String> {
        (0..n).find_map(|i| {
            let x = pencil.get(i, i);
            let r = x.div(&RatFunc::from(f.clone()))?;
            (!x.is_zero() && r.as_constant().is_some())
                .then(|| format!("K{a}{a} - lambda*M{a}{a} = {}", math(text(x)), a = i + 1))
        })
    };
    let whence = match entry(right) {
        Some(name) => format!("it is the entry {name}"),
        None => {
            let out: Vec<String> = fe
                .factors
                .iter()
                .filter(|f| f.poly != *right)
                .map(|f| match entry(&f.poly) {
                    Some(name) => name,
                    None => math(poly_text(&f.poly)),
                })
                .collect();
            if out.is_empty() {
                "the whole determinant".to_string()
            } else {
                format!(
                    "what is left once {} {} taken out",
                    super::diagnoses::and_list(&out),
                    if out.len() == 1 { "is" } else { "are" }
                )
            }
        }
    };
    Some((
        Diagnosis::Sign,
        format!(
            "a term of your factor {} has the wrong sign{}",
            math(poly_text(yours)),
            hide(format!(
                ": {} where the factor {} of det(K - lambda M) has {} ({whence})",
                super::diagnoses::and_list(&mine),
                math(poly_text(right)),
                super::diagnoses::and_list(&theirs_terms),
            ))
        ),
    ))
}

/// Every permutation of 0..n with its sign.
fn permutations(n: usize) -> Vec<(Vec<usize>, i64)> {
    if n == 0 {
        return vec![(Vec::new(), 1)];
    }
    let mut out = Vec::new();
    for (p, s) in permutations(n - 1) {
        for k in 0..n {
            let mut q = p.clone();
            q.insert(k, n - 1);
            // inserting n-1 at k moves it past (n-1-k) elements
            let sign = if (n - 1 - k) % 2 == 0 { s } else { -s };
            out.push((q, sign));
        }
    }
    out
}

/// A product of the determinant's expansion with the wrong sign (d = -2 sign P) or left
/// out (d = -sign P).
fn product_slip(c: &Checker, pencil: &Matrix, d: &RatFunc) -> Option<(Diagnosis, String)> {
    let n = pencil.rows();
    let letters = |p: &[usize]| -> String {
        p.iter()
            .enumerate()
            .map(|(i, &j)| format!("(K{a}{b} - lambda*M{a}{b})", a = i + 1, b = j + 1))
            .collect::<Vec<_>>()
            .join("*")
    };
    for (p, sign) in permutations(n) {
        let product = p
            .iter()
            .enumerate()
            .fold(RatFunc::one(), |acc, (i, &j)| acc.mul(pencil.get(i, j)));
        if product.is_zero() {
            continue;
        }
        let signed = product.scale(&mdof_algebra::Q::int(sign));
        let minus = if sign < 0 { "minus" } else { "plus" };
        if *d == signed.scale(&mdof_algebra::Q::int(-2)) {
            return Some((Diagnosis::Sign, format!(
                "the product {} enters det(K - lambda M) with the sign of its permutation, {minus}; yours has it the other way{}",
                letters(&p),
                hide(format!(" ({} = {})", letters(&p), math(text(&product))))
            )));
        }
        if *d == signed.neg() {
            return Some((
                Diagnosis::MissingTerm,
                format!(
                    "the product {} of det(K - lambda M) is left out",
                    letters(&p)
                ),
            ));
        }
    }
    let _ = c;
    None
}

/// A diagonal entry of K or M that differs: d = delta times its cofactor (times -lambda
/// for M), delta free of lambda.
fn entry_slip(c: &Checker, pencil: &Matrix, d: &RatFunc) -> Option<(Diagnosis, String)> {
    let n = pencil.rows();
    for i in 0..n {
        let keep: Vec<usize> = (0..n).filter(|&k| k != i).collect();
        let minor = Matrix::from_fn(n - 1, n - 1, |a, b| pencil.get(keep[a], keep[b]).clone());
        let cofactor = if n == 1 { RatFunc::one() } else { minor.det() };
        for (letter, by) in [
            ("K", cofactor.clone()),
            ("M", cofactor.mul(&RatFunc::var(c.lambda)).neg()),
        ] {
            let Some(delta) = d.div(&by) else { continue };
            if delta.is_zero() || delta.depends_on(c.lambda) {
                continue;
            }
            return Some((Diagnosis::WrongTerm, format!(
                "it is the determinant with entry ({a}, {a}) of {letter} changed{}: check {letter}{a}{a} in K - lambda M",
                hide(format!(" by {}", math(text(&delta)))),
                a = i + 1
            )));
        }
    }
    None
}

/// A polynomial in lambda shown factored when it factors.
fn factored(p: &RatFunc, lambda: Var) -> String {
    let f = mdof_algebra::factor::factor(p, lambda);
    if f.factors.len() > 1 || f.factors.iter().any(|x| x.multiplicity > 1) {
        mdof_algebra::print::Printer::new(mdof_algebra::print::Style::Text).factorisation(&f)
    } else {
        text(p)
    }
}

#[cfg(test)]
mod tests {
    use super::permutations;

    #[test]
    fn permutations_carry_their_signs() {
        let p = permutations(3);
        assert_eq!(p.len(), 6);
        let sign = |q: &[usize]| p.iter().find(|(x, _)| x == q).unwrap().1;
        assert_eq!(sign(&[0, 1, 2]), 1);
        assert_eq!(sign(&[1, 0, 2]), -1);
        assert_eq!(sign(&[1, 2, 0]), 1);
        assert_eq!(sign(&[2, 1, 0]), -1);
    }
}
