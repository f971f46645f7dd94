//! A torsional system: discs on a shaft, a gear pair stepping to a second shaft.

use super::labels::{connector_label, mass_label, quantity_label, width, Placer};
use super::symbols::{arrow, dashpot, fit, ground};
use super::{all, ink, MOST};
use crate::figures::scene::{Anchor, Colour, Label, Rect, Scene, Stroke};
use crate::figures::{MARGIN, WIDTH};
use mdof_input::elements::{Connector, ConnectorKind, Elements, End, InertiaElement};
use mdof_input::schema::Problem;

/// The height of a disc.
const DISC_H: f64 = 64.0;

/// A node of the shafts: (coordinate, geared) — geared points (n*theta) sit on the second
/// shaft; None for an end that is not one angle.
fn node(n: usize, e: &End) -> Option<(usize, bool)> {
    match e {
        End::Point(p) => {
            let m: Vec<usize> = (0..n).filter(|&i| !p.coefficients[i].is_zero()).collect();
            if m.len() != 1 {
                return None;
            }
            Some((m[0], !p.coefficients[m[0]].is_one()))
        }
        _ => None,
    }
}

/// Where the discs go: the shaft line of each coordinate and the spacing along them.
struct Layout {
    n: usize,
    /// The shaft line (0 or 1) of each coordinate.
    line: Vec<usize>,
    pitch: f64,
    x0: f64,
    /// Whether a wall holds the first and the last coordinate.
    walls: [bool; 2],
}

impl Layout {
    fn x_of(&self, i: usize) -> f64 {
        self.x0 + self.pitch * i as f64
    }

    fn line_y(&self, l: usize) -> f64 {
        MARGIN + 50.0 + 40.0 + 110.0 * l as f64
    }

    /// Where a node is drawn.
    fn pos(&self, (i, g): (usize, bool)) -> (f64, f64) {
        if g {
            (self.x_of(i), self.line_y(self.line[i] + 1))
        } else {
            (self.x_of(i), self.line_y(self.line[i]))
        }
    }

    fn node(&self, e: &End) -> Option<(usize, bool)> {
        node(self.n, e)
    }
}

pub(super) fn draw(problem: &Problem, el: &Elements) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n > MOST {
        return None;
    }
    let list = all(el);
    // one angle per end, and no lever arm (a spring at a*theta is not a shaft)
    if list.iter().any(|(_, _, c)| {
        !mdof_model::mechanics::elements::is_rotational(c, problem, el)
            || [&c.from, &c.to]
                .iter()
                .any(|e| matches!(e, End::Point(_)) && node(n, e).is_none())
    }) {
        return None;
    }
    let geared = list.iter().any(|(_, _, c)| {
        [&c.from, &c.to]
            .iter()
            .any(|e| matches!(node(n, e), Some((_, true))))
    }) || el.masses.iter().any(|m| !m.ratio.is_one());
    let held = |k: usize| {
        list.iter().any(|(_, _, c)| {
            c.from.is_fixed() && node(n, &c.to).is_some_and(|(i, _)| i == k)
                || c.to.is_fixed() && node(n, &c.from).is_some_and(|(i, _)| i == k)
        })
    };
    let pitch = ((WIDTH - 2.0 * MARGIN - 60.0) / (n as f64 + 0.5)).min(120.0);
    let total = pitch * (n as f64 - 1.0);
    let layout = Layout {
        n,
        line: shaft_lines(n, &list),
        pitch,
        x0: (WIDTH - total) / 2.0,
        walls: [held(0), held(n - 1)],
    };
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    for (kind, idx, c) in &list {
        layout.connector(&mut scene, &mut placer, el, (*kind, *idx, c));
    }
    // discs and gears
    for i in 0..n {
        let gear_point = geared
            && (list.iter().any(|(_, _, c)| {
                [&c.from, &c.to]
                    .iter()
                    .any(|e| layout.node(e) == Some((i, true)))
            }) || el
                .masses
                .iter()
                .any(|m| m.coordinate == i && !m.ratio.is_one()));
        let arc_top = if gear_point {
            layout.gears(&mut scene, &mut placer, el, i)
        } else {
            layout.disc(&mut scene, &mut placer, el, i)
        };
        angle(&mut scene, &mut placer, problem, i, layout.x_of(i), arc_top);
    }
    fit(scene, &placer)
}

/// The shaft line of each coordinate, walked from the first: a connector from a gear's
/// point (n*theta) to a coordinate steps to the second shaft, any other stays on its line.
fn shaft_lines(n: usize, list: &[(ConnectorKind, usize, &Connector)]) -> Vec<usize> {
    let mut line: Vec<Option<usize>> = vec![None; n];
    line[0] = Some(0);
    for _ in 0..n {
        for (_, _, c) in list {
            for (a, b) in [(&c.from, &c.to), (&c.to, &c.from)] {
                if let (Some((i, gi)), Some((j, gj))) = (node(n, a), node(n, b)) {
                    if let (Some(li), None) = (line[i], line[j]) {
                        let step = usize::from(gi) + usize::from(gj);
                        line[j] = Some((li + step).min(1));
                    }
                }
            }
        }
    }
    line.into_iter().map(|l| l.unwrap_or(0)).collect()
}

