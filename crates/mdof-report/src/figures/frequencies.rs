//! The natural frequencies on a frequency axis, with the operating speed and its
//! resonance band.

use super::axis::{spread, Axis};
use super::frame::Frame;
use super::scene::{
    label_width, Anchor, Colour, Dash, Label, Rect, Scene, Size, Stroke, Text, Weight, ASCENT,
    DESCENT,
};
use super::{MARGIN, WIDTH};
use crate::number::sig;
use mdof_analysis::RESONANCE_BAND;

/// The frequency chart: natural frequencies in Hz, the operating speed in Hz.
#[derive(Clone, Debug)]
pub struct Frequencies<'a> {
    /// The natural frequencies, Hz, ascending.
    pub hz: &'a [f64],
    /// The operating speed in Hz, if there is one.
    pub operating: Option<f64>,
    /// Significant figures of the values, as in the tables.
    pub digits: usize,
}

impl Default for Frequencies<'_> {
    fn default() -> Self {
        Frequencies {
            hz: &[],
            operating: None,
            digits: super::DIGITS,
        }
    }
}

const X_A: f64 = 36.0;
const X_B: f64 = WIDTH - 36.0;
/// The height of the frequency lines, and the room above them for leaders.
const LINES: f64 = 46.0;
const LEADERS: f64 = 14.0;

/// One label over the axis: at a frequency, in a colour; the longest that fits of
/// `f₁ = 14.68 Hz`, `f₁ = 14.68` and `f₁` is shown.
struct Mark {
    at: f64,
    labels: [Label; 3],
    colour: Colour,
}

impl Frequencies<'_> {
    fn axis(&self) -> Axis {
        let top = self
            .hz
            .iter()
            .copied()
            .chain(self.operating.map(|o| o * (1.0 + RESONANCE_BAND)))
            .filter(|f| f.is_finite())
            .fold(0.0f64, f64::max);
        Axis::from_zero(top * 1.05, 5)
    }

    fn marks(&self) -> Vec<Mark> {
        let mut marks: Vec<Mark> = self
            .hz
            .iter()
            .enumerate()
            .filter(|(_, f)| f.is_finite())
            .map(|(i, &f)| {
                let value = Label::symbol(format!("f{}", i + 1))
                    .then_text(" = ")
                    .then_number(sig(f, self.digits));
                Mark {
                    at: f,
                    labels: [
                        value.clone().then_text(" Hz"),
                        value,
                        Label::symbol(format!("f{}", i + 1)),
                    ],
                    colour: Colour::Blue,
                }
            })
            .collect();
        if let Some(op) = self.operating.filter(|o| o.is_finite()) {
            let value = Label::text("operating ").then_number(sig(op, self.digits));
            marks.push(Mark {
                at: op,
                labels: [
                    value.clone().then_text(" Hz"),
                    value,
                    Label::text("operating"),
                ],
                colour: Colour::Red,
            });
        }
        marks.sort_by(|a, b| a.at.total_cmp(&b.at));
        marks
    }

    pub(crate) fn scene(&self) -> Scene {
        let mut scene = Scene::new(WIDTH);
        let axis = self.axis();
        let x = |f: f64| X_A + (X_B - X_A) * axis.at(f);
        let size = Size::Normal.units();

        let baseline = MARGIN + ASCENT * size;
        let label_bottom = baseline + DESCENT * size;
        let line_top = label_bottom + LEADERS;
        let axis_y = line_top + LINES;

        // the labels in one row, moved apart where they would touch; when even the
        // names do not fit, the operating speed's and every k-th frequency's
        let marks = self.marks();
        let want: Vec<f64> = marks.iter().map(|m| x(m.at)).collect();
        let width = |l: &Label| label_width(l, size, Weight::Normal);
        let place = |level: usize, chosen: &[usize]| {
            let w: Vec<f64> = chosen
                .iter()
                .map(|&i| width(&marks[i].labels[level]))
                .collect();
            let at: Vec<f64> = chosen.iter().map(|&i| want[i]).collect();
            let centres = spread(&at, &w, 8.0, MARGIN, WIDTH - MARGIN)?;
            let mut out: Vec<Option<(usize, f64)>> = vec![None; marks.len()];
            for (&i, c) in chosen.iter().zip(centres) {
                out[i] = Some((level, c));
            }
            Some(out)
        };
        let all: Vec<usize> = (0..marks.len()).collect();
        let labels: Vec<Option<(usize, f64)>> = (0..3)
            .find_map(|level| place(level, &all))
            .or_else(|| {
                (2..marks.len().max(2)).find_map(|k| {
                    let mut n = 0;
                    let chosen: Vec<usize> = all
                        .iter()
                        .copied()
                        .filter(|&i| {
                            let keep = marks[i].colour == Colour::Red || n % k == 0;
                            n += (marks[i].colour != Colour::Red) as usize;
                            keep
                        })
                        .collect();
                    place(2, &chosen)
                })
            })
            .unwrap_or_else(|| vec![None; marks.len()]);

        if let Some(op) = self.operating.filter(|o| o.is_finite()) {
            let (a, b) = (
                x(op * (1.0 - RESONANCE_BAND)),
                x(op * (1.0 + RESONANCE_BAND)),
            );
            scene.rect(
                Rect::new((a, line_top), (b, axis_y)),
                Some(Colour::Band),
                None,
            );
        }
        for ((m, label), &w) in marks.iter().zip(&labels).zip(&want) {
            let stroke = match m.colour {
                Colour::Red => Stroke::dashed(Colour::Red, 1.5, Dash::DASHED),
                colour => Stroke::solid(colour, 2.0),
            };
            let reach = label_bottom + 3.0;
            match label {
                Some((_, c)) if (c - w).abs() < 0.5 => scene.line((w, axis_y), (w, reach), stroke),
                Some((_, c)) => {
                    scene.line((w, axis_y), (w, line_top), stroke);
                    scene.line((w, line_top), (*c, reach), Stroke::solid(m.colour, 0.8));
                }
                None => scene.line((w, axis_y), (w, line_top), stroke),
            }
        }
        for (m, label) in marks.iter().zip(&labels) {
            if let Some((level, c)) = label {
                scene.text(
                    Text::new((*c, baseline), m.labels[*level].clone(), Anchor::Middle)
                        .colour(m.colour),
                );
            }
        }

        let frame = Frame {
            left: X_A,
            right: X_B,
        };
        frame.axis(&mut scene, axis_y);
        let ticks: Vec<(f64, String)> = axis
            .ticks()
            .into_iter()
            .map(|t| (x(t), axis.label(t)))
            .collect();
        let baseline = frame.x_ticks(
            &mut scene,
            axis_y,
            None,
            ticks.iter().map(|(x, l)| (*x, l.as_str())),
        );
        frame.titles(
            &mut scene,
            baseline,
            Label::text("frequency (Hz)"),
            Vec::new(),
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
