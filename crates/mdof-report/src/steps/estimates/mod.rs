//! The estimates of the fundamental frequency, one step each: Dunkerley's (a lower bound),
//! Rayleigh's (an upper bound) and the whirling speed of a shaft (the energy method beside
//! Dunkerley's), each with its working and the check against the determinant method. This
//! module owns what they share: the comparison with the determinant method.

pub(crate) mod dunkerley;
pub(crate) mod rayleigh;
pub(crate) mod whirling;

use crate::block::{m, note, para, t, Block, Line};
use crate::math::{exact, indexed, number, op, quantity, row, sup, sym, Math, Op};
use crate::note::NoteCode;
use crate::steps::Context;
use mdof_algebra::RatFunc;
use mdof_analysis::Lumped;
use mdof_model::methods::estimates::Bound;

/// An estimate of omega_k^2 beside the determinant method's value of the eigenvalue it
/// bounds.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Compared {
    pub(crate) estimate: Option<f64>,
    pub(crate) exact: Option<f64>,
    /// The mode whose eigenvalue it bounds (0-based).
    pub(crate) mode: usize,
}

impl Compared {
    /// Against omega_1^2 by the determinant method (the whirling speed).
    pub(crate) fn new(a: &Lumped, f: &RatFunc) -> Compared {
        Compared {
            estimate: a.eval(f),
            exact: a.methods.exact_omega_squared,
            mode: 0,
        }
    }

    /// Against the eigenvalue it bounds.
    pub(crate) fn bounding(a: &Lumped, f: &RatFunc, bound: &Bound) -> Compared {
        Compared {
            estimate: a.eval(f),
            exact: bound.omega_squared,
            mode: bound.mode,
        }
    }

    /// omega_k^2, k the mode it bounds.
    pub(crate) fn label(&self) -> Math {
        sup(indexed("omega", self.mode + 1), Math::Int(2))
    }

    /// Whether the estimate is on the side of the exact value it should be (to rounding).
    pub(crate) fn bound_holds(&self, lower: bool) -> Option<bool> {
        let (e, x) = (self.estimate?, self.exact?);
        let slack = 1e-12 * x.abs().max(e.abs());
        Some(if lower {
            e <= x + slack
        } else {
            e >= x - slack
        })
    }

    /// (estimate - exact) / exact for omega (not omega^2); None when either omega is not
    /// real and positive (a rigid-body or an unstable mode).
    pub(crate) fn error(&self) -> Option<f64> {
        let (e, x) = (self.estimate?, self.exact?);
        (e >= 0.0 && x > 0.0).then(|| (e.sqrt() - x.sqrt()) / x.sqrt())
    }
}

/// A method that does not apply: its heading and the note saying why.
pub(crate) fn not_applicable(a: &Lumped, cx: &Context, method: &str, heading: &str) -> Vec<Block> {
    a.methods
        .not_applicable
        .iter()
        .filter(|n| n.method == method)
        .flat_map(|n| {
            [
                Block::Heading(cx.sub(), heading.into()),
                note(NoteCode::NotApplicable, method, format!("{}.", n.reason)),
            ]
        })
        .collect()
}

fn verdict(c: &Compared, lower: bool) -> String {
    let bound = if lower {
        "a lower bound"
    } else {
        "an upper bound"
    };
    let holds = if c.bound_holds(lower).unwrap_or(false) {
        "holds"
    } else {
        "FAILS"
    };
    match (c.exact, c.error()) {
        (Some(_), Some(err)) => format!(
            " by the determinant method: an error of {:+.2}%. As {bound} it {holds}.",
            err * 100.0
        ),
        (Some(x), None) if x == 0.0 => format!(
            " (a rigid-body mode) by the determinant method. As {bound} it {holds}, and says nothing of the elastic modes: a trial M-orthogonal to the rigid-body modes bounds the first elastic one."
        ),
        (Some(_), None) => format!(" by the determinant method (an unstable mode). As {bound} it {holds}."),
        (None, _) => ".".into(),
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
                label.clone(),
                op(Op::Approx),
                quantity(number(e), "s^-2"),
            ])),
        ];
        if e >= 0.0 {
            items.push(t(", "));
            items.push(m(row(vec![
                sym("omega"),
                op(Op::Approx),
                quantity(number(e.sqrt()), "rad/s"),
            ])));
        } else {
            items.push(t(" (negative: no real frequency)"));
        }
        if let Some(x) = c.exact {
            items.push(t(", against "));
            items.push(m(if x > 0.0 {
                quantity(number(x.sqrt()), "rad/s")
            } else {
                row(vec![label, op(Op::Eq), quantity(number(x), "s^-2")])
            }));
        }
        items.push(t(verdict(c, lower)));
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
