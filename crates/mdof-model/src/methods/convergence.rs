//! Why lumping works: uniform beams lumped at N stations by load sharing, their first
//! natural frequencies against the exact Euler-Bernoulli values
//! (omega_n = C_n sqrt(EI/(m L^3)), m the beam's mass).

use crate::mechanics::beam;
use crate::modal::eigen::Scaling;
use crate::modal::eigen::{self, Dense};
use mdof_algebra::RatFunc;
use mdof_input::schema::Support;

/// beta_n L of a uniform cantilever's first three modes.
pub(crate) const CANTILEVER_BETA_L: [f64; 3] = [
    1.875_104_068_711_961,
    4.694_091_132_974_175,
    7.854_757_438_237_613,
];

/// C_n = omega_n sqrt(m L^3/EI) of the exact Euler-Bernoulli beam.
pub(crate) fn exact_coefficients(support: Support) -> [f64; 3] {
    match support {
        Support::Cantilever => CANTILEVER_BETA_L.map(|b| b * b),
        Support::SimplySupported => {
            [1.0, 2.0, 3.0].map(|n: f64| (n * std::f64::consts::PI).powi(2))
        }
        // (beta_n L) of a clamped-clamped beam
        Support::ClampedClamped => [
            4.730_040_744_862_704_f64,
            7.853_204_624_095_838,
            10.995_607_838_001_67,
        ]
        .map(|b| b * b),
    }
}

/// One lumped model of the study.
#[derive(Clone, Debug)]
pub struct Row {
    /// Its number of active stations N.
    pub stations: usize,
    /// C_n of the lumped model, as many as it has modes (at most 3).
    pub coefficients: Vec<f64>,
    /// (lumped - exact)/exact.
    pub errors: Vec<f64>,
}

/// The convergence of lumped models of a uniform beam to its exact frequencies.
#[derive(Clone, Debug)]
pub struct Study {
    /// How the beam is supported.
    pub support: Support,
    /// The exact C_1, C_2, C_3.
    pub exact: [f64; 3],
    /// One row per number of stations, in the order asked.
    pub rows: Vec<Row>,
}

/// The lumped model with L = EI = m = 1: exact flexibility, then the numeric eigen-solution.
pub(crate) fn lumped_coefficients(support: Support, stations: usize) -> Vec<f64> {
    let one = RatFunc::one();
    let (st, _, _) = beam::load_sharing(support, &one, &one, stations);
    let pos: Vec<f64> = st
        .iter()
        .map(|s| s.at.eval_f64(&|_| None).expect("numeric"))
        .collect();
    let (a, _) = beam::influence(support, &one, &one, &st, &pos);
    let k = a
        .inverse()
        .expect("a supported beam's flexibility is invertible");
    let num = |m: &mdof_algebra::matrix::Matrix| -> Dense {
        (0..m.rows())
            .map(|i| {
                (0..m.cols())
                    .map(|j| m.get(i, j).eval_f64(&|_| None).expect("numeric"))
                    .collect()
            })
            .collect()
    };
    let mass: Dense = (0..stations)
        .map(|i| {
            (0..stations)
                .map(|j| {
                    if i == j {
                        st[i].mass().eval_f64(&|_| None).expect("numeric")
                    } else {
                        0.0
                    }
                })
                .collect()
        })
        .collect();
    let solution = eigen::solve(&mass, &num(&k), Scaling::LargestComponent)
        .expect("the lumped mass matrix is positive definite");
    solution
        .eigenvalues
        .iter()
        .take(3)
        .map(|l| l.sqrt())
        .collect()
}

/// The study of a beam so supported, lumped at each number of stations given.
pub fn study(support: Support, stations: &[usize]) -> Study {
    let exact = exact_coefficients(support);
    let rows = stations
        .iter()
        .map(|&n| {
            let coefficients = lumped_coefficients(support, n);
            let errors = coefficients
                .iter()
                .zip(exact)
                .map(|(c, e)| (c - e) / e)
                .collect();
            Row {
                stations: n,
                coefficients,
                errors,
            }
        })
        .collect();
    Study {
        support,
        exact,
        rows,
    }
}
