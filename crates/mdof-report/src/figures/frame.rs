//! The plot frame every chart is drawn in: the plot's left and right edges (room for a
//! vertical title and the widest tick label at the left, half the last tick label at the
//! right), the grid, the box, the ticks with their labels on the left and at the bottom,
//! the axis titles that end a figure, the legend and the strokes of its curves.

use super::scene::{
    label_width, Anchor, Colour, Dash, Label, Rect, Scene, Size, Stroke, Text, Weight, ASCENT,
    DESCENT,
};
use super::{MARGIN, WIDTH};

/// The length of a tick.
pub(crate) const TICK: f64 = 4.0;

/// Where a plot is across the figure, between its left and right edges.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Frame {
    pub(crate) left: f64,
    pub(crate) right: f64,
}

/// The width of a tick label.
fn tick_width(l: &str) -> f64 {
    label_width(&Label::number(l), Size::Small.units(), Weight::Normal)
}

/// Where the vertical titles' baselines are.
fn y_title_x() -> f64 {
    MARGIN + ASCENT * Size::Normal.units()
}

/// The stroke of the i-th curve.
pub(crate) fn series_stroke(i: usize) -> Stroke {
    match i % 4 {
        0 => Stroke::solid(Colour::Blue, 1.8),
        1 => Stroke::dashed(Colour::Red, 1.8, Dash::DASHED),
        2 => Stroke::dashed(Colour::Ink, 1.8, Dash::DOTTED),
        _ => Stroke::dashed(Colour::Grey, 1.8, Dash::Pattern(9.0, 3.0)),
    }
}

fn ink() -> Stroke {
    Stroke::solid(Colour::Ink, 1.0)
}

impl Frame {
    /// Room at the left for a vertical title, the widest of `y_labels` and the ticks; at
    /// the right for half the last x tick label (at least the margin's 8 units).
    pub(crate) fn new<'a>(
        y_labels: impl IntoIterator<Item = &'a String>,
        last_x_label: Option<&str>,
    ) -> Frame {
        let size = Size::Normal.units();
        let widest = y_labels
            .into_iter()
            .map(|l| tick_width(l))
            .fold(0.0, f64::max);
        let left = y_title_x() + DESCENT * size + 8.0 + widest + 3.0 + TICK;
        let last_half = last_x_label.map_or(0.0, |l| tick_width(l) / 2.0);
        let right = WIDTH - MARGIN - last_half.max(8.0);
        Frame { left, right }
    }

    /// Faint grid lines across the plot at heights `ys`.
    pub(crate) fn rows(&self, scene: &mut Scene, ys: impl IntoIterator<Item = f64>) {
        for y in ys {
            scene.line(
                (self.left, y),
                (self.right, y),
                Stroke::solid(Colour::Faint, 1.0),
            );
        }
    }

    /// Faint grid lines up the plot at `xs`, through each of the panels `spans` (top,
    /// bottom).
    pub(crate) fn columns(
        &self,
        scene: &mut Scene,
        xs: impl IntoIterator<Item = f64>,
        spans: &[(f64, f64)],
    ) {
        for x in xs {
            for &(top, bottom) in spans {
                scene.line((x, top), (x, bottom), Stroke::solid(Colour::Faint, 1.0));
            }
        }
    }

    /// The box around a panel from `top` to `bottom`.
    pub(crate) fn boxed(&self, scene: &mut Scene, top: f64, bottom: f64) {
        scene.rect(
            Rect::new((self.left, top), (self.right, bottom)),
            None,
            Some(ink()),
        );
    }

    /// An axis line across the plot at `y`, for a chart without a box.
    pub(crate) fn axis(&self, scene: &mut Scene, y: f64) {
        scene.line((self.left, y), (self.right, y), ink());
    }

    /// The ticks on the left edge at heights `y` with their labels.
    pub(crate) fn y_ticks<'a>(
        &self,
        scene: &mut Scene,
        ticks: impl IntoIterator<Item = (f64, &'a str)>,
    ) {
        let small = Size::Small.units();
        for (y, l) in ticks {
            scene.line((self.left - TICK, y), (self.left, y), ink());
            scene.text(
                Text::new(
                    (self.left - TICK - 3.0, y + 0.35 * small),
                    Label::number(l),
                    Anchor::End,
                )
                .size(Size::Small),
            );
        }
    }

    /// The ticks under `bottom` at `x` with their labels below, each also ticking up from
    /// `inner` (the bottom of a panel above) when given; returns the labels' baseline.
    pub(crate) fn x_ticks<'a>(
        &self,
        scene: &mut Scene,
        bottom: f64,
        inner: Option<f64>,
        ticks: impl IntoIterator<Item = (f64, &'a str)>,
    ) -> f64 {
        let small = Size::Small.units();
        let baseline = bottom + TICK + 3.0 + ASCENT * small;
        for (x, l) in ticks {
            if let Some(y) = inner {
                scene.line((x, y), (x, y - TICK), ink());
            }
            scene.line((x, bottom), (x, bottom + TICK), ink());
            scene
                .text(Text::new((x, baseline), Label::number(l), Anchor::Middle).size(Size::Small));
        }
        baseline
    }

    /// The titles, which end the figure: the x axis's under the tick labels whose baseline
    /// is `tick_baseline`, then each panel's vertical title beside its span (top, bottom);
    /// sets the scene's height.
    pub(crate) fn titles(
        &self,
        scene: &mut Scene,
        tick_baseline: f64,
        x_title: Label,
        y_titles: Vec<(Label, (f64, f64))>,
    ) {
        let (size, small) = (Size::Normal.units(), Size::Small.units());
        let title = tick_baseline + DESCENT * small + 5.0 + ASCENT * size;
        scene.text(Text::new(
            ((self.left + self.right) / 2.0, title),
            x_title,
            Anchor::Middle,
        ));
        for (label, (top, bottom)) in y_titles {
            scene.text(
                Text::new((y_title_x(), (top + bottom) / 2.0), label, Anchor::Middle).vertical(),
            );
        }
        scene.height = title + DESCENT * size + MARGIN;
    }

    /// A legend, a sample of each series' stroke and its label, in rows from `top`
    /// across the plot; returns where the content below it starts.
    pub(crate) fn legend(&self, scene: &mut Scene, labels: &[&Label], top: f64) -> f64 {
        self.legend_from(scene, labels, top, 0)
    }

    /// A legend whose series are the `first`-th onwards (their strokes), as `legend`.
    pub(crate) fn legend_from(
        &self,
        scene: &mut Scene,
        labels: &[&Label],
        top: f64,
        first: usize,
    ) -> f64 {
        let (left, right) = (self.left, self.right);
        let size = Size::Normal.units();
        let sample = 26.0;
        let line_h = ASCENT * size + DESCENT * size;
        let (mut x, mut y) = (left, top);
        for (i, label) in labels.iter().enumerate() {
            let w = sample + 5.0 + label_width(label, size, Weight::Normal);
            if x + w > right && x > left {
                x = left;
                y += line_h + 4.0;
            }
            let mid = y + ASCENT * size * 0.6;
            scene.line((x, mid), (x + sample, mid), series_stroke(first + i));
            scene.text(Text::new(
                (x + sample + 5.0, y + ASCENT * size),
                (*label).clone(),
                Anchor::Start,
            ));
            x += w + 14.0;
        }
        y + line_h + 6.0
    }
}
