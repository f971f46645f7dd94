//! The mode shapes: one panel per mode, each the system displaced in that mode — a chain's
//! masses as dots on their displacement joined by a line, a beam's deflected line through
//! its masses at their stations, a shaft's discs turned, a rigid body in bounce and pitch
//! as the body displaced with its node marked, on its springs (and wheels, a half car's);
//! fixed ends at zero with a support symbol.
//! The moving parts swing between the mode and its opposite in an animated figure.

use super::scene::{
    label_width, Anchor, Colour, Dash, Label, Rect, Scene, Size, Stroke, Text, Weight, ASCENT,
    DESCENT,
};
use super::{MARGIN, WIDTH};
use crate::number::sig;

/// One mode to draw: a caption (`Mode 1`), its natural frequency in Hz (0 for a
/// rigid-body mode; None without values) and the displacements (scaled to the largest).
#[derive(Clone, Debug, PartialEq)]
pub struct ModeTrace {
    /// The panel's caption.
    pub label: String,
    /// The natural frequency in Hz.
    pub hz: Option<f64>,
    /// The displacement of each coordinate.
    pub shape: Vec<f64>,
}

/// What holds an end of the line of masses.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum End {
    /// Nothing: the end mass moves freely.
    #[default]
    Free,
    /// Built in: no displacement, no slope (a hatched wall).
    Clamped,
    /// Simply supported: no displacement (a hatched pin).
    Supported,
}

impl End {
    /// Held at zero displacement (clamped or supported).
    pub(crate) fn is_fixed(self) -> bool {
        self != End::Free
    }
}

/// The ends of the line of masses, left (before the first coordinate) and right.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct Ends {
    /// Before the first coordinate.
    pub left: End,
    /// After the last coordinate.
    pub right: End,
}

impl Ends {
    /// Both ends free (a free-free chain).
    pub const FREE: Ends = Ends {
        left: End::Free,
        right: End::Free,
    };
    /// Both ends clamped (a chain fixed to walls).
    pub const CLAMPED: Ends = Ends {
        left: End::Clamped,
        right: End::Clamped,
    };
}

/// What the panels draw: the system's layout.
#[derive(Clone, Debug, Default, PartialEq)]
pub enum Kind {
    /// Masses in a line, evenly spaced: dots on their displacement, joined.
    #[default]
    Chain,
    /// Coordinates that are not neighbours along a line (several bodies, a ring, a
    /// translation beside a rotation): each a dot on its stem, not joined.
    Points,
    /// A beam of this length with a mass at each station (its distance from the left end):
    /// the deflected line through them, the masses at scale.
    Beam {
        /// The station of each coordinate.
        stations: Vec<f64>,
        /// The span.
        length: f64,
    },
    /// Discs on a shaft: each disc turned by its rotation (the largest by `TURN`).
    Shaft,
    /// One rigid body in bounce and pitch: the body displaced, `y + x theta` at a point x
    /// along it, its node (where that vanishes) marked.
    Body {
        /// The translation's coordinate.
        translation: usize,
        /// The rotation's coordinate.
        rotation: usize,
        /// The body's ends, x from the reference point of the translation (m).
        extent: (f64, f64),
        /// What the body stands on: springs to the ground or to wheels, left to right.
        legs: Vec<Leg>,
    },
}

/// A spring under a rigid body at `at` (m from the reference point of the translation):
/// to the ground, or to a wheel (a coordinate of its own, a translation) on a tyre.
#[derive(Clone, Debug, PartialEq)]
pub struct Leg {
    /// Where the spring meets the body.
    pub at: f64,
    /// The wheel's coordinate, if the spring stands on one.
    pub wheel: Option<usize>,
}

/// Below a body: the least length of a spring, a wheel's radius and the ground's hatching.
const SPRING: f64 = 18.0;
const WHEEL: f64 = 7.0;
const HATCH: f64 = 5.0;

/// The largest turn of a disc, in degrees.
const TURN: f64 = 60.0;

/// The mode-shape figure: one panel per mode, in one column, or in two when a column
/// would be taller than a page allows; beyond that the first modes that fit are drawn,
/// and a line under them says so.
#[derive(Clone, Debug)]
pub struct ModeShapes<'a> {
    /// The coordinates' names, along the horizontal axis.
    pub coordinates: &'a [String],
    /// The modes, one panel each.
    pub modes: &'a [ModeTrace],
    /// What holds the ends.
    pub ends: Ends,
    /// What the panels draw.
    pub kind: Kind,
    /// Significant figures of the frequencies, as in the tables.
    pub digits: usize,
}

impl Default for ModeShapes<'_> {
    fn default() -> Self {
        ModeShapes {
            coordinates: &[],
            modes: &[],
            ends: Ends::FREE,
            kind: Kind::Chain,
            digits: super::DIGITS,
        }
    }
}

/// The largest displacement and the dots' radius.
const AMPLITUDE: f64 = 28.0;
const FLAT: f64 = 18.0;
const DOT: f64 = 4.5;
/// Space between a panel's rows (title, band, names), between panels and columns.
const GAP: f64 = 7.0;
const PANEL_GAP: f64 = 12.0;
const COLUMN_GAP: f64 = 20.0;
/// The half-height of a support symbol.
const SUPPORT: f64 = 15.0;
/// The tallest a figure may be: 20 cm, with room for its caption on an A4 page.
const MAX_HEIGHT: f64 = 680.0;

