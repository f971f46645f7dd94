//! Sketches of a system, drawn from its description: masses as blocks, springs as
//! zigzags, dampers as dashpots, the ground hatched (a moving ground with its arrow), the
//! coordinates as arrows with their names, element labels beside the elements. A chain of
//! masses is laid out left to right; rigid bodies (a coordinate pair y, theta) as a bar
//! with its attachment points at scale, what hangs under it below, the ground at the
//! bottom; a torsional system as discs on a shaft, a gear pair stepping to a second shaft;
//! a beam with its supports and lumped masses at scale. Labels are placed where they meet
//! no other label.

use super::scene::{
    label_width, split_symbol, Anchor, Colour, Label, Rect, Scene, Size, Span, Stroke, Text,
    Weight, ASCENT, DESCENT,
};
use super::{svg, tikz, MARGIN, WIDTH};
use mdof_algebra::{RatFunc, Var};
use mdof_input::elements::{Connector, ConnectorKind, Elements, End};
use mdof_input::schema::{BeamSpec, Problem, Support};

/// A drawn sketch.
#[derive(Clone, Debug)]
pub(crate) struct Sketch {
    pub(crate) scene: Scene,
}

impl Sketch {
    /// The figure as an SVG document.
    pub(crate) fn svg(&self) -> String {
        svg::render(&self.scene)
    }
    /// The figure as a TikZ picture.
    pub(crate) fn tikz(&self) -> String {
        tikz::render(&self.scene)
    }
}

/// The most masses a chain or a torsional sketch draws; larger systems get none.
pub(crate) const MOST: usize = 8;

const INK: Colour = Colour::Ink;
const LEAD: f64 = 8.0;
const ZIG: f64 = 4.5;
const HATCH: f64 = 7.0;

fn ink(w: f64) -> Stroke {
    Stroke::solid(INK, w)
}

// --- labels ------------------------------------------------------------------------------

/// A label from a name or an expression in the problem-file syntax: names as symbols,
/// whole-number powers raised, the rest as text (`*` dropped): `2*m` is 2m, `m1 + me` is
/// m₁ + mₑ, `L^3` is L³.
pub(crate) fn label_of(text: &str) -> Label {
    let mut spans = Vec::new();
    let mut rest = text;
    let mut plain = String::new();
    while let Some(c) = rest.chars().next() {
        if c == '^' {
            let digits: String = rest[1..].chars().take_while(char::is_ascii_digit).collect();
            if !digits.is_empty() {
                if !plain.is_empty() {
                    spans.push(Span::Text(std::mem::take(&mut plain)));
                }
                rest = &rest[1 + digits.len()..];
                spans.push(Span::Power(digits));
                continue;
            }
        }
        if c.is_ascii_alphabetic() || c == '_' {
            let end = rest
                .char_indices()
                .find(|(_, ch)| !(ch.is_ascii_alphanumeric() || *ch == '_' || *ch == '\''))
                .map_or(rest.len(), |(i, _)| i);
            if !plain.is_empty() {
                spans.push(Span::Text(std::mem::take(&mut plain)));
            }
            spans.push(Span::Symbol(rest[..end].to_string()));
            rest = &rest[end..];
            continue;
        }
        if c != '*' {
            plain.push(c);
        }
        rest = &rest[c.len_utf8()..];
    }
    if !plain.is_empty() {
        spans.push(Span::Text(plain));
    }
    Label(spans)
}

/// A conservative width of a label: the larger of the scene's metrics and a plain
/// 0.6 em a character.
fn width(label: &Label, size: f64) -> f64 {
    let chars: f64 = label
        .0
        .iter()
        .map(|s| match s {
            Span::Text(t) | Span::Number(t) => t.chars().count() as f64 * 0.6,
            Span::Power(p) => p.chars().count() as f64 * 0.45,
            Span::Symbol(n) => {
                let (stem, sub, primes) = split_symbol(n);
                let stem = if super::scene::greek(stem).is_some() {
                    1
                } else {
                    stem.chars().count()
                };
                0.6 * stem as f64
                    + sub.map_or(0.0, |x| 0.6 * x.chars().count() as f64)
                    + 0.2 * primes as f64
            }
        })
        .sum();
    label_width(label, size, Weight::Normal).max(chars * size) + 2.0
}

/// Places texts where they meet no other text and stay inside the figure.
struct Placer {
    taken: Vec<Rect>,
    width: f64,
}

impl Placer {
    fn bounds(label: &Label, at: (f64, f64), anchor: Anchor) -> Rect {
        let s = Size::Normal.units();
        let w = width(label, s);
        let x0 = match anchor {
            Anchor::Start => at.0,
            Anchor::Middle => at.0 - w / 2.0,
            Anchor::End => at.0 - w,
        };
        Rect::new(
            (x0, at.1 - ASCENT * s - 1.0),
            (x0 + w, at.1 + DESCENT * s + 1.0),
        )
    }

