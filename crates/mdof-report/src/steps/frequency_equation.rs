//! The frequency equation det(K - lambda M) = 0: the determinant, expanded, factored over
//! the rationals, and the same at the parameter values.

use super::Context;
use crate::block::{m, para, prose, t, Block, Line};
use crate::math::{exact, exact_in, named_matrix, named_vector, op, row, sym, Fence, Math, Op};
use crate::note::NoteCode;
use mdof_algebra::factor::Factorisation;
use mdof_algebra::print::{Printer, Style};
use mdof_algebra::{RatFunc, Var};
use mdof_analysis::{Cut, Lumped};
use schemars::JsonSchema;
use serde::{Deserialize, Serialize};

/// An irreducible factor of the frequency equation.
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct FactorJson {
    /// A factor of the frequency equation, a polynomial in lambda.
    pub factor: String,
    /// How often it divides the polynomial.
    pub multiplicity: u32,
    /// `proven`: no further factor over the rationals exists; `not_proven`: none was found.
    pub irreducible: String,
}

/// The frequency equation at the parameter values (`characteristic_polynomial.at_values`).
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct PolynomialJson {
    /// det(K - lambda M) expanded, in `lambda`.
    pub expanded: String,
    /// Null when the polynomial is too large to factor (more than 12 coordinates).
    pub factored: Option<String>,
    /// The factor free of lambda (sign, number and parameters).
    pub content: Option<String>,
    /// The irreducible factors in lambda with their multiplicities; null when not factored.
    pub factors: Option<Vec<FactorJson>>,
}

/// `characteristic_polynomial`: det(K - lambda M).
#[derive(Deserialize, Serialize, JsonSchema)]
pub struct CharacteristicJson {
    /// Always `lambda` (= omega^2).
    pub variable: String,
    /// det(K - lambda M) expanded, a polynomial in lambda = omega^2, in the problem-file
    /// syntax.
    pub expanded: String,
    /// Null when the polynomial is too large to factor (more than 12 coordinates).
    pub factored: Option<String>,
    /// The constant factor taken out before factoring; null when not factored.
    pub content: Option<String>,
    /// The irreducible factors in lambda with their multiplicities; null when not factored.
    pub factors: Option<Vec<FactorJson>>,
    /// The same with every parameter value substituted exactly; null when a parameter
    /// has no value or the polynomial has no parameters.
    pub at_values: Option<PolynomialJson>,
}

fn polynomial(expanded: &RatFunc, factored: Option<&Factorisation>, lambda: Var) -> PolynomialJson {
    let p = Printer::with_main(Style::Text, lambda);
    let expanded_text = p.ratfunc(expanded);
    PolynomialJson {
        factored: factored.map(|f| {
            // a single factor is the expanded form again: print it once
            if !splits(f) && f.content.is_one() {
                expanded_text.clone()
            } else {
                p.factorisation(f)
            }
        }),
        content: factored.map(|f| mdof_algebra::print::text(&f.content)),
        factors: factored.map(|f| {
            f.factors
                .iter()
                .map(|x| FactorJson {
                    factor: if f.factors.len() == 1 && f.content.is_one() && x.multiplicity == 1 {
                        expanded_text.clone()
                    } else {
                        p.poly(&x.poly)
                    },
                    multiplicity: x.multiplicity,
                    irreducible: if x.irreducible {
                        "proven".to_string()
                    } else {
                        "not_proven".to_string()
                    },
                })
                .collect()
        }),
        expanded: expanded_text,
    }
}

