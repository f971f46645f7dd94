//! The symbols a sketch is drawn with — springs, dashpots, hatched grounds, arrows,
//! blocks — and the fitting of a drawn scene to the figure.

use super::labels::Placer;
use super::{ink, HATCH, LEAD, ZIG};
use crate::figures::scene::{Anchor, Colour, Label, Rect, Scene, Stroke};
use crate::figures::{MARGIN, WIDTH};
use mdof_algebra::{RatFunc, Var};
use mdof_input::elements::ConnectorKind;

pub(super) fn unit(a: (f64, f64), b: (f64, f64)) -> ((f64, f64), f64) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let l = (dx * dx + dy * dy).sqrt().max(1e-9);
    ((dx / l, dy / l), l)
}

/// A spring from a to b: straight leads, a zigzag between.
pub(super) fn spring(scene: &mut Scene, a: (f64, f64), b: (f64, f64)) {
    let ((ux, uy), l) = unit(a, b);
    let (nx, ny) = (-uy, ux);
    let lead = LEAD.min(l / 4.0);
    let body = l - 2.0 * lead;
    let peaks = 8;
    let mut pts = vec![a, (a.0 + ux * lead, a.1 + uy * lead)];
    for k in 0..peaks {
        let s = lead + body * (k as f64 + 0.5) / peaks as f64;
        let side = if k % 2 == 0 { ZIG } else { -ZIG };
        pts.push((a.0 + ux * s + nx * side, a.1 + uy * s + ny * side));
    }
    pts.push((b.0 - ux * lead, b.1 - uy * lead));
    pts.push(b);
    scene.polyline(pts, ink(1.2));
}

/// A dashpot from a to b: a cylinder open towards b, a piston on a rod from b.
pub(super) fn dashpot(scene: &mut Scene, a: (f64, f64), b: (f64, f64)) {
    let ((ux, uy), l) = unit(a, b);
    let (nx, ny) = (-uy, ux);
    let p = |s: f64, side: f64| (a.0 + ux * s + nx * side, a.1 + uy * s + ny * side);
    let (c0, c1) = (l * 0.3, l * 0.7);
    let half = 6.0;
    scene.line(a, p(c0, 0.0), ink(1.2));
    scene.polyline(
        vec![p(c1, half), p(c0, half), p(c0, -half), p(c1, -half)],
        ink(1.2),
    );
    let piston = (c0 + c1) / 2.0 + 2.0;
    scene.line(p(piston, half - 2.0), p(piston, -half + 2.0), ink(1.6));
    scene.line(p(piston, 0.0), b, ink(1.2));
}

pub(super) fn connector(scene: &mut Scene, kind: ConnectorKind, a: (f64, f64), b: (f64, f64)) {
    match kind {
        ConnectorKind::Spring => spring(scene, a, b),
        ConnectorKind::Damper => dashpot(scene, a, b),
    }
}

/// A hatched ground: a line across `at` along (dx, dy), hatching on the side (sx, sy).
pub(super) fn ground(
    scene: &mut Scene,
    at: (f64, f64),
    along: (f64, f64),
    side: (f64, f64),
    half: f64,
) {
    let grey = Stroke::solid(Colour::Grey, 1.5);
    let hatch = Stroke::solid(Colour::Grey, 1.0);
    let a = (at.0 - along.0 * half, at.1 - along.1 * half);
    let b = (at.0 + along.0 * half, at.1 + along.1 * half);
    scene.line(a, b, grey);
    let n = ((2.0 * half) / 6.0).floor().max(2.0) as usize;
    for k in 0..=n {
        let s = -half + 2.0 * half * k as f64 / n as f64;
        let p = (at.0 + along.0 * s, at.1 + along.1 * s);
        let q = (
            p.0 + side.0 * HATCH - along.0 * HATCH * 0.7,
            p.1 + side.1 * HATCH - along.1 * HATCH * 0.7,
        );
        scene.line(p, q, hatch);
    }
}

/// An arrow from a to b with its head at b.
pub(super) fn arrow(scene: &mut Scene, a: (f64, f64), b: (f64, f64), colour: Colour) {
    let ((ux, uy), _) = unit(a, b);
    let (nx, ny) = (-uy, ux);
    let head = 6.0;
    let base = (b.0 - ux * head, b.1 - uy * head);
    scene.line(a, base, Stroke::solid(colour, 1.2));
    scene.polygon(
        vec![
            b,
            (base.0 + nx * 3.0, base.1 + ny * 3.0),
            (base.0 - nx * 3.0, base.1 - ny * 3.0),
        ],
        Stroke::solid(colour, 0.8),
        Some(colour),
    );
}

/// A block: a rectangle with its label inside.
pub(super) fn block(scene: &mut Scene, placer: &mut Placer, r: Rect, label: Label) {
    scene.rect(r, Some(Colour::White), Some(ink(1.4)));
    let c = ((r.min.0 + r.max.0) / 2.0, (r.min.1 + r.max.1) / 2.0 + 4.0);
    placer.place(scene, label, &[(c, Anchor::Middle)]);
}

pub(super) fn value(v: &dyn Fn(Var) -> Option<f64>, f: &RatFunc) -> f64 {
    f.eval_f64(&|x| Some(v(x).unwrap_or(1.0))).unwrap_or(1.0)
}

/// Moves a drawn scene so that its top is at the margin and sets its height to its
/// content; None when something leaves the figure's width.
pub(super) fn fit(mut scene: Scene, placer: &Placer) -> Option<Scene> {
    use crate::figures::scene::Item;
    let mut ys: Vec<f64> = Vec::new();
    let mut xs: Vec<f64> = Vec::new();
    for item in &scene.items {
        match item {
            Item::Line { from, to, .. } => {
                ys.extend([from.1, to.1]);
                xs.extend([from.0, to.0]);
            }
            Item::Polyline { points, .. } => {
                ys.extend(points.iter().map(|p| p.1));
                xs.extend(points.iter().map(|p| p.0));
            }
            Item::Circle { centre, radius, .. } => {
                ys.extend([centre.1 - radius, centre.1 + radius]);
                xs.extend([centre.0 - radius, centre.0 + radius]);
            }
            Item::Rect { rect, .. } => {
                ys.extend([rect.min.1, rect.max.1]);
                xs.extend([rect.min.0, rect.max.0]);
            }
            // a sketch is still
            Item::Text(_) | Item::Moving { .. } => {}
        }
    }
    for r in &placer.taken {
        ys.extend([r.min.1, r.max.1]);
        xs.extend([r.min.0, r.max.0]);
    }
    let (top, bottom) = ys
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
            (a.min(*y), b.max(*y))
        });
    let (left, right) = xs
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
            (a.min(*x), b.max(*x))
        });
    if !top.is_finite() || left < 0.0 || right > WIDTH {
        return None;
    }
    let dy = MARGIN - top;
    // centred across the width
    let dx = (WIDTH - left - right) / 2.0;
    let shift = |p: &mut (f64, f64)| {
        p.0 += dx;
        p.1 += dy;
    };
    for item in &mut scene.items {
        match item {
            Item::Line { from, to, .. } => {
                shift(from);
                shift(to);
            }
            Item::Polyline { points, .. } => points.iter_mut().for_each(shift),
            Item::Circle { centre, .. } => shift(centre),
            Item::Rect { rect, .. } => {
                shift(&mut rect.min);
                shift(&mut rect.max);
            }
            Item::Text(t) => shift(&mut t.at),
            Item::Moving { .. } => {}
        }
    }
    scene.height = (bottom + dy + MARGIN).ceil();
    Some(scene)
}
