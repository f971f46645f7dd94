//! Rigid bodies (a coordinate pair y, theta) as bars with their attachment points at
//! scale, what hangs under them below, the ground at the bottom.

use super::labels::{connector_label, label_of, mass_label, width, Placer};
use super::symbols::{arrow, connector, fit, ground, value};
use super::{all, ink, moved, INK, MOST};
use crate::figures::scene::{Anchor, Colour, Label, Rect, Scene, Span, Stroke};
use crate::figures::{MARGIN, WIDTH};
use mdof_algebra::Var;
use mdof_input::elements::{Connector, ConnectorKind, Elements, End};
use mdof_input::schema::Problem;

/// A vertical run of a connector: from the upper end down to the lower one, and whether
/// the lower one is the ground.
type Run = ((f64, f64), (f64, f64), bool);

/// A body of the vertical layout.
#[derive(Clone, Debug)]
enum Body {
    /// A translation with a rotation: (y, theta).
    Bar(usize, usize),
    /// A translation alone.
    Block(usize),
}

/// Where the bodies go: what each is, its level above the ground and its place across,
/// and the scale of the bars' offsets.
struct Layout<'a> {
    el: &'a Elements,
    v: &'a dyn Fn(Var) -> Option<f64>,
    bodies: Vec<Body>,
    /// The body of each coordinate.
    body_of: Vec<usize>,
    /// Each body's level: 1 for those tied to the ground, one above the lowest neighbour
    /// for the others.
    level: Vec<usize>,
    top_level: usize,
    /// Scene units per unit of a bar's offset.
    scale: f64,
    /// Each body's centre across.
    x_of: Vec<f64>,
}

const ROW_H: f64 = 92.0;
const TOP: f64 = MARGIN + 36.0;
const BAR_H: f64 = 10.0;
const BLOCK: (f64, f64) = (48.0, 34.0);

pub(super) fn draw(
    problem: &Problem,
    el: &Elements,
    v: &dyn Fn(Var) -> Option<f64>,
) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n > MOST {
        return None;
    }
    let (bodies, body_of) = bodies(el, n)?;
    let nb = bodies.len();
    let mut layout = Layout {
        el,
        v,
        bodies,
        body_of,
        level: vec![0; nb],
        top_level: 0,
        scale: 1.0,
        x_of: vec![WIDTH / 2.0; nb],
    };
    layout.levels()?;
    layout.across();
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    layout.connectors(&mut scene, &mut placer);
    for bi in 0..nb {
        match layout.bodies[bi] {
            Body::Bar(t, r) => layout.bar(problem, &mut scene, &mut placer, bi, (t, r)),
            Body::Block(i) => layout.block(problem, &mut scene, &mut placer, bi, i),
        }
    }
    layout.forces(&mut scene, &mut placer);
    fit(scene, &placer)
}

/// The bodies: each rotation paired with the translation it appears with (a bar), each
/// other translation a block; None for a rotation without a body to turn.
fn bodies(el: &Elements, n: usize) -> Option<(Vec<Body>, Vec<usize>)> {
    let mut bodies: Vec<Body> = Vec::new();
    let mut body_of = vec![usize::MAX; n];
    for c in el.connectors() {
        for e in [&c.from, &c.to] {
            let m = moved(e);
            let t = m.iter().copied().find(|&i| !el.rotational[i]);
            let r = m.iter().copied().find(|&i| el.rotational[i]);
            if let (Some(t), Some(r)) = (t, r) {
                if body_of[t] == usize::MAX && body_of[r] == usize::MAX {
                    body_of[t] = bodies.len();
                    body_of[r] = bodies.len();
                    bodies.push(Body::Bar(t, r));
                }
            }
        }
    }
    for (i, slot) in body_of.iter_mut().enumerate() {
        if *slot == usize::MAX {
            if el.rotational[i] {
                return None; // a rotation without a body to turn
            }
            *slot = bodies.len();
            bodies.push(Body::Block(i));
        }
    }
    Some((bodies, body_of))
}

