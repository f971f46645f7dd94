//! The resonances of a forced response found in its numbers: the peaks of every swept
//! receptance of a damped system (each with the mode nearest it), and the anti-resonances
//! of the driving-point receptances (exactly from the held system when undamped, else the
//! minima of a sweep). Peaks and minima are refined with an evaluator at any frequency.

use super::closed::EXACT_RESPONSE_DOF;
use super::frame::Grid;
use super::routes::{numeric, NumericSystem, Routes};
use super::sweep::{self, ComplexModes};
use super::{peaks, AntiResonance, DampingModel, Frf, PeakAt, Setup};
use crate::mechanics::lagrange::Linear;
use crate::modal::eigen;
use faer::c64;
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::response::{Input, InputKind};

/// A receptance at any frequency, to refine a peak or a minimum found on a sweep.
type AtFrequency<'a> = Box<dyn Fn(f64) -> Option<c64> + 'a>;

/// Receptances at any frequency: the cheap modal sum where it applies, else a direct solve.
pub(super) struct Evaluator<'a> {
    /// The damping model of the routes.
    pub(super) damping: DampingModel,
    /// The coordinate of each output.
    pub(super) outputs: &'a [usize],
    /// M, K and the excitations in numbers.
    pub(super) system: &'a NumericSystem,
    /// The modes and the damping matrix of the routes.
    pub(super) routes: &'a Routes,
}

impl<'a> Evaluator<'a> {
    /// H of output `oi` (an index into the outputs) to input `input`.
    fn at(&self, input: usize, oi: usize) -> AtFrequency<'a> {
        let Some(b) = self
            .system
            .excitations
            .as_ref()
            .map(|b| vec![b[input].clone()])
        else {
            return Box::new(|_| None);
        };
        let o = vec![self.outputs[oi]];
        let general = self.damping == DampingModel::General;
        match (&self.routes.real_modes, &self.routes.complex_modes) {
            (_, Some(cm)) if general => Box::new(move |w| {
                sweep::state_space(cm, &b, &o, &[w])[0]
                    .as_ref()
                    .map(|x| x[0][0])
            }),
            (Some(rm), _) if !general => {
                Box::new(move |w| sweep::modal(rm, &b, &o, &[w])[0].as_ref().map(|x| x[0][0]))
            }
            _ => {
                let (m, c, k) = (
                    self.system.mass.as_ref(),
                    self.routes.damping_matrix.as_ref(),
                    self.system.stiffness.as_ref(),
                );
                Box::new(move |w| {
                    let (m, k) = (m?, k?);
                    let c = c
                        .cloned()
                        .unwrap_or_else(|| vec![vec![0.0; m.len()]; m.len()]);
                    sweep::solve_at(m, &c, k, &b, w).map(|x| x[0][o[0]])
                })
            }
        }
    }

    /// The index of coordinate `c` among the outputs.
    fn output_index(&self, c: usize) -> Option<usize> {
        self.outputs.iter().position(|&o| o == c)
    }
}

/// The peaks of every receptance, on a sweep of a damped system.
pub(super) fn resonance_peaks(
    frf: &[Frf],
    grid: &Grid,
    natural: &[f64],
    eval: &Evaluator,
) -> Vec<PeakAt> {
    let mut found = Vec::new();
    if !grid.swept() || eval.damping == DampingModel::None {
        return found;
    }
    for f in frf {
        let Some(v) = f.values() else { continue };
        let oi = eval.output_index(f.output).unwrap_or(0);
        let at = eval.at(f.input, oi);
        for p in peaks::peaks(&grid.omegas, v, &*at) {
            let (mode, mode_ratio) = nearest_mode(
                p.omega,
                eval.damping,
                natural,
                &eval.routes.ratios,
                eval.routes.complex_modes.as_ref(),
            );
            found.push(PeakAt {
                output: f.output,
                input: f.input,
                peak: p,
                mode,
                mode_ratio,
            });
        }
    }
    found
}

/// The anti-resonances of each driving-point receptance (a force observed where applied).
pub(super) fn antiresonances(
    setup: &Setup,
    inputs: &[Input],
    frf: &[Frf],
    grid: &Grid,
    eval: &Evaluator,
) -> Vec<AntiResonance> {
    let mut found = Vec::new();
    for (i, input) in inputs.iter().enumerate() {
        let InputKind::Force(c) = input.kind else {
            continue;
        };
        let Some(oi) = eval.output_index(c) else {
            continue;
        };
        if setup.linear.mass.rows() < 2 {
            continue;
        }
        if eval.damping == DampingModel::None {
            found.extend(undamped_antiresonances(
                setup.linear,
                c,
                setup,
                &grid.omegas,
            ));
        } else if grid.swept() {
            if let Some(v) = frf
                .iter()
                .find(|f| f.output == c && f.input == i)
                .and_then(Frf::values)
            {
                let at = eval.at(i, oi);
                for (w, mag) in peaks::minima(&grid.omegas, v, &*at) {
                    found.push(AntiResonance {
                        coordinate: c,
                        exact: None,
                        omega: Some(w),
                        magnitude: Some(mag),
                        in_range: true,
                    });
                }
            }
        }
    }
    found
}

