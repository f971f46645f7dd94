//! A line chart of one or more series with an optional reference level: the convergence of
//! an iteration or of a discretisation (dots at the points), a time history (curves, with
//! a legend).

use super::axis::Axis;
use super::frame::{series_stroke, Frame};
use super::scene::{Colour, Dash, Label, Scene, Stroke};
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
        let y_ticks: Vec<(f64, String)> =
            ay.ticks().into_iter().map(|t| (t, ay.label(t))).collect();
        let x_ticks: Vec<(f64, String)> =
            ax.ticks().into_iter().map(|t| (t, ax.label(t))).collect();
        let frame = Frame::new(
            y_ticks.iter().map(|(_, l)| l),
            x_ticks.last().map(|(_, l)| l.as_str()),
        );
        let (left, right) = (frame.left, frame.right);
        let labels: Vec<&Label> = self
            .series
            .iter()
            .filter_map(|s| s.label.as_ref())
            .collect();
        let top = if labels.is_empty() {
            TOP
        } else {
            frame.legend(&mut scene, &labels, MARGIN)
        };
        let bottom = top + PLOT_H;
        let map =
            |(x, y): (f64, f64)| (left + (right - left) * ax.at(x), bottom - PLOT_H * ay.at(y));

        let inner = y_ticks.iter().skip(1).take(y_ticks.len().saturating_sub(2));
        frame.rows(&mut scene, inner.map(|(t, _)| map((ax.lo, *t)).1));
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
        frame.boxed(&mut scene, top, bottom);
        frame.y_ticks(
            &mut scene,
            y_ticks
                .iter()
                .map(|(t, l)| (map((ax.lo, *t)).1, l.as_str())),
        );
        let baseline = frame.x_ticks(
            &mut scene,
            bottom,
            None,
            x_ticks
                .iter()
                .map(|(t, l)| (map((*t, ay.lo)).0, l.as_str())),
        );
        frame.titles(
            &mut scene,
            baseline,
            Label::markup(self.x_label),
            vec![(Label::markup(self.y_label), (top, bottom))],
        );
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
