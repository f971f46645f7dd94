//! The stage of a model given by Matrix Market files, numeric only: the modes nearest the
//! shift by the sparse solver (`modal::sparse`), then the forced response by the modal and
//! direct routes (`response::sparse`). It never reaches the exact layer: there are no exact
//! matrices and no frequency equation.

use crate::damping::{Stability, StabilityBasis};
use crate::modes::Mode;
use crate::progress::Progress;
use crate::{fail, scaling, Error, Kind};
use mdof_algebra::budget::{self, Budget};
use mdof_input::matrix_market::{MatrixFile, DEFAULT_MODES};
use mdof_input::schema::{Problem, System};
use mdof_model::modal::sparse::{self, Effort, Lower};
use mdof_model::Forms;

/// Above this many numbers (degrees of freedom times modes) the JSON gives the modes only
/// at the output coordinates.
pub const MAX_MODE_NUMBERS: usize = 200_000;

/// The analysis of a model given by Matrix Market files: numbers only, the lowest modes by
/// shift-invert Lanczos, and the forced response over them.
#[derive(Clone, Debug)]
pub struct Sparse {
    /// The problem as read.
    pub problem: Problem,
    /// The modes found, lowest first: eigenvalues only (no exact forms; the shapes are
    /// `shapes` and `all_modes`).
    pub modes: Vec<Mode>,
    /// Whether the equilibrium is stable (every eigenvalue found non-negative).
    pub stability: Stability,
    /// The forced response over the modes found, where the problem asks for one.
    pub response: Option<mdof_model::response::Response>,
    /// The number of degrees of freedom.
    pub n: usize,
    /// Stored entries (the lower triangle) of M, K and C.
    pub entries: [Option<usize>; 3],
    /// The modes asked for, and whether `[solve] modes` gave the number.
    pub requested: usize,
    /// Whether `[solve] modes` gave the number of modes.
    pub requested_given: bool,
    /// sigma in (rad/s)^2, and whether `[solve] shift` gave it.
    pub shift: f64,
    /// Whether `[solve] shift` gave the shift.
    pub shift_given: bool,
    /// How many eigenvalues lie below zero, found or not (K is not positive semi-definite:
    /// that many unstable modes); without a shift asked, the modes found start with them.
    pub below_zero: usize,
    /// The shift below every eigenvalue the modes below zero were found from, when there
    /// are some and no shift was asked.
    pub under_shift: Option<f64>,
    /// The eigenvalues omega^2 found, in (rad/s)^2, lowest first.
    pub eigenvalues: Vec<f64>,
    /// The modal masses u_r^T M u_r.
    pub modal_mass: Vec<f64>,
    /// The modal stiffnesses u_r^T K u_r.
    pub modal_stiffness: Vec<f64>,
    /// The relative eigen-residual of each mode, |K u - lambda M u| / (|K u| + |lambda M u|).
    pub residuals: Vec<f64>,
    /// The largest |u_r^T M u_s| off the diagonal, relative to the modal masses.
    pub orthogonality: f64,
    /// What the sparse eigensolver did (factorisations, solves, restarts, time).
    pub effort: Effort,
    /// Every mode at every coordinate (`shapes[r][i]`), when the model is small enough.
    pub shapes: Option<Vec<Vec<f64>>>,
    /// Every mode at every coordinate, whatever the size: n x N, column r the r-th mode
    /// (for `mdof solve --modes-out`).
    pub all_modes: faer::Mat<f64>,
    /// The modes at the response's output coordinates: (coordinate, one value per mode).
    pub at_outputs: Vec<(usize, Vec<f64>)>,
    /// The forced response over the computed modes, where the problem asks for one.
    pub extras: Option<mdof_model::response::sparse::Extras>,
    /// Whether the modal route adds the residual flexibility of the modes left out.
    pub residual_flexibility: bool,
}

fn lower(f: &MatrixFile) -> Lower<'_> {
    let m = &f.matrix;
    Lower {
        n: m.n,
        col_ptr: &m.col_ptr,
        row_idx: &m.row_idx,
        values: &m.values,
    }
}

/// The modes nearest the shift (or the lowest), within the memory an analysis may hold:
/// past it, out of memory (an error, not an abort); a failure located at its key.
fn modes(
    problem: &Problem,
    files: &mdof_input::matrix_market::MatrixFiles,
    requested: usize,
    shift: Option<f64>,
    progress: &mut Progress,
) -> Result<(sparse::SparseModes, sparse::Factor), Error> {
    use mdof_model::modal::eigen::ModalError;
    let options = &problem.options;
    let budget = Budget::work(u64::MAX).memory(crate::budgets::memory_bytes());
    budget::run(budget, || {
        sparse::solve(
            lower(&files.mass),
            lower(&files.stiffness),
            sparse::Request {
                count: requested,
                shift,
                scaling: scaling(options.normalise),
            },
            &mut |done, total| progress.update("mdof: modes converged", done, total),
        )
    })
    .unwrap_or(Err(ModalError::OutOfMemory))
    .map_err(|error| {
        let at = match (&error, &options.shift) {
            (ModalError::SingularShift, Some(s)) => s.loc.clone(),
            (ModalError::MassNotPositiveDefinite, _) => files.mass.loc.clone(),
            _ => options
                .modes
                .as_ref()
                .map_or_else(|| files.stiffness.loc.clone(), |m| m.1.clone()),
        };
        fail(problem, Kind::Sparse { error, at })
    })
}

