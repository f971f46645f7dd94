//! The numeric stage of a forced response: M, C, K and the excitations in numbers, the real
//! modes as the modal route uses them (with their damping ratios), the complex modes for
//! non-proportional damping, and the sweeps of the direct and the modal routes.

use super::sweep::{self, ComplexModes, Excitation, RealModes, Sweep};
use super::{DampingModel, Request};
use crate::mechanics::lagrange::Linear;
use crate::modal::eigen::{self, Dense, ModalError, ModalSolution};
use mdof_algebra::matrix::Matrix;
use mdof_algebra::{RatFunc, Var};
use mdof_input::response::ModalDamping;

/// A matrix in numbers, None when an entry has no numeric value.
pub(super) fn numeric(m: &Matrix, value: &dyn Fn(Var) -> Option<f64>) -> Option<Dense> {
    (0..m.rows())
        .map(|i| (0..m.cols()).map(|j| m.get(i, j).eval_f64(value)).collect())
        .collect()
}

/// The linear system and its excitations in numbers, each None without every value.
pub(super) struct NumericSystem {
    /// M.
    pub(super) mass: Option<Dense>,
    /// C as given.
    pub(super) damping: Option<Dense>,
    /// K.
    pub(super) stiffness: Option<Dense>,
    /// Each input's b0, b1 and b2.
    pub(super) excitations: Option<Vec<Excitation>>,
}

impl NumericSystem {
    /// M, C, K and the excitation parts at the values.
    pub(super) fn of(
        lin: &Linear,
        parts: &[[Vec<RatFunc>; 3]],
        value: &dyn Fn(Var) -> Option<f64>,
    ) -> NumericSystem {
        let excitations = parts
            .iter()
            .map(|p| {
                let ev = |v: &Vec<RatFunc>| {
                    v.iter()
                        .map(|x| x.eval_f64(value))
                        .collect::<Option<Vec<f64>>>()
                };
                Some(Excitation {
                    b0: ev(&p[0])?,
                    b1: ev(&p[1])?,
                    b2: ev(&p[2])?,
                })
            })
            .collect();
        NumericSystem {
            mass: numeric(&lin.mass, value),
            damping: numeric(&lin.damping, value),
            stiffness: numeric(&lin.stiffness, value),
            excitations,
        }
    }
}

/// The numeric routes: the modes they use and the receptances they give at every frequency.
#[derive(Default)]
pub(super) struct Routes {
    /// The real (undamped) modes the modal route sums over.
    pub(super) real_modes: Option<RealModes>,
    /// zeta_r of each real mode (None for a rigid-body mode).
    pub(super) ratios: Vec<Option<f64>>,
    /// The complex modes of the state-space form (non-proportional damping).
    pub(super) complex_modes: Option<ComplexModes>,
    /// The damping matrix the direct route uses, unless zero.
    pub(super) damping_matrix: Option<Dense>,
    /// The direct route's sweep.
    pub(super) direct: Option<Sweep>,
    /// The modal route's sweep.
    pub(super) modal: Option<Sweep>,
}

impl Routes {
    /// Some frequency makes Z singular on a route: no value there.
    pub(super) fn singular(&self) -> bool {
        [&self.direct, &self.modal]
            .iter()
            .any(|s| s.as_ref().is_some_and(|s| s.iter().any(Option::is_none)))
    }

    /// max |H_direct - H_modal| / |H|, where both routes are swept.
    pub(super) fn agreement(&self) -> Option<f64> {
        match (&self.direct, &self.modal) {
            (Some(a), Some(b)) => sweep::agreement(a, b),
            _ => None,
        }
    }
}

