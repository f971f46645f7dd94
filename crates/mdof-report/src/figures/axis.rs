//! Axes at round values ("nice numbers", after Heckbert, Graphics Gems 1990) and labels
//! kept apart along a line.

/// An axis from `lo` to `hi` with a tick every `step`, a round value
/// (1, 2, 2.5 or 5 × 10^k); every tick label has the same decimals.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Axis {
    pub(crate) lo: f64,
    pub(crate) hi: f64,
    pub(crate) step: f64,
    pub(crate) decimals: usize,
}

/// The smallest round step at least `raw`; a whole number when `integer`.
pub(crate) fn nice_step(raw: f64, integer: bool) -> f64 {
    if !(raw.is_finite() && raw > 0.0) {
        return 1.0;
    }
    if integer && raw <= 1.0 {
        return 1.0;
    }
    let p = 10f64.powi(raw.log10().floor() as i32);
    for m in [1.0, 2.0, 2.5, 5.0, 10.0] {
        let s = m * p;
        if s >= raw * (1.0 - 1e-9) && !(integer && (s - s.round()).abs() > 1e-9) {
            return s;
        }
    }
    10.0 * p
}

/// The decimals that print every multiple of `step` exactly.
pub(crate) fn decimals_of(step: f64) -> usize {
    (0..=12)
        .find(|&d| {
            let v = step * 10f64.powi(d as i32);
            (v - v.round()).abs() < 1e-6 * v.max(1.0)
        })
        .unwrap_or(12)
}

impl Axis {
    /// Loose labelling: the ticks at or around `min` and `max` end the axis, about
    /// `intervals` intervals apart; whole-number steps for `integer` data.
    pub(crate) fn loose(min: f64, max: f64, intervals: usize, integer: bool) -> Axis {
        let (mut min, mut max) = (min.min(max), min.max(max));
        if !(min.is_finite() && max.is_finite()) {
            (min, max) = (0.0, 1.0);
        }
        if max - min <= 1e-12 * max.abs().max(min.abs()).max(1e-300) {
            let half = if max == 0.0 { 0.5 } else { 0.05 * max.abs() };
            (min, max) = (min - half, max + half);
        }
        let step = nice_step((max - min) / intervals.max(1) as f64, integer);
        let lo = (min / step + 1e-9).floor() * step;
        let hi = (max / step - 1e-9).ceil() * step;
        Axis {
            lo,
            hi: if hi > lo { hi } else { lo + step },
            step,
            decimals: decimals_of(step),
        }
    }

    /// Ticks at round values inside `min .. max` widened by `pad` of the span on each
    /// side, which ends the axis: no point sits on the frame.
    pub(crate) fn inside(min: f64, max: f64, intervals: usize, integer: bool, pad: f64) -> Axis {
        let loose = Axis::loose(min, max, intervals, integer);
        let (min, max) = (min.min(max), min.max(max));
        let span = if max > min {
            max - min
        } else {
            loose.hi - loose.lo
        };
        Axis {
            lo: min - pad * span,
            hi: max + pad * span,
            ..loose
        }
    }

    /// Loose labelling, the ends pushed out by `pad` of the span where a value sits on
    /// them (the ticks stay at round values): no point sits on the frame.
    pub(crate) fn loose_clear(
        min: f64,
        max: f64,
        intervals: usize,
        integer: bool,
        pad: f64,
    ) -> Axis {
        let mut a = Axis::loose(min, max, intervals, integer);
        let room = pad * (a.hi - a.lo);
        if min.min(max) - a.lo < room {
            a.lo -= room;
        }
        if a.hi - min.max(max) < room {
            a.hi += room;
        }
        a
    }

    /// From 0 to the tick at or above `max`.
    pub(crate) fn from_zero(max: f64, intervals: usize) -> Axis {
        let max = if max.is_finite() && max > 0.0 {
            max
        } else {
            1.0
        };
        Axis::loose(0.0, max, intervals, false)
    }

    /// The multiples of the step from `lo` to `hi`.
    pub(crate) fn ticks(&self) -> Vec<f64> {
        let first = (self.lo / self.step - 1e-9).ceil() as i64;
        let last = (self.hi / self.step + 1e-9).floor() as i64;
        let k = 10f64.powi(self.decimals as i32);
        (first..=last)
            .map(|i| (i as f64 * self.step * k).round() / k)
            .collect()
    }

    /// A tick value with the axis's decimals.
    pub(crate) fn label(&self, v: f64) -> String {
        let s = format!("{:.*}", self.decimals, v);
        match s.strip_prefix('-') {
            Some(rest) if rest.chars().all(|c| c == '0' || c == '.') => rest.to_string(),
            _ => s,
        }
    }

    /// `v` as a fraction of the axis.
    pub(crate) fn at(&self, v: f64) -> f64 {
        (v - self.lo) / (self.hi - self.lo)
    }
}

