//! The mode shapes: one panel per mode, the lumped masses as dots on their displacement,
//! fixed ends at zero with a support symbol.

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
    /// Significant figures of the frequencies, as in the tables.
    pub digits: usize,
}

impl Default for ModeShapes<'_> {
    fn default() -> Self {
        ModeShapes {
            coordinates: &[],
            modes: &[],
            ends: Ends::FREE,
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
    second_row: Vec<bool>,
    size: Size,
}

impl Names {
    fn complete(&self) -> bool {
        self.shown.iter().all(|&s| s)
    }
    fn height(&self) -> f64 {
        let h = (ASCENT + DESCENT) * self.size.units();
        if self.second_row.iter().any(|&s| s) {
            2.0 * h + 2.0
        } else {
            h
        }
    }
}

/// A layout worked out: the sizes, how many modes are drawn, how high the figure is.
#[derive(Clone, Debug)]
struct Plan {
    layout: Layout,
    title: Size,
    names: Names,
    dot: f64,
    rows: usize,
    drawn: usize,
    height: f64,
}

impl Plan {
    fn panel_height(&self) -> f64 {
        (ASCENT + DESCENT) * self.title.units()
            + 2.0 * GAP
            + 2.0 * (self.layout.amplitude + DOT)
            + self.names.height()
            + PANEL_GAP
    }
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
                .all(|(&i, &j)| xs[j] - xs[i] >= (w[i] + w[j]) / 2.0 + 6.0)
        };
        let options = [
            (Size::Normal, 1),
            (Size::Small, 1),
            (Size::Normal, 2),
            (Size::Small, 2),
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
            second_row: (0..xs.len()).map(|i| step == 2 && i % 2 == 1).collect(),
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
        let (layout, names) = (plan.layout, &plan.names);
        let a = layout.amplitude;
        let (pa, pb) = (
            x0 + layout.inset(),
            x0 + layout.panel_width() - layout.inset(),
        );
        let (left, xs, right) = self.stations(pa, pb);
        let blue = Stroke::solid(Colour::Blue, 2.0);
        let stem = Stroke::dashed(Colour::Blue, 1.0, Dash::DOTTED);
        let zero = Stroke::dashed(Colour::Grey, 1.0, Dash::DASHED);
        let baseline = top + ASCENT * plan.title.units();
        let title_bottom = baseline + DESCENT * plan.title.units();
        let y0 = title_bottom + GAP + a + DOT;
        let band_bottom = y0 + a + DOT;
        let u = scaled(&mode.shape);
        let ys: Vec<f64> = (0..xs.len())
            .map(|i| y0 - u.get(i).copied().unwrap_or(0.0) * a)
            .collect();

        scene.line((pa, y0), (pb, y0), zero);
        Self::support(scene, self.ends.left, pa, y0, -1.0);
        Self::support(scene, self.ends.right, pb, y0, 1.0);
        for (&x, &y) in xs.iter().zip(&ys) {
            if (y - y0).abs() > plan.dot {
                scene.line((x, y0), (x, y), stem);
            }
        }
        let mut line: Vec<(f64, f64)> = left.map(|x| (x, y0)).into_iter().collect();
        line.extend(xs.iter().copied().zip(ys.iter().copied()));
        line.extend(right.map(|x| (x, y0)));
        if line.len() > 1 {
            scene.polyline(line, blue);
        }
        for (&x, &y) in xs.iter().zip(&ys) {
            scene.dot((x, y), plan.dot, Colour::Blue);
        }
        scene.text(
            Text::new((x0, baseline), self.title(mode), Anchor::Start)
                .size(plan.title)
                .bold(),
        );
        let s = names.size.units();
        let row1 = band_bottom + GAP + ASCENT * s;
        let row2 = row1 + (ASCENT + DESCENT) * s + 2.0;
        for (i, name) in self.coordinates.iter().enumerate() {
            if !names.shown[i] {
                continue;
            }
            let row = if names.second_row[i] { row2 } else { row1 };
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