    /// The first candidate position that is free; the first one when none is.
    fn place(&mut self, scene: &mut Scene, label: Label, candidates: &[((f64, f64), Anchor)]) {
        let inside = |r: &Rect, w: f64| r.min.0 >= 1.0 && r.max.0 <= w - 1.0;
        let mut chosen = None;
        for &(at, anchor) in candidates {
            let r = Self::bounds(&label, at, anchor);
            if inside(&r, self.width) && self.taken.iter().all(|t| !t.intersects(&r)) {
                chosen = Some((at, anchor, r));
                break;
            }
        }
        let (at, anchor, r) = chosen.unwrap_or_else(|| {
            // move the last candidate up until it is free
            let (mut at, anchor) = candidates[candidates.len() - 1];
            let mut r = Self::bounds(&label, at, anchor);
            let mut tries = 0;
            while self.taken.iter().any(|t| t.intersects(&r)) && tries < 40 {
                at.1 -= 4.0;
                r = Self::bounds(&label, at, anchor);
                tries += 1;
            }
            (at, anchor, r)
        });
        self.taken.push(r);
        scene.text(Text::new(at, label, anchor));
    }
}

// --- symbols -----------------------------------------------------------------------------

fn unit(a: (f64, f64), b: (f64, f64)) -> ((f64, f64), f64) {
    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
    let l = (dx * dx + dy * dy).sqrt().max(1e-9);
    ((dx / l, dy / l), l)
}