/// The routes asked for at the frequencies `omegas`, when M, C, K, the excitations and the
/// numeric modes are all there (else none); an error when a numeric solution fails.
pub(super) fn numeric_routes(
    solution: Option<&ModalSolution>,
    request: &Request,
    damping: DampingModel,
    natural: &[f64],
    omegas: &[f64],
    system: &NumericSystem,
) -> Result<Routes, ModalError> {
    let (Some(m), Some(c), Some(k), Some(b), Some(sol)) = (
        &system.mass,
        &system.damping,
        &system.stiffness,
        &system.excitations,
        solution,
    ) else {
        return Ok(Routes::default());
    };
    let rm = real_modes(sol, c, request.modal_damping.as_ref());
    let ratios = damping_ratios(&rm, natural);
    let c_used = match damping {
        DampingModel::Modal => modal_damping_matrix(m, &rm),
        _ => c.clone(),
    };
    let mut routes = Routes {
        ratios,
        ..Routes::default()
    };
    if !omegas.is_empty() {
        if request.method.direct() {
            routes.direct = Some(sweep::direct(m, &c_used, k, b, &request.outputs, omegas)?);
        }
        if request.method.modal() {
            routes.modal = match damping {
                DampingModel::General => {
                    routes.complex_modes = sweep::complex_modes(m, &c_used, k, &rm.shapes)?;
                    routes
                        .complex_modes
                        .as_ref()
                        .map(|cm| sweep::state_space(cm, b, &request.outputs, omegas))
                }
                _ => Some(sweep::modal(&rm, b, &request.outputs, omegas)),
            };
            // never null when asked for: a defective state-space form falls back to
            // nothing only with a note (see the report)
        }
    }
    if damping == DampingModel::General && routes.complex_modes.is_none() {
        routes.complex_modes = sweep::complex_modes(m, &c_used, k, &rm.shapes)?;
    }
    routes.damping_matrix = (!is_zero_matrix(&c_used)).then_some(c_used);
    routes.real_modes = Some(rm);
    Ok(routes)
}

/// The numeric modes with their modal damping c_r: 2 zeta_r sqrt(k_r m_r) from the ratios
/// given, else phi_r^T C phi_r.
fn real_modes(sol: &ModalSolution, c: &Dense, ratios: Option<&ModalDamping>) -> RealModes {
    let mass = sol.modal_mass.clone();
    let stiffness = sol.modal_stiffness.clone();
    let damping: Vec<f64> = match ratios {
        Some(d) => d
            .ratios
            .iter()
            .zip(mass.iter().zip(&stiffness))
            .map(|(z, (mr, kr))| 2.0 * z.to_f64().unwrap_or(0.0) * (kr.max(0.0) * mr).sqrt())
            .collect(),
        None => sol
            .modes
            .iter()
            .map(|u| eigen::dot(u, &eigen::mat_vec(c, u)))
            .collect(),
    };
    RealModes {
        shapes: sol.modes.clone(),
        mass,
        stiffness,
        damping,
    }
}

/// zeta_r = c_r / (2 m_r omega_r) of each mode, None for a rigid-body mode.
fn damping_ratios(modes: &RealModes, natural: &[f64]) -> Vec<Option<f64>> {
    (0..modes.shapes.len())
        .map(|r| {
            let w = natural.get(r).copied().unwrap_or(0.0);
            (w > 0.0).then(|| modes.damping[r] / (2.0 * modes.mass[r] * w))
        })
        .collect()
}

fn is_zero_matrix(d: &Dense) -> bool {
    d.iter().flatten().all(|x| *x == 0.0)
}

/// The damping matrix that gives the modes the ratios zeta_r: C = M Phi diag(c_r/m_r^2) Phi^T M.
fn modal_damping_matrix(m: &Dense, modes: &RealModes) -> Dense {
    let n = m.len();
    let mphi: Vec<Vec<f64>> = modes.shapes.iter().map(|u| eigen::mat_vec(m, u)).collect();
    (0..n)
        .map(|a| {
            (0..n)
                .map(|b| {
                    (0..modes.shapes.len())
                        .map(|r| {
                            mphi[r][a] * mphi[r][b] * modes.damping[r]
                                / (modes.mass[r] * modes.mass[r])
                        })
                        .sum()
                })
                .collect()
        })
        .collect()
}
