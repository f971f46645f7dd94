//! The forced response of a model given by sparse matrices: the modal route over exactly
//! the computed modes (with the residual flexibility of the modes left out as an option),
//! the direct route by a sparse complex LU of Z(omega) = K - omega^2 M + j omega C per
//! frequency (one symbolic analysis for all, the frequencies shared among threads), and the
//! two routes compared at check frequencies, so the truncation error is seen.

use super::{peaks, DampingModel, Frf, PeakAt, Request, Response};
use crate::modal::eigen::ModalError;
use crate::modal::sparse::{Factor, Lower};
use faer::c64;
use faer::linalg::solvers::Solve;
use faer::sparse::linalg::solvers::{Lu, SymbolicLu};
use faer::sparse::{SparseColMatRef, SymbolicSparseColMatRef};
use faer::{Mat, MatRef};
use mdof_input::response::{InputKind, Method};

/// The model and its computed modes.
pub struct Setup<'a> {
    /// M.
    pub mass: Lower<'a>,
    /// K.
    pub stiffness: Lower<'a>,
    /// C, if there is damping.
    pub damping: Option<Lower<'a>>,
    /// lambda_r, ascending.
    pub eigenvalues: &'a [f64],
    /// n x N, the modes as scaled.
    pub modes: MatRef<'a, f64>,
    /// m_r of each mode, as scaled.
    pub modal_mass: &'a [f64],
    /// sigma and the factor of K - sigma M (for the residual flexibility).
    pub shift: f64,
    /// The LDL^T factor of K - sigma M.
    pub factor: &'a Factor,
    /// How many threads the direct route may use.
    pub threads: usize,
}

/// H at a check frequency by each route.
#[derive(Clone, Debug)]
pub struct Check {
    /// rad/s.
    pub omega: f64,
    /// Per receptance (in the order of `Response::frf`): modal (with the residual
    /// flexibility when asked), direct.
    pub values: Vec<(Option<c64>, Option<c64>)>,
    /// With the residual flexibility: the modal sum without it, per receptance.
    pub uncorrected: Option<Vec<Option<c64>>>,
    /// max |H_modal - H_direct| / |H_direct| here.
    pub difference: Option<f64>,
}

/// What the response of a model given by files adds to `Response`.
#[derive(Clone, Debug)]
pub struct Extras {
    /// The modes the modal route sums.
    pub modes: usize,
    /// The static correction for the modes left out, per receptance; None unless asked.
    pub residual: Option<Vec<f64>>,
    /// The same receptances without the correction, at every frequency (for the effect
    /// of the correction); None unless asked.
    pub uncorrected: Option<Vec<Vec<Option<c64>>>>,
    /// The routes compared at the check frequencies.
    pub checks: Vec<Check>,
    /// max |c_rs| / sqrt(c_rr c_ss) over r != s of Phi^T C Phi: how far the damping
    /// matrix couples the modes (the modal route keeps the diagonal); None without C.
    pub coupling: Option<f64>,
    /// Why the direct route is not computed (modal damping without a damping matrix).
    pub no_direct: bool,
}

/// The symmetric pattern of several lower triangles as full columns, with each matrix's
/// values on it.
struct Pattern {
    col_ptr: Vec<usize>,
    row_idx: Vec<usize>,
    values: Vec<Vec<f64>>,
}

