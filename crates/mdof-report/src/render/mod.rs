//! Renderers of the blocks: plain text, Markdown, LaTeX (formulas through `tex`), and HTML
//! (formulas through `mathml`).

pub mod html;
pub mod latex;
pub mod markdown;
pub mod mathml;
pub mod speech;
pub mod tex;
pub mod text;

use crate::math::Math;
use mdof_algebra::print::Printer;
use mdof_algebra::RatFunc;

/// A format's printer of exact values: without a main variable, a sum is led by a positive
/// term (`b k2 - a k1`), as the equations of motion write their coefficients, so a matrix
/// entry reads as its equation's coefficient.
pub(crate) fn lead(p: Printer) -> Printer {
    if p.main.is_none() {
        p.positive_first()
    } else {
        p
    }
}

/// The signed terms of a combination `sum c_j x_j` in one format (`math` writes an `x_j`),
/// zeros left out, a term that is its coefficient alone (an empty product) written whole.
pub(crate) fn combination_pieces(
    printer: &Printer,
    terms: &[(RatFunc, Math)],
    math: impl Fn(&Math) -> String,
) -> Vec<(bool, String)> {
    terms
        .iter()
        .filter(|(c, _)| !c.is_zero())
        .map(|(c, x)| {
            let x = if crate::math::is_empty(x) {
                String::new()
            } else {
                math(x)
            };
            mdof_algebra::print::piece(printer, c, &x)
        })
        .collect()
}

/// Signed terms joined in a line of text or LaTeX: `a + b - c`, `0` for none.
pub(crate) fn joined(pieces: Vec<(bool, String)>) -> String {
    let mut out = String::new();
    for (i, (negative, body)) in pieces.into_iter().enumerate() {
        match (i == 0, negative) {
            (true, true) => out.push('-'),
            (true, false) => {}
            (false, true) => out.push_str(" - "),
            (false, false) => out.push_str(" + "),
        }
        out.push_str(&body);
    }
    if out.is_empty() {
        out.push('0');
    }
    out
}
