//! Frequency-response plots: the Bode plot (the magnitude in decibels over the phase,
//! against frequency on a logarithmic or linear axis, one curve per output, the natural
//! frequencies marked) and the Nyquist plot of a receptance (Im against Re).

use super::axis::{spread, Axis};
use super::frame::{series_stroke, Frame};
use super::scene::{
    label_width, Anchor, Colour, Dash, Label, Scene, Size, Stroke, Text, Weight, ASCENT, DESCENT,
};
use super::{MARGIN, WIDTH};
use crate::number::short;

/// One curve: its legend and, per frequency, (|H|, phase in degrees) where defined.
#[derive(Clone, Debug)]
pub(crate) struct BodeSeries {
    pub(crate) label: Label,
    pub(crate) points: Vec<Option<(f64, f64)>>,
}

#[derive(Clone, Debug)]
pub(crate) struct Bode<'a> {
    /// The frequencies, in the unit of `x_label`, ascending.
    pub(crate) x: &'a [f64],
    pub(crate) series: Vec<BodeSeries>,
    /// Natural frequencies to mark (same unit), with their labels.
    pub(crate) marks: Vec<(f64, Label)>,
    pub(crate) log_x: bool,
    pub(crate) x_label: &'a str,
    pub(crate) magnitude_label: &'a str,
}

const MAG_H: f64 = 170.0;
const PHASE_H: f64 = 110.0;
const GAP: f64 = 18.0;
/// The most points a curve is drawn with.
const MAX_POINTS: usize = 600;
/// The magnitude axis spans at most this many decibels below the largest value.
const MAX_DB_SPAN: f64 = 160.0;

/// Ticks of a logarithmic axis from `lo` to `hi` (> 0): decades, or 1-2-5 in each decade
/// when the range holds fewer than two decades.
fn log_ticks(lo: f64, hi: f64) -> Vec<f64> {
    let first = lo.log10().floor() as i32 - 1;
    let last = hi.log10().ceil() as i32 + 1;
    for mantissas in [
        &[1.0][..],
        &[1.0, 2.0, 5.0],
        &[1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0, 8.0, 9.0],
    ] {
        let ticks: Vec<f64> = (first..=last)
            .flat_map(|e| mantissas.iter().map(move |m| m * 10f64.powi(e)))
            .filter(|t| *t >= lo * (1.0 - 1e-9) && *t <= hi * (1.0 + 1e-9))
            .collect();
        if ticks.len() >= 2 {
            // at most about eight labels
            let every = ticks.len().div_ceil(8);
            return ticks.into_iter().step_by(every).collect();
        }
    }
    vec![lo, hi]
}

/// Phases made continuous along a curve (jumps over 180 degrees removed).
pub(crate) fn unwrap_degrees(points: &[Option<(f64, f64)>]) -> Vec<Option<(f64, f64)>> {
    let mut last: Option<f64> = None;
    points
        .iter()
        .map(|p| {
            let (m, ph) = (*p)?;
            let mut ph = ph;
            if let Some(l) = last {
                while ph - l > 180.0 {
                    ph -= 360.0;
                }
                while l - ph > 180.0 {
                    ph += 360.0;
                }
            }
            last = Some(ph);
            Some((m, ph))
        })
        .collect()
}

fn decibels(m: f64) -> f64 {
    20.0 * m.log10()
}

/// Every k-th index so that at most MAX_POINTS remain (the ends kept).
fn thinned(n: usize) -> Vec<usize> {
    let every = n.div_ceil(MAX_POINTS).max(1);
    let mut v: Vec<usize> = (0..n).step_by(every).collect();
    if v.last() != Some(&(n.saturating_sub(1))) && n > 0 {
        v.push(n - 1);
    }
    v
}