fn full_pattern(parts: &[Lower<'_>]) -> Pattern {
    let n = parts[0].n;
    let mut entries: Vec<(usize, usize, usize, f64)> = Vec::new();
    for (p, a) in parts.iter().enumerate() {
        for j in 0..n {
            for k in a.col_ptr[j]..a.col_ptr[j + 1] {
                let i = a.row_idx[k];
                entries.push((j, i, p, a.values[k]));
                if i != j {
                    entries.push((i, j, p, a.values[k]));
                }
            }
        }
    }
    entries.sort_unstable_by_key(|e| (e.0, e.1));
    let mut col_ptr = vec![0usize; n + 1];
    let mut row_idx = Vec::new();
    let mut values = vec![Vec::new(); parts.len()];
    let mut last = None;
    for (j, i, p, v) in entries {
        if last != Some((j, i)) {
            last = Some((j, i));
            row_idx.push(i);
            col_ptr[j + 1] += 1;
            for x in values.iter_mut() {
                x.push(0.0);
            }
        }
        let at = row_idx.len() - 1;
        values[p][at] += v;
    }
    for j in 0..n {
        col_ptr[j + 1] += col_ptr[j];
    }
    Pattern {
        col_ptr,
        row_idx,
        values,
    }
}

/// The direct route: for each frequency, X = Z(omega)^-1 [e_inputs], read at the outputs.
/// None where Z is singular (an undamped resonance).
fn direct(
    setup: &Setup<'_>,
    inputs: &[usize],
    outputs: &[usize],
    omegas: &[f64],
) -> Result<Vec<Option<Vec<Vec<c64>>>>, ModalError> {
    let n = setup.mass.n;
    let mut parts = vec![setup.stiffness, setup.mass];
    parts.extend(setup.damping);
    let pattern = full_pattern(&parts);
    let symbolic_pattern =
        SymbolicSparseColMatRef::new_checked(n, n, &pattern.col_ptr, None, &pattern.row_idx);
    let symbolic = SymbolicLu::try_new(symbolic_pattern).map_err(|_| ModalError::OutOfMemory)?;
    let at = |w: f64| -> Option<Vec<Vec<c64>>> {
        let (k, m) = (&pattern.values[0], &pattern.values[1]);
        let c = pattern.values.get(2);
        let z: Vec<c64> = (0..k.len())
            .map(|e| c64::new(k[e] - w * w * m[e], c.map_or(0.0, |c| w * c[e])))
            .collect();
        let matrix = SparseColMatRef::new(symbolic_pattern, &z);
        let lu = Lu::try_new_with_symbolic(symbolic.clone(), matrix).ok()?;
        let mut x = Mat::<c64>::zeros(n, inputs.len());
        for (l, &i) in inputs.iter().enumerate() {
            x[(i, l)] = c64::new(1.0, 0.0);
        }
        lu.solve_in_place(x.as_mut());
        let out: Vec<Vec<c64>> = (0..inputs.len())
            .map(|l| outputs.iter().map(|&o| x[(o, l)]).collect())
            .collect();
        out.iter()
            .flatten()
            .all(|h| h.re.is_finite() && h.im.is_finite())
            .then_some(out)
    };
    let threads = setup.threads.clamp(1, omegas.len().max(1));
    let mut results: Vec<Option<Vec<Vec<c64>>>> = vec![None; omegas.len()];
    std::thread::scope(|scope| {
        let at = &at;
        let chunks: Vec<_> = results
            .chunks_mut(omegas.len().div_ceil(threads).max(1))
            .zip(omegas.chunks(omegas.len().div_ceil(threads).max(1)))
            .map(|(out, ws)| {
                scope.spawn(move || {
                    for (o, &w) in out.iter_mut().zip(ws) {
                        *o = at(w);
                    }
                })
            })
            .collect();
        for c in chunks {
            let _ = c.join();
        }
    });
    Ok(results)
}

/// The modal damping c_r of each mode and the coupling the modal route leaves out.
fn modal_damping(setup: &Setup<'_>, request: &Request) -> (Vec<f64>, Option<f64>) {
    let count = setup.eigenvalues.len();
    if let Some(d) = &request.modal_damping {
        let c = (0..count)
            .map(|r| {
                let zeta = d.ratios.get(r).and_then(|q| q.to_f64()).unwrap_or(0.0);
                2.0 * zeta * setup.eigenvalues[r].max(0.0).sqrt() * setup.modal_mass[r]
            })
            .collect();
        return (c, None);
    }
    let Some(damping) = setup.damping else {
        return (vec![0.0; count], None);
    };
    let n = setup.mass.n;
    let mut cphi = Mat::<f64>::zeros(n, count);
    damping.mul(setup.modes, cphi.as_mut());
    let mut g = Mat::<f64>::zeros(count, count);
    faer::linalg::matmul::matmul(
        g.as_mut(),
        faer::Accum::Replace,
        setup.modes.transpose(),
        cphi.as_ref(),
        1.0,
        faer::Par::Seq,
    );
    let c: Vec<f64> = (0..count).map(|r| g[(r, r)]).collect();
    let mut coupling = 0.0f64;
    for r in 0..count {
        for s in 0..count {
            let scale = (c[r].abs() * c[s].abs()).sqrt();
            if r != s && scale > 0.0 {
                coupling = coupling.max(g[(r, s)].abs() / scale);
            }
        }
    }
    (c, Some(coupling))
}

/// The modal sum at one frequency for one receptance (output o, input i), None at an
/// undamped resonance.
fn modal_at(setup: &Setup<'_>, c: &[f64], o: usize, i: usize, w: f64) -> Option<c64> {
    let mut h = c64::new(0.0, 0.0);
    for (r, (&m, &l)) in setup.modal_mass.iter().zip(setup.eigenvalues).enumerate() {
        let d = c64::new(m * (l - w * w), w * c[r]);
        if d.norm() == 0.0 {
            return None;
        }
        h += c64::new(setup.modes[(o, r)] * setup.modes[(i, r)], 0.0) / d;
    }
    Some(h)
}

/// The residual flexibility at each (output, input): (K - sigma M)^-1 less the computed
/// modes' part of it, the static contribution of the modes left out.
fn residual_flexibility(setup: &Setup<'_>, inputs: &[usize], outputs: &[usize]) -> Vec<Vec<f64>> {
    let n = setup.mass.n;
    let mut x = Mat::<f64>::zeros(n, inputs.len());
    for (l, &i) in inputs.iter().enumerate() {
        x[(i, l)] = 1.0;
    }
    setup.factor.solve(x.as_mut());
    inputs
        .iter()
        .enumerate()
        .map(|(l, &i)| {
            outputs
                .iter()
                .map(|&o| {
                    let kept: f64 = (0..setup.eigenvalues.len())
                        .map(|r| {
                            setup.modes[(o, r)] * setup.modes[(i, r)]
                                / (setup.modal_mass[r] * (setup.eigenvalues[r] - setup.shift))
                        })
                        .sum();
                    x[(o, l)] - kept
                })
                .collect()
        })
        .collect()
}

/// How many check frequencies the direct route is computed at by default.
pub const CHECKS: usize = 3;

/// The response of a large model by the routes asked: the modal sum over the computed
/// modes (with the residual flexibility when `residual`), the direct sparse solve, and
/// the direct route at `checks` frequencies when only the modal route is swept.
pub fn solve(
    setup: &Setup<'_>,
    request: Request,
    residual: bool,
    checks: usize,
) -> Result<(Response, Extras), ModalError> {
    let natural: Vec<f64> = setup
        .eigenvalues
        .iter()
        .map(|l| l.max(0.0).sqrt())
        .collect();
    let grid = super::frequencies(
        &request.frequencies,
        &natural,
        &std::collections::HashMap::new(),
    );
    let inputs = forced_coordinates(&request);
    let outputs = request.outputs.clone();
    let (c, coupling) = modal_damping(setup, &request);
    let damping = damping_model(&request, coupling);
    let no_direct = request.modal_damping.is_some() && setup.damping.is_none();
    let sum = ModalSum {
        setup,
        damping: &c,
        inputs: &inputs,
        outputs: &outputs,
        correction: residual.then(|| residual_flexibility(setup, &inputs, &outputs)),
    };
    let modal_wanted = request.method.modal();
    let direct_wanted = request.method.direct() && !no_direct;
    let direct_values = if direct_wanted {
        Some(direct(setup, &inputs, &outputs, &grid.omegas)?)
    } else {
        None
    };
    let frf = receptances(&sum, &grid.omegas, modal_wanted, direct_values.as_ref());
    let uncorrected = residual.then(|| sum.uncorrected_sweep(&grid.omegas));
    let agreement = (modal_wanted && direct_wanted)
        .then(|| agreement(&frf))
        .flatten();
    let check_points = if request.method == Method::Modal && !no_direct {
        check_points(&sum, &grid.omegas, checks, residual)?
    } else {
        Vec::new()
    };
    let ratios = damping_ratios(setup, &c);
    let peaks = resonance_peaks(&frf, &grid, damping, &natural, &ratios, &sum);
    let singular = frf
        .iter()
        .any(|f| f.values().is_some_and(|v| v.iter().any(Option::is_none)));
    let extras = Extras {
        modes: setup.eigenvalues.len(),
        residual: sum.correction.as_ref().map(|r| {
            // per receptance, outputs first
            (0..outputs.len())
                .flat_map(|oi| r.iter().map(move |row| row[oi]).collect::<Vec<_>>())
                .collect()
        }),
        uncorrected,
        checks: check_points,
        coupling,
        no_direct,
    };
    let real_modes = real_modes(setup, c);
    let response = Response {
        request,
        damping,
        omegas: grid.omegas,
        omegas_exact: grid.exact,
        spacing: grid.spacing,
        excitations: Vec::new(),
        direct: None,
        modal: None,
        modal_shapes: None,
        direct_gap: Some(super::ExactGap::TooLarge),
        modal_gap: Some(super::ExactGap::TooLarge),
        modal_verified: None,
        frf,
        real_modes: Some(real_modes),
        ratios,
        complex_modes: None,
        damping_matrix: None,
        peaks,
        antiresonances: Vec::new(),
        amplitudes: Vec::new(),
        time: Vec::new(),
        participation: Vec::new(),
        agreement,
        exact_check: None,
        singular,
        natural,
    };
    Ok((response, extras))
}

/// The coordinate of each force input (base motions have none in a model given by files).
fn forced_coordinates(request: &Request) -> Vec<usize> {
    request
        .inputs
        .iter()
        .filter_map(|i| match i.kind {
            InputKind::Force(c) => Some(c),
            InputKind::Base { .. } => None,
        })
        .collect()
}

/// The damping model: modal ratios when given, else how far C couples the modes.
fn damping_model(request: &Request, coupling: Option<f64>) -> DampingModel {
    if request.modal_damping.is_some() {
        DampingModel::Modal
    } else {
        match coupling {
            None => DampingModel::None,
            Some(x) if x <= 1e-6 => DampingModel::Proportional,
            Some(_) => DampingModel::General,
        }
    }
}

/// The modal route: the sum over the computed modes with their damping c_r, plus the
/// residual flexibility of the modes left out when that is asked.
struct ModalSum<'a> {
    setup: &'a Setup<'a>,
    /// c_r of each mode.
    damping: &'a [f64],
    /// The coordinate of each input.
    inputs: &'a [usize],
    /// The coordinate of each output.
    outputs: &'a [usize],
    /// The residual flexibility `[input][output]`, when asked.
    correction: Option<Vec<Vec<f64>>>,
}

