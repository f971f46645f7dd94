//! Resonance peaks of a receptance found on a sweep and refined on the continuous function
//! (golden-section search), their half-power points (|H| = |H|max / sqrt 2, by bisection)
//! and the damping ratio the bandwidth implies, zeta ~ (omega_b - omega_a) / (2 omega_peak);
//! and the minima of a driving-point receptance (its anti-resonances when damped).

use faer::c64;

#[derive(Clone, Debug, PartialEq)]
pub struct Peak {
    pub omega: f64,
    pub magnitude: f64,
    /// The half-power points below and above the peak; None where the curve does not fall
    /// to the half-power level before the next minimum (or the end of the sweep).
    pub lower: Option<f64>,
    pub upper: Option<f64>,
}

impl Peak {
    pub fn bandwidth(&self) -> Option<f64> {
        Some(self.upper? - self.lower?)
    }
    /// The damping ratio the half-power bandwidth implies.
    pub fn damping_ratio(&self) -> Option<f64> {
        self.bandwidth().map(|b| b / (2.0 * self.omega))
    }
}

fn size(eval: &dyn Fn(f64) -> Option<c64>, w: f64) -> f64 {
    eval(w).map_or(f64::INFINITY, |h| h.norm())
}

/// The extremum of |H| in [a, b] (a maximum when `max`), by golden-section search.
fn golden(eval: &dyn Fn(f64) -> Option<c64>, mut a: f64, mut b: f64, max: bool) -> (f64, f64) {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let f = |w: f64| {
        let s = size(eval, w);
        if max {
            -s
        } else {
            s
        }
    };
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (f(c), f(d));
    for _ in 0..200 {
        if (b - a).abs() <= 1e-14 * b.abs().max(f64::MIN_POSITIVE) {
            break;
        }
        if fc < fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = f(c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = f(d);
        }
    }
    let w = (a + b) / 2.0;
    (w, size(eval, w))
}

/// Where |H| crosses `level` between `lo` (below it) and `hi` (above it), by bisection.
fn crossing(eval: &dyn Fn(f64) -> Option<c64>, mut lo: f64, mut hi: f64, level: f64) -> f64 {
    for _ in 0..200 {
        let mid = (lo + hi) / 2.0;
        if mid == lo || mid == hi {
            break;
        }
        if size(eval, mid) < level {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    (lo + hi) / 2.0
}

/// The peaks of |H| inside the sweep, refined, with their half-power points.
pub(crate) fn peaks(
    omegas: &[f64],
    values: &[Option<c64>],
    eval: &dyn Fn(f64) -> Option<c64>,
) -> Vec<Peak> {
    let mag: Vec<f64> = values
        .iter()
        .map(|v| v.map_or(f64::NAN, |h| h.norm()))
        .collect();
    let n = mag.len();
    let mut out = Vec::new();
    for i in 1..n.saturating_sub(1) {
        let (l, c, r) = (mag[i - 1], mag[i], mag[i + 1]);
        if !(c.is_finite() && l.is_finite() && r.is_finite() && c > l && c >= r) {
            continue;
        }
        let (w, peak) = golden(eval, omegas[i - 1], omegas[i + 1], true);
        if !peak.is_finite() {
            continue;
        }
        let level = peak / 2f64.sqrt();
        // down the left flank until below the level, unless it rises again first
        let mut lower = None;
        let mut j = i;
        while j > 0 {
            j -= 1;
            if mag[j] < level {
                let hi = if j + 1 >= i { w } else { omegas[j + 1] };
                lower = Some(crossing(eval, omegas[j], hi.max(omegas[j]), level));
                break;
            }
            if j + 1 < i && mag[j] > mag[j + 1] {
                break;
            }
        }
        let mut upper = None;
        let mut j = i;
        while j + 1 < n {
            j += 1;
            if mag[j] < level {
                let lo = if j <= i + 1 { w } else { omegas[j - 1] };
                upper = Some(crossing(eval, omegas[j], lo.min(omegas[j]), level));
                break;
            }
            if j > i + 1 && mag[j] > mag[j - 1] {
                break;
            }
        }
        out.push(Peak {
            omega: w,
            magnitude: peak,
            lower,
            upper,
        });
    }
    out
}

/// The minima of |H| inside the sweep, refined: (omega, |H|).
pub(crate) fn minima(
    omegas: &[f64],
    values: &[Option<c64>],
    eval: &dyn Fn(f64) -> Option<c64>,
) -> Vec<(f64, f64)> {
    let mag: Vec<f64> = values
        .iter()
        .map(|v| v.map_or(f64::NAN, |h| h.norm()))
        .collect();
    let n = mag.len();
    (1..n.saturating_sub(1))
        .filter(|&i| {
            let (l, c, r) = (mag[i - 1], mag[i], mag[i + 1]);
            l.is_finite() && c.is_finite() && r.is_finite() && c < l && c <= r
        })
        .map(|i| golden(eval, omegas[i - 1], omegas[i + 1], false))
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_oscillator_peak_and_bandwidth() {
        // m = 1, k = 100, zeta = 0.01: peak at omega_n sqrt(1 - 2 zeta^2), bandwidth ~ 2 zeta omega_n
        let (m, k, z) = (1.0f64, 100.0f64, 0.01f64);
        let c = 2.0 * z * (k * m).sqrt();
        let h = |w: f64| Some(c64::new(1.0, 0.0) / c64::new(k - m * w * w, c * w));
        let omegas: Vec<f64> = (0..400).map(|i| 5.0 + 10.0 * i as f64 / 399.0).collect();
        let values: Vec<Option<c64>> = omegas.iter().map(|&w| h(w)).collect();
        let p = peaks(&omegas, &values, &h);
        assert_eq!(p.len(), 1);
        let expected = 10.0 * (1.0 - 2.0 * z * z).sqrt();
        assert!((p[0].omega - expected).abs() < 1e-6, "{}", p[0].omega);
        let hmax = 1.0 / (2.0 * z * (1.0 - z * z).sqrt() * k);
        assert!((p[0].magnitude - hmax).abs() < 1e-9 * hmax);
        let est = p[0].damping_ratio().unwrap();
        assert!((est - z).abs() < 1e-3 * z * 10.0, "{est}");
        assert!(minima(&omegas, &values, &h).is_empty());
    }
}