/// The expanded determinant and its factors, each `= 0`; a denominator is multiplied out.
fn expansion(
    out: &mut Vec<Block>,
    expanded: &RatFunc,
    factored: Option<&Factorisation>,
    lambda: Var,
    cut: bool,
    unsolved: &[&str],
) {
    // = 0 allows multiplying through by the denominator and the coefficients' denominators
    let num = expanded.num();
    let content = num.content();
    let clear = if content.is_integer() {
        mdof_algebra::Q::from_integer(1.into())
    } else {
        content.recip()
    };
    let multiplier = RatFunc::from(expanded.den().clone()).scale(&clear);
    if multiplier.is_one() {
        out.push(prose("Expanding the determinant:"));
    } else {
        out.push(para(vec![
            t("Expanding the determinant and multiplying through by "),
            m(exact(&multiplier)),
            t(":"),
        ]));
    }
    let numerator = RatFunc::from(num.scale(&clear));
    out.push(Block::Display(vec![Line::eq(
        exact_in(&numerator, lambda),
        Math::Int(0),
    )]));
    let Some(factored) = factored else {
        let message = if cut {
            "Factoring this frequency equation exactly exceeds the exact layer's work budget: it has no closed-form roots or exact mode shapes here, and its roots are found numerically where every parameter has a value."
        } else {
            "A frequency equation of this degree is not factored exactly: its roots are found numerically."
        };
        let mut paths = vec![
            "characteristic_polynomial.factored",
            "characteristic_polynomial.content",
            "characteristic_polynomial.factors",
        ];
        paths.extend(unsolved);
        out.push(crate::block::remark(
            NoteCode::BudgetExceeded,
            &paths,
            message,
        ));
        return;
    };
    if splits(factored) {
        // the factors of the equation just displayed, with the same scaling: one
        // multiplier per display, not `7*L^9/9` above and `/(7*L^9)` again here
        let mut scaled = factored.clone();
        scaled.content = scaled.content.mul(&multiplier);
        out.push(prose("In factors over the rationals:"));
        out.push(Block::Display(vec![Line::eq(
            Math::Factored(Box::new(scaled)),
            Math::Int(0),
        )]));
    }
    out.extend(factor_remark(factored, lambda).map(prose));
    if factored.search_cut {
        out.push(crate::block::note(
            NoteCode::BudgetExceeded,
            "characteristic_polynomial.factored",
            "The search for factors of degree 1 and 2 in lambda in a factor of higher degree was stopped by its work budget: such a factor may have been missed, so the roots of that factor have no closed form here and are found numerically where every parameter has a value.",
        ));
    }
}

/// Whether the polynomial has more than one factor (else its factored form repeats it).
fn splits(f: &Factorisation) -> bool {
    f.factors.len() > 1 || f.factors.iter().any(|x| x.multiplicity > 1)
}

/// What is known of the factors: proven irreducible, or a large one not split.
fn factor_remark(f: &Factorisation, lambda: Var) -> Option<&'static str> {
    let unsplit = f
        .factors
        .iter()
        .any(|x| !x.irreducible && x.poly.degree(lambda) > 2);
    let proven = f.factors.iter().all(|x| x.irreducible);
    match (splits(f), unsplit, proven) {
        (true, true, _) => Some("A factor of degree above 2 was not split further: no factor over the rationals was found."),
        (false, true, _) => Some("No factor over the rationals was found: the polynomial is not split."),
        (true, false, true) => Some("Each factor is irreducible over the rationals."),
        (false, false, true) => Some("The polynomial is irreducible over the rationals."),
        (_, false, false) => None,
    }
}

/// An entry of K - lambda M as a lecturer writes it: `k_ij - m_ij lambda`, each
/// coefficient as the equations of motion write theirs (`L1^2 (m1 + m2) lambda`).
fn pencil_entry(k: &RatFunc, m: &RatFunc) -> Math {
    if m.is_zero() {
        return exact(k);
    }
    Math::Combination(vec![(k.clone(), row(Vec::new())), (m.neg(), sym("lambda"))])
}

/// The keys of the factored frequency equation at the values.
const VALUED_FACTORS: [&str; 3] = [
    "characteristic_polynomial.at_values.factored",
    "characteristic_polynomial.at_values.content",
    "characteristic_polynomial.at_values.factors",
];

/// The frequency equation at the values, when the symbolic one has parameters.
fn has_values_form(a: &Lumped) -> Option<(&RatFunc, Option<&Factorisation>)> {
    let symbolic = a
        .frequency_equation
        .symbolic
        .as_ref()?
        .expanded
        .vars()
        .iter()
        .any(|v| *v != a.lambda && !v.is_numeric());
    if !symbolic {
        return None;
    }
    let valued = a.frequency_equation.at_values.as_ref()?;
    Some((&valued.expanded, valued.factored.as_ref()))
}

