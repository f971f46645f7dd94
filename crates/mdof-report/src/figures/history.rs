//! A time history in panels, one per unit (the translations in m above the rotations in
//! rad), on one time axis that ends where the data ends; each panel with its legend and
//! its vertical title, in the plot frame every chart shares.

use super::axis::Axis;
use super::frame::{series_stroke, Frame};
use super::scene::{Label, Scene};
use super::MARGIN;

/// One panel: its curves, with their labels, and the quantity on its vertical axis with
/// its unit (`displacement (m)`).
#[derive(Clone, Debug)]
pub(crate) struct Panel<'a> {
    pub(crate) series: Vec<(&'a [(f64, f64)], Label)>,
    pub(crate) y_label: String,
}

/// Curves against time, in panels that share the time axis.
#[derive(Clone, Debug)]
pub(crate) struct History<'a> {
    pub(crate) panels: Vec<Panel<'a>>,
}

const PLOT_H: f64 = 150.0;
const PANEL_GAP: f64 = 10.0;

impl History<'_> {
    /// The time axis: from 0 to the last sample, ticks at round values inside.
    fn time_axis(&self) -> Axis {
        let end = self
            .panels
            .iter()
            .flat_map(|p| p.series.iter().flat_map(|(pts, _)| pts.iter().map(|p| p.0)))
            .filter(|t| t.is_finite())
            .fold(0.0f64, f64::max);
        let end = if end > 0.0 { end } else { 1.0 };
        Axis {
            lo: 0.0,
            hi: end,
            ..Axis::loose(0.0, end, 5, false)
        }
    }

    fn value_axis(panel: &Panel) -> Axis {
        let (lo, hi) = panel
            .series
            .iter()
            .flat_map(|(pts, _)| pts.iter().map(|p| p.1))
            .filter(|y| y.is_finite())
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), y| {
                (a.min(y), b.max(y))
            });
        Axis::loose_clear(lo, hi, 4, false, 0.03)
    }

    pub(crate) fn scene(&self) -> Scene {
        let mut scene = Scene::new(super::WIDTH);
        let ax = self.time_axis();
        let axes: Vec<Axis> = self.panels.iter().map(Self::value_axis).collect();
        let y_ticks: Vec<Vec<(f64, String)>> = axes
            .iter()
            .map(|a| a.ticks().into_iter().map(|t| (t, a.label(t))).collect())
            .collect();
        let x_ticks: Vec<(f64, String)> =
            ax.ticks().into_iter().map(|t| (t, ax.label(t))).collect();
        let frame = Frame::new(
            y_ticks.iter().flatten().map(|(_, l)| l),
            x_ticks.last().map(|(_, l)| l.as_str()),
        );
        let (left, right) = (frame.left, frame.right);
        let x_at = |t: f64| left + (right - left) * ax.at(t);
        let mut top = MARGIN;
        let mut spans = Vec::new();
        let mut titles = Vec::new();
        let mut first = 0;
        for ((panel, ay), ticks) in self.panels.iter().zip(&axes).zip(&y_ticks) {
            let labels: Vec<&Label> = panel.series.iter().map(|(_, l)| l).collect();
            let plot_top = frame.legend_from(&mut scene, &labels, top, first);
            let bottom = plot_top + PLOT_H;
            let y_at = |y: f64| bottom - PLOT_H * ay.at(y);
            let inner = ticks.iter().skip(1).take(ticks.len().saturating_sub(2));
            frame.rows(&mut scene, inner.map(|(t, _)| y_at(*t)));
            for (k, (pts, _)) in panel.series.iter().enumerate() {
                let line: Vec<(f64, f64)> = pts
                    .iter()
                    .filter(|p| p.0.is_finite() && p.1.is_finite())
                    .map(|&(t, y)| (x_at(t), y_at(y)))
                    .collect();
                if line.len() > 1 {
                    scene.polyline(line, series_stroke(first + k));
                }
            }
            frame.boxed(&mut scene, plot_top, bottom);
            frame.y_ticks(
                &mut scene,
                ticks.iter().map(|(t, l)| (y_at(*t), l.as_str())),
            );
            spans.push((plot_top, bottom));
            titles.push((Label::markup(&panel.y_label), (plot_top, bottom)));
            first += panel.series.len();
            top = bottom + PANEL_GAP;
        }
        let bottom = spans.last().map_or(top, |s| s.1);
        let inner = spans.len().checked_sub(2).map(|k| spans[k].1);
        let baseline = frame.x_ticks(
            &mut scene,
            bottom,
            inner,
            x_ticks.iter().map(|(t, l)| (x_at(*t), l.as_str())),
        );
        frame.titles(&mut scene, baseline, Label::markup("time $t$ (s)"), titles);
        scene
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::figures::scene::{Item, Span};

    fn texts(scene: &Scene) -> Vec<String> {
        scene
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Text(t) => Some(
                    t.label
                        .0
                        .iter()
                        .map(|s| match s {
                            Span::Text(x) | Span::Number(x) | Span::Symbol(x) | Span::Power(x) => {
                                x.as_str()
                            }
                        })
                        .collect::<String>(),
                ),
                _ => None,
            })
            .collect()
    }

    #[test]
    fn each_unit_has_its_panel_and_time_ends_with_the_data() {
        // y = 0.01 cos(t) m, theta = 0.002 sin(1.2 t) rad, to 21.5 s (a beat's period)
        let y: Vec<(f64, f64)> = (0..=430)
            .map(|k| {
                let t = 0.05 * k as f64;
                (t, 0.01 * t.cos())
            })
            .collect();
        let th: Vec<(f64, f64)> = y
            .iter()
            .map(|&(t, _)| (t, 0.002 * (1.2 * t).sin()))
            .collect();
        let chart = History {
            panels: vec![
                Panel {
                    series: vec![(&y, Label::symbol("y"))],
                    y_label: "displacement (m)".into(),
                },
                Panel {
                    series: vec![(&th, Label::symbol("theta"))],
                    y_label: "rotation (rad)".into(),
                },
            ],
        };
        assert_eq!(chart.time_axis().hi, 21.5);
        let scene = chart.scene();
        let words = texts(&scene);
        assert!(words.contains(&"displacement (m)".to_string()));
        assert!(words.contains(&"rotation (rad)".to_string()));
        assert!(!words.iter().any(|w| w.contains("SI")));
        // the time ticks stop at the last round value inside the data: 20 s, not 25
        assert!(words.contains(&"20".to_string()) && !words.contains(&"25".to_string()));
        // the curves reach the right edge of the frame and no further
        let right = scene
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Polyline { points, .. } => points.last().map(|p| p.0),
                _ => None,
            })
            .fold(0.0f64, f64::max);
        let frame_right = scene
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Rect { rect, .. } if rect.width() < scene.width => Some(rect.max.0),
                _ => None,
            })
            .fold(0.0f64, f64::max);
        assert!((right - frame_right).abs() < 1e-9, "{right} {frame_right}");
        // two boxes, one above the other
        let boxes: Vec<f64> = scene
            .items
            .iter()
            .filter_map(|i| match i {
                Item::Rect { rect, .. } if rect.width() < scene.width => Some(rect.min.1),
                _ => None,
            })
            .collect();
        assert_eq!(boxes.len(), 2);
        assert!(boxes[1] > boxes[0] + PLOT_H);
    }
}
