//! Sketches of a system, drawn from its description: masses as blocks, springs as
//! zigzags, dampers as dashpots, the ground hatched (a moving ground with its arrow), the
//! coordinates as arrows with their names, element labels beside the elements. A chain of
//! masses is laid out left to right; rigid bodies (a coordinate pair y, theta) as a bar
//! with its attachment points at scale, what hangs under it below, the ground at the
//! bottom; a torsional system as discs on a shaft, a gear pair stepping to a second shaft;
//! a beam with its supports and lumped masses at scale. Labels are placed where they meet
//! no other label.
//!
//! The parts: `labels` (rich text and where it goes), `symbols` (springs, dashpots,
//! grounds, arrows, blocks, and fitting a scene), and one file per layout: `chain`,
//! `bars`, `torsional`, `beam`. This module owns the sketch type, the constants the
//! layouts share and the choice of layout.

mod bars;
mod beam;
mod chain;
mod labels;
mod symbols;
mod torsional;

pub(crate) use beam::beam;

use crate::figures::scene::{Colour, Scene, Stroke};
use mdof_algebra::Var;
use mdof_input::elements::{Connector, ConnectorKind, Elements, End};
use mdof_input::schema::Problem;

/// The most masses a chain or a torsional sketch draws; larger systems get none.
pub(crate) const MOST: usize = 8;

const INK: Colour = Colour::Ink;
const LEAD: f64 = 8.0;
const ZIG: f64 = 4.5;
const HATCH: f64 = 7.0;

fn ink(w: f64) -> Stroke {
    Stroke::solid(INK, w)
}

/// Every connector with its kind and index.
fn all(el: &Elements) -> Vec<(ConnectorKind, usize, &Connector)> {
    let s = el
        .springs
        .iter()
        .enumerate()
        .map(|(k, c)| (ConnectorKind::Spring, k, c));
    let d = el
        .dampers
        .iter()
        .enumerate()
        .map(|(k, c)| (ConnectorKind::Damper, k, c));
    s.chain(d).collect()
}

/// The coordinates an end moves with (nonzero coefficients).
fn moved(end: &End) -> Vec<usize> {
    match end {
        End::Point(p) => (0..p.coefficients.len())
            .filter(|&i| !p.coefficients[i].is_zero())
            .collect(),
        _ => Vec::new(),
    }
}

/// The sketch of an element network, or None when it is too large to draw.
pub(crate) fn of(
    problem: &Problem,
    el: &Elements,
    v: &dyn Fn(Var) -> Option<f64>,
) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n == 0 {
        return None;
    }
    let points: Vec<&End> = el.connectors().flat_map(|c| [&c.from, &c.to]).collect();
    let bars = points.iter().any(|e| {
        let m = moved(e);
        m.iter().any(|&i| el.rotational[i]) && m.iter().any(|&i| !el.rotational[i])
    });
    let scene = if el.rotational.iter().all(|&r| r) {
        torsional::draw(problem, el)?
    } else if bars {
        bars::draw(problem, el, v)?
    } else {
        chain::draw(problem, el)?
    };
    Some(scene)
}