impl ModalSum<'_> {
    /// H of output `oi` to input `l` (indices into the outputs and inputs) at `w`.
    fn at(&self, l: usize, oi: usize, w: f64) -> Option<c64> {
        let h = self.uncorrected(self.outputs[oi], self.inputs[l], w)?;
        Some(match &self.correction {
            Some(r) => h + c64::new(r[l][oi], 0.0),
            None => h,
        })
    }

    /// The modal sum alone for coordinates `o` and `i` at `w`.
    fn uncorrected(&self, o: usize, i: usize, w: f64) -> Option<c64> {
        modal_at(self.setup, self.damping, o, i, w)
    }

    /// Every receptance (outputs first) without the correction, at every frequency.
    fn uncorrected_sweep(&self, omegas: &[f64]) -> Vec<Vec<Option<c64>>> {
        self.outputs
            .iter()
            .flat_map(|&o| self.inputs.iter().map(move |&i| (o, i)))
            .map(|(o, i)| omegas.iter().map(|&w| self.uncorrected(o, i, w)).collect())
            .collect()
    }
}

/// Every receptance, outputs first: the modal sum where wanted, the direct values where
/// computed.
fn receptances(
    sum: &ModalSum,
    omegas: &[f64],
    modal_wanted: bool,
    direct_values: Option<&Vec<Option<Vec<Vec<c64>>>>>,
) -> Vec<Frf> {
    let mut frf = Vec::new();
    for (oi, &o) in sum.outputs.iter().enumerate() {
        for l in 0..sum.inputs.len() {
            let modal = modal_wanted.then(|| omegas.iter().map(|&w| sum.at(l, oi, w)).collect());
            let direct = direct_values.map(|d| {
                d.iter()
                    .map(|x| x.as_ref().map(|x| x[l][oi]))
                    .collect::<Vec<Option<c64>>>()
            });
            frf.push(Frf {
                output: o,
                input: l,
                h: crate::Forms {
                    numeric: super::ByRoute::of(direct, modal),
                    ..crate::Forms::default()
                },
            });
        }
    }
    frf
}

