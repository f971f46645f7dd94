//! An expression collected by chosen variables, in their order: `f = sum c_j * v^a_j`,
//! each coefficient free of the variables, the terms ordered by the first variable each
//! holds (then lower degree first), the term free of them last. What the variables are,
//! and which order they go in, is the caller's choice: the algebra only collects.

use super::{signed_coefficient, Printer};
use crate::poly::{Monomial, Poly, Q};
use crate::ratfunc::RatFunc;
use crate::var::Var;
use std::cmp::Ordering;
use std::collections::HashMap;

/// Variables with their exponents.
type Powers = Vec<(Var, u32)>;

/// One collected term: `coefficient * power`, the coefficient free of the variables.
#[derive(Clone, Debug, PartialEq)]
pub struct Collected {
    /// The coefficient: free of every variable collected by.
    pub coefficient: RatFunc,
    /// The product of the variables' powers (1 for the term free of them).
    pub power: Monomial,
}

/// The sort key of a power of the variables: the position of the first variable it
/// holds (past the end for none), its degree, then its exponents, higher first.
fn key(m: &Monomial, vars: &[Var]) -> (usize, u32, Vec<std::cmp::Reverse<u32>>) {
    let exponents: Vec<u32> = vars.iter().map(|v| m.degree(*v)).collect();
    let first = exponents.iter().position(|e| *e > 0).unwrap_or(vars.len());
    let degree = exponents.iter().sum();
    (
        first,
        degree,
        exponents.into_iter().map(std::cmp::Reverse).collect(),
    )
}

/// `f` collected by the powers of `vars`, in their order (see the module); None when
/// the denominator holds one of them. A zero `f` has no terms.
pub fn collect(f: &RatFunc, vars: &[Var]) -> Option<Vec<Collected>> {
    if vars.iter().any(|v| f.den().contains_var(*v)) {
        return None;
    }
    let mut groups: Vec<(Monomial, Vec<(Monomial, Q)>)> = Vec::new();
    let mut index: HashMap<Monomial, usize> = HashMap::new();
    for (m, c) in f.num().terms() {
        let (inside, outside): (Powers, Powers) =
            m.pairs().iter().partition(|(v, _)| vars.contains(v));
        let power = Monomial::from_pairs(inside);
        let at = *index.entry(power.clone()).or_insert_with(|| {
            groups.push((power, Vec::new()));
            groups.len() - 1
        });
        groups[at]
            .1
            .push((Monomial::from_pairs(outside), c.clone()));
    }
    let mut out: Vec<Collected> = groups
        .into_iter()
        .map(|(power, rest)| Collected {
            coefficient: RatFunc::new(Poly::from_terms(rest), f.den().clone()),
            power,
        })
        .filter(|t| !t.coefficient.is_zero())
        .collect();
    out.sort_by(|a, b| {
        let (ka, kb) = (key(&a.power, vars), key(&b.power, vars));
        ka.cmp(&kb).then(Ordering::Equal)
    });
    Some(out)
}

/// `sum c_j * x_j` with each coefficient printed as a factor and each `x_j` as given
/// (already printed): `m*y'' + (k1 + k2)*y + (b*k2 - a*k1)*theta`. An empty `x_j` is a
/// term of its own: its coefficient printed whole.
pub fn combination(printer: &Printer, terms: &[(RatFunc, String)]) -> String {
    let pieces = terms
        .iter()
        .filter(|(c, _)| !c.is_zero())
        .map(|(c, x)| piece(printer, c, x))
        .collect();
    printer.join_signed(pieces)
}

/// One signed term `c * x` of a combination: its sign apart, the coefficient a factor
/// (none for 1), `x` empty for a term that is its coefficient alone.
pub fn piece(printer: &Printer, c: &RatFunc, x: &str) -> (bool, String) {
    let (negative, coeff) = signed_coefficient(printer, c);
    if x.is_empty() && !negative && !c.is_one() {
        // a term that is its coefficient alone needs no brackets after a + sign
        return (false, printer.positive_first().ratfunc(c));
    }
    let body = match (coeff, x.is_empty()) {
        (None, true) => printer.number(1),
        (None, false) => x.to_string(),
        (Some(k), true) => k,
        (Some(k), false) => format!("{k}{}{x}", printer.times()),
    };
    (negative, body)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::print::{text, Style};

    fn collected(f: &str, vars: &[&str]) -> String {
        let vars: Vec<Var> = vars.iter().map(|v| Var::symbol(v)).collect();
        let f: RatFunc = f.parse().expect("parses");
        let p = Printer::new(Style::Text);
        let terms: Vec<(RatFunc, String)> = collect(&f, &vars)
            .expect("collects")
            .into_iter()
            .map(|t| {
                let x = if t.power.is_one() {
                    String::new()
                } else {
                    text(&RatFunc::new(
                        Poly::term(t.power, crate::poly::q_int(1)),
                        Poly::one(),
                    ))
                };
                (t.coefficient, x)
            })
            .collect();
        combination(&p, &terms)
    }

    #[test]
    fn terms_go_by_the_variables_order_collected() {
        assert_eq!(
            collected(
                "-a*k1*theta + b*k2*theta + k1*y + k2*y + m*y''",
                &["y''", "theta''", "y", "theta"]
            ),
            "m*y'' + (k1 + k2)*y + (b*k2 - a*k1)*theta"
        );
        assert_eq!(
            collected("-k1*y - k2*y + 3*theta - F", &["y", "theta"]),
            "-(k1 + k2)*y + 3*theta - F"
        );
        // the term free of the variables last, a product of them after the linear ones
        assert_eq!(
            collected("g*m + m*r*w^2 + k*r + m*r''", &["r''", "w", "r"]),
            "m*r'' + m*r*w^2 + k*r + g*m"
        );
        assert_eq!(collected("0", &["y"]), "0");
        assert!(collect(&"1/y".parse().expect("parses"), &[Var::symbol("y")]).is_none());
    }
}