/// How the panels are arranged: columns of panels, and the largest displacement.
#[derive(Clone, Copy, Debug)]
struct Layout {
    columns: usize,
    amplitude: f64,
}

impl Layout {
    fn panel_width(self) -> f64 {
        let c = self.columns as f64;
        (WIDTH - 2.0 * MARGIN - (c - 1.0) * COLUMN_GAP) / c
    }
    /// The plot's inset from the panel's sides: room for the supports.
    fn inset(self) -> f64 {
        if self.columns == 1 {
            40.0
        } else {
            24.0
        }
    }
}

/// The names under a panel: centres (from the panel's left), which are drawn and which
/// go on a second row, and their size.
#[derive(Clone, Debug)]
struct Names {
    centres: Vec<f64>,
    shown: Vec<bool>,
    /// The row of each name: 0, or 1 and 2 when neighbours are staggered.
    row: Vec<usize>,
    size: Size,
}

impl Names {
    fn complete(&self) -> bool {
        self.shown.iter().all(|&s| s)
    }
    fn height(&self) -> f64 {
        let h = (ASCENT + DESCENT) * self.size.units();
        let rows = self.row.iter().max().map_or(1, |r| r + 1) as f64;
        rows * h + (rows - 1.0) * 2.0
    }
}

/// A layout worked out: the sizes, how many modes are drawn, how high the figure is.
#[derive(Clone, Debug)]
struct Plan {
    layout: Layout,
    title: Size,
    names: Names,
    dot: f64,
    /// The height of what a body stands on, below its band (0 for other kinds).
    legs: f64,
    rows: usize,
    drawn: usize,
    height: f64,
}

impl Plan {
    fn panel_height(&self) -> f64 {
        (ASCENT + DESCENT) * self.title.units()
            + 2.0 * GAP
            + 2.0 * (self.layout.amplitude + DOT)
            + self.legs
            + self.names.height()
            + PANEL_GAP
    }
}

/// Where a body's legs are drawn, at rest: the spring's foot (the ground or a wheel's top),
/// a wheel's centre and the ground under it (page y, downwards), for a band at `y0` with
/// the largest displacement `a`.
struct Legs {
    foot: f64,
    wheel: f64,
    ground: f64,
}

impl Legs {
    fn new(y0: f64, a: f64, wheels: bool) -> Legs {
        // the body's underside moves by a either way from y0 + BAR/2, a wheel too: each
        // spring keeps at least SPRING
        let low = y0 + BAR / 2.0 + a + SPRING;
        if !wheels {
            return Legs {
                foot: low,
                wheel: low,
                ground: low,
            };
        }
        let foot = low + a;
        let wheel = foot + WHEEL;
        Legs {
            foot,
            wheel,
            ground: wheel + WHEEL + a + SPRING,
        }
    }
    /// The height below the band (y0 + a + DOT) that the legs take, with the hatching.
    fn height(y0: f64, a: f64, wheels: bool) -> f64 {
        Legs::new(y0, a, wheels).ground + HATCH - (y0 + a + DOT)
    }
}

/// Where a panel's plot is: its left and right ends, its zero line, the largest
/// displacement and the baseline of the names under it.
struct Band {
    pa: f64,
    pb: f64,
    y0: f64,
    a: f64,
    names_row: f64,
}

/// The thickness of a rigid body.
const BAR: f64 = 8.0;

/// A rigid body's mode in its own terms: its node, x = -Y/Theta where the displacement
/// Y + x Theta vanishes (None for a translation without a turn), and the stretch of x
/// drawn: the body, and the node beside it when it is within a body's length of an end.
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) struct BodyGeometry {
    pub(crate) node: Option<f64>,
    pub(crate) drawn: (f64, f64),
}

impl BodyGeometry {
    pub(crate) fn new(y: f64, theta: f64, (e0, e1): (f64, f64)) -> BodyGeometry {
        let length = (e1 - e0).abs().max(f64::MIN_POSITIVE);
        let node = (theta.abs() * length > 1e-9 * y.abs()).then(|| -y / theta);
        let drawn = match node {
            Some(x) if x >= e0 - length && x <= e1 + length => (e0.min(x), e1.max(x)),
            _ => (e0, e1),
        };
        BodyGeometry { node, drawn }
    }
}

/// A vertical spring from `a` to `b` at rest, its ends moved by `(da, db)` (downwards) in
/// the still frame: a zigzag whose every point moves in proportion along it, so that it
/// stretches and shortens as it swings.
fn spring(scene: &mut Scene, a: (f64, f64), b: (f64, f64), (da, db): (f64, f64)) {
    let peaks = 6;
    let zig = 4.0;
    // fractions along the spring and the zigzag's side
    let mut along = vec![(0.0, 0.0), (0.2, 0.0)];
    for k in 0..peaks {
        let f = 0.2 + 0.6 * (k as f64 + 0.5) / peaks as f64;
        along.push((f, if k % 2 == 0 { zig } else { -zig }));
    }
    along.extend([(0.8, 0.0), (1.0, 0.0)]);
    let (top, bottom) = (a.1 + da, b.1 + db);
    let points = along
        .iter()
        .map(|&(f, side)| (a.0 + side, top + f * (bottom - top)))
        .collect();
    let shift = along
        .iter()
        .map(|&(f, _)| (0.0, da + f * (db - da)))
        .collect();
    scene.polyline(points, Stroke::solid(Colour::Grey, 1.2));
    scene.shifting(shift);
}