/// max |H_modal - H_direct| / |H_direct| over every receptance and frequency.
fn agreement(frf: &[Frf]) -> Option<f64> {
    relative_difference(frf.iter().flat_map(|f| {
        f.modal()
            .into_iter()
            .flatten()
            .zip(f.direct().into_iter().flatten())
            .filter_map(|(a, b)| Some(((*a)?, (*b)?)))
    }))
}

/// The routes at `checks` frequencies spread over the sweep: the modal route alone is
/// checked against the direct.
fn check_points(
    sum: &ModalSum,
    omegas: &[f64],
    checks: usize,
    residual: bool,
) -> Result<Vec<Check>, ModalError> {
    if checks == 0 || omegas.is_empty() {
        return Ok(Vec::new());
    }
    let picks: Vec<f64> = (1..=checks)
        .map(|k| omegas[(k * omegas.len() / (checks + 1)).min(omegas.len() - 1)])
        .collect();
    let direct_at = direct(sum.setup, sum.inputs, sum.outputs, &picks)?;
    let points = picks
        .iter()
        .zip(&direct_at)
        .map(|(&w, direct)| {
            let values: Vec<(Option<c64>, Option<c64>)> = (0..sum.outputs.len())
                .flat_map(|oi| (0..sum.inputs.len()).map(move |l| (oi, l)))
                .map(|(oi, l)| (sum.at(l, oi, w), direct.as_ref().map(|x| x[l][oi])))
                .collect();
            let difference =
                relative_difference(values.iter().filter_map(|(a, b)| Some(((*a)?, (*b)?))));
            let uncorrected = residual.then(|| {
                sum.outputs
                    .iter()
                    .flat_map(|&o| sum.inputs.iter().map(move |&i| (o, i)))
                    .map(|(o, i)| sum.uncorrected(o, i, w))
                    .collect()
            });
            Check {
                omega: w,
                values,
                uncorrected,
                difference,
            }
        })
        .collect();
    Ok(points)
}