/// The numeric-only analysis of a model given by Matrix Market files: its lowest modes by shift-invert Lanczos, then the forced response it asks for.
pub(crate) fn analyse(problem: Problem) -> Result<Sparse, Error> {
    let System::MatrixFiles(files) = &problem.system else {
        unreachable!("the sparse stage is only called for a model given by files")
    };
    let n = files.n();
    let (mass, stiffness) = (lower(&files.mass), lower(&files.stiffness));
    let damping = files.damping.as_ref().map(lower);
    let options = &problem.options;
    let requested = options.modes.as_ref().map_or(DEFAULT_MODES, |m| m.0).min(n);
    let shift = options.shift.as_ref().map(|s| {
        let w = s.rad_per_s.eval_f64(&|_| None).unwrap_or(0.0);
        w * w
    });
    let mut progress = Progress::default();
    let found = mdof_algebra::stopwatch::time("modes", || {
        modes(&problem, files, requested, shift, &mut progress)
    })?;
    let (found, factor) = found;
    let outputs: Vec<usize> = problem
        .response
        .as_ref()
        .map(|r| r.outputs.clone())
        .unwrap_or_default();
    let count = found.eigenvalues.len();
    let at_outputs = outputs
        .iter()
        .map(|&o| (o, (0..count).map(|r| found.modes[(o, r)]).collect()))
        .collect();
    let (response, extras) = match &problem.response {
        Some(spec) => {
            progress.update("mdof: forced response", 0, 1);
            let setup = mdof_model::response::sparse::Setup {
                mass,
                stiffness,
                damping,
                eigenvalues: &found.eigenvalues,
                modes: found.modes.as_ref(),
                modal_mass: &found.modal_mass,
                shift: found.shift,
                factor: &factor,
                threads: mdof_model::threads::available(),
            };
            let (r, x) = mdof_algebra::stopwatch::time("forced response", || {
                mdof_model::response::sparse::solve(
                    &setup,
                    mdof_model::response::Request::from_spec(spec),
                    spec.residual_flexibility,
                    spec.direct_checks
                        .unwrap_or(mdof_model::response::sparse::CHECKS),
                )
            })
            .map_err(|error| {
                fail(
                    &problem,
                    Kind::Sparse {
                        error,
                        at: spec.loc.clone(),
                    },
                )
            })?;
            (Some(r), Some(x))
        }
        None => (None, None),
    };
    drop(progress);
    let modes_whole = (n * count <= MAX_MODE_NUMBERS).then(|| {
        (0..count)
            .map(|r| (0..n).map(|i| found.modes[(i, r)]).collect())
            .collect()
    });
    let modes: Vec<Mode> = found
        .eigenvalues
        .iter()
        .map(|&l| Mode {
            eigenvalue: Forms {
                numeric: Some(l),
                ..Forms::default()
            },
            shape: Forms::default(),
            unit_shape: None,
            rigid: l == 0.0,
            multiplicity: 1,
        })
        .collect();
    let unstable: Vec<usize> = modes
        .iter()
        .enumerate()
        .filter(|(_, m)| m.unstable())
        .map(|(r, _)| r + 1)
        .collect();
    Ok(Sparse {
        modes,
        stability: Stability {
            // an eigenvalue below zero among those not found makes it unstable too
            stable: Some(unstable.is_empty() && found.below_zero == 0),
            unstable_modes: unstable,
            growing_damped_modes: Vec::new(),
            basis: StabilityBasis::Numbers,
            definite: false,
        },
        response,
        n,
        entries: [
            Some(files.mass.matrix.nnz()),
            Some(files.stiffness.matrix.nnz()),
            files.damping.as_ref().map(|d| d.matrix.nnz()),
        ],
        requested,
        requested_given: options.modes.is_some(),
        shift: found.shift,
        shift_given: shift.is_some(),
        below_zero: found.below_zero,
        under_shift: found.under_shift,
        eigenvalues: found.eigenvalues,
        modal_mass: found.modal_mass,
        modal_stiffness: found.modal_stiffness,
        residuals: found.residuals,
        orthogonality: found.orthogonality,
        effort: found.effort,
        shapes: modes_whole,
        all_modes: found.modes,
        at_outputs,
        extras,
        residual_flexibility: problem
            .response
            .as_ref()
            .is_some_and(|r| r.residual_flexibility),
        problem,
    })
}
