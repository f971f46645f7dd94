//! How the elements of a network are named in a worked solution: each spring, damper and
//! force by its symbol (`k2`) or its number (`spring 3`), each coordinate's body by its
//! masses, each end by what it is attached to. Shared by the Newton, influence and sketch
//! steps so that they call every element the same.

use crate::block::{m, t, Inline};
use crate::math::{exact, sym, text, Math};
use mdof_input::elements::{Connector, ConnectorKind, Elements, End, InertiaKind};
use mdof_input::schema::{Expression, Problem};

/// Whether a typed value is a bare name, which then names the element.
fn plain_name(e: &Expression) -> Option<&str> {
    let s = e.text.trim();
    let mut chars = s.chars();
    let ok = chars
        .next()
        .is_some_and(|c| c.is_ascii_alphabetic() || c == '_')
        && chars.all(|c| c.is_ascii_alphanumeric() || c == '_');
    ok.then_some(s)
}

/// An element's label: its symbol, or its kind and number.
#[derive(Clone, Debug)]
pub(crate) struct Label {
    /// As in the JSON and the text: `k2`, `spring 3`.
    pub(crate) text: String,
    /// As in a formula: the symbol, or the words.
    pub(crate) math: Math,
    /// The kind in words: `spring`, `shaft`, `damper`, `torsional damper`, `force`.
    pub(crate) kind: &'static str,
    /// The element's description from the file (`push rod`).
    pub(crate) name: Option<String>,
}

impl Label {
    /// `spring k2 (push rod)` as inline pieces.
    pub(crate) fn inline(&self) -> Vec<Inline> {
        let mut out = if matches!(self.math, Math::Text(_)) {
            vec![t(self.text.clone())]
        } else {
            vec![t(format!("{} ", self.kind)), m(self.math.clone())]
        };
        if let Some(n) = &self.name {
            out.push(t(format!(" ({n})")));
        }
        out
    }
}

/// The label of a connector (by its index in its list).
pub(crate) fn connector(
    problem: &Problem,
    el: &Elements,
    kind: ConnectorKind,
    index: usize,
) -> Label {
    let c = match kind {
        ConnectorKind::Spring => &el.springs[index],
        ConnectorKind::Damper => &el.dampers[index],
    };
    let rotational = mdof_model::mechanics::elements::is_rotational(c, problem, el);
    let word = match (kind, rotational) {
        (ConnectorKind::Spring, false) => "spring",
        (ConnectorKind::Spring, true) => "shaft",
        (ConnectorKind::Damper, false) => "damper",
        (ConnectorKind::Damper, true) => "torsional damper",
    };
    match (c.typed.as_ref().and_then(plain_name), &c.name) {
        (Some(n), name) => Label {
            text: n.to_string(),
            math: sym(n),
            kind: word,
            name: name.clone(),
        },
        // without a symbol, the element goes by its description, or its kind and number
        (None, Some(name)) => Label {
            text: name.clone(),
            math: text(name.clone()),
            kind: word,
            name: None,
        },
        (None, None) => {
            let words = format!("{word} {}", index + 1);
            Label {
                text: words.clone(),
                math: text(words),
                kind: word,
                name: None,
            }
        }
    }
}

/// The label of an applied force.
pub(crate) fn force(el: &Elements, index: usize) -> Label {
    let f = &el.forces[index];
    let (text, math) = match plain_name(&f.force) {
        Some(n) => (n.to_string(), sym(n)),
        None => (format!("force {}", index + 1), exact(&f.force.value)),
    };
    Label {
        text,
        math,
        kind: "force",
        name: f.name.clone(),
    }
}

/// The masses at coordinate `i`, as a formula: `m1`, `m1 + me`, `Jg1 + n^2*Jg2`.
pub(crate) fn body_math(el: &Elements, i: usize) -> Math {
    let shares: Vec<Math> = el
        .masses
        .iter()
        .filter(|x| x.coordinate == i)
        .map(|x| {
            if x.ratio.is_one() {
                match plain_name(&x.value) {
                    Some(n) => sym(n),
                    None => exact(&x.value.value),
                }
            } else {
                exact(&x.value.value.mul(&x.ratio).mul(&x.ratio))
            }
        })
        .collect();
    if shares.len() == 1 {
        shares.into_iter().next().unwrap_or_else(|| text(""))
    } else {
        let mut row = Vec::new();
        for (k, s) in shares.into_iter().enumerate() {
            if k > 0 {
                row.push(Math::Op(crate::math::Op::Plus));
            }
            row.push(s);
        }
        Math::Row(row)
    }
}

/// What moves with coordinate `i`, in words and symbols: `m1`, `disc J1`.
pub(crate) fn body(el: &Elements, i: usize) -> Vec<Inline> {
    let first = el.masses.iter().find(|x| x.coordinate == i);
    let word = match first.map(|x| x.kind) {
        Some(InertiaKind::Inertia) => "disc ",
        _ => "mass ",
    };
    vec![t(word), m(body_math(el, i))]
}

/// What the other end of a connector is, seen from coordinate `i`.
pub(crate) fn other_end(problem: &Problem, el: &Elements, c: &Connector, i: usize) -> Vec<Inline> {
    let at_to = !c.to.coefficient(i).is_zero();
    let other = if at_to { &c.from } else { &c.to };
    end(problem, el, other)
}

/// An end in words: `the ground`, `the moving ground h`, `m2`, `the point y + l2 theta`.
pub(crate) fn end(problem: &Problem, el: &Elements, e: &End) -> Vec<Inline> {
    match e {
        End::Ground => vec![t("the ground")],
        End::Base { name, .. } => vec![t("the moving ground "), m(sym(name))],
        End::Point(p) => {
            let used: Vec<usize> = (0..problem.coordinates.len())
                .filter(|&j| !p.coefficients[j].is_zero())
                .collect();
            if used.len() == 1 && p.coefficients[used[0]].is_one() {
                body(el, used[0])
            } else {
                vec![t("the point "), m(typed(&p.expr))]
            }
        }
    }
}

/// An expression as typed (a point, the place of a mass), as a formula.
pub(crate) fn typed(e: &Expression) -> Math {
    Math::Typed {
        tree: Box::new(e.tree.clone()),
        text: e.text.clone(),
    }
}

/// An end as typed, for the table of elements and the JSON.
pub(crate) fn end_text(e: &End) -> String {
    match e {
        End::Ground => "ground".into(),
        End::Base { name, .. } => name.clone(),
        End::Point(p) => p.expr.text.clone(),
    }
}
