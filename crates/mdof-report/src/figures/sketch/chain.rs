//! A chain of masses, left to right: blocks on a line, the connectors between them and
//! to the grounds at either end, the coordinates as arrows above.

use super::labels::{connector_label, label_of, mass_label, width, Placer};
use super::symbols::{arrow, block, connector, fit, ground};
use super::{all, ink, moved, MOST};
use crate::figures::scene::{Anchor, Colour, Label, Rect, Scene, Stroke};
use crate::figures::{MARGIN, WIDTH};
use mdof_input::elements::{Connector, ConnectorKind, Elements, End};
use mdof_input::schema::Problem;

/// Where a connector goes: in the gap between neighbours (or a wall), or below the blocks.
#[derive(Clone, Copy, PartialEq)]
enum Place {
    /// Gap g: between mass g-1 and g (0 = left wall, n = right wall).
    Gap(usize),
    Below,
}

/// Where the blocks go: their width and height, the gaps between them, the walls.
struct Layout<'a> {
    n: usize,
    list: Vec<(ConnectorKind, usize, &'a Connector)>,
    places: Vec<Place>,
    bw: f64,
    bh: f64,
    gap: f64,
    x0: f64,
    total: f64,
    top: f64,
}

/// Which coordinate an end is at (the first it moves with).
fn at(e: &End) -> Option<usize> {
    moved(e).first().copied()
}

pub(super) fn draw(problem: &Problem, el: &Elements) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n > MOST || el.rotational.iter().any(|&r| r) {
        return None;
    }
    let layout = Layout::new(n, el);
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    layout.walls(&mut scene, &mut placer);
    layout.gaps(&mut scene, &mut placer, el);
    layout.blocks(&mut scene, &mut placer, problem, el);
    layout.below(&mut scene, &mut placer, el);
    fit(scene, &placer)
}

