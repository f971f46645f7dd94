//! The estimates of the fundamental frequency, one step each: Dunkerley's (a lower bound),
//! Rayleigh's (an upper bound) and the whirling speed of a shaft (the energy method beside
//! Dunkerley's), each with its working and the check against the determinant method. This
//! module owns what they share: the comparison with the determinant method.

pub(crate) mod dunkerley;
pub(crate) mod rayleigh;
pub(crate) mod whirling;

use crate::block::{m, para, t, Block, Line};
use crate::math::{exact, number, op, quantity, row, sym, Math, Op};
use mdof_algebra::RatFunc;
use mdof_analysis::Lumped;

/// An estimate of omega_1^2 beside the determinant method's value.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Compared {
    pub(crate) estimate: Option<f64>,
    pub(crate) exact: Option<f64>,
}

impl Compared {
    pub(crate) fn new(a: &Lumped, f: &RatFunc) -> Compared {
        Compared {
            estimate: a.eval(f),
            exact: a.methods.exact_omega_squared,
        }
    }

    /// Whether the estimate is on the side of the exact value it should be (to rounding).
    pub(crate) fn bound_holds(&self, lower: bool) -> Option<bool> {
        let (e, x) = (self.estimate?, self.exact?);
        Some(if lower {
            e <= x * (1.0 + 1e-12)
        } else {
            e >= x * (1.0 - 1e-12)
        })
    }

    /// (estimate - exact) / exact for omega (not omega^2).
    pub(crate) fn error(&self) -> Option<f64> {
        let (e, x) = (self.estimate?, self.exact?);
        Some((e.sqrt() - x.sqrt()) / x.sqrt())
    }
}

pub(crate) fn compared_blocks(label: Math, f: &RatFunc, c: &Compared, lower: bool) -> Vec<Block> {
    let mut out = vec![Block::Display(vec![Line {
        lhs: label.clone(),
        chain: vec![(Op::Approx, exact(f))],
    }])];
    if let Some(e) = c.estimate {
        let mut items = vec![
            t("that is "),
            m(row(vec![
                label,
                op(Op::Approx),
                quantity(number(e), "s^-2"),
            ])),
            t(", "),
            m(row(vec![
                sym("omega"),
                op(Op::Approx),
                quantity(number(e.sqrt()), "rad/s"),
            ])),
        ];
        match (c.exact, c.error()) {
            (Some(x), Some(err)) => {
                let holds = c.bound_holds(lower).unwrap_or(false);
                let bound = if lower {
                    "a lower bound"
                } else {
                    "an upper bound"
                };
                items.push(t(", against "));
                items.push(m(quantity(number(x.sqrt()), "rad/s")));
                items.push(t(format!(
                    " by the determinant method: an error of {:+.2}%. As {bound} it {}.",
                    err * 100.0,
                    if holds { "holds" } else { "FAILS" }
                )));
            }
            _ => items.push(t(".")),
        }
        out.push(para(items));
    }
    out
}

pub(crate) fn sum(terms: &[RatFunc]) -> Math {
    let mut items = Vec::new();
    for (i, x) in terms.iter().enumerate() {
        if i > 0 {
            items.push(op(Op::Plus));
        }
        items.push(exact(x));
    }
    row(items)
}
