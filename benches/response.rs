//! The forced response in numbers: a 1,000-point sweep of a 100-DOF dense model (every
//! entry of M and K non-zero, Rayleigh damping C = alpha M + beta K), one unit force, every
//! coordinate an output — by the direct route (a complex LU of Z(omega) per frequency) and
//! by the modal route (the sum over the real modes, modes computed once, outside the sweep);
//! and the modes themselves.

use criterion::{criterion_group, criterion_main, Criterion};
use mdof_input::response::Spacing;
use mdof_model::modal::eigen::{self, Dense, Scaling};
use mdof_model::response::sweep::{self, Excitation, RealModes};
use mdof_model::response::sweep_points;
use std::hint::black_box;
use std::time::Duration;

const N: usize = 100;
const POINTS: usize = 1000;

/// A deterministic pseudo-random number in [-1, 1).
fn lcg(state: &mut u64) -> f64 {
    *state = state
        .wrapping_mul(6364136223846793005)
        .wrapping_add(1442695040888963407);
    ((*state >> 11) as f64 / (1u64 << 53) as f64) * 2.0 - 1.0
}

/// A dense symmetric positive definite matrix: A A^T / n + shift I.
fn spd(seed: u64, scale: f64, shift: f64) -> Dense {
    let mut s = seed;
    let a: Vec<Vec<f64>> = (0..N)
        .map(|_| (0..N).map(|_| lcg(&mut s)).collect())
        .collect();
    (0..N)
        .map(|i| {
            (0..N)
                .map(|j| {
                    let d: f64 = (0..N).map(|k| a[i][k] * a[j][k]).sum();
                    scale * (d / N as f64 + if i == j { shift } else { 0.0 })
                })
                .collect()
        })
        .collect()
}

pub struct Model {
    pub m: Dense,
    pub c: Dense,
    pub k: Dense,
    pub omegas: Vec<f64>,
    pub modes: RealModes,
}

pub fn model() -> Model {
    let m = spd(1, 1.0, 1.0);
    let k = spd(2, 1e4, 0.5);
    let (alpha, beta) = (0.5, 2e-4);
    let c: Dense = (0..N)
        .map(|i| (0..N).map(|j| alpha * m[i][j] + beta * k[i][j]).collect())
        .collect();
    let sol = eigen::solve(&m, &k, Scaling::UnitModalMass).expect("SPD");
    let w: Vec<f64> = sol.eigenvalues.iter().map(|l| l.sqrt()).collect();
    let omegas = sweep_points(w[0] / 2.0, w[N - 1] * 2.0, POINTS, Spacing::Log);
    let damping = sol
        .modes
        .iter()
        .map(|u| eigen::dot(u, &eigen::mat_vec(&c, u)))
        .collect();
    let modes = RealModes {
        shapes: sol.modes.clone(),
        mass: sol.modal_mass.clone(),
        stiffness: sol.modal_stiffness.clone(),
        damping,
    };
    Model {
        m,
        c,
        k,
        omegas,
        modes,
    }
}

fn sweeps(cr: &mut Criterion) {
    let md = model();
    let b = [Excitation::unit(N, 0)];
    let outputs: Vec<usize> = (0..N).collect();
    // the two routes agree on this model
    let d = sweep::direct(&md.m, &md.c, &md.k, &b, &outputs, &md.omegas).unwrap();
    let s = sweep::modal(&md.modes, &b, &outputs, &md.omegas);
    let g = sweep::agreement(&d, &s).unwrap();
    assert!(g < 1e-8, "the routes differ by {g}");
    let mut group = cr.benchmark_group("response_sweep_100dof_1000pt");
    group
        .sample_size(10)
        .measurement_time(Duration::from_secs(12));
    group.bench_function("direct", |x| {
        x.iter(|| black_box(sweep::direct(&md.m, &md.c, &md.k, &b, &outputs, &md.omegas)))
    });
    group.bench_function("modal", |x| {
        x.iter(|| black_box(sweep::modal(&md.modes, &b, &outputs, &md.omegas)))
    });
    group.bench_function("modes", |x| {
        x.iter(|| black_box(eigen::solve(&md.m, &md.k, Scaling::UnitModalMass)))
    });
    group.finish();
}

criterion_group!(benches, sweeps);
criterion_main!(benches);