impl<'a> Layout<'a> {
    /// Connectors between neighbours (or a wall) go in lanes, the others below the blocks;
    /// the blocks are as high as the most lanes need.
    fn new(n: usize, el: &'a Elements) -> Layout<'a> {
        let list = all(el);
        let places: Vec<Place> = list
            .iter()
            .map(|(_, _, c)| match (at(&c.from), at(&c.to)) {
                (Some(i), Some(j)) if i.abs_diff(j) == 1 => Place::Gap(i.max(j)),
                (Some(i), None) | (None, Some(i)) if i == 0 => Place::Gap(0),
                (Some(i), None) | (None, Some(i)) if i == n - 1 => Place::Gap(n),
                _ => Place::Below,
            })
            .collect();
        let lanes = (0..=n)
            .map(|g| places.iter().filter(|p| **p == Place::Gap(g)).count())
            .max()
            .unwrap_or(1)
            .max(1);
        let bw = if n <= 5 { 50.0 } else { 38.0 };
        let bh = (24.0 * lanes as f64 + 16.0).max(44.0);
        let wall = 14.0;
        let inner = WIDTH - 2.0 * MARGIN - 2.0 * wall;
        let gaps = n + 1;
        let gap = ((inner - bw * n as f64) / gaps as f64).min(110.0);
        let total = bw * n as f64 + gap * gaps as f64;
        Layout {
            n,
            list,
            places,
            bw,
            bh,
            gap,
            x0: MARGIN + wall + (inner - total) / 2.0,
            total,
            top: MARGIN + 40.0,
        }
    }

    fn mid(&self) -> f64 {
        self.top + self.bh / 2.0
    }

    /// The left edge of block i.
    fn left(&self, i: usize) -> f64 {
        self.x0 + self.gap * (i as f64 + 1.0) + self.bw * i as f64
    }

    fn wall_x(&self) -> [f64; 2] {
        [self.x0 + self.gap * 0.0, self.x0 + self.total]
    }

    /// The walls at either end that connectors reach, a moving one with its arrow.
    fn walls(&self, scene: &mut Scene, placer: &mut Placer) {
        let n = self.n;
        let walls = [
            self.places.contains(&Place::Gap(0)),
            self.places.contains(&Place::Gap(n)),
        ];
        let wall_x = self.wall_x();
        for (k, &w) in walls.iter().enumerate() {
            if !w {
                continue;
            }
            let side = if k == 0 { (-1.0, 0.0) } else { (1.0, 0.0) };
            // a moving ground at this wall: its arrow
            let base = self
                .list
                .iter()
                .zip(&self.places)
                .find_map(|((_, _, c), p)| {
                    let gap_index = if k == 0 { 0 } else { n };
                    (*p == Place::Gap(gap_index))
                        .then(|| {
                            [&c.from, &c.to].into_iter().find_map(|e| match e {
                                End::Base { name, .. } => Some(name.clone()),
                                _ => None,
                            })
                        })
                        .flatten()
                });
            ground(
                scene,
                (wall_x[k], self.mid()),
                (0.0, 1.0),
                side,
                self.bh / 2.0 + 6.0,
            );
            if let Some(h) = base {
                let y = self.top - 14.0;
                let x = wall_x[k];
                arrow(scene, (x - 10.0, y), (x + 14.0, y), Colour::Red);
                scene.line((x, y - 4.0), (x, y + 4.0), Stroke::solid(Colour::Red, 1.0));
                placer.place(
                    scene,
                    Label::symbol(h),
                    &[
                        ((x + 18.0, y + 4.0), Anchor::Start),
                        ((x - 6.0, y - 8.0), Anchor::Start),
                    ],
                );
            }
        }
    }

    /// The connectors in the gaps, in lanes.
    fn gaps(&self, scene: &mut Scene, placer: &mut Placer, el: &Elements) {
        let (n, bw, wall_x) = (self.n, self.bw, self.wall_x());
        for g in 0..=n {
            let here: Vec<usize> = (0..self.list.len())
                .filter(|&k| self.places[k] == Place::Gap(g))
                .collect();
            let xa = if g == 0 {
                wall_x[0]
            } else {
                self.left(g - 1) + bw
            };
            let xb = if g == n { wall_x[1] } else { self.left(g) };
            for (lane, &k) in here.iter().enumerate() {
                let (kind, idx, _) = self.list[k];
                let y = self.mid() + (lane as f64 - (here.len() as f64 - 1.0) / 2.0) * 24.0;
                connector(scene, kind, (xa, y), (xb, y));
                let xm = (xa + xb) / 2.0;
                placer.place(
                    scene,
                    connector_label(el, kind, idx),
                    &[
                        ((xm, y - 8.0), Anchor::Middle),
                        ((xm, y + 17.0), Anchor::Middle),
                        ((xm, y - 20.0), Anchor::Middle),
                    ],
                );
            }
        }
    }

    /// The blocks with their coordinates as arrows above, and the forces below.
    fn blocks(&self, scene: &mut Scene, placer: &mut Placer, problem: &Problem, el: &Elements) {
        let (bw, bh, top) = (self.bw, self.bh, self.top);
        for i in 0..self.n {
            let left = self.left(i);
            let r = Rect::new((left, top), (left + bw, top + bh));
            block(scene, placer, r, mass_label(el, i));
            let xc = left + bw / 2.0;
            let y = top - 14.0;
            scene.line(
                (xc - 10.0, y - 4.0),
                (xc - 10.0, y + 4.0),
                Stroke::solid(Colour::Blue, 1.0),
            );
            arrow(scene, (xc - 10.0, y), (xc + 14.0, y), Colour::Blue);
            placer.place(
                scene,
                Label::symbol(problem.coordinates[i].name.clone()),
                &[
                    ((xc + 17.0, y + 4.0), Anchor::Start),
                    ((xc, y - 8.0), Anchor::Middle),
                ],
            );
        }
        for (k, f) in el.forces.iter().enumerate() {
            let Some(i) = moved(&End::Point(f.at.clone())).first().copied() else {
                continue;
            };
            let xc = self.left(i) + bw / 2.0;
            let y = top + bh + 14.0 + 0.0 * k as f64;
            // the force's arrow left of the centre, clear of what hangs below the block's right
            arrow(scene, (xc - 18.0, y), (xc + 6.0, y), Colour::Red);
            let label = label_of(f.force.text.trim());
            let w = width(&label, 12.0);
            placer.place(
                scene,
                label,
                &[
                    ((xc - 22.0 - w, y + 4.0), Anchor::Start),
                    ((xc - 6.0, y + 16.0), Anchor::Middle),
                ],
            );
        }
    }

    /// The connectors that do not join neighbours: below the blocks, each on its own
    /// level, to another block or to the ground.
    fn below(&self, scene: &mut Scene, placer: &mut Placer, el: &Elements) {
        let (bw, bh, top) = (self.bw, self.bh, self.top);
        let mut level = 0;
        for (k, (kind, idx, c)) in self.list.iter().enumerate() {
            if self.places[k] != Place::Below {
                continue;
            }
            let y = top + bh + 34.0 + 30.0 * level as f64;
            level += 1;
            let xs: Vec<f64> = [&c.from, &c.to]
                .iter()
                .map(|e| match at(e) {
                    Some(i) => self.left(i) + bw - 6.0,
                    None => f64::NAN,
                })
                .collect();
            let label = connector_label(el, *kind, *idx);
            match (xs[0].is_nan(), xs[1].is_nan()) {
                (false, false) => {
                    let (a, b) = (xs[0].min(xs[1]), xs[0].max(xs[1]));
                    scene.line((a, top + bh), (a, y), ink(1.2));
                    scene.line((b, top + bh), (b, y), ink(1.2));
                    connector(scene, *kind, (a, y), (b, y));
                    placer.place(scene, label, &[(((a + b) / 2.0, y + 18.0), Anchor::Middle)]);
                }
                _ => {
                    let x = if xs[0].is_nan() { xs[1] } else { xs[0] };
                    connector(scene, *kind, (x, top + bh), (x, y + 10.0));
                    ground(scene, (x, y + 10.0), (1.0, 0.0), (0.0, 1.0), 14.0);
                    placer.place(scene, label, &[((x + 10.0, y), Anchor::Start)]);
                }
            }
        }
    }
}