impl Bode<'_> {
    /// The frequencies' range, and whether the axis is logarithmic (never for a range
    /// that reaches zero).
    fn x_range(&self) -> (f64, f64, bool) {
        let finite = |x: &f64| x.is_finite();
        let xs: Vec<f64> = self.x.iter().copied().filter(finite).collect();
        let (x0, x1) = xs
            .iter()
            .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
                (a.min(x), b.max(x))
            });
        let (x0, x1) = if x0 < x1 {
            (x0, x1)
        } else {
            (x0 * 0.9, x0 * 1.1 + 1.0)
        };
        (x0, x1, self.log_x && x0 > 0.0)
    }

    /// The frequency ticks inside the range.
    fn x_ticks(x0: f64, x1: f64, log_x: bool) -> Vec<f64> {
        if log_x {
            log_ticks(x0, x1)
        } else {
            Axis::loose(x0, x1, 5, false)
                .ticks()
                .into_iter()
                .filter(|t| *t >= x0 - 1e-9 * x1.abs() && *t <= x1 + 1e-9 * x1.abs())
                .collect()
        }
    }

    pub(crate) fn scene(&self) -> Scene {
        let mut scene = Scene::new(WIDTH);
        let small = Size::Small.units();
        let series: Vec<BodeSeries> = self
            .series
            .iter()
            .map(|s| BodeSeries {
                label: s.label.clone(),
                points: unwrap_degrees(&s.points),
            })
            .collect();
        let (x0, x1, log_x) = self.x_range();
        let (ay, pa) = (magnitude_axis(&series), phase_axis(&series));
        let y_labels: Vec<String> = ay.ticks().iter().map(|t| ay.label(*t)).collect();
        let p_labels: Vec<String> = pa.ticks().iter().map(|t| pa.label(*t)).collect();
        let x_ticks = Self::x_ticks(x0, x1, log_x);
        let x_tick_labels: Vec<String> = x_ticks.iter().map(|t| short(*t, 4)).collect();
        let frame = Frame::new(
            y_labels.iter().chain(&p_labels),
            x_tick_labels.last().map(String::as_str),
        );
        let (left, right) = (frame.left, frame.right);
        let labels: Vec<&Label> = series.iter().map(|s| &s.label).collect();
        let y = frame.legend(&mut scene, &labels, MARGIN);

        let xmap = |v: f64| {
            let t = if log_x {
                (v.ln() - x0.ln()) / (x1.ln() - x0.ln())
            } else {
                (v - x0) / (x1 - x0)
            };
            left + (right - left) * t
        };
        let marks: Vec<&(f64, Label)> = self
            .marks
            .iter()
            .filter(|(f, _)| f.is_finite() && *f >= x0 && *f <= x1)
            .collect();
        let mark_baseline = y + ASCENT * small;
        mark_labels(&mut scene, &marks, &xmap, mark_baseline);
        let mag_top = if marks.is_empty() {
            y
        } else {
            mark_baseline + DESCENT * small + 4.0
        };
        let mag = (mag_top, mag_top + MAG_H);
        let phase = (mag.1 + GAP, mag.1 + GAP + PHASE_H);
        let ymap = |v: f64| mag.1 - MAG_H * ay.at(v.clamp(ay.lo, ay.hi));
        let pmap = |v: f64| phase.1 - PHASE_H * pa.at(v.clamp(pa.lo, pa.hi));

        frame.rows(&mut scene, ay.ticks().into_iter().map(ymap));
        frame.rows(&mut scene, pa.ticks().into_iter().map(pmap));
        frame.columns(&mut scene, x_ticks.iter().map(|t| xmap(*t)), &[mag, phase]);
        for (f, _) in &marks {
            let xx = xmap(*f);
            let st = Stroke::dashed(Colour::Grey, 1.0, Dash::DASHED);
            scene.line((xx, mag.0), (xx, mag.1), st);
            scene.line((xx, phase.0), (xx, phase.1), st);
        }
        self.curves(&mut scene, &series, &xmap, [&ymap, &pmap]);
        frame.boxed(&mut scene, mag.0, mag.1);
        frame.boxed(&mut scene, phase.0, phase.1);
        frame.y_ticks(&mut scene, ticks_at(&ay, &y_labels, &ymap));
        frame.y_ticks(&mut scene, ticks_at(&pa, &p_labels, &pmap));
        let x_ticks = x_ticks.iter().zip(&x_tick_labels);
        let baseline = frame.x_ticks(
            &mut scene,
            phase.1,
            Some(mag.1),
            x_ticks.map(|(t, l)| (xmap(*t), l.as_str())),
        );
        frame.titles(
            &mut scene,
            baseline,
            Label::markup(self.x_label),
            vec![
                (Label::markup(self.magnitude_label), mag),
                (Label::text("phase (deg)"), phase),
            ],
        );
        scene
    }

    /// The curves in both panels (the magnitude in dB, the phase), broken where a value is
    /// missing.
    fn curves(
        &self,
        scene: &mut Scene,
        series: &[BodeSeries],
        xmap: &dyn Fn(f64) -> f64,
        panels: [&dyn Fn(f64) -> f64; 2],
    ) {
        let keep = thinned(self.x.len());
        for (i, s) in series.iter().enumerate() {
            for (panel, f) in panels.into_iter().enumerate() {
                let mut run: Vec<(f64, f64)> = Vec::new();
                let flush = |run: &mut Vec<(f64, f64)>, scene: &mut Scene| {
                    if run.len() > 1 {
                        scene.polyline(std::mem::take(run), series_stroke(i));
                    }
                    run.clear();
                };
                for &k in &keep {
                    let Some(p) = s.points.get(k).copied().flatten() else {
                        flush(&mut run, scene);
                        continue;
                    };
                    let v = if panel == 0 { decibels(p.0) } else { p.1 };
                    if !v.is_finite() || !self.x[k].is_finite() {
                        flush(&mut run, scene);
                        continue;
                    }
                    run.push((xmap(self.x[k]), f(v)));
                }
                flush(&mut run, scene);
            }
        }
    }
}