/// Centres for labels of the given widths, wanted at `want` (ascending), at least `gap`
/// apart edge to edge and inside `[lo, hi]`, each moved as little as the others allow:
/// labels that would touch form a cluster centred on their wishes. None when the labels
/// are wider than the room.
pub(crate) fn spread(want: &[f64], widths: &[f64], gap: f64, lo: f64, hi: f64) -> Option<Vec<f64>> {
    let n = want.len().min(widths.len());
    let total: f64 = widths[..n].iter().sum::<f64>() + gap * n.saturating_sub(1) as f64;
    if total > hi - lo {
        return None;
    }
    // clusters of consecutive labels: (first, last, left edge)
    let mut clusters: Vec<(usize, usize, f64)> = Vec::new();
    let extent = |a: usize, b: usize| widths[a..=b].iter().sum::<f64>() + gap * (b - a) as f64;
    let place = |a: usize, b: usize| {
        // the left edge that puts the members nearest their wishes (least squares)
        let mut offset = 0.0;
        let mut sum = 0.0;
        for i in a..=b {
            sum += want[i] - (offset + widths[i] / 2.0);
            offset += widths[i] + gap;
        }
        let left = sum / (b - a + 1) as f64;
        left.clamp(lo, hi - extent(a, b))
    };
    for i in 0..n {
        clusters.push((i, i, place(i, i)));
        while clusters.len() > 1 {
            let (a2, b2, l2) = clusters[clusters.len() - 1];
            let (a1, b1, l1) = clusters[clusters.len() - 2];
            if l1 + extent(a1, b1) + gap <= l2 + 1e-9 {
                break;
            }
            clusters.truncate(clusters.len() - 2);
            debug_assert_eq!(b1 + 1, a2);
            clusters.push((a1, b2, place(a1, b2)));
        }
    }
    let mut out = Vec::with_capacity(n);
    for (a, b, left) in clusters {
        let mut x = left;
        for w in &widths[a..=b] {
            out.push(x + w / 2.0);
            x += w + gap;
        }
    }
    Some(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn steps_are_round() {
        assert_eq!(nice_step(2.3, false), 2.5);
        assert_eq!(nice_step(2.3, true), 5.0);
        assert_eq!(nice_step(0.031, false), 0.05);
        assert_eq!(nice_step(7.0, false), 10.0);
        assert_eq!(nice_step(0.4, true), 1.0);
        assert_eq!(nice_step(17.0, true), 20.0);
        assert_eq!(nice_step(21.0, true), 25.0);
    }

    #[test]
    fn the_iteration_axis_ticks_at_round_values() {
        // the estimates 92.25 .. 102.3 rad/s once gave ticks 91.46, 97.21, 103
        let a = Axis::loose(92.25, 102.3, 4, false);
        assert_eq!(a.ticks(), vec![90.0, 95.0, 100.0, 105.0]);
        assert_eq!(a.label(95.0), "95");
        let b = Axis::loose(3.41, 3.52, 4, false);
        assert_eq!(b.step, 0.05);
        assert_eq!(b.ticks(), vec![3.4, 3.45, 3.5, 3.55]);
        assert_eq!(b.label(3.4), "3.40");
        let x = Axis::loose(1.0, 5.0, 5, true);
        assert_eq!(x.ticks(), vec![1.0, 2.0, 3.0, 4.0, 5.0]);
        let z = Axis::loose(-0.3, 0.2, 4, false);
        assert_eq!(z.label(z.ticks()[2]), "0.0");
        assert!(z.ticks().contains(&0.0));
        let i = Axis::inside(1.0, 5.0, 5, true, 0.04);
        assert_eq!(i.ticks(), vec![1.0, 2.0, 3.0, 4.0, 5.0]);
        assert!(i.lo < 1.0 && i.hi > 5.0);
        let c = Axis::loose_clear(-0.002, 0.0013, 4, false, 0.03);
        assert_eq!(c.ticks(), vec![-0.002, -0.001, 0.0, 0.001, 0.002]);
        assert!(c.lo < -0.002 && c.hi == 0.002);
        let f = Axis::from_zero(140.0, 5);
        assert_eq!((f.step, f.hi), (50.0, 150.0));
    }

    #[test]
    fn labels_spread_apart_and_stay_inside() {
        let c = spread(&[100.0, 102.0, 300.0], &[40.0, 40.0, 40.0], 8.0, 0.0, 560.0).unwrap();
        assert!((c[1] - c[0] - 48.0).abs() < 1e-9);
        assert!(((c[0] + c[1]) / 2.0 - 101.0).abs() < 1e-9);
        assert_eq!(c[2], 300.0);
        let edge = spread(&[0.0], &[40.0], 8.0, 8.0, 552.0).unwrap();
        assert_eq!(edge, vec![28.0]);
        assert!(spread(&[1.0, 2.0], &[300.0, 300.0], 8.0, 0.0, 560.0).is_none());
    }
}
