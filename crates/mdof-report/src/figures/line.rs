//! A line chart of one or more series with an optional reference level: the convergence of
//! an iteration or of a discretisation (dots at the points), a time history (curves, with
//! a legend).

use super::axis::Axis;
use super::bode::{legend, series_stroke};
use super::scene::{
    label_width, Anchor, Colour, Dash, Label, Rect, Scene, Size, Stroke, Text, Weight, ASCENT,
    DESCENT,
};
use super::{MARGIN, WIDTH};

/// A line chart of series of (x, y) points and an optional reference level (dashed). In
/// the axis labels `$name$` marks a symbol (`"$omega$ estimate (rad/s)"` shows ω,
/// `$\omega$`). Labelled series get a legend above the plot.
#[derive(Clone, Debug)]
pub struct LineChart<'a> {
    /// The curves.
    pub series: Vec<Series<'a>>,
    /// The level the series approach (the exact value), drawn dashed.
    pub reference: Option<f64>,
    /// The horizontal axis's label.
    pub x_label: &'a str,
    /// The vertical axis's label.
    pub y_label: &'a str,
}

/// One curve of a line chart.
#[derive(Clone, Debug)]
pub struct Series<'a> {
    /// The (x, y) points, in order along the curve.
    pub(crate) points: &'a [(f64, f64)],
    /// In the legend; None for a chart of one unlabelled series.
    pub(crate) label: Option<Label>,
    /// A dot at every point (a sequence of estimates), or a plain curve (a history).
    pub(crate) dots: bool,
}

impl<'a> Series<'a> {
    /// Estimates joined by a line, a dot at each.
    pub fn dotted(points: &'a [(f64, f64)]) -> Series<'a> {
        Series {
            points,
            label: None,
            dots: true,
        }
    }
}

const TOP: f64 = 12.0;
const PLOT_H: f64 = 190.0;
const TICK: f64 = 4.0;
const DOT: f64 = 3.5;

impl LineChart<'_> {
    fn axes(&self) -> (Axis, Axis) {
        let finite = |v: &f64| v.is_finite();
        let points = || self.series.iter().flat_map(|s| s.points.iter());
        let xs: Vec<f64> = points().map(|p| p.0).filter(finite).collect();
        let ys: Vec<f64> = points()
            .map(|p| p.1)
            .chain(self.reference)
            .filter(finite)
            .collect();
        let range = |v: &[f64]| {
            v.iter()
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                    (a.min(x), b.max(x))
                })
        };
        let (x0, x1) = range(&xs);
        let (y0, y1) = range(&ys);
        let integer = !xs.is_empty() && xs.iter().all(|x| x.fract() == 0.0);
        // room around the points: none sits on the frame; a history's time axis starts at 0
        let history = self.series.iter().all(|s| !s.dots);
        let ax = if history {
            Axis::loose(x0, x1, 5, false)
        } else {
            Axis::inside(x0, x1, 5, integer, 0.04)
        };
        (ax, Axis::loose_clear(y0, y1, 4, false, 0.03))
    }

    pub(crate) fn scene(&self) -> Scene {
        let mut scene = Scene::new(WIDTH);
        let (ax, ay) = self.axes();
        let (size, small) = (Size::Normal.units(), Size::Small.units());
        let tick_width = |l: &str| label_width(&Label::number(l), small, Weight::Normal);

        let y_ticks: Vec<(f64, String)> =
            ay.ticks().into_iter().map(|t| (t, ay.label(t))).collect();
        let widest = y_ticks
            .iter()
            .map(|(_, l)| tick_width(l))
            .fold(0.0, f64::max);
        let y_title_x = MARGIN + ASCENT * size;
        let left = y_title_x + DESCENT * size + 8.0 + widest + 3.0 + TICK;
        let x_ticks: Vec<(f64, String)> =
            ax.ticks().into_iter().map(|t| (t, ax.label(t))).collect();
        let last_half = x_ticks.last().map_or(0.0, |(_, l)| tick_width(l) / 2.0);
        let right = WIDTH - MARGIN - last_half.max(8.0);
        let labels: Vec<&Label> = self
            .series
            .iter()
            .filter_map(|s| s.label.as_ref())
            .collect();
        let top = if labels.is_empty() {
            TOP
        } else {
            legend(&mut scene, &labels, (left, right), MARGIN)
        };
        let bottom = top + PLOT_H;
        let map =
            |(x, y): (f64, f64)| (left + (right - left) * ax.at(x), bottom - PLOT_H * ay.at(y));

        let ink = Stroke::solid(Colour::Ink, 1.0);
        for (t, _) in y_ticks.iter().skip(1).take(y_ticks.len().saturating_sub(2)) {
            let y = map((ax.lo, *t)).1;
            scene.line((left, y), (right, y), Stroke::solid(Colour::Faint, 1.0));
        }
        if let Some(r) = self.reference.filter(|r| r.is_finite()) {
            let y = map((ax.lo, r)).1;
            scene.line(
                (left, y),
                (right, y),
                Stroke::dashed(Colour::Red, 1.5, Dash::DASHED),
            );
        }
        for (i, s) in self.series.iter().enumerate() {
            let pts: Vec<(f64, f64)> = s
                .points
                .iter()
                .filter(|p| p.0.is_finite() && p.1.is_finite())
                .map(|&p| map(p))
                .collect();
            if s.dots {
                if pts.len() > 1 {
                    scene.polyline(pts.clone(), Stroke::solid(Colour::Blue, 2.0));
                }
                for p in pts {
                    scene.dot(p, DOT, Colour::Blue);
                }
            } else if pts.len() > 1 {
                scene.polyline(pts, series_stroke(i));
            }
        }
        scene.rect(Rect::new((left, top), (right, bottom)), None, Some(ink));

        for (t, l) in &y_ticks {
            let y = map((ax.lo, *t)).1;
            scene.line((left - TICK, y), (left, y), ink);
            scene.text(
                Text::new(
                    (left - TICK - 3.0, y + 0.35 * small),
                    Label::number(l),
                    Anchor::End,
                )
                .size(Size::Small),
            );
        }
        let tick_baseline = bottom + TICK + 3.0 + ASCENT * small;
        for (t, l) in &x_ticks {
            let x = map((*t, ay.lo)).0;
            scene.line((x, bottom), (x, bottom + TICK), ink);
            scene.text(
                Text::new((x, tick_baseline), Label::number(l), Anchor::Middle).size(Size::Small),
            );
        }
        let title = tick_baseline + DESCENT * small + 5.0 + ASCENT * size;
        scene.text(Text::new(
            ((left + right) / 2.0, title),
            Label::markup(self.x_label),
            Anchor::Middle,
        ));
        scene.text(
            Text::new(
                (y_title_x, (top + bottom) / 2.0),
                Label::markup(self.y_label),
                Anchor::Middle,
            )
            .vertical(),
        );
        scene.height = title + DESCENT * size + MARGIN;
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