/// An axis's ticks where `map` puts them, with their labels.
fn ticks_at<'a>(
    axis: &Axis,
    labels: &'a [String],
    map: &dyn Fn(f64) -> f64,
) -> Vec<(f64, &'a str)> {
    axis.ticks()
        .into_iter()
        .zip(labels)
        .map(|(t, l)| (map(t), l.as_str()))
        .collect()
}

/// The magnitude axis in decibels: at most `MAX_DB_SPAN` below the largest value.
fn magnitude_axis(series: &[BodeSeries]) -> Axis {
    let db: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().flatten().map(|p| decibels(p.0)))
        .filter(|x| x.is_finite())
        .collect();
    let top_db = db.iter().copied().fold(f64::NEG_INFINITY, f64::max);
    let low_db = db
        .iter()
        .copied()
        .fold(f64::INFINITY, f64::min)
        .max(top_db - MAX_DB_SPAN);
    let (top_db, low_db) = if top_db.is_finite() {
        (top_db, low_db)
    } else {
        (1.0, 0.0)
    };
    Axis::loose(low_db, top_db, 4, false)
}

/// The phase axis in degrees: ticks every 45, 90 or 180 degrees.
fn phase_axis(series: &[BodeSeries]) -> Axis {
    let ph: Vec<f64> = series
        .iter()
        .flat_map(|s| s.points.iter().flatten().map(|p| p.1))
        .collect();
    let (p0, p1) = ph
        .iter()
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), &x| {
            (a.min(x), b.max(x))
        });
    let (p0, p1) = if p0.is_finite() {
        (p0, p1)
    } else {
        (-180.0, 0.0)
    };
    let pstep = if p1 - p0 > 360.0 {
        180.0
    } else if p1 - p0 > 180.0 {
        90.0
    } else {
        45.0
    };
    Axis {
        lo: (p0 / pstep - 1e-9).floor() * pstep,
        hi: ((p1 / pstep + 1e-9).ceil() * pstep).max((p0 / pstep - 1e-9).floor() * pstep + pstep),
        step: pstep,
        decimals: 0,
    }
}

/// The natural frequencies' labels above the magnitude panel, moved apart where they
/// would touch (none when they do not fit).
fn mark_labels(
    scene: &mut Scene,
    marks: &[&(f64, Label)],
    xmap: &dyn Fn(f64) -> f64,
    baseline: f64,
) {
    let small = Size::Small.units();
    let widths: Vec<f64> = marks
        .iter()
        .map(|(_, l)| label_width(l, small, Weight::Normal))
        .collect();
    let want: Vec<f64> = marks.iter().map(|(f, _)| xmap(*f)).collect();
    if let Some(centres) = spread(&want, &widths, 6.0, MARGIN, WIDTH - MARGIN) {
        for ((_, l), c) in marks.iter().zip(centres) {
            scene.text(
                Text::new((c, baseline), l.clone(), Anchor::Middle)
                    .size(Size::Small)
                    .colour(Colour::Muted),
            );
        }
    }
}

/// The Nyquist plot of a receptance: Im H against Re H, equal scales, the origin marked.
#[derive(Clone, Debug)]
pub(crate) struct Nyquist<'a> {
    pub(crate) points: &'a [(f64, f64)],
    pub(crate) label: Label,
}

const NYQUIST_H: f64 = 260.0;

