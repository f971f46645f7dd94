//! The operating speed against the natural frequencies: the ratio to each, the nearest
//! mode and the verdict.

use super::{Mode, Values};
use mdof_algebra::RatFunc;
use mdof_input::schema::Problem;

/// Designs within this fraction of a natural frequency are called close to resonance.
pub const RESONANCE_BAND: f64 = 0.2;

/// The verdict on an operating speed: its ratio to each natural frequency and how near the
/// nearest one it is.
#[derive(Clone, Debug)]
pub struct Verdict {
    /// operating speed / natural frequency, per mode (None for rigid-body modes).
    pub ratios: Vec<Option<f64>>,
    /// The mode whose frequency is nearest the operating speed (None when no mode has a
    /// positive frequency).
    pub nearest: Option<usize>,
    /// |speed - omega| / omega for that mode.
    pub margin: Option<f64>,
    /// The unstable modes (omega^2 < 0, 1-based): they diverge at any speed.
    pub unstable: Vec<usize>,
    /// Outside the resonance band of every mode, and no mode unstable.
    pub safe: bool,
}

/// An operating speed against the natural frequencies.
#[derive(Clone, Debug)]
pub struct SpeedCheck {
    /// As typed.
    pub text: String,
    /// In rad/s, exactly.
    pub exact: RatFunc,
    /// In rad/s, in floating point.
    pub rad_per_s: f64,
    /// None when the natural frequencies have no numbers.
    pub verdict: Option<Verdict>,
}

pub(super) fn check(problem: &Problem, modes: &[Mode], values: &Values) -> Option<SpeedCheck> {
    let s = problem.options.operating_speed.as_ref()?;
    let w = s.rad_per_s.eval_f64(&|v| values.get(v))?;
    // the stable modes are compared; an unstable one has no frequency
    let numbers = modes.iter().all(|m| m.eigenvalue.numeric.is_some());
    let omegas: Vec<Option<f64>> = modes.iter().map(Mode::omega).collect();
    let verdict = numbers.then_some(()).and_then(|()| {
        let ratios: Vec<Option<f64>> = omegas
            .iter()
            .map(|o| o.filter(|&o| o > 0.0).map(|o| w / o))
            .collect();
        let nearest = omegas
            .iter()
            .enumerate()
            .filter_map(|(i, o)| o.filter(|&o| o > 0.0).map(|o| (i, (w - o).abs() / o)))
            .min_by(|a, b| a.1.total_cmp(&b.1));
        let unstable: Vec<usize> = modes
            .iter()
            .enumerate()
            .filter(|(_, m)| m.unstable())
            .map(|(i, _)| i + 1)
            .collect();
        // a system with no frequency to compare and nothing unstable has no verdict
        if nearest.is_none() && unstable.is_empty() {
            return None;
        }
        Some(Verdict {
            ratios,
            nearest: nearest.map(|n| n.0),
            margin: nearest.map(|n| n.1),
            safe: unstable.is_empty() && nearest.is_some_and(|n| n.1 >= RESONANCE_BAND),
            unstable,
        })
    });
    Some(SpeedCheck {
        text: s.text.clone(),
        exact: s.rad_per_s.clone(),
        rad_per_s: w,
        verdict,
    })
}