impl Layout {
    /// A connector: a spring as a length of shaft, a damper as a dashpot below, to a wall
    /// when one end is fixed.
    fn connector(
        &self,
        scene: &mut Scene,
        placer: &mut Placer,
        el: &Elements,
        (kind, idx, c): (ConnectorKind, usize, &Connector),
    ) {
        let (a, b) = match (self.node(&c.from), self.node(&c.to)) {
            (Some(a), Some(b)) => (self.pos(a), self.pos(b)),
            (Some(a), None) | (None, Some(a)) => {
                let p = self.pos(a);
                let left = a.0 == 0 && self.walls[0];
                let w = if left {
                    p.0 - self.pitch * 0.55
                } else {
                    p.0 + self.pitch * 0.55
                };
                ground(
                    scene,
                    (w, p.1),
                    (0.0, 1.0),
                    (if left { -1.0 } else { 1.0 }, 0.0),
                    18.0,
                );
                ((w, p.1), p)
            }
            _ => return,
        };
        let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
        let label = connector_label(el, kind, idx);
        match kind {
            ConnectorKind::Spring => {
                scene.line(a, b, ink(2.4));
                let xm = (a.0 + b.0) / 2.0;
                placer.place(
                    scene,
                    label,
                    &[
                        ((xm, a.1 - 8.0), Anchor::Middle),
                        ((xm, a.1 + 18.0), Anchor::Middle),
                    ],
                );
            }
            ConnectorKind::Damper => {
                let y = a.1 + DISC_H / 2.0 + 8.0;
                scene.line((a.0 + 8.0, a.1), (a.0 + 8.0, y), ink(1.0));
                scene.line((b.0 - 8.0, b.1), (b.0 - 8.0, y), ink(1.0));
                dashpot(scene, (a.0 + 8.0, y), (b.0 - 8.0, y));
                placer.place(
                    scene,
                    label,
                    &[(((a.0 + b.0) / 2.0, y + 20.0), Anchor::Middle)],
                );
            }
        }
    }

    /// A gear pair at coordinate `i`: gear 1 on this shaft, gear 2 meshing below it (as
    /// ellipses, seen edge-on), their inertias and the ratio; returns the top of the
    /// angle's arrow.
    fn gears(&self, scene: &mut Scene, placer: &mut Placer, el: &Elements, i: usize) -> f64 {
        let (x, y) = self.pos((i, false));
        let masses: Vec<&InertiaElement> = el.masses.iter().filter(|m| m.coordinate == i).collect();
        let y2 = self.pos((i, true)).1;
        let gap = y2 - y;
        let (r1, r2) = (gap * 0.32, gap * 0.68);
        let ellipse = |c: (f64, f64), r: f64| -> Vec<(f64, f64)> {
            (0..32)
                .map(|k| {
                    let a = std::f64::consts::TAU * k as f64 / 32.0;
                    (c.0 + r * 0.32 * a.cos(), c.1 + r * a.sin())
                })
                .collect()
        };
        scene.polygon(ellipse((x, y), r1), ink(1.4), Some(Colour::White));
        scene.polygon(ellipse((x, y2), r2), ink(1.4), Some(Colour::White));
        for m in masses.iter().filter(|m| m.ratio.is_one()) {
            let l = quantity_label(m.value.text.trim());
            let w = width(&l, 12.0);
            placer.place(
                scene,
                l,
                &[((x - r1 * 0.32 - 8.0 - w, y - r1 * 0.45), Anchor::Start)],
            );
        }
        for m in masses.iter().filter(|m| !m.ratio.is_one()) {
            placer.place(
                scene,
                quantity_label(m.value.text.trim()),
                &[((x + r2 * 0.32 + 6.0, y2 + r2 * 0.6), Anchor::Start)],
            );
            let ratio =
                m.at.text
                    .trim()
                    .rsplit_once('*')
                    .map_or("n", |(r, _)| r)
                    .to_string();
            placer.place(
                scene,
                Label::text("ratio ").then_symbol(ratio),
                &[((x + r1 * 0.32 + 6.0, y + r1 + 6.0), Anchor::Start)],
            );
        }
        y - r1 - 4.0
    }

    /// A disc at coordinate `i` with its inertia below; returns the top of the angle's
    /// arrow.
    fn disc(&self, scene: &mut Scene, placer: &mut Placer, el: &Elements, i: usize) -> f64 {
        let (x, y) = self.pos((i, false));
        let r = Rect::new((x - 7.0, y - DISC_H / 2.0), (x + 7.0, y + DISC_H / 2.0));
        scene.rect(r, Some(Colour::White), Some(ink(1.4)));
        placer.place(
            scene,
            mass_label(el, i),
            &[
                ((x, y + DISC_H / 2.0 + 16.0), Anchor::Middle),
                ((x, y + DISC_H / 2.0 + 30.0), Anchor::Middle),
            ],
        );
        y - DISC_H / 2.0 - 6.0
    }
}

/// The angle of coordinate `i`: an arrow curving over its disc, and its name.
fn angle(
    scene: &mut Scene,
    placer: &mut Placer,
    problem: &Problem,
    i: usize,
    x: f64,
    arc_top: f64,
) {
    let arc: Vec<(f64, f64)> = (0..=8)
        .map(|k| {
            let a = std::f64::consts::PI * (0.25 + 0.5 * k as f64 / 8.0);
            (x - 16.0 * a.cos(), arc_top - 8.0 * a.sin())
        })
        .collect();
    let n_arc = arc.len();
    scene.polyline(arc.clone(), Stroke::solid(Colour::Blue, 1.2));
    arrow(scene, arc[n_arc - 2], arc[n_arc - 1], Colour::Blue);
    placer.place(
        scene,
        Label::symbol(problem.coordinates[i].name.clone()),
        &[
            ((x + 18.0, arc_top), Anchor::Start),
            ((x, arc_top - 14.0), Anchor::Middle),
        ],
    );
}