pub(crate) fn blocks(a: &Lumped, cx: &Context) -> Vec<Block> {
    if super::one_degree::applies(a) {
        return Vec::new();
    }
    let lin = &a.system.linear;
    let l = a.lambda;
    let mut out = vec![Block::Heading(cx.sub(), "Frequency equation".into())];
    out.push(para(vec![
        t("With "),
        m(row(vec![
            named_vector("x"),
            op(Op::Eq),
            named_vector("X"),
            Math::Sup(
                Box::new(sym("e")),
                Box::new(row(vec![sym("j"), sym("omega"), sym("t")])),
            ),
        ])),
        t(" and "),
        m(row(vec![
            sym("lambda"),
            op(Op::Eq),
            Math::Sup(Box::new(sym("omega")), Box::new(Math::Int(2))),
        ])),
        t(", "),
        m(row(vec![
            Math::Fenced(
                Fence::Paren,
                Box::new(row(vec![
                    named_matrix("K"),
                    op(Op::Minus),
                    sym("lambda"),
                    named_matrix("M"),
                ])),
            ),
            named_vector("X"),
            op(Op::Eq),
            Math::Int(0),
        ])),
        t(" has non-zero solutions only where"),
    ]));
    let n = lin.mass.rows();
    let det = crate::math::grid(Fence::Bar, n, n, |i, j| {
        pencil_entry(lin.stiffness.get(i, j), lin.mass.get(i, j))
    });
    out.push(Block::Display(vec![Line::eq(
        row(vec![
            Math::Text("det".into()),
            Math::Fenced(
                Fence::Paren,
                Box::new(row(vec![
                    named_matrix("K"),
                    op(Op::Minus),
                    sym("lambda"),
                    named_matrix("M"),
                ])),
            ),
        ]),
        det,
    )
    .then(Op::Eq, Math::Int(0))]));
    let Some(equation) = &a.frequency_equation.symbolic else {
        let message = if a.cuts.contains(&Cut::Expansion) {
            "Expanding this determinant exactly exceeds the exact layer's work budget, so the frequency equation is neither expanded nor factored: the natural frequencies come from the numeric eigen-solution where every parameter has a value."
        } else {
            "A system this large has its frequency equation neither expanded nor factored exactly: the natural frequencies come from the numeric eigen-solution."
        };
        let mut paths = vec!["characteristic_polynomial"];
        paths.extend(super::gaps::from_closed_forms(a));
        out.push(crate::block::remark(
            NoteCode::BudgetExceeded,
            &paths,
            message,
        ));
        return out;
    };
    let cut = a.cuts.contains(&Cut::Factorisation);
    let mut unsolved = super::gaps::from_closed_forms(a);
    // the equation at the values is not factored either
    let valued_unfactored = has_values_form(a).is_some_and(|(_, f)| f.is_none());
    if valued_unfactored {
        unsolved.extend(VALUED_FACTORS);
    }
    expansion(
        &mut out,
        &equation.expanded,
        equation.factored.as_ref(),
        l,
        cut,
        &unsolved,
    );
    if valued_unfactored && equation.factored.is_some() {
        out.push(crate::block::remark(
            NoteCode::BudgetExceeded,
            &VALUED_FACTORS,
            "The frequency equation at the parameter values is not factored exactly: its roots are found numerically.",
        ));
    }
    if let Some((valued, factored)) = has_values_form(a) {
        // a constant factor does not change the roots: integer coefficients read best
        let primitive = RatFunc::from(valued.num().primitive());
        out.push(prose(
            "With the parameter values substituted exactly (and a constant factor divided out), the frequency equation is",
        ));
        let mut lines = vec![Line::eq(exact_in(&primitive, l), Math::Int(0))];
        if let Some(factored) = factored {
            let mut factors = factored.clone();
            factors.content = RatFunc::one();
            // the expanded form may already print as the product (`lambda*(...)`)
            let p = Printer::with_main(Style::Text, l);
            if splits(&factors) && p.factorisation(&factors) != p.ratfunc(&primitive) {
                lines.push(Line::eq(Math::Factored(Box::new(factors)), Math::Int(0)));
            }
        }
        out.push(Block::Display(lines));
    }
    out
}

/// The frequency equation in the JSON.
#[derive(Deserialize, Serialize, JsonSchema, Default)]
pub struct Fragment {
    /// det(K - lambda M) = 0, lambda = omega^2: expanded, factored, and at the parameter
    /// values; null for one coordinate or a model given by files.
    pub characteristic_polynomial: Option<CharacteristicJson>,
}

pub(crate) fn json(a: &Lumped) -> Fragment {
    let Some(equation) = &a.frequency_equation.symbolic else {
        return Fragment::default();
    };
    let p = polynomial(&equation.expanded, equation.factored.as_ref(), a.lambda);
    let characteristic_polynomial = Some(CharacteristicJson {
        variable: "lambda".to_string(),
        expanded: p.expanded,
        factored: p.factored,
        content: p.content,
        factors: p.factors,
        at_values: has_values_form(a).map(|(v, f)| polynomial(v, f, a.lambda)),
    });
    Fragment {
        characteristic_polynomial,
    }
}