/// A spring from a to b: straight leads, a zigzag between.
fn spring(scene: &mut Scene, a: (f64, f64), b: (f64, f64)) {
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
fn dashpot(scene: &mut Scene, a: (f64, f64), b: (f64, f64)) {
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

fn connector(scene: &mut Scene, kind: ConnectorKind, a: (f64, f64), b: (f64, f64)) {
    match kind {
        ConnectorKind::Spring => spring(scene, a, b),
        ConnectorKind::Damper => dashpot(scene, a, b),
    }
}

/// A hatched ground: a line across `at` along (dx, dy), hatching on the side (sx, sy).
fn ground(scene: &mut Scene, at: (f64, f64), along: (f64, f64), side: (f64, f64), half: f64) {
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
fn arrow(scene: &mut Scene, a: (f64, f64), b: (f64, f64), colour: Colour) {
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
fn block(scene: &mut Scene, placer: &mut Placer, r: Rect, label: Label) {
    scene.rect(r, Some(Colour::White), Some(ink(1.4)));
    let c = ((r.min.0 + r.max.0) / 2.0, (r.min.1 + r.max.1) / 2.0 + 4.0);
    placer.place(scene, label, &[(c, Anchor::Middle)]);
}

fn value(v: &dyn Fn(Var) -> Option<f64>, f: &RatFunc) -> f64 {
    f.eval_f64(&|x| Some(v(x).unwrap_or(1.0))).unwrap_or(1.0)
}

/// Moves a drawn scene so that its top is at the margin and sets its height to its
/// content; None when something leaves the figure's width.
fn fit(mut scene: Scene, placer: &Placer) -> Option<Scene> {
    use super::scene::Item;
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
            Item::Text(_) => {}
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
        }
    }
    scene.height = (bottom + dy + MARGIN).ceil();
    Some(scene)
}

// --- what is drawn -------------------------------------------------------------------------

/// The label of the masses at a coordinate.
fn mass_label(el: &Elements, i: usize) -> Label {
    let parts: Vec<String> = el
        .masses
        .iter()
        .filter(|m| m.coordinate == i && m.ratio.is_one())
        .map(|m| m.value.text.trim().to_string())
        .collect();
    let text = if parts.is_empty() {
        el.masses
            .iter()
            .find(|m| m.coordinate == i)
            .map(|m| m.value.text.trim().to_string())
            .unwrap_or_default()
    } else {
        parts.join(" + ")
    };
    quantity_label(&text)
}

/// A value as typed: a number with a unit, or an expression.
fn quantity_label(text: &str) -> Label {
    match mdof_input::units::split_quantity(text) {
        Some((n, u)) => Label(vec![
            Span::Number(text[..n].trim().to_string()),
            Span::Text(format!(" {}", text[u..].trim())),
        ]),
        None => label_of(text),
    }
}

fn connector_label(el: &Elements, kind: ConnectorKind, k: usize) -> Label {
    let c = match kind {
        ConnectorKind::Spring => &el.springs[k],
        ConnectorKind::Damper => &el.dampers[k],
    };
    match &c.typed {
        Some(t) => quantity_label(t.text.trim()),
        // a stiffness from a formula: the formula in the parameters (12 EI/h^3)
        None => label_of(&mdof_algebra::print::text(&c.value)),
    }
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
) -> Option<Sketch> {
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
        torsional(problem, el)?
    } else if bars {
        bar_layout(problem, el, v)?
    } else {
        chain(problem, el)?
    };
    Some(Sketch { scene })
}

// --- a chain, left to right ---------------------------------------------------------------

fn chain(problem: &Problem, el: &Elements) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n > MOST || el.rotational.iter().any(|&r| r) {
        return None;
    }
    // which coordinate an end is at (the first it moves with)
    let at = |e: &End| moved(e).first().copied();
    // connectors between neighbours (or a wall) go in lanes; others below the blocks
    #[derive(Clone, Copy, PartialEq)]
    enum Place {
        Gap(usize), // gap g: between mass g-1 and g (0 = left wall, n = right wall)
        Below,
    }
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
    let walls = [
        places.contains(&Place::Gap(0)),
        places.contains(&Place::Gap(n)),
    ];
    let bw = if n <= 5 { 50.0 } else { 38.0 };
    let bh = (24.0 * lanes as f64 + 16.0).max(44.0);
    let wall = 14.0;
    let inner = WIDTH - 2.0 * MARGIN - 2.0 * wall;
    let gaps = n + 1;
    let gap = ((inner - bw * n as f64) / gaps as f64).min(110.0);
    let total = bw * n as f64 + gap * gaps as f64;
    let x0 = MARGIN + wall + (inner - total) / 2.0;
    let top = MARGIN + 40.0;
    let mid = top + bh / 2.0;
    let left = |i: usize| x0 + gap * (i as f64 + 1.0) + bw * i as f64;
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    // walls
    let wall_x = [x0 + gap * 0.0, x0 + total];
    for (k, &w) in walls.iter().enumerate() {
        if !w {
            continue;
        }
        let side = if k == 0 { (-1.0, 0.0) } else { (1.0, 0.0) };
        // a moving ground at this wall: its arrow
        let base = list.iter().zip(&places).find_map(|((_, _, c), p)| {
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
            &mut scene,
            (wall_x[k], mid),
            (0.0, 1.0),
            side,
            bh / 2.0 + 6.0,
        );
        if let Some(h) = base {
            let y = top - 14.0;
            let x = wall_x[k];
            arrow(&mut scene, (x - 10.0, y), (x + 14.0, y), Colour::Red);
            scene.line((x, y - 4.0), (x, y + 4.0), Stroke::solid(Colour::Red, 1.0));
            placer.place(
                &mut scene,
                Label::symbol(h),
                &[
                    ((x + 18.0, y + 4.0), Anchor::Start),
                    ((x - 6.0, y - 8.0), Anchor::Start),
                ],
            );
        }
    }
    // connectors in the gaps
    for g in 0..=n {
        let here: Vec<usize> = (0..list.len())
            .filter(|&k| places[k] == Place::Gap(g))
            .collect();
        let xa = if g == 0 { wall_x[0] } else { left(g - 1) + bw };
        let xb = if g == n { wall_x[1] } else { left(g) };
        for (lane, &k) in here.iter().enumerate() {
            let (kind, idx, _) = list[k];
            let y = mid + (lane as f64 - (here.len() as f64 - 1.0) / 2.0) * 24.0;
            connector(&mut scene, kind, (xa, y), (xb, y));
            let xm = (xa + xb) / 2.0;
            placer.place(
                &mut scene,
                connector_label(el, kind, idx),
                &[
                    ((xm, y - 8.0), Anchor::Middle),
                    ((xm, y + 17.0), Anchor::Middle),
                    ((xm, y - 20.0), Anchor::Middle),
                ],
            );
        }
    }
    // blocks, coordinates and forces
    for i in 0..n {
        let r = Rect::new((left(i), top), (left(i) + bw, top + bh));
        block(&mut scene, &mut placer, r, mass_label(el, i));
        let xc = left(i) + bw / 2.0;
        let y = top - 14.0;
        scene.line(
            (xc - 10.0, y - 4.0),
            (xc - 10.0, y + 4.0),
            Stroke::solid(Colour::Blue, 1.0),
        );
        arrow(&mut scene, (xc - 10.0, y), (xc + 14.0, y), Colour::Blue);
        placer.place(
            &mut scene,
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
        let xc = left(i) + bw / 2.0;
        let y = top + bh + 14.0 + 0.0 * k as f64;
        // the force's arrow left of the centre, clear of what hangs below the block's right
        arrow(&mut scene, (xc - 18.0, y), (xc + 6.0, y), Colour::Red);
        let label = label_of(f.force.text.trim());
        let w = width(&label, 12.0);
        placer.place(
            &mut scene,
            label,
            &[
                ((xc - 22.0 - w, y + 4.0), Anchor::Start),
                ((xc - 6.0, y + 16.0), Anchor::Middle),
            ],
        );
    }
    // connectors that do not join neighbours: below the blocks, each on its own level
    let mut level = 0;
    for (k, (kind, idx, c)) in list.iter().enumerate() {
        if places[k] != Place::Below {
            continue;
        }
        let y = top + bh + 34.0 + 30.0 * level as f64;
        level += 1;
        let xs: Vec<f64> = [&c.from, &c.to]
            .iter()
            .map(|e| match at(e) {
                Some(i) => left(i) + bw - 6.0,
                None => f64::NAN,
            })
            .collect();
        match (xs[0].is_nan(), xs[1].is_nan()) {
            (false, false) => {
                let (a, b) = (xs[0].min(xs[1]), xs[0].max(xs[1]));
                scene.line((a, top + bh), (a, y), ink(1.2));
                scene.line((b, top + bh), (b, y), ink(1.2));
                connector(&mut scene, *kind, (a, y), (b, y));
                placer.place(
                    &mut scene,
                    connector_label(el, *kind, *idx),
                    &[(((a + b) / 2.0, y + 18.0), Anchor::Middle)],
                );
            }
            _ => {
                let x = if xs[0].is_nan() { xs[1] } else { xs[0] };
                connector(&mut scene, *kind, (x, top + bh), (x, y + 10.0));
                ground(&mut scene, (x, y + 10.0), (1.0, 0.0), (0.0, 1.0), 14.0);
                placer.place(
                    &mut scene,
                    connector_label(el, *kind, *idx),
                    &[((x + 10.0, y), Anchor::Start)],
                );
            }
        }
    }
    fit(scene, &placer)
}

// --- rigid bodies: bars over what they rest on -------------------------------------------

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

fn bar_layout(problem: &Problem, el: &Elements, v: &dyn Fn(Var) -> Option<f64>) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n > MOST {
        return None;
    }
    // pair each rotation with the translation it appears with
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
    // a point of a body: its body and its offset along the bar (0 for a block)
    let offset = |e: &End| -> Option<(usize, f64)> {
        let m = moved(e);
        let first = *m.first()?;
        let b = body_of[first];
        match bodies[b] {
            Body::Bar(t, r) => {
                let p = match e {
                    End::Point(p) => p,
                    _ => return None,
                };
                let ct = value(v, &p.coefficients[t]);
                let cr = value(v, &p.coefficients[r]);
                Some((b, if ct.abs() > 1e-12 { cr / ct } else { cr }))
            }
            Body::Block(_) => Some((b, 0.0)),
        }
    };
    // levels: bodies tied to the ground at 1, the others one above their lowest neighbour
    let nb = bodies.len();
    let mut level = vec![0usize; nb];
    let list = all(el);
    for (_, _, c) in &list {
        for (a, b) in [(&c.from, &c.to), (&c.to, &c.from)] {
            if a.is_fixed() {
                if let Some((body, _)) = offset(b) {
                    level[body] = 1;
                }
            }
        }
    }
    for _ in 0..nb {
        for (_, _, c) in &list {
            if let (Some((a, _)), Some((b, _))) = (offset(&c.from), offset(&c.to)) {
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
    let top_level = *level.iter().max()?;
    // horizontal scale: the bars' offsets at scale, blocks under what they carry
    let span = bodies
        .iter()
        .enumerate()
        .filter(|(_, b)| matches!(b, Body::Bar(..)))
        .flat_map(|(bi, _)| {
            list.iter()
                .flat_map(|(_, _, c)| [&c.from, &c.to])
                .filter_map(|e| offset(e).filter(|(b, _)| *b == bi).map(|(_, o)| o.abs()))
                .collect::<Vec<f64>>()
        })
        .fold(0.0f64, f64::max)
        .max(1e-9);
    let half = 190.0;
    let scale = half / span;
    let centre = WIDTH / 2.0;
    let mut x_of = vec![centre; nb];
    let mut placed = vec![false; nb];
    for (bi, b) in bodies.iter().enumerate() {
        if matches!(b, Body::Bar(..)) {
            placed[bi] = true;
        }
    }
    for _ in 0..nb {
        for (_, _, c) in &list {
            if let (Some((a, oa)), Some((b, ob))) = (offset(&c.from), offset(&c.to)) {
                for ((x, ox), (y, oy)) in [((a, oa), (b, ob)), ((b, ob), (a, oa))] {
                    if placed[x] && !placed[y] {
                        x_of[y] = x_of[x] + ox * scale - oy * scale;
                        placed[y] = true;
                    }
                }
            }
        }
    }
    let mut spare = 0;
    for bi in 0..nb {
        if !placed[bi] {
            x_of[bi] = MARGIN + 60.0 + 90.0 * spare as f64;
            spare += 1;
        }
    }
    let row_h = 92.0;
    let top = MARGIN + 36.0;
    let y_of = |l: usize| top + row_h * (top_level - l) as f64;
    let ground_y = y_of(0) + 10.0;
    let bar_h = 10.0;
    let block = (48.0, 34.0);
    // where an end attaches: (x, top y, bottom y)
    let attach = |e: &End| -> Option<(f64, f64, f64)> {
        let (b, o) = offset(e)?;
        let y = y_of(level[b]);
        Some(match bodies[b] {
            Body::Bar(..) => (x_of[b] + o * scale, y - bar_h / 2.0, y + bar_h / 2.0),
            Body::Block(_) => (x_of[b], y - block.1 / 2.0, y + block.1 / 2.0),
        })
    };
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    // connectors: vertical, side by side where several join the same two places
    let runs: Vec<Option<Run>> = list
        .iter()
        .map(|(_, _, c)| {
            let (lo, hi) = match (attach(&c.from), attach(&c.to)) {
                (Some(a), Some(b)) if a.1 < b.1 => (b, Some(a)),
                (Some(a), Some(b)) => (a, Some(b)),
                (Some(a), None) | (None, Some(a)) => (a, None),
                _ => return None,
            };
            // from the upper body's underside down to the lower one's top (or the ground)
            Some(match hi {
                Some(h) => ((h.0, h.2), (lo.0, lo.1), false),
                None => ((lo.0, lo.2), (lo.0, ground_y), true),
            })
        })
        .collect();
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
            connector(&mut scene, *kind, (b.0, knee.1), b);
        } else {
            connector(&mut scene, *kind, a, b);
        }
        if grounded {
            ground(&mut scene, (b.0, ground_y), (1.0, 0.0), (0.0, 1.0), 13.0);
            let base = [&c.from, &c.to].into_iter().find_map(|e| match e {
                End::Base { name, .. } => Some(name.clone()),
                _ => None,
            });
            if let Some(h) = base {
                let x = b.0 + 18.0;
                arrow(
                    &mut scene,
                    (x, ground_y + 10.0),
                    (x, ground_y - 12.0),
                    Colour::Red,
                );
                placer.place(
                    &mut scene,
                    Label::symbol(h),
                    &[((x + 4.0, ground_y + 12.0), Anchor::Start)],
                );
            }
        }
        let ym = (a.1 + b.1) / 2.0 + 4.0;
        let label = connector_label(el, *kind, *idx);
        let w = width(&label, 12.0);
        let left = ((b.0 - 9.0 - w, ym), Anchor::Start);
        let right = ((b.0 + 9.0, ym), Anchor::Start);
        let first = if group.len() > 1 && rank == 0 {
            [left, right]
        } else {
            [right, left]
        };
        placer.place(
            &mut scene,
            label,
            &[
                first[0],
                first[1],
                ((first[0].0 .0, ym - 14.0), Anchor::Start),
                ((first[0].0 .0, ym + 14.0), Anchor::Start),
            ],
        );
    }
    // bodies, coordinates, forces
    for (bi, b) in bodies.iter().enumerate() {
        let y = y_of(level[bi]);
        match *b {
            Body::Bar(t, r) => {
                let offsets: Vec<f64> = list
                    .iter()
                    .flat_map(|(_, _, c)| [&c.from, &c.to])
                    .filter_map(|e| offset(e).filter(|(x, _)| *x == bi).map(|(_, o)| o))
                    .collect();
                let lo = offsets.iter().copied().fold(0.0f64, f64::min) * scale - 24.0;
                let hi = offsets.iter().copied().fold(0.0f64, f64::max) * scale + 24.0;
                let rect = Rect::new(
                    (x_of[bi] + lo, y - bar_h / 2.0),
                    (x_of[bi] + hi, y + bar_h / 2.0),
                );
                scene.rect(rect, Some(Colour::White), Some(ink(1.4)));
                let xc = x_of[bi];
                // the centre of mass
                scene.polygon(
                    vec![(xc, y - 3.5), (xc + 3.5, y), (xc, y + 3.5), (xc - 3.5, y)],
                    ink(0.8),
                    Some(INK),
                );
                // y up, theta turning
                arrow(
                    &mut scene,
                    (xc, y - bar_h / 2.0 - 2.0),
                    (xc, y - 30.0),
                    Colour::Blue,
                );
                placer.place(
                    &mut scene,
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
                arrow(&mut scene, before, (end.0 - 2.0, end.1 + 0.5), Colour::Blue);
                placer.place(
                    &mut scene,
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
                    &mut scene,
                    label,
                    &[
                        (
                            (
                                x_of[bi] + lo - 6.0 - width(&mass_label(el, t), 12.0) - 24.0,
                                y + 4.0,
                            ),
                            Anchor::Start,
                        ),
                        ((x_of[bi] + lo, y - 12.0), Anchor::Start),
                    ],
                );
            }
            Body::Block(i) => {
                let r = Rect::new(
                    (x_of[bi] - block.0 / 2.0, y - block.1 / 2.0),
                    (x_of[bi] + block.0 / 2.0, y + block.1 / 2.0),
                );
                scene.rect(r, Some(Colour::White), Some(ink(1.4)));
                let label = mass_label(el, i);
                placer.place(&mut scene, label, &[((x_of[bi], y + 4.0), Anchor::Middle)]);
                let x = x_of[bi] - block.0 / 2.0 - 14.0;
                arrow(&mut scene, (x, y + 8.0), (x, y - 14.0), Colour::Blue);
                let name = Label::symbol(problem.coordinates[i].name.clone());
                let w = width(&name, 12.0);
                placer.place(
                    &mut scene,
                    name,
                    &[
                        ((x - 4.0 - w, y), Anchor::Start),
                        ((x - 4.0 - w, y - 14.0), Anchor::Start),
                    ],
                );
            }
        }
    }
    for f in &el.forces {
        let Some((x, yt, _)) = attach(&End::Point(f.at.clone())) else {
            continue;
        };
        arrow(&mut scene, (x, yt - 26.0), (x, yt - 1.0), Colour::Red);
        placer.place(
            &mut scene,
            label_of(f.force.text.trim()),
            &[
                ((x + 5.0, yt - 16.0), Anchor::Start),
                ((x + 5.0, yt - 30.0), Anchor::Start),
            ],
        );
    }
    fit(scene, &placer)
}

// --- discs on a shaft -----------------------------------------------------------------------

fn torsional(problem: &Problem, el: &Elements) -> Option<Scene> {
    let n = problem.coordinates.len();
    if n > MOST {
        return None;
    }
    // a node: (coordinate, geared) — geared points (n*theta) sit on the second shaft
    let node = |e: &End| -> Option<(usize, bool)> {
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
    };
    let list = all(el);
    // one angle per end, and no lever arm (a spring at a*theta is not a shaft)
    if list.iter().any(|(_, _, c)| {
        !mdof_model::mechanics::elements::is_rotational(c, problem, el)
            || [&c.from, &c.to]
                .iter()
                .any(|e| matches!(e, End::Point(_)) && node(e).is_none())
    }) {
        return None;
    }
    // the shaft line of each coordinate, walked from the first: a connector from a gear's
    // point (n*theta) to a coordinate steps to the second shaft, any other stays on its line
    let mut line: Vec<Option<usize>> = vec![None; n];
    line[0] = Some(0);
    for _ in 0..n {
        for (_, _, c) in &list {
            for (a, b) in [(&c.from, &c.to), (&c.to, &c.from)] {
                if let (Some((i, gi)), Some((j, gj))) = (node(a), node(b)) {
                    if let (Some(li), None) = (line[i], line[j]) {
                        let step = usize::from(gi) + usize::from(gj);
                        line[j] = Some((li + step).min(1));
                    }
                }
            }
        }
    }
    let line: Vec<usize> = line.into_iter().map(|l| l.unwrap_or(0)).collect();
    let geared = list.iter().any(|(_, _, c)| {
        [&c.from, &c.to]
            .iter()
            .any(|e| matches!(node(e), Some((_, true))))
    }) || el.masses.iter().any(|m| !m.ratio.is_one());
    let walls = [
        list.iter().any(|(_, _, c)| {
            c.from.is_fixed() && node(&c.to).is_some_and(|(i, _)| i == 0)
                || c.to.is_fixed() && node(&c.from).is_some_and(|(i, _)| i == 0)
        }),
        list.iter().any(|(_, _, c)| {
            c.from.is_fixed() && node(&c.to).is_some_and(|(i, _)| i == n - 1)
                || c.to.is_fixed() && node(&c.from).is_some_and(|(i, _)| i == n - 1)
        }),
    ];
    let pitch = ((WIDTH - 2.0 * MARGIN - 60.0) / (n as f64 + 0.5)).min(120.0);
    let total = pitch * (n as f64 - 1.0);
    let x0 = (WIDTH - total) / 2.0;
    let x_of = |i: usize| x0 + pitch * i as f64;
    let top = MARGIN + 50.0;
    let line_y = |l: usize| top + 40.0 + 110.0 * l as f64;
    let disc_h = 64.0;
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    let shaft = ink(2.4);
    let pos = |(i, g): (usize, bool)| -> (f64, f64) {
        if g {
            (x_of(i), line_y(line[i] + 1))
        } else {
            (x_of(i), line_y(line[i]))
        }
    };
    let mut ground_side: Vec<f64> = Vec::new();
    for (kind, idx, c) in &list {
        let (a, b) = match (node(&c.from), node(&c.to)) {
            (Some(a), Some(b)) => (pos(a), pos(b)),
            (Some(a), None) | (None, Some(a)) => {
                let p = pos(a);
                let left = a.0 == 0 && walls[0];
                let w = if left {
                    p.0 - pitch * 0.55
                } else {
                    p.0 + pitch * 0.55
                };
                ground(
                    &mut scene,
                    (w, p.1),
                    (0.0, 1.0),
                    (if left { -1.0 } else { 1.0 }, 0.0),
                    18.0,
                );
                ground_side.push(w);
                ((w, p.1), p)
            }
            _ => continue,
        };
        let (a, b) = if a.0 <= b.0 { (a, b) } else { (b, a) };
        let label = connector_label(el, *kind, *idx);
        match kind {
            ConnectorKind::Spring => {
                scene.line(a, b, shaft);
                let xm = (a.0 + b.0) / 2.0;
                placer.place(
                    &mut scene,
                    label,
                    &[
                        ((xm, a.1 - 8.0), Anchor::Middle),
                        ((xm, a.1 + 18.0), Anchor::Middle),
                    ],
                );
            }
            ConnectorKind::Damper => {
                let y = a.1 + disc_h / 2.0 + 8.0;
                scene.line((a.0 + 8.0, a.1), (a.0 + 8.0, y), ink(1.0));
                scene.line((b.0 - 8.0, b.1), (b.0 - 8.0, y), ink(1.0));
                dashpot(&mut scene, (a.0 + 8.0, y), (b.0 - 8.0, y));
                placer.place(
                    &mut scene,
                    label,
                    &[(((a.0 + b.0) / 2.0, y + 20.0), Anchor::Middle)],
                );
            }
        }
    }
    // discs and gears
    for i in 0..n {
        let (x, y) = pos((i, false));
        let masses: Vec<&mdof_input::elements::InertiaElement> =
            el.masses.iter().filter(|m| m.coordinate == i).collect();
        let plain: Vec<&&mdof_input::elements::InertiaElement> =
            masses.iter().filter(|m| m.ratio.is_one()).collect();
        let is_gear_point = geared
            && (list
                .iter()
                .any(|(_, _, c)| [&c.from, &c.to].iter().any(|e| node(e) == Some((i, true))))
                || masses.iter().any(|m| !m.ratio.is_one()));
        let mut arc_top = y - disc_h / 2.0 - 6.0;
        if is_gear_point {
            // gear 1 on this shaft, gear 2 meshing below it (as ellipses, seen edge-on)
            let y2 = pos((i, true)).1;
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
            arc_top = y - r1 - 4.0;
            for m in &plain {
                let l = quantity_label(m.value.text.trim());
                let w = width(&l, 12.0);
                placer.place(
                    &mut scene,
                    l,
                    &[((x - r1 * 0.32 - 8.0 - w, y - r1 * 0.45), Anchor::Start)],
                );
            }
            for m in masses.iter().filter(|m| !m.ratio.is_one()) {
                placer.place(
                    &mut scene,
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
                    &mut scene,
                    Label::text("ratio ").then_symbol(ratio),
                    &[((x + r1 * 0.32 + 6.0, y + r1 + 6.0), Anchor::Start)],
                );
            }
        } else {
            let r = Rect::new((x - 7.0, y - disc_h / 2.0), (x + 7.0, y + disc_h / 2.0));
            scene.rect(r, Some(Colour::White), Some(ink(1.4)));
            placer.place(
                &mut scene,
                mass_label(el, i),
                &[
                    ((x, y + disc_h / 2.0 + 16.0), Anchor::Middle),
                    ((x, y + disc_h / 2.0 + 30.0), Anchor::Middle),
                ],
            );
        }
        // the angle: an arrow curving over the disc
        let arc: Vec<(f64, f64)> = (0..=8)
            .map(|k| {
                let a = std::f64::consts::PI * (0.25 + 0.5 * k as f64 / 8.0);
                (x - 16.0 * a.cos(), arc_top - 8.0 * a.sin())
            })
            .collect();
        let n_arc = arc.len();
        scene.polyline(arc.clone(), Stroke::solid(Colour::Blue, 1.2));
        arrow(&mut scene, arc[n_arc - 2], arc[n_arc - 1], Colour::Blue);
        placer.place(
            &mut scene,
            Label::symbol(problem.coordinates[i].name.clone()),
            &[
                ((x + 18.0, arc_top), Anchor::Start),
                ((x, arc_top - 14.0), Anchor::Middle),
            ],
        );
    }
    fit(scene, &placer)
}

// --- a beam with lumped masses --------------------------------------------------------------

/// A beam's sketch: its supports, the lumped masses at scale, their deflections as arrows.
pub(crate) fn beam(
    problem: &Problem,
    spec: &BeamSpec,
    stations: &[(f64, String)],
    v: &dyn Fn(Var) -> Option<f64>,
) -> Option<Sketch> {
    let n = problem.coordinates.len();
    if n > 16 || stations.len() != n {
        return None;
    }
    let length = value(v, &spec.length.value);
    if length <= 0.0 {
        return None;
    }
    let (x0, x1) = (MARGIN + 40.0, WIDTH - MARGIN - 40.0);
    let y = MARGIN + 50.0;
    let mut scene = Scene::new(WIDTH);
    let mut placer = Placer {
        taken: Vec::new(),
        width: WIDTH,
    };
    scene.line((x0, y), (x1, y), ink(3.0));
    let support = |scene: &mut Scene, x: f64, outward: f64, clamped: bool| {
        if clamped {
            ground(scene, (x, y), (0.0, 1.0), (outward, 0.0), 22.0);
        } else {
            let (h, b) = (11.0, 7.0);
            scene.polygon(
                vec![(x, y + 1.5), (x - b, y + h), (x + b, y + h)],
                Stroke::solid(Colour::Grey, 1.5),
                Some(Colour::White),
            );
            ground(scene, (x, y + h), (1.0, 0.0), (0.0, 1.0), 11.0);
        }
    };
    match spec.support {
        Support::Cantilever => support(&mut scene, x0, -1.0, true),
        Support::SimplySupported => {
            support(&mut scene, x0, -1.0, false);
            support(&mut scene, x1, 1.0, false);
        }
        Support::ClampedClamped => {
            support(&mut scene, x0, -1.0, true);
            support(&mut scene, x1, 1.0, true);
        }
    }
    for (i, (at, label)) in stations.iter().enumerate() {
        let x = x0 + (x1 - x0) * (at / length).clamp(0.0, 1.0);
        let (w, h) = (if n <= 6 { 34.0 } else { 22.0 }, 22.0);
        let r = Rect::new((x - w / 2.0, y - 1.5 - h), (x + w / 2.0, y - 1.5));
        scene.rect(r, Some(Colour::White), Some(ink(1.2)));
        placer.place(
            &mut scene,
            label_of(label),
            &[
                ((x, y - h - 8.0), Anchor::Middle),
                ((x, y - h - 22.0), Anchor::Middle),
            ],
        );
        arrow(&mut scene, (x, y + 6.0), (x, y + 30.0), Colour::Blue);
        placer.place(
            &mut scene,
            Label::symbol(problem.coordinates[i].name.clone()),
            &[
                ((x + 4.0, y + 30.0), Anchor::Start),
                ((x - 4.0 - 20.0, y + 30.0), Anchor::Start),
            ],
        );
    }
    let lab = Label::symbol(spec.length.text.trim().to_string());
    scene.line(
        (x0, y + 48.0),
        (x1, y + 48.0),
        Stroke::solid(Colour::Muted, 0.8),
    );
    scene.line(
        (x0, y + 44.0),
        (x0, y + 52.0),
        Stroke::solid(Colour::Muted, 0.8),
    );
    scene.line(
        (x1, y + 44.0),
        (x1, y + 52.0),
        Stroke::solid(Colour::Muted, 0.8),
    );
    placer.place(
        &mut scene,
        lab,
        &[(((x0 + x1) / 2.0, y + 64.0), Anchor::Middle)],
    );
    fit(scene, &placer).map(|scene| Sketch { scene })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_label_raises_whole_powers() {
        assert_eq!(
            label_of("3*EI_r/L_r^3").0,
            vec![
                Span::Text("3".into()),
                Span::Symbol("EI_r".into()),
                Span::Text("/".into()),
                Span::Symbol("L_r".into()),
                Span::Power("3".into()),
            ]
        );
        // a caret before anything but digits stays as written
        assert_eq!(
            label_of("k^n").0,
            vec![
                Span::Symbol("k".into()),
                Span::Text("^".into()),
                Span::Symbol("n".into())
            ]
        );
    }
}