/// A beam's deflected line through `knots` (its supports and masses, left to right): a
/// cubic between neighbours with the slope of its neighbours' chord at each knot (flat at
/// a clamp), straight on to a free tip at `tip`; sampled finely.
fn deflected(knots: &[(f64, f64)], ends: Ends, y0: f64, tip: Option<f64>) -> Vec<(f64, f64)> {
    let n = knots.len();
    if n < 2 {
        return knots.to_vec();
    }
    let chord = |i: usize, j: usize| (knots[j].1 - knots[i].1) / (knots[j].0 - knots[i].0);
    let slopes: Vec<f64> = (0..n)
        .map(|i| match i {
            0 if ends.left == End::Clamped => 0.0,
            0 => chord(0, 1),
            i if i == n - 1 && ends.right == End::Clamped => 0.0,
            i if i == n - 1 => chord(n - 2, n - 1),
            i => chord(i - 1, i + 1),
        })
        .collect();
    let mut out = vec![knots[0]];
    for i in 0..n - 1 {
        let ((x0, p0), (x1, p1)) = (knots[i], knots[i + 1]);
        let h = x1 - x0;
        let steps = ((h / 4.0).ceil() as usize).max(1);
        for s in 1..=steps {
            let t = s as f64 / steps as f64;
            let (t2, t3) = (t * t, t * t * t);
            let y = (2.0 * t3 - 3.0 * t2 + 1.0) * p0
                + (t3 - 2.0 * t2 + t) * h * slopes[i]
                + (-2.0 * t3 + 3.0 * t2) * p1
                + (t3 - t2) * h * slopes[i + 1];
            out.push((x0 + t * h, y));
        }
    }
    if let Some(x) = tip {
        let (xl, yl) = knots[n - 1];
        let y = yl + slopes[n - 1] * (x - xl);
        // the displacement of the tip stays within the band of the largest one
        let limit = knots.iter().fold(0.0f64, |m, k| m.max((k.1 - y0).abs()));
        out.push((x, y0 + (y - y0).clamp(-limit, limit)));
    }
    out
}

/// The note under a figure that leaves modes out.
const NOTE: Size = Size::Small;

fn scaled(shape: &[f64]) -> Vec<f64> {
    let biggest = shape
        .iter()
        .filter(|x| x.is_finite())
        .fold(0.0f64, |m, x| m.max(x.abs()));
    let k = if biggest > 0.0 { 1.0 / biggest } else { 0.0 };
    shape
        .iter()
        .map(|x| if x.is_finite() { x * k } else { 0.0 })
        .collect()
}