/// The (1-based) mode nearest the frequency `w` and its damping ratio: among the damped
/// modes for general damping, else among the undamped natural frequencies.
pub(crate) fn nearest_mode(
    w: f64,
    damping: DampingModel,
    natural: &[f64],
    ratios: &[Option<f64>],
    complex: Option<&ComplexModes>,
) -> (Option<usize>, Option<f64>) {
    if damping == DampingModel::General {
        // the damped modes: |s| and -Re(s)/|s| of the poles with Im(s) > 0
        let best = complex.and_then(|cm| {
            cm.poles
                .iter()
                .filter(|s| s.im > 0.0)
                .map(|s| (s.norm(), -s.re / s.norm()))
                .min_by(|a, b| (a.0 - w).abs().total_cmp(&(b.0 - w).abs()))
        });
        let index = best.and_then(|(wn, _)| {
            natural
                .iter()
                .enumerate()
                .filter(|(_, x)| **x > 0.0)
                .min_by(|a, b| (a.1 - wn).abs().total_cmp(&(b.1 - wn).abs()))
                .map(|(r, _)| r + 1)
        });
        return (index, best.map(|b| b.1));
    }
    let r = natural
        .iter()
        .enumerate()
        .filter(|(_, x)| **x > 0.0)
        .min_by(|a, b| (a.1 - w).abs().total_cmp(&(b.1 - w).abs()))
        .map(|(r, _)| r);
    (
        r.map(|r| r + 1),
        r.and_then(|r| ratios.get(r).copied().flatten()),
    )
}

/// The anti-resonances of an undamped driving-point receptance H_cc: the natural
/// frequencies of the system held at coordinate c (the roots of the cofactor of Z).
fn undamped_antiresonances(
    lin: &Linear,
    c: usize,
    setup: &Setup,
    omegas: &[f64],
) -> Vec<AntiResonance> {
    let n = lin.mass.rows();
    let keep: Vec<usize> = (0..n).filter(|&a| a != c).collect();
    let sub = |m: &Matrix| {
        Matrix::from_fn(keep.len(), keep.len(), |i, j| {
            m.get(keep[i], keep[j]).clone()
        })
    };
    let (ms, ks) = (sub(&lin.mass), sub(&lin.stiffness));
    let lo = omegas.iter().copied().fold(f64::INFINITY, f64::min);
    let hi = omegas.iter().copied().fold(0.0, f64::max);
    let numbers = |m: &Matrix| numeric(m, setup.value);
    let numeric_roots: Option<Vec<f64>> = match (numbers(&ms), numbers(&ks)) {
        (Some(m), Some(k)) => eigen::solve(&m, &k, eigen::Scaling::LargestComponent)
            .ok()
            .map(|s| s.eigenvalues),
        _ => None,
    };
    let exact_roots = exact_held_roots(&ms, &ks, setup);
    let count = numeric_roots.as_ref().map_or(exact_roots.len(), Vec::len);
    (0..count)
        .filter_map(|r| {
            let lam = numeric_roots.as_ref().map(|v| v[r]);
            if lam.is_some_and(|l| l <= 0.0) {
                return None;
            }
            let exact = exact_roots.get(r).cloned();
            if exact.as_ref().is_some_and(RatFunc::is_zero) {
                return None;
            }
            let omega = lam.map(f64::sqrt);
            Some(AntiResonance {
                coordinate: c,
                exact,
                omega,
                magnitude: omega.map(|_| 0.0),
                in_range: omega.is_some_and(|w| !omegas.is_empty() && w >= lo && w <= hi),
            })
        })
        .collect()
}

/// The roots lambda of det(K' - lambda M') of the held system, ascending, when it factors
/// into closed forms (one per coordinate); else none.
fn exact_held_roots(ms: &Matrix, ks: &Matrix, setup: &Setup) -> Vec<RatFunc> {
    let lambda = Var::symbol("lambda");
    if ms.rows() > EXACT_RESPONSE_DOF {
        return Vec::new();
    }
    let pencil = ks.sub(&ms.scale(&RatFunc::var(lambda)));
    let f = mdof_algebra::factor::factor(&pencil.det(), lambda);
    let mut roots: Vec<RatFunc> = f.exact_roots().into_iter().map(|(r, _)| r).collect();
    if roots.len() != ms.rows() {
        return Vec::new();
    }
    roots.sort_by(|a, b| {
        let at = |x: &RatFunc| {
            x.eval_f64(&|v| (setup.value)(v).or(Some(1.0)))
                .unwrap_or(0.0)
        };
        at(a).total_cmp(&at(b))
    });
    roots
}
