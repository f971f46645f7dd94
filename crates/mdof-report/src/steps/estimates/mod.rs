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
        (Some(0.0), None) => format!(
            " (a rigid-body mode) by the determinant method. As {bound} it {holds}, and says nothing of the elastic modes: a trial M-orthogonal to the rigid-body modes bounds the first elastic one."
        ),
        (Some(_), None) => format!(" by the determinant method (an unstable mode). As {bound} it {holds}."),
        (None, _) => ".".into(),
    }
}

pub(crate) fn compared_blocks(label: Math, f: Math, c: &Compared, lower: bool) -> Vec<Block> {
    let mut out = vec![Block::Display(vec![Line {
        lhs: label.clone(),
        chain: vec![(Op::Approx, f)],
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

/// How the exact working of an estimate is shown: in the parameters when every part is
/// short enough (240 characters), else exactly at the values, else in numbers (each part
/// then given in full in the JSON, note `long_form`).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub(crate) enum Shown {
    /// In the parameters.
    Exact,
    /// Exactly at the parameter values.
    AtValues,
    /// In numbers at the values.
    Numbers,
    /// Without values and too long: given in the JSON only.
    JsonOnly,
}

impl Shown {
    /// How a group of expressions is shown together.
    pub(crate) fn of(a: &Lumped, parts: &[&RatFunc]) -> Shown {
        if parts.iter().all(|f| crate::steps::presentable(f)) {
            return Shown::Exact;
        }
        let at = |f: &RatFunc| mdof_algebra::calculus::try_substitute(f, &a.values.exact);
        if parts
            .iter()
            .all(|f| at(f).is_some_and(|v| crate::steps::presentable(&v)))
        {
            return Shown::AtValues;
        }
        if parts.iter().all(|f| a.eval(f).is_some()) {
            return Shown::Numbers;
        }
        Shown::JsonOnly
    }

    /// One expression as shown.
    pub(crate) fn math(self, a: &Lumped, f: &RatFunc) -> Math {
        let at = || mdof_algebra::calculus::try_substitute(f, &a.values.exact);
        match self {
            Shown::Exact => exact(f),
            Shown::AtValues => at().map_or_else(|| exact(f), |v| exact(&v)),
            Shown::Numbers => a.eval(f).map_or_else(|| exact(f), number),
            Shown::JsonOnly => Math::Text(crate::steps::TOO_LONG.into()),
        }
    }

    /// A vector as shown.
    pub(crate) fn tuple(self, a: &Lumped, v: &[RatFunc]) -> Math {
        match self {
            Shown::Exact => crate::math::tuple(v),
            _ => Math::List(
                crate::math::Fence::Paren,
                v.iter().map(|x| self.math(a, x)).collect(),
            ),
        }
    }

    /// The note for a working not shown in the parameters, explaining `paths`.
    pub(crate) fn note(self, paths: &[&str], what: &str) -> Option<Block> {
        let how = match self {
            Shown::Exact => return None,
            Shown::AtValues => "so it is worked exactly at the parameter values",
            Shown::Numbers => "so it is worked in numbers at the parameter values",
            Shown::JsonOnly => "and the parameters have no values",
        };
        Some(crate::block::remark(
            NoteCode::LongForm,
            paths,
            format!("The working of {what} in the parameters is longer than 240 characters, {how}; it is given in full in {}.", crate::steps::IN_FULL),
        ))
    }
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

/// The sum of terms as shown.
pub(crate) fn sum_shown(a: &Lumped, shown: Shown, terms: &[RatFunc]) -> Math {
    if shown == Shown::Exact {
        return sum(terms);
    }
    let mut items = Vec::new();
    for (i, x) in terms.iter().enumerate() {
        if i > 0 {
            items.push(op(Op::Plus));
        }
        items.push(shown.math(a, x));
    }
    row(items)
}