/// zeta_r = c_r / (2 sqrt(k_r m_r)) of each mode, None for a rigid-body mode.
fn damping_ratios(setup: &Setup<'_>, c: &[f64]) -> Vec<Option<f64>> {
    (0..setup.eigenvalues.len())
        .map(|r| {
            let k = setup.modal_mass[r] * setup.eigenvalues[r];
            (k > 0.0).then(|| c[r] / (2.0 * (k * setup.modal_mass[r]).sqrt()))
        })
        .collect()
}

/// The peaks of the modal (else direct) receptances over a sweep of a damped system.
fn resonance_peaks(
    frf: &[Frf],
    grid: &super::frame::Grid,
    damping: DampingModel,
    natural: &[f64],
    ratios: &[Option<f64>],
    sum: &ModalSum,
) -> Vec<PeakAt> {
    let mut found = Vec::new();
    if grid.spacing.is_none() || damping == DampingModel::None {
        return found;
    }
    for f in frf {
        let Some(v) = f.values() else { continue };
        let oi = sum.outputs.iter().position(|&o| o == f.output).unwrap_or(0);
        let l = f.input;
        let eval = |w: f64| sum.at(l, oi, w);
        for p in peaks::peaks(&grid.omegas, v, &eval) {
            let (mode, mode_ratio) = super::nearest_mode(p.omega, damping, natural, ratios, None);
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

/// The computed modes as the modal route uses them (no shapes kept).
fn real_modes(setup: &Setup<'_>, damping: Vec<f64>) -> super::sweep::RealModes {
    super::sweep::RealModes {
        shapes: Vec::new(),
        mass: setup.modal_mass.to_vec(),
        stiffness: (0..setup.eigenvalues.len())
            .map(|r| setup.modal_mass[r] * setup.eigenvalues[r])
            .collect(),
        damping,
    }
}

/// max |a - b| / |b| over pairs (modal, direct), the denominator at least a millionth of
/// the largest |b| (so an anti-resonance does not dominate).
fn relative_difference(pairs: impl Iterator<Item = (c64, c64)>) -> Option<f64> {
    let pairs: Vec<(c64, c64)> = pairs.collect();
    let largest = pairs.iter().map(|p| p.1.norm()).fold(0.0f64, f64::max);
    if pairs.is_empty() || largest == 0.0 {
        return None;
    }
    Some(
        pairs
            .iter()
            .map(|(a, b)| (a - b).norm() / b.norm().max(1e-6 * largest))
            .fold(0.0, f64::max),
    )
}