impl Layout<'_> {
    /// A point of a body: its body and its offset along the bar (0 for a block).
    fn offset(&self, e: &End) -> Option<(usize, f64)> {
        let m = moved(e);
        let first = *m.first()?;
        let b = self.body_of[first];
        match self.bodies[b] {
            Body::Bar(t, r) => {
                let p = match e {
                    End::Point(p) => p,
                    _ => return None,
                };
                let ct = value(self.v, &p.coefficients[t]);
                let cr = value(self.v, &p.coefficients[r]);
                Some((b, if ct.abs() > 1e-12 { cr / ct } else { cr }))
            }
            Body::Block(_) => Some((b, 0.0)),
        }
    }

    /// The levels: bodies tied to the ground at 1, the others one above their lowest
    /// neighbour.
    fn levels(&mut self) -> Option<()> {
        let nb = self.bodies.len();
        let mut level = vec![0usize; nb];
        let list = all(self.el);
        for (_, _, c) in &list {
            for (a, b) in [(&c.from, &c.to), (&c.to, &c.from)] {
                if a.is_fixed() {
                    if let Some((body, _)) = self.offset(b) {
                        level[body] = 1;
                    }
                }
            }
        }
        for _ in 0..nb {
            for (_, _, c) in &list {
                if let (Some((a, _)), Some((b, _))) = (self.offset(&c.from), self.offset(&c.to)) {
                    for (x, y) in [(a, b), (b, a)] {
                        if level[x] == 0 && level[y] > 0 {
                            level[x] = level[y] + 1;
                        }
                    }
                }
            }
        }
        for l in level.iter_mut() {
            if *l == 0 {
                *l = 1;
            }
        }
        self.top_level = *level.iter().max()?;
        self.level = level;
        Some(())
    }

    /// The horizontal scale and places: the bars' offsets at scale, blocks under what they
    /// carry, the rest side by side at the left.
    fn across(&mut self) {
        let nb = self.bodies.len();
        let list = all(self.el);
        let span = self
            .bodies
            .iter()
            .enumerate()
            .filter(|(_, b)| matches!(b, Body::Bar(..)))
            .flat_map(|(bi, _)| {
                list.iter()
                    .flat_map(|(_, _, c)| [&c.from, &c.to])
                    .filter_map(|e| {
                        self.offset(e)
                            .filter(|(b, _)| *b == bi)
                            .map(|(_, o)| o.abs())
                    })
                    .collect::<Vec<f64>>()
            })
            .fold(0.0f64, f64::max)
            .max(1e-9);
        let half = 190.0;
        self.scale = half / span;
        let scale = self.scale;
        let mut placed = vec![false; nb];
        for (bi, b) in self.bodies.iter().enumerate() {
            if matches!(b, Body::Bar(..)) {
                placed[bi] = true;
            }
        }
        for _ in 0..nb {
            for (_, _, c) in &list {
                if let (Some((a, oa)), Some((b, ob))) = (self.offset(&c.from), self.offset(&c.to)) {
                    for ((x, ox), (y, oy)) in [((a, oa), (b, ob)), ((b, ob), (a, oa))] {
                        if placed[x] && !placed[y] {
                            self.x_of[y] = self.x_of[x] + ox * scale - oy * scale;
                            placed[y] = true;
                        }
                    }
                }
            }
        }
        let unplaced = self.x_of.iter_mut().zip(&placed).filter(|(_, p)| !**p);
        for (spare, (x, _)) in unplaced.enumerate() {
            *x = MARGIN + 60.0 + 90.0 * spare as f64;
        }
    }

    /// The height of a level's centre.
    fn y_of(&self, l: usize) -> f64 {
        TOP + ROW_H * (self.top_level - l) as f64
    }

    fn ground_y(&self) -> f64 {
        self.y_of(0) + 10.0
    }

    /// Where an end attaches: (x, top y, bottom y).
    fn attach(&self, e: &End) -> Option<(f64, f64, f64)> {
        let (b, o) = self.offset(e)?;
        let y = self.y_of(self.level[b]);
        Some(match self.bodies[b] {
            Body::Bar(..) => (
                self.x_of[b] + o * self.scale,
                y - BAR_H / 2.0,
                y + BAR_H / 2.0,
            ),
            Body::Block(_) => (self.x_of[b], y - BLOCK.1 / 2.0, y + BLOCK.1 / 2.0),
        })
    }

    /// Each connector's vertical run: from the upper body's underside down to the lower
    /// one's top (or the ground).
    fn runs(&self, list: &[(ConnectorKind, usize, &Connector)]) -> Vec<Option<Run>> {
        let ground_y = self.ground_y();
        list.iter()
            .map(|(_, _, c)| {
                let (lo, hi) = match (self.attach(&c.from), self.attach(&c.to)) {
                    (Some(a), Some(b)) if a.1 < b.1 => (b, Some(a)),
                    (Some(a), Some(b)) => (a, Some(b)),
                    (Some(a), None) | (None, Some(a)) => (a, None),
                    _ => return None,
                };
                Some(match hi {
                    Some(h) => ((h.0, h.2), (lo.0, lo.1), false),
                    None => ((lo.0, lo.2), (lo.0, ground_y), true),
                })
            })
            .collect()
    }

    /// The connectors: vertical, side by side where several join the same two places, a
    /// ground (moving, with its arrow) under each grounded one, and their labels.
    fn connectors(&self, scene: &mut Scene, placer: &mut Placer) {
        let list = all(self.el);
        let runs = self.runs(&list);
        let ground_y = self.ground_y();
        let key = |r: &Run| [r.0 .0, r.0 .1, r.1 .0, r.1 .1].map(|x| (x * 10.0).round() as i64);
        for (k, (kind, idx, c)) in list.iter().enumerate() {
            let Some(run) = runs[k] else { continue };
            let group: Vec<usize> = (0..list.len())
                .filter(|&o| runs[o].is_some_and(|r| key(&r) == key(&run)))
                .collect();
            let rank = group.iter().position(|&o| o == k).unwrap_or(0);
            let shift = (rank as f64 - (group.len() as f64 - 1.0) / 2.0) * 28.0;
            let ((xt, yt), (xb, yb), grounded) = run;
            let a = (xt + shift, yt);
            let b = (xb + shift, yb);
            if (xt - xb).abs() > 0.5 {
                // a slanted run: across at mid-height first
                let knee = (a.0, (yt + yb) / 2.0 - 12.0);
                scene.line(a, knee, ink(1.2));
                scene.line(knee, (b.0, knee.1), ink(1.2));
                connector(scene, *kind, (b.0, knee.1), b);
            } else {
                connector(scene, *kind, a, b);
            }
            if grounded {
                grounded_end(scene, placer, c, b.0, ground_y);
            }
            let ym = (a.1 + b.1) / 2.0 + 4.0;
            let label = connector_label(self.el, *kind, *idx);
            let w = width(&label, 12.0);
            let left = ((b.0 - 9.0 - w, ym), Anchor::Start);
            let right = ((b.0 + 9.0, ym), Anchor::Start);
            let first = if group.len() > 1 && rank == 0 {
                [left, right]
            } else {
                [right, left]
            };
            placer.place(
                scene,
                label,
                &[
                    first[0],
                    first[1],
                    ((first[0].0 .0, ym - 14.0), Anchor::Start),
                    ((first[0].0 .0, ym + 14.0), Anchor::Start),
                ],
            );
        }
    }

    /// A bar: its outline at scale, the centre of mass, y up and theta turning, its masses.
    fn bar(
        &self,
        problem: &Problem,
        scene: &mut Scene,
        placer: &mut Placer,
        bi: usize,
        (t, r): (usize, usize),
    ) {
        let el = self.el;
        let y = self.y_of(self.level[bi]);
        let offsets: Vec<f64> = all(el)
            .iter()
            .flat_map(|(_, _, c)| [&c.from, &c.to])
            .filter_map(|e| self.offset(e).filter(|(x, _)| *x == bi).map(|(_, o)| o))
            .collect();
        let lo = offsets.iter().copied().fold(0.0f64, f64::min) * self.scale - 24.0;
        let hi = offsets.iter().copied().fold(0.0f64, f64::max) * self.scale + 24.0;
        let xc = self.x_of[bi];
        let rect = Rect::new((xc + lo, y - BAR_H / 2.0), (xc + hi, y + BAR_H / 2.0));
        scene.rect(rect, Some(Colour::White), Some(ink(1.4)));
        // the centre of mass
        scene.polygon(
            vec![(xc, y - 3.5), (xc + 3.5, y), (xc, y + 3.5), (xc - 3.5, y)],
            ink(0.8),
            Some(INK),
        );
        // y up, theta turning
        arrow(
            scene,
            (xc, y - BAR_H / 2.0 - 2.0),
            (xc, y - 30.0),
            Colour::Blue,
        );
        placer.place(
            scene,
            Label::symbol(problem.coordinates[t].name.clone()),
            &[((xc + 5.0, y - 22.0), Anchor::Start)],
        );
        let arc: Vec<(f64, f64)> = (0..=10)
            .map(|k| {
                let a = std::f64::consts::PI * (0.15 + 0.5 * k as f64 / 10.0);
                (xc + 30.0 * a.cos() + 40.0, y - 30.0 * a.sin() + 8.0)
            })
            .collect();
        let end = arc[arc.len() - 1];
        let before = arc[arc.len() - 2];
        scene.polyline(arc.clone(), Stroke::solid(Colour::Blue, 1.2));
        arrow(scene, before, (end.0 - 2.0, end.1 + 0.5), Colour::Blue);
        placer.place(
            scene,
            Label::symbol(problem.coordinates[r].name.clone()),
            &[((arc[0].0 + 4.0, arc[0].1 - 6.0), Anchor::Start)],
        );
        let label = Label(
            mass_label(el, t)
                .0
                .into_iter()
                .chain([Span::Text(", ".into())])
                .chain(mass_label(el, r).0)
                .collect(),
        );
        placer.place(
            scene,
            label,
            &[
                (
                    (
                        xc + lo - 6.0 - width(&mass_label(el, t), 12.0) - 24.0,
                        y + 4.0,
                    ),
                    Anchor::Start,
                ),
                ((xc + lo, y - 12.0), Anchor::Start),
            ],
        );
    }

    /// A block: its mass inside, its coordinate as an arrow at its left.
    fn block(
        &self,
        problem: &Problem,
        scene: &mut Scene,
        placer: &mut Placer,
        bi: usize,
        i: usize,
    ) {
        let y = self.y_of(self.level[bi]);
        let xc = self.x_of[bi];
        let r = Rect::new(
            (xc - BLOCK.0 / 2.0, y - BLOCK.1 / 2.0),
            (xc + BLOCK.0 / 2.0, y + BLOCK.1 / 2.0),
        );
        scene.rect(r, Some(Colour::White), Some(ink(1.4)));
        let label = mass_label(self.el, i);
        placer.place(scene, label, &[((xc, y + 4.0), Anchor::Middle)]);
        let x = xc - BLOCK.0 / 2.0 - 14.0;
        arrow(scene, (x, y + 8.0), (x, y - 14.0), Colour::Blue);
        let name = Label::symbol(problem.coordinates[i].name.clone());
        let w = width(&name, 12.0);
        placer.place(
            scene,
            name,
            &[
                ((x - 4.0 - w, y), Anchor::Start),
                ((x - 4.0 - w, y - 14.0), Anchor::Start),
            ],
        );
    }

    /// The applied forces, as arrows down onto their points.
    fn forces(&self, scene: &mut Scene, placer: &mut Placer) {
        for f in &self.el.forces {
            let Some((x, yt, _)) = self.attach(&End::Point(f.at.clone())) else {
                continue;
            };
            arrow(scene, (x, yt - 26.0), (x, yt - 1.0), Colour::Red);
            placer.place(
                scene,
                label_of(f.force.text.trim()),
                &[
                    ((x + 5.0, yt - 16.0), Anchor::Start),
                    ((x + 5.0, yt - 30.0), Anchor::Start),
                ],
            );
        }
    }
}

/// A connector's ground: hatched, and for a moving ground its arrow and name.
fn grounded_end(scene: &mut Scene, placer: &mut Placer, c: &Connector, x: f64, ground_y: f64) {
    ground(scene, (x, ground_y), (1.0, 0.0), (0.0, 1.0), 13.0);
    let base = [&c.from, &c.to].into_iter().find_map(|e| match e {
        End::Base { name, .. } => Some(name.clone()),
        _ => None,
    });
    if let Some(h) = base {
        let x = x + 18.0;
        arrow(
            scene,
            (x, ground_y + 10.0),
            (x, ground_y - 12.0),
            Colour::Red,
        );
        placer.place(
            scene,
            Label::symbol(h),
            &[((x + 4.0, ground_y + 12.0), Anchor::Start)],
        );
    }
}