impl Nyquist<'_> {
    pub(crate) fn scene(&self) -> Scene {
        let mut scene = Scene::new(WIDTH);
        let size = Size::Normal.units();
        let raw: Vec<(f64, f64)> = self
            .points
            .iter()
            .copied()
            .filter(|p| p.0.is_finite() && p.1.is_finite())
            .collect();
        // values scaled by a power of ten, given in the axis titles
        let biggest = raw
            .iter()
            .fold(0.0f64, |a, p| a.max(p.0.abs()).max(p.1.abs()));
        let e = if biggest > 0.0 {
            biggest.log10().floor() as i32
        } else {
            0
        };
        let e = if (-2..=2).contains(&e) { 0 } else { e };
        let k = 10f64.powi(e);
        let pts: Vec<(f64, f64)> = raw.iter().map(|p| (p.0 / k, p.1 / k)).collect();
        let titled = |t: &str| {
            if e == 0 {
                Label::text(t)
            } else {
                Label::text(format!("{t} (×"))
                    .then_number(format!("1e{e}"))
                    .then_text(")")
            }
        };
        let range = |f: &dyn Fn(&(f64, f64)) -> f64| {
            pts.iter()
                .map(f)
                .chain(std::iter::once(0.0))
                .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), x| {
                    (a.min(x), b.max(x))
                })
        };
        let (r0, r1) = range(&|p| p.0);
        let (i0, i1) = range(&|p| p.1);
        let ax = Axis::loose(r0, r1, 4, false);
        let ay = Axis::loose(i0, i1, 4, false);
        let y_labels: Vec<String> = ay.ticks().iter().map(|t| ay.label(*t)).collect();
        let x_labels: Vec<String> = ax.ticks().iter().map(|t| ax.label(*t)).collect();
        let mut frame = Frame::new(&y_labels, x_labels.last().map(String::as_str));
        let room_w = frame.right - frame.left;
        // equal scales: the smaller of the two fits
        let scale = (room_w / (ax.hi - ax.lo)).min(NYQUIST_H / (ay.hi - ay.lo));
        let (w, h) = ((ax.hi - ax.lo) * scale, (ay.hi - ay.lo) * scale);
        let top = MARGIN + ASCENT * size + DESCENT * size + 6.0;
        let left = frame.left;
        frame.right = left + w;
        let (right, bottom) = (frame.right, top + h);
        let map = |(x, y): (f64, f64)| (left + (x - ax.lo) * scale, bottom - (y - ay.lo) * scale);
        scene.text(Text::new(
            (left, MARGIN + ASCENT * size),
            self.label.clone(),
            Anchor::Start,
        ));
        frame.columns(
            &mut scene,
            ax.ticks().into_iter().map(|t| map((t, ay.lo)).0),
            &[(top, bottom)],
        );
        frame.rows(
            &mut scene,
            ay.ticks().into_iter().map(|t| map((ax.lo, t)).1),
        );
        let grey = Stroke::solid(Colour::Grey, 1.0);
        let (ox, oy) = map((0.0, 0.0));
        scene.line((ox, top), (ox, bottom), grey);
        scene.line((left, oy), (right, oy), grey);
        let keep = thinned(pts.len());
        let line: Vec<(f64, f64)> = keep.iter().map(|&k| map(pts[k])).collect();
        if line.len() > 1 {
            scene.polyline(line, series_stroke(0));
        }
        frame.boxed(&mut scene, top, bottom);
        let y_ticks = ay.ticks().into_iter().zip(&y_labels);
        frame.y_ticks(
            &mut scene,
            y_ticks.map(|(t, l)| (map((ax.lo, t)).1, l.as_str())),
        );
        let x_ticks = ax.ticks().into_iter().zip(&x_labels);
        let baseline = frame.x_ticks(
            &mut scene,
            bottom,
            None,
            x_ticks.map(|(t, l)| (map((t, ay.lo)).0, l.as_str())),
        );
        frame.titles(
            &mut scene,
            baseline,
            titled("Re H"),
            vec![(titled("Im H"), (top, bottom))],
        );
        scene
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn log_ticks_are_decades_or_one_two_five() {
        assert_eq!(log_ticks(0.1, 20.0), vec![0.1, 1.0, 10.0]);
        assert_eq!(log_ticks(0.5, 3.0), vec![0.5, 1.0, 2.0]);
    }

    #[test]
    fn phases_unwrap() {
        let p = unwrap_degrees(&[
            Some((1.0, -170.0)),
            Some((1.0, 175.0)),
            None,
            Some((1.0, 160.0)),
        ]);
        assert_eq!(p[1], Some((1.0, -185.0)));
        assert_eq!(p[3], Some((1.0, -200.0)));
    }
}