impl ModeShapes<'_> {
    /// The x of each point along a plot from `a` to `b`: the fixed ends at its edges,
    /// the masses evenly between (half a space from a free end).
    fn stations(&self, a: f64, b: f64) -> (Option<f64>, Vec<f64>, Option<f64>) {
        if let Kind::Beam { stations, length } = &self.kind {
            if *length > 0.0 {
                let x = |s: f64| a + (b - a) * s / length;
                return (
                    self.ends.left.is_fixed().then_some(a),
                    stations.iter().map(|&s| x(s)).collect(),
                    self.ends.right.is_fixed().then_some(b),
                );
            }
        }
        let n = self.coordinates.len();
        let (l, r) = (self.ends.left.is_fixed(), self.ends.right.is_fixed());
        let k = n + l as usize + r as usize;
        let (off_l, off_r) = (if l { 0.0 } else { 0.5 }, if r { 0.0 } else { 0.5 });
        let slots = (k as f64 - 1.0 + off_l + off_r).max(1.0);
        let x = |j: usize| a + (b - a) * (j as f64 + off_l) / slots;
        let first = l as usize;
        (
            l.then(|| x(0)),
            (0..n).map(|i| x(first + i)).collect(),
            r.then(|| x(k - 1)),
        )
    }

    fn title(&self, mode: &ModeTrace) -> Label {
        match mode.hz {
            Some(0.0) => Label::text(format!("{}: rigid-body mode (", mode.label))
                .then_symbol("f")
                .then_text(" = 0)"),
            Some(f) => Label::text(format!("{}: ", mode.label))
                .then_symbol("f")
                .then_text(" = ")
                .then_number(sig(f, self.digits))
                .then_text(" Hz"),
            None => Label::text(mode.label.clone()),
        }
    }

    /// The titles' size: the body size where every title fits a panel's width.
    fn title_size(&self, width: f64) -> Size {
        let fits = |s: Size| {
            self.modes
                .iter()
                .all(|m| label_width(&self.title(m), s.units(), Weight::Bold) <= width)
        };
        if fits(Size::Normal) {
            Size::Normal
        } else {
            Size::Small
        }
    }

    /// The coordinate names under stations `xs` of a panel `width` wide: a smaller size,
    /// or a second row for every other name, when neighbours would touch; failing those,
    /// every k-th name.
    fn names(&self, xs: &[f64], width: f64) -> Names {
        let labels: Vec<Label> = self.coordinates.iter().map(Label::symbol).collect();
        let widths = |size: Size| -> Vec<f64> {
            labels
                .iter()
                .map(|l| label_width(l, size.units(), Weight::Normal))
                .collect()
        };
        // the names i, i + step, ... stand apart
        let apart = |size: Size, step: usize, every: usize| {
            let w = widths(size);
            let shown: Vec<usize> = (0..xs.len()).step_by(every).collect();
            shown
                .iter()
                .zip(shown.iter().skip(step))
                .all(|(&i, &j)| xs[j] - xs[i] >= (w[i] + w[j]) / 2.0 + 5.0)
        };
        let options = [
            (Size::Normal, 1),
            (Size::Small, 1),
            (Size::Normal, 2),
            (Size::Small, 2),
            (Size::Small, 3),
        ];
        let (size, step, every) = options
            .into_iter()
            .find(|&(s, step)| apart(s, step, 1))
            .map(|(s, step)| (s, step, 1))
            .or_else(|| {
                (2..xs.len().max(2))
                    .find(|&k| apart(Size::Small, 1, k))
                    .map(|k| (Size::Small, 1, k))
            })
            .unwrap_or((Size::Small, 1, xs.len().max(1)));
        let w = widths(size);
        Names {
            centres: xs
                .iter()
                .zip(&w)
                .map(|(&x, &w)| x.clamp(w / 2.0, (width - w / 2.0).max(w / 2.0)))
                .collect(),
            shown: (0..xs.len()).map(|i| i % every == 0).collect(),
            row: (0..xs.len()).map(|i| i % step).collect(),
            size,
        }
    }

    /// The layout with every mode drawn: the first of one column, two columns, two
    /// columns of flatter panels that fits the height and keeps the names and dots
    /// apart; failing that, flat panels with as many modes as fit.
    fn plan(&self) -> Plan {
        let all = self.modes.len();
        let make = |layout: Layout, drawn: Option<usize>| {
            let width = layout.panel_width();
            let (l, xs, r) = self.stations(layout.inset(), width - layout.inset());
            let points: Vec<f64> = l.into_iter().chain(xs.iter().copied()).chain(r).collect();
            let spacing = points
                .windows(2)
                .map(|w| w[1] - w[0])
                .fold(f64::INFINITY, f64::min);
            let mut plan = Plan {
                layout,
                title: self.title_size(width),
                names: self.names(&xs, width),
                dot: DOT.min(0.4 * spacing),
                legs: match &self.kind {
                    Kind::Body { legs, .. } if !legs.is_empty() => {
                        let wheels = legs.iter().any(|l| l.wheel.is_some());
                        Legs::height(0.0, layout.amplitude, wheels)
                    }
                    _ => 0.0,
                },
                rows: 0,
                drawn: all,
                height: 0.0,
            };
            let panel = plan.panel_height();
            let note = (ASCENT + DESCENT) * NOTE.units();
            let fit_rows = ((MAX_HEIGHT - 2.0 * MARGIN - note + PANEL_GAP) / panel).floor();
            plan.drawn = drawn.map_or(all, |d| d.min(fit_rows.max(1.0) as usize * layout.columns));
            plan.rows = plan.drawn.div_ceil(layout.columns);
            plan.height = 2.0 * MARGIN + plan.rows as f64 * panel - PANEL_GAP
                + if plan.drawn < all { note } else { 0.0 };
            plan
        };
        let legible = |p: &Plan| p.layout.columns == 1 || (p.names.complete() && p.dot >= DOT);
        [(1, AMPLITUDE), (2, AMPLITUDE), (2, FLAT)]
            .into_iter()
            .map(|(columns, amplitude)| make(Layout { columns, amplitude }, None))
            .find(|p| p.height <= MAX_HEIGHT && legible(p))
            .unwrap_or_else(|| {
                // as many modes as fit, in one column of flat panels or two
                let mut best = make(
                    Layout {
                        columns: 1,
                        amplitude: FLAT,
                    },
                    Some(all),
                );
                let two = make(
                    Layout {
                        columns: 2,
                        amplitude: FLAT,
                    },
                    Some(all),
                );
                if legible(&two) && two.drawn > best.drawn {
                    best = two;
                }
                best
            })
    }

    fn support(scene: &mut Scene, end: End, x: f64, y0: f64, outward: f64) {
        let grey = Stroke::solid(Colour::Grey, 1.5);
        let hatch = Stroke::solid(Colour::Grey, 1.0);
        match end {
            End::Free => {}
            End::Clamped => {
                scene.line((x, y0 - SUPPORT), (x, y0 + SUPPORT), grey);
                let n = 6;
                for k in 0..n {
                    let y = y0 - SUPPORT + 2.0 + k as f64 * (2.0 * SUPPORT - 8.0) / (n - 1) as f64;
                    scene.line((x, y), (x + 6.0 * outward, y + 6.0), hatch);
                }
            }
            End::Supported => {
                let (h, b) = (11.0, 7.0);
                scene.polygon(
                    vec![(x, y0), (x - b, y0 + h), (x + b, y0 + h)],
                    grey,
                    Some(Colour::White),
                );
                scene.line((x - b - 4.0, y0 + h), (x + b + 4.0, y0 + h), grey);
                for k in 0..5 {
                    let x1 = x - b - 1.0 + k as f64 * 5.0;
                    scene.line((x1, y0 + h), (x1 - 4.5, y0 + h + 4.5), hatch);
                }
                scene.ring((x, y0), 2.0, Stroke::solid(Colour::Grey, 1.2));
            }
        }
    }

    /// One mode's panel with its left edge at `x0` and its top at `top`.
    fn panel(&self, scene: &mut Scene, mode: &ModeTrace, plan: &Plan, x0: f64, top: f64) {
        let layout = plan.layout;
        let a = layout.amplitude;
        let (pa, pb) = (
            x0 + layout.inset(),
            x0 + layout.panel_width() - layout.inset(),
        );
        let baseline = top + ASCENT * plan.title.units();
        let title_bottom = baseline + DESCENT * plan.title.units();
        let y0 = title_bottom + GAP + a + DOT;
        let band_bottom = y0 + a + DOT + plan.legs;
        let names_row = band_bottom + GAP + ASCENT * plan.names.size.units();
        if !matches!(self.kind, Kind::Body { .. }) {
            let zero = Stroke::dashed(Colour::Grey, 1.0, Dash::DASHED);
            scene.line((pa, y0), (pb, y0), zero);
        }
        let at = Band {
            pa,
            pb,
            y0,
            a,
            names_row,
        };
        match &self.kind {
            Kind::Chain | Kind::Points | Kind::Beam { .. } => {
                self.line_of_masses(scene, mode, plan, &at)
            }
            Kind::Shaft => self.shaft(scene, mode, plan, &at),
            Kind::Body {
                translation,
                rotation,
                extent,
                legs,
            } => self.body(scene, mode, (*translation, *rotation), (*extent, legs), &at),
        }
        scene.text(
            Text::new((x0, baseline), self.title(mode), Anchor::Start)
                .size(plan.title)
                .bold(),
        );
        if !matches!(self.kind, Kind::Body { .. }) {
            self.names_under(scene, plan, x0, names_row);
        }
    }

    /// The coordinates' names under their stations.
    fn names_under(&self, scene: &mut Scene, plan: &Plan, x0: f64, row1: f64) {
        let names = &plan.names;
        let s = names.size.units();
        let line = (ASCENT + DESCENT) * s + 2.0;
        for (i, name) in self.coordinates.iter().enumerate() {
            if !names.shown[i] {
                continue;
            }
            let row = row1 + names.row[i] as f64 * line;
            scene.text(
                Text::new(
                    (x0 + names.centres[i], row),
                    Label::symbol(name),
                    Anchor::Middle,
                )
                .size(names.size)
                .colour(Colour::Muted),
            );
        }
    }

    /// A chain's masses as dots on their displacement joined by straight lines, or a
    /// beam's deflected line through them (a smooth curve, flat at a clamp); each dot and
    /// the line swing with the mode.
    fn line_of_masses(&self, scene: &mut Scene, mode: &ModeTrace, plan: &Plan, at: &Band) {
        let (left, xs, right) = self.stations(at.pa, at.pb);
        let blue = Stroke::solid(Colour::Blue, 2.0);
        let stem = Stroke::dashed(Colour::Blue, 1.0, Dash::DOTTED);
        let y0 = at.y0;
        let u = scaled(&mode.shape);
        let ys: Vec<f64> = (0..xs.len())
            .map(|i| y0 - u.get(i).copied().unwrap_or(0.0) * at.a)
            .collect();
        Self::support(scene, self.ends.left, at.pa, y0, -1.0);
        Self::support(scene, self.ends.right, at.pb, y0, 1.0);
        for (&x, &y) in xs.iter().zip(&ys) {
            if (y - y0).abs() > plan.dot {
                scene.line((x, y0), (x, y), stem);
                scene.shifting(vec![(0.0, 0.0), (0.0, y - y0)]);
            }
        }
        let mut knots: Vec<(f64, f64)> = left.map(|x| (x, y0)).into_iter().collect();
        knots.extend(xs.iter().copied().zip(ys.iter().copied()));
        knots.extend(right.map(|x| (x, y0)));
        let line = match &self.kind {
            Kind::Beam { .. } => {
                let free_tip = (right.is_none() && xs.last().is_some_and(|&x| x < at.pb - 1.0))
                    .then_some(at.pb);
                deflected(&knots, self.ends, y0, free_tip)
            }
            _ => knots,
        };
        if line.len() > 1 && self.kind != Kind::Points {
            let shift = line.iter().map(|p| (0.0, p.1 - y0)).collect();
            scene.polyline(line, blue);
            scene.shifting(shift);
        }
        for (&x, &y) in xs.iter().zip(&ys) {
            scene.dot((x, y), plan.dot, Colour::Blue);
            scene.shifting(vec![(0.0, y - y0)]);
        }
    }

    /// Discs on a shaft, each turned by its rotation: a spoke from the centre, upright at
    /// rest (dashed), turned anticlockwise for a positive rotation.
    fn shaft(&self, scene: &mut Scene, mode: &ModeTrace, plan: &Plan, at: &Band) {
        let (_, xs, _) = self.stations(at.pa, at.pb);
        let y0 = at.y0;
        let spacing = xs
            .windows(2)
            .map(|w| w[1] - w[0])
            .fold(f64::INFINITY, f64::min);
        let r = (at.a + DOT).min(0.42 * spacing).max(plan.dot);
        let u = scaled(&mode.shape);
        Self::support(scene, self.ends.left, at.pa, y0, -1.0);
        Self::support(scene, self.ends.right, at.pb, y0, 1.0);
        let from = if self.ends.left.is_fixed() {
            at.pa
        } else {
            xs.first().copied().unwrap_or(at.pa)
        };
        let to = if self.ends.right.is_fixed() {
            at.pb
        } else {
            xs.last().copied().unwrap_or(at.pb)
        };
        scene.line((from, y0), (to, y0), Stroke::solid(Colour::Grey, 3.0));
        for (i, &x) in xs.iter().enumerate() {
            let turn = u.get(i).copied().unwrap_or(0.0) * TURN;
            let alpha = turn.to_radians();
            // the disc's rim, a polygon fine enough to read as a circle
            let rim = (0..48)
                .map(|k| {
                    let phi = std::f64::consts::TAU * k as f64 / 48.0;
                    (x + r * phi.cos(), y0 + r * phi.sin())
                })
                .collect();
            scene.polygon(rim, Stroke::solid(Colour::Blue, 1.5), Some(Colour::White));
            scene.line(
                (x, y0),
                (x, y0 - r),
                Stroke::dashed(Colour::Grey, 1.0, Dash::DASHED),
            );
            let tip = (x - r * alpha.sin(), y0 - r * alpha.cos());
            scene.line((x, y0), tip, Stroke::solid(Colour::Blue, 2.0));
            scene.turning((x, y0), -turn);
            scene.dot(tip, plan.dot.min(3.5), Colour::Blue);
            scene.turning((x, y0), -turn);
            scene.dot((x, y0), 2.0, Colour::Blue);
        }
    }

    /// A rigid body in bounce and pitch: at rest (dashed) and displaced by `y + x theta`
    /// at each x along it, its node (where that vanishes) marked by a red ring, which
    /// stays still; the name of the translation under its reference point.
    fn body(
        &self,
        scene: &mut Scene,
        mode: &ModeTrace,
        (t, r): (usize, usize),
        (extent, legs): ((f64, f64), &[Leg]),
        at: &Band,
    ) {
        let y = mode.shape.get(t).copied().unwrap_or(0.0);
        let theta = mode.shape.get(r).copied().unwrap_or(0.0);
        let geometry = BodyGeometry::new(y, theta, extent);
        let (lo, hi) = geometry.drawn;
        let x_at = |x: f64| at.pa + (at.pb - at.pa) * (x - lo) / (hi - lo);
        let u = |x: f64| y + x * theta;
        let wheel = |l: &Leg| l.wheel.and_then(|w| mode.shape.get(w).copied());
        // one scale for the body and its wheels: both displacements in metres
        let biggest = legs
            .iter()
            .filter_map(wheel)
            .fold(u(extent.0).abs().max(u(extent.1).abs()), |m, z| {
                m.max(z.abs())
            });
        let k = if biggest > 0.0 { at.a / biggest } else { 0.0 };
        let dy = |x: f64| -k * u(x);
        let y0 = at.y0;
        let h = BAR / 2.0;
        let (e0, e1) = extent;
        let below = Legs::new(y0, at.a, legs.iter().any(|l| l.wheel.is_some()));
        for leg in legs {
            let x = x_at(leg.at);
            let dz = wheel(leg).map(|z| -k * z);
            self.leg(scene, x, (y0 + h, dy(leg.at)), dz, &below);
            if let (Some(w), Some(_)) = (leg.wheel, dz) {
                let name = self.coordinates.get(w).cloned().unwrap_or_default();
                scene.text(
                    Text::new(
                        (x + WHEEL + 4.0, below.wheel + 4.0),
                        Label::symbol(name),
                        Anchor::Start,
                    )
                    .size(Size::Small)
                    .colour(Colour::Muted),
                );
            }
        }
        let corners = |x: f64, lift: f64| [(x_at(x), y0 - h + lift), (x_at(x), y0 + h + lift)];
        let rest = vec![
            corners(e0, 0.0)[0],
            corners(e1, 0.0)[0],
            corners(e1, 0.0)[1],
            corners(e0, 0.0)[1],
        ];
        scene.polygon(rest, Stroke::dashed(Colour::Grey, 1.0, Dash::DASHED), None);
        let moved = vec![
            corners(e0, dy(e0))[0],
            corners(e1, dy(e1))[0],
            corners(e1, dy(e1))[1],
            corners(e0, dy(e0))[1],
        ];
        let shift = vec![(0.0, dy(e0)), (0.0, dy(e1)), (0.0, dy(e1)), (0.0, dy(e0))];
        scene.polygon(moved, Stroke::solid(Colour::Blue, 1.5), Some(Colour::Band));
        scene.shifting(shift);
        // the reference point of the translation
        scene.line(
            (x_at(0.0), y0 + h + 2.0),
            (x_at(0.0), y0 + h + 8.0),
            Stroke::solid(Colour::Grey, 1.0),
        );
        let name = self.coordinates.get(t).cloned().unwrap_or_default();
        let row = at.names_row;
        let small = Size::Small;
        let name_label = Label::symbol(name);
        let name_w = label_width(&name_label, small.units(), Weight::Normal);
        match geometry.node {
            Some(xn) if xn >= lo && xn <= hi => {
                let beyond = if xn > e1 {
                    Some((e1, xn))
                } else if xn < e0 {
                    Some((xn, e0))
                } else {
                    None
                };
                if let Some((p, q)) = beyond {
                    scene.line(
                        (x_at(p), y0 + dy(p)),
                        (x_at(q), y0 + dy(q)),
                        Stroke::dashed(Colour::Blue, 1.0, Dash::DASHED),
                    );
                    scene.shifting(vec![(0.0, dy(p)), (0.0, dy(q))]);
                }
                scene.ring((x_at(xn), y0), 4.0, Stroke::solid(Colour::Red, 2.0));
                let node = Label::text("node");
                let node_w = label_width(&node, small.units(), Weight::Normal);
                let clash = (x_at(xn) - x_at(0.0)).abs() < (node_w + name_w) / 2.0 + 6.0;
                let node_x =
                    x_at(xn).clamp(at.pa - 20.0 + node_w / 2.0, at.pb + 20.0 - node_w / 2.0);
                scene.text(
                    Text::new((node_x, row), node, Anchor::Middle)
                        .size(small)
                        .colour(Colour::Red),
                );
                if !clash {
                    scene.text(
                        Text::new((x_at(0.0), row), name_label, Anchor::Middle)
                            .size(small)
                            .colour(Colour::Muted),
                    );
                }
            }
            node => {
                let words = match node {
                    None => "no node: the body moves without turning",
                    Some(x) if x > hi => "node beyond the right end",
                    Some(_) => "node beyond the left end",
                };
                scene.text(
                    Text::new(
                        ((at.pa + at.pb) / 2.0, row),
                        Label::text(words),
                        Anchor::Middle,
                    )
                    .size(small)
                    .colour(Colour::Muted),
                );
            }
        }
    }

    /// A leg under a body at page x: a spring from the body's underside (at `top`, moving
    /// by `lift`) to the ground, or to a wheel (moving by `dz`) on a tyre spring to the
    /// ground; the ground hatched. The springs stretch as their ends move.
    fn leg(&self, scene: &mut Scene, x: f64, (top, lift): (f64, f64), dz: Option<f64>, at: &Legs) {
        let grey = Stroke::solid(Colour::Grey, 1.0);
        match dz {
            None => spring(scene, (x, top), (x, at.foot), (lift, 0.0)),
            Some(dz) => {
                spring(scene, (x, top), (x, at.foot), (lift, dz));
                scene.ring((x, at.wheel + dz), WHEEL, Stroke::solid(Colour::Blue, 1.5));
                scene.shifting(vec![(0.0, dz)]);
                spring(scene, (x, at.wheel + WHEEL), (x, at.ground), (dz, 0.0));
            }
        }
        scene.line(
            (x - 10.0, at.ground),
            (x + 10.0, at.ground),
            Stroke::solid(Colour::Grey, 1.5),
        );
        for k in 0..4 {
            let x1 = x - 8.0 + k as f64 * 5.5;
            scene.line((x1, at.ground), (x1 - HATCH, at.ground + HATCH), grey);
        }
    }

    pub(crate) fn scene(&self) -> Scene {
        let mut scene = Scene::new(WIDTH);
        if self.modes.is_empty() {
            scene.height = 2.0 * MARGIN;
            return scene;
        }
        let plan = self.plan();
        let panel = plan.panel_height();
        for (k, mode) in self.modes.iter().take(plan.drawn).enumerate() {
            let (column, row) = (k / plan.rows, k % plan.rows);
            let x0 = MARGIN + column as f64 * (plan.layout.panel_width() + COLUMN_GAP);
            let top = MARGIN + row as f64 * panel;
            self.panel(&mut scene, mode, &plan, x0, top);
        }
        if plan.drawn < self.modes.len() {
            let y = MARGIN + plan.rows as f64 * panel - PANEL_GAP + ASCENT * NOTE.units();
            scene.text(
                Text::new(
                    (MARGIN, y),
                    Label::text(format!(
                        "The first {} of the {} modes are drawn.",
                        plan.drawn,
                        self.modes.len()
                    )),
                    Anchor::Start,
                )
                .size(NOTE)
                .colour(Colour::Muted),
            );
        }
        scene.height = plan.height;
        debug_assert!(scene
            .marks()
            .iter()
            .all(|m| m.inside(&Rect::new((0.0, 0.0), (scene.width, scene.height)))));
        scene
    }

    /// The figure as an SVG document.
    pub fn svg(&self) -> String {
        super::svg::render(&self.scene())
    }

    /// The figure as a TikZ picture.
    pub fn tikz(&self) -> String {
        super::tikz::render(&self.scene())
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::scene::{Item, Swing};

    fn trace(shape: Vec<f64>) -> ModeTrace {
        ModeTrace {
            label: "Mode 1".into(),
            hz: Some(1.047),
            shape,
        }
    }

    #[test]
    fn a_body_in_bounce_and_pitch_is_drawn_with_its_node() {
        // the car of car-bounce-pitch-damped: a bar of the same m and J, half-length
        // sqrt(3 J/m) = 2.236 m; mode 1 is y = 1, theta = -0.5 rad/m: the node at 2 m
        let half = (3.0f64 * 2500.0 / 1500.0).sqrt();
        let g = BodyGeometry::new(1.0, -0.5, (-half, half));
        assert_eq!(g.node, Some(2.0));
        assert_eq!(g.drawn, (-half, half));
        // a node 10 m off is more than a body's length beyond the end: not drawn
        let far = BodyGeometry::new(1.0, 0.1, (-half, half));
        assert_eq!((far.node, far.drawn), (Some(-10.0), (-half, half)));
        // a node 1 m beyond the end widens what is drawn to reach it
        let near = BodyGeometry::new(1.0, 1.0 / (half + 1.0), (-half, half));
        assert!((near.drawn.0 + half + 1.0).abs() < 1e-12 && near.drawn.1 == half);
        assert_eq!(BodyGeometry::new(1.0, 0.0, (-1.0, 1.0)).node, None);

        let names = ["y".to_string(), "theta".to_string()];
        let modes = [trace(vec![1.0, -0.5])];
        let chart = ModeShapes {
            coordinates: &names,
            modes: &modes,
            kind: Kind::Body {
                translation: 0,
                rotation: 1,
                extent: (-half, half),
                legs: Vec::new(),
            },
            ..Default::default()
        };
        let scene = chart.scene();
        // the node's ring stays still, on the zero line, 2 m along a bar drawn across
        // the panel from its inset
        let (pa, pb) = (8.0 + 40.0, WIDTH - 8.0 - 40.0);
        let ring = scene
            .items
            .iter()
            .find_map(|i| match i {
                Item::Circle {
                    centre,
                    stroke: Some(s),
                    ..
                } if s.colour == Colour::Red => Some(*centre),
                _ => None,
            })
            .expect("the node is marked");
        let expected = pa + (pb - pa) * (2.0 + half) / (2.0 * half);
        assert!((ring.0 - expected).abs() < 1e-9, "{} {expected}", ring.0);
        // the body moves: its ends by -k (y + x theta), the left end (x = -2.236 m, u =
        // 2.118) the largest, at the amplitude
        let shift = scene
            .items
            .iter()
            .find_map(|i| match i {
                Item::Moving {
                    item,
                    swing: Swing::Shift(d),
                } if matches!(**item, Item::Polyline { closed: true, .. }) => Some(d.clone()),
                _ => None,
            })
            .expect("the body moves");
        assert!((shift[0].1 + AMPLITUDE).abs() < 1e-9);
        let right = -AMPLITUDE * (1.0 - 0.5 * half) / (1.0 + 0.5 * half);
        assert!((shift[1].1 - right).abs() < 1e-9);
        assert!(scene.marks().iter().any(|_| true));
    }

    #[test]
    fn discs_turn_and_a_beam_deflects_smoothly() {
        let names = ["theta1".to_string(), "theta2".to_string()];
        let modes = [trace(vec![1.0, -0.5])];
        let shaft = ModeShapes {
            coordinates: &names,
            modes: &modes,
            kind: Kind::Shaft,
            ends: Ends::CLAMPED,
            ..Default::default()
        };
        let turns: Vec<f64> = shaft
            .scene()
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Moving {
                    swing: Swing::Turn { degrees, .. },
                    item,
                } if matches!(**item, Item::Line { .. }) => Some(*degrees),
                _ => None,
            })
            .collect();
        // anticlockwise on the page for a positive rotation: the largest by 60 degrees
        assert_eq!(turns, vec![-60.0, 30.0]);

        // a cantilever of 2 m, masses at 1 m and 2 m: flat at the clamp, through both
        let knots = [(0.0, 100.0), (240.0, 90.0), (480.0, 70.0)];
        let ends = Ends {
            left: End::Clamped,
            right: End::Free,
        };
        let line = deflected(&knots, ends, 100.0, None);
        assert!(line.len() > 100);
        for k in knots {
            assert!(line
                .iter()
                .any(|p| (p.0 - k.0).abs() < 1e-9 && (p.1 - k.1).abs() < 1e-9));
        }
        // flat at the clamp: the first step rises far less than the chord would
        let (p0, p1) = (line[0], line[1]);
        assert!((p1.1 - p0.1).abs() < 0.02 * (p1.0 - p0.0));
    }

    #[test]
    fn coordinates_that_are_not_a_chain_are_not_joined() {
        // the half car: y (m), theta (rad), z1, z2 (m); mode 3 a front wheel hop
        let names: Vec<String> = ["y", "theta", "z1", "z2"].map(String::from).to_vec();
        let modes = [trace(vec![0.02, -0.01, 1.0, 0.003])];
        let chart = |kind| ModeShapes {
            coordinates: &names,
            modes: &modes,
            kind,
            ..Default::default()
        };
        let open_lines = |s: &Scene| {
            s.items
                .iter()
                .filter(|i| match i {
                    Item::Moving { item, .. } => matches!(**item, Item::Polyline { .. }),
                    _ => false,
                })
                .count()
        };
        assert_eq!(open_lines(&chart(Kind::Chain).scene()), 1);
        let points = chart(Kind::Points).scene();
        assert_eq!(open_lines(&points), 0);
        // each dot still swings on its own: z1 by the amplitude
        let dots: Vec<f64> = points
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Moving {
                    item,
                    swing: Swing::Shift(d),
                } if matches!(**item, Item::Circle { .. }) => Some(d[0].1),
                _ => None,
            })
            .collect();
        assert_eq!(dots.len(), 4);
        assert!((dots[2] + AMPLITUDE).abs() < 1e-9);
        assert!((dots[1] - 0.01 * AMPLITUDE).abs() < 1e-9);
    }

    #[test]
    fn the_html_figure_moves_and_the_other_formats_are_still() {
        let names = ["x1".to_string(), "x2".to_string()];
        let modes = [trace(vec![1.0, -1.0])];
        let chart = ModeShapes {
            coordinates: &names,
            modes: &modes,
            ..Default::default()
        };
        let scene = chart.scene();
        assert!(scene.animated());
        let moving = super::super::svg::animated(&scene);
        let still = super::super::svg::render(&scene);
        let tikz = super::super::tikz::render(&scene);
        assert!(moving.contains("<animate attributeName=\"cy\""));
        assert!(moving.contains("prefers-reduced-motion: reduce"));
        assert!(moving.contains("@media print"));
        assert!(!still.contains("animate") && !still.contains("mdof-still"));
        assert!(!tikz.contains("animate"));
        // the first dot swings from 28 above the zero line to 28 below and back
        let values = moving
            .split("<animate attributeName=\"cy\" values=\"")
            .nth(1)
            .and_then(|s| s.split('"').next())
            .unwrap();
        let ys: Vec<f64> = values.split(';').map(|v| v.parse().unwrap()).collect();
        assert_eq!(ys.len(), 25);
        assert_eq!(ys[0], ys[24]);
        assert!((ys[12] - ys[0] - 2.0 * AMPLITUDE).abs() < 0.01);
    }
}
